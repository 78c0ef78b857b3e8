// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/OutputFiles.h>

#include <hydrosim/run/OutputColumns.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace hydrosim {

void appendCsvNumber(std::string& out, double v) {
    // 10 significant digits resolve 1e-12 m on a 10 mm stroke and are the same on every run.
    // to_chars with a precision is specified as printf's "%.10g" in the C locale, byte for byte
    // ("-1.234567891e-308", "-inf", "nan" and the like all fit in buf), without its cost.
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
    out.append(buf, r.ptr);
}

std::string csvHeader(const std::vector<std::string>& columns) {
    std::string out;
    for (const std::string& c : columns) {
        if (!out.empty()) out += ',';
        out += c;
    }
    return out += '\n';
}

void appendCsvRow(std::string& out, const double* values, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
        if (k > 0) out += ',';
        appendCsvNumber(out, values[k]);
    }
    out += '\n';
}

std::string timeseriesCsv(const RunResult& r) {
    std::string out = csvHeader(benchColumns(r.signalNames));
    out.reserve(r.rows.size() * 200);
    std::vector<double> row(kBenchPlantColumns + r.signalNames.size());
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
        benchRowValues(r, i, row.data());
        appendCsvRow(out, row.data(), row.size());
    }
    return out;
}

void addIndexes(nlohmann::ordered_json& j, const TrackingIndexes& m) {
    const std::array<double, kIndexCount> v = indexValues(m);
    for (std::size_t k = 0; k < kIndexCount; ++k) j[kIndexKeys[k]] = v[k];
}

nlohmann::ordered_json runStatisticsJson(double simTime_s, const RunStatistics& stats) {
    nlohmann::ordered_json j;
    j["sim_time_s"] = simTime_s;
    j["steps"] = stats.steps;
    j["steps_attempted"] = stats.stepsAttempted;
    j["realizations"] = stats.realizations;
    // The only field that differs between identical runs.
    j["wall_time_s"] = stats.wallTime_s;
    return j;
}

void writeTextFile(const std::filesystem::path& path, const std::string& content) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << content;
    f.close();
    if (!f) throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
}

std::string jsonFileText(const nlohmann::ordered_json& j) {
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

} // namespace hydrosim
