// SPDX-License-Identifier: Apache-2.0
#pragma once
// The files a run leaves in its output folder (written into an OutputSet's staging folder, so
// they appear together or not at all; report/OutputSet.h):
//   timeseries.csv  one row per output interval, SI units (run/OutputColumns.h, docs/running.md);
//                   streamed as the run goes by report/TimeseriesWriter.h, or whole from rows held in memory
//   summary.json    report/RunSummary.h
// and the pieces every such file is written with.
#include <hydrosim/run/Simulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hydrosim {

// The header line of a CSV of these columns (run/OutputColumns.h), comma-separated, with its newline.
std::string csvHeader(const std::vector<std::string>& columns);
// count numbers, comma-separated, then a newline.
void appendCsvRow(std::string& out, const double* values, std::size_t count);
// The bench's timeseries.csv from a result whose rows are in memory (runScenario without
// observers), byte for byte as report/TimeseriesWriter streams it.
std::string timeseriesCsv(const RunResult& r);
// Appends v as timeseries.csv writes every number: printf's "%.10g", byte for byte.
void appendCsvNumber(std::string& out, double v);
// The indexes under their keys (input/IndexTable.h), in that order: the one writer of them.
void addIndexes(nlohmann::ordered_json& j, const TrackingIndexes& m);
// A summary's last fields: sim_time_s, steps, steps_attempted, realizations, wall_time_s.
nlohmann::ordered_json runStatisticsJson(double simTime_s, const RunStatistics& stats);

// The output folder cannot be used (not creatable, not a directory, not writable, holding what
// hydrosim did not write) or a file in it cannot be written. The message names the path and why.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writes content into path (created or truncated); throws OutputError naming the path.
void writeTextFile(const std::filesystem::path& path, const std::string& content);
// The text of every JSON file hydrosim writes: indented by 2, non-UTF-8 text (a name, a path) with
// U+FFFD in its place, a newline at the end.
std::string jsonFileText(const nlohmann::ordered_json& j);

} // namespace hydrosim
