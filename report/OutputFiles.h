#pragma once
// The files a run leaves in its output directory, each written whole or not at all (a temporary
// file in the same directory, then rename):
//   timeseries.csv  one row per output interval, SI units (columns in README.md)
//   summary.json    scenario, tracking indexes over the last reference period, run statistics
#include <hydrosim/run/Simulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hydrosim {

std::string timeseriesCsv(const RunResult& r);
// Appends v as timeseries.csv writes every number: printf's "%.10g", byte for byte.
void appendCsvNumber(std::string& out, double v);
nlohmann::ordered_json summaryJson(const RunResult& r);
// A readable table of the summary for the terminal (mm and V).
std::string summaryTable(const RunResult& r);

// The output folder cannot be used: not creatable, not a directory, not writable, or a target in
// it that cannot be replaced. The message names the path and why.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Creates dir if needed and checks that a file can be written in it and that each of targets, if
// it exists, is a regular file that can be replaced; throws OutputError. Called before a
// simulation runs, so a bad --out costs no simulation.
void prepareOutputDirectory(const std::filesystem::path& dir, const std::vector<std::string>& targets = {});
// Throws OutputError if dir/name exists and is not a regular file.
void checkReplaceable(const std::filesystem::path& dir, const std::string& name);

// Writes every (name, content) pair into dir as temporaries first and renames them only when all
// were written; if a rename fails, the files already renamed are removed too, so dir holds this
// run's whole set or none of it. Temporaries of killed runs are removed. Throws OutputError.
void writeFilesAtomically(const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& files);

void writeRunOutputs(const std::filesystem::path& dir, const RunResult& r);

} // namespace hydrosim
