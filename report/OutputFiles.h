// SPDX-License-Identifier: Apache-2.0
#pragma once
// The files a run leaves in its output folder (written into an OutputSet's staging folder, so
// they appear together or not at all; report/OutputSet.h):
//   timeseries.csv  one row per output interval, SI units (columns in docs/running.md); streamed as the
//                   run goes by report/TimeseriesWriter.h, or whole from rows held in memory
//   summary.json    scenario, tracking indexes over the last reference period, run statistics
#include <hydrosim/run/Simulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hydrosim {

// The header line of timeseries.csv and one row of it (both end in a newline).
std::string timeseriesHeader(const std::vector<std::string>& signalNames);
// The columns before the controller's signals: t, x1d, y, ..., F_stop; a sample's values of them.
inline constexpr std::size_t kTimeseriesPlantColumns = 16;
void timeseriesValues(const SampleRecord& s, double* out);
// count numbers, comma-separated, then a newline.
void appendCsvRow(std::string& out, const double* values, std::size_t count);
void appendTimeseriesRow(std::string& out, const SampleRecord& s, const double* signals, std::size_t signalCount);
// The whole file from a result whose rows are in memory.
std::string timeseriesCsv(const RunResult& r);
// Appends v as timeseries.csv writes every number: printf's "%.10g", byte for byte.
void appendCsvNumber(std::string& out, double v);
nlohmann::ordered_json summaryJson(const RunResult& r);
// The indexes under their keys (input/IndexTable.h), in that order: the one writer of them.
void addIndexes(nlohmann::ordered_json& j, const TrackingIndexes& m);
// A summary's last fields: sim_time_s, steps, steps_attempted, realizations, wall_time_s.
nlohmann::ordered_json runStatisticsJson(double simTime_s, const RunStatistics& stats);
// A readable table of the summary for the terminal (mm and V).
std::string summaryTable(const RunResult& r);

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
// DIR/summary.json; non-UTF-8 text (a name, a path) is written with U+FFFD in its place.
void writeSummary(const std::filesystem::path& dir, const RunResult& r);

} // namespace hydrosim
