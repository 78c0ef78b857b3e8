// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/OutputFiles.h>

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

std::string timeseriesHeader(const std::vector<std::string>& signalNames) {
    std::string out = "t,x1d,y,y_meas,e,u,xv,P1,P2,z,Ff,u_raw,ydot,Q1,Q2,F_stop";
    for (const auto& n : signalNames) {
        out += ',';
        out += n;
    }
    return out += '\n';
}

void timeseriesValues(const SampleRecord& s, double* out) {
    const ActuatorReadout& p = s.plant;
    const double v[kTimeseriesPlantColumns] = {s.t_s,
                                               s.ref.x_m,
                                               s.y_m,
                                               s.yMeasured_m,
                                               s.error_m,
                                               s.command_V,
                                               p.spool,
                                               p.P1_Pa,
                                               p.P2_Pa,
                                               p.bristle_m,
                                               p.frictionForce_N,
                                               s.commandRaw_V,
                                               p.strokeRate_m_per_s,
                                               p.Q1_m3_per_s,
                                               p.Q2_m3_per_s,
                                               p.endStopForce_N};
    std::copy(v, v + kTimeseriesPlantColumns, out);
}

void appendCsvRow(std::string& out, const double* values, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
        if (k > 0) out += ',';
        appendCsvNumber(out, values[k]);
    }
    out += '\n';
}

void appendTimeseriesRow(std::string& out, const SampleRecord& s, const double* signals, std::size_t signalCount) {
    double v[kTimeseriesPlantColumns];
    timeseriesValues(s, v);
    appendCsvRow(out, v, kTimeseriesPlantColumns);
    if (signalCount == 0) return;
    out.back() = ',';
    appendCsvRow(out, signals, signalCount);
}

std::string timeseriesCsv(const RunResult& r) {
    std::string out = timeseriesHeader(r.signalNames);
    out.reserve(r.rows.size() * 200);
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        appendTimeseriesRow(out, r.rows[i], r.signalRow(i), r.signalNames.size());
    return out;
}

void addIndexes(nlohmann::ordered_json& j, const TrackingIndexes& m) {
    const std::array<double, kIndexCount> v = indexValues(m);
    for (std::size_t k = 0; k < kIndexCount; ++k) j[kIndexKeys[k]] = v[k];
}

nlohmann::ordered_json summaryJson(const RunResult& r) {
    const ScenarioSpec& s = r.spec;
    const TrackingIndexes& m = r.indexes;
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["scenario_file"] = s.sourceFile;
    j["controller"] = s.controller.name();
    j["trajectory"] = toString(s.trajectory.type);
    j["trajectory_frequency_rad_per_s"] = s.trajectory.frequency_rad_per_s;
    j["Ts_s"] = s.controller.samplePeriod_s;
    j["index_window_s"] = {m.windowStart_s, m.windowEnd_s};
    addIndexes(j, m);
    j["u_max_run_V"] = r.uMaxRun_V;
    // The shape of a mechanism's summary (mechanism/MechanismOutputs): the one actuator, and the worst.
    nlohmann::ordered_json a;
    a["controller"] = s.controller.name();
    a["Ts_s"] = s.controller.samplePeriod_s;
    addIndexes(a, m);
    a["u_max_run_V"] = r.uMaxRun_V;
    a["design_mass_kg"] = s.designPlant.mass_kg;
    j["actuators"][kBenchActuatorName] = a;
    addIndexes(j["worst"], m);
    // Where an adaptation ended (theta_hat against the plant's true theta, docs/sweeps.md).
    if (!r.signalNames.empty() && r.finalSignals.size() == r.signalNames.size()) {
        nlohmann::ordered_json e;
        for (std::size_t i = 0; i < r.signalNames.size(); ++i) e[r.signalNames[i]] = r.finalSignals[i];
        j["estimates_end"] = e;
    }
    j["integrator"] = toString(s.simulation.integrator);
    j["accuracy"] = s.simulation.accuracy;
    j["bristle_rate_cap_per_s"] = std::isfinite(s.plant.actuator.bristleRateCap_per_s)
                                      ? nlohmann::ordered_json(s.plant.actuator.bristleRateCap_per_s)
                                      : nlohmann::ordered_json("inf");
    j.update(runStatisticsJson(r.simTime_s, r.stats));
    return j;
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

std::string summaryTable(const RunResult& r) {
    const TrackingIndexes& m = r.indexes;
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "  scenario      %s (%s, %s trajectory)\n"
                  "  window        last period, t = %.3f .. %.3f s\n"
                  "  Me            %.4f mm\n"
                  "  mu            %.4f mm\n"
                  "  sigma         %.4f mm\n"
                  "  peak |u|      %.3f V (whole run %.3f V)\n"
                  "  saturated     %.2f %% of samples\n"
                  "  integrator    %s, accuracy %g: %lld steps, %lld realizations\n"
                  "  time          %.2f s simulated in %.2f s wall (%.1fx real time)\n",
                  r.spec.name.c_str(), r.spec.controller.name().c_str(), toString(r.spec.trajectory.type),
                  m.windowStart_s, m.windowEnd_s, m.Me_m * 1e3, m.mu_m * 1e3, m.sigma_m * 1e3, m.uMax_V, r.uMaxRun_V,
                  100.0 * m.saturatedFraction, toString(r.spec.simulation.integrator), r.spec.simulation.accuracy,
                  r.stats.steps, r.stats.realizations, r.simTime_s, r.stats.wallTime_s,
                  r.simTime_s / std::max(r.stats.wallTime_s, 1e-9));
    return buf;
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

void writeSummary(const std::filesystem::path& dir, const RunResult& r) {
    writeTextFile(dir / "summary.json", jsonFileText(summaryJson(r)));
}

} // namespace hydrosim
