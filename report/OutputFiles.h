#pragma once
// The files a run leaves in its output directory, each written whole or not at all (a temporary
// file in the same directory, then rename):
//   timeseries.csv  one row per output interval, SI units (columns in README.md)
//   summary.json    scenario, tracking indexes over the last reference period, run statistics
#include <hydrosim/run/Simulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace hydrosim {

std::string timeseriesCsv(const RunResult& r);
// Appends v as timeseries.csv writes every number: printf's "%.10g", byte for byte.
void appendCsvNumber(std::string& out, double v);
nlohmann::ordered_json summaryJson(const RunResult& r);
// A readable table of the summary for the terminal (mm and V).
std::string summaryTable(const RunResult& r);

// Writes every (name, content) pair into dir as temporaries first and renames them only when all
// were written, so a failed run leaves none of them. Creates dir if needed. Throws on I/O errors.
void writeFilesAtomically(const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& files);

void writeRunOutputs(const std::filesystem::path& dir, const RunResult& r);

} // namespace hydrosim
