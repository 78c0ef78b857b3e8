// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/RunSummary.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hydrosim {

namespace {

nlohmann::ordered_json indexesJson(const TrackingIndexes& m) {
    nlohmann::ordered_json j;
    addIndexes(j, m);
    return j;
}

// Where the circuit's pump work went (physics/CircuitEnergy.h), pressures from the tank.
nlohmann::ordered_json energyJson(const CircuitEnergy& e, const MechanismSpec& s) {
    using A = CircuitEnergy::Actuator;
    nlohmann::ordered_json j;
    j["pump_work_J"] = e.pumpWork_J;
    j["rod_work_J"] = e.total(&A::rodWork_J);
    j["valve_loss_J"] = e.total(&A::valveLoss_J);
    j["relief_loss_J"] = e.reliefLoss_J;
    j["leakage_loss_J"] = e.total(&A::leakageLoss_J);
    j["stored_change_J"] = e.storedChange_J();
    j["node_stored_change_J"] = e.nodeStored_J;
    j["accumulator_stored_change_J"] = e.accumulatorStored_J;
    j["residual_J"] = e.residual_J();
    j["residual_fraction_of_pump_work"] = e.pumpWork_J != 0 ? e.residual_J() / e.pumpWork_J : 0.0;
    nlohmann::ordered_json actuators = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < e.actuators.size(); ++k) {
        const A& a = e.actuators[k];
        actuators[s.actuators[s.circuit->feeds[k]].name] = {{"rod_work_J", a.rodWork_J},
                                                            {"valve_loss_J", a.valveLoss_J},
                                                            {"leakage_loss_J", a.leakageLoss_J},
                                                            {"stored_change_J", a.chamberStored_J}};
    }
    j["actuators"] = actuators;
    return j;
}

std::string energyTable(const CircuitEnergy& e, const MechanismSpec& s) {
    using A = CircuitEnergy::Actuator;
    char buf[256];
    std::string out = "  energy [kJ]   pump work   rod work  valve loss  relief loss  leakage loss  stored change\n";
    for (std::size_t k = 0; k < e.actuators.size(); ++k) {
        const A& a = e.actuators[k];
        std::snprintf(buf, sizeof buf, "  %-13s %9s %10.4f %11.4f %12s %13.4f %14.4f\n",
                      s.actuators[s.circuit->feeds[k]].name.c_str(), "", a.rodWork_J * 1e-3, a.valveLoss_J * 1e-3, "",
                      a.leakageLoss_J * 1e-3, a.chamberStored_J * 1e-3);
        out += buf;
    }
    std::snprintf(buf, sizeof buf, "  %-13s %9.4f %10.4f %11.4f %12.4f %13.4f %14.4f   (node %.4f, accumulator %.4f)\n",
                  "circuit", e.pumpWork_J * 1e-3, e.total(&A::rodWork_J) * 1e-3, e.total(&A::valveLoss_J) * 1e-3,
                  e.reliefLoss_J * 1e-3, e.total(&A::leakageLoss_J) * 1e-3, e.storedChange_J() * 1e-3,
                  e.nodeStored_J * 1e-3, e.accumulatorStored_J * 1e-3);
    out += buf;
    std::snprintf(buf, sizeof buf, "  %-13s %.4g J, %.2g %% of the pump work\n", "residual", e.residual_J(),
                  e.pumpWork_J != 0 ? 100 * e.residual_J() / e.pumpWork_J : 0.0);
    return out + buf;
}

nlohmann::ordered_json mechanismJson(const MechanismRunResult& r) {
    const MechanismSpec& s = r.spec;
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["scenario_file"] = s.sourceFile;
    j["urdf_file"] = s.urdf->fileName();
    j["index_window_s"] = {r.worst.windowStart_s, r.worst.windowEnd_s};
    nlohmann::ordered_json actuators = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < r.actuators.size(); ++i) {
        const ActuatorRunResult& a = r.actuators[i];
        nlohmann::ordered_json x;
        x["controller"] = s.actuators[i].controller.name();
        x["Ts_s"] = s.actuators[i].controller.samplePeriod_s;
        x.update(indexesJson(a.indexes));
        x["u_max_run_V"] = a.uMaxRun_V;
        x["effective_mass_kg"] = a.effectiveMass_kg;
        x["design_mass_kg"] = a.designMass_kg;
        x["static_force_N"] = a.staticForce_N;
        x["mid_length_m"] = a.midLength_m;
        if (a.payloadEstimate_kg) x["payload_estimate_kg"] = *a.payloadEstimate_kg;
        if (a.minChamberPressureAbsolute_Pa) x["chamber_pressure_min_absolute_Pa"] = *a.minChamberPressureAbsolute_Pa;
        actuators[a.name] = x;
    }
    j["actuators"] = actuators;
    // The payload the plant carries (which the controllers do not know), beside their estimates.
    if (s.payload) j["payload"] = {{"link", s.payload->point.link}, {"mass_kg", s.payload->mass_kg}};
    // What <mechanism balance_inertia="true"> changed in the URDF, so that no repair goes unseen.
    for (const UrdfInertiaBalance& b : s.inertiaBalanced) {
        const SimTK::Vec3& p = b.principalMoments_kg_m2;
        j["inertia_balanced"].push_back({{"link", b.link},
                                         {"where", b.where},
                                         {"principal_moments_kg_m2", {p[0], p[1], p[2]}},
                                         {"balanced_kg_m2", b.balanced_kg_m2}});
    }
    if (r.energy) j["energy"] = energyJson(*r.energy, s);
    j["worst"] = indexesJson(r.worst);
    j["integrator"] = toString(s.simulation.integrator);
    j["accuracy"] = s.simulation.accuracy;
    j.update(runStatisticsJson(r.simTime_s, r.stats));
    return j;
}

std::string mechanismTable(const MechanismRunResult& r) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "  scenario      %s (%zu actuator%s), indexes over t = %.3f .. %.3f s\n",
                  r.spec.name.c_str(), r.actuators.size(), r.actuators.size() == 1 ? "" : "s", r.worst.windowStart_s,
                  r.worst.windowEnd_s);
    std::string out = buf;
    out +=
        "  actuator      controller   Me [mm]   mu [mm]  sigma [mm]  |u|max [V]  sat. [%]  m_eff [kg]  F_static [N]\n";
    auto line = [&](const std::string& name, const char* controller, const TrackingIndexes& m, double meff, double F) {
        std::snprintf(buf, sizeof buf, "  %-13s %-10s %9.4f %9.4f %11.4f %11.3f %9.2f %11.4g %13.5g\n", name.c_str(),
                      controller, m.Me_m * 1e3, m.mu_m * 1e3, m.sigma_m * 1e3, m.uMax_V, 100 * m.saturatedFraction,
                      meff, F);
        out += buf;
    };
    for (std::size_t i = 0; i < r.actuators.size(); ++i) {
        const ActuatorRunResult& a = r.actuators[i];
        line(a.name, r.spec.actuators[i].controller.name().c_str(), a.indexes, a.effectiveMass_kg, a.staticForce_N);
    }
    std::snprintf(buf, sizeof buf, "  %-13s %-10s %9.4f %9.4f %11.4f %11.3f %9.2f\n", "worst", "", r.worst.Me_m * 1e3,
                  r.worst.mu_m * 1e3, r.worst.sigma_m * 1e3, r.worst.uMax_V, 100 * r.worst.saturatedFraction);
    out += buf;
    std::string estimates;
    for (const ActuatorRunResult& a : r.actuators)
        if (a.payloadEstimate_kg) {
            std::snprintf(buf, sizeof buf, "%s %s %.3f kg", estimates.empty() ? "" : ",", a.name.c_str(),
                          *a.payloadEstimate_kg);
            estimates += buf;
        }
    for (const ActuatorRunResult& a : r.actuators)
        if (a.minChamberPressureAbsolute_Pa) {
            std::snprintf(buf, sizeof buf, "  %-13s lowest chamber pressure %.4g kPa absolute (entrained air)\n",
                          a.name.c_str(), *a.minChamberPressureAbsolute_Pa * 1e-3);
            out += buf;
        }
    if (r.spec.payload || !estimates.empty()) {
        if (r.spec.payload)
            std::snprintf(buf, sizeof buf, "  payload       %.3f kg on %s", r.spec.payload->mass_kg,
                          r.spec.payload->point.link.c_str());
        else std::snprintf(buf, sizeof buf, "  payload       none");
        out += buf;
        out += estimates.empty() ? "\n" : "; estimated at the end by" + estimates + "\n";
    }
    if (r.energy) out += energyTable(*r.energy, r.spec);
    for (const UrdfInertiaBalance& b : r.spec.inertiaBalanced) {
        const SimTK::Vec3& p = b.principalMoments_kg_m2;
        std::snprintf(buf, sizeof buf,
                      "  inertia       link '%s' balanced (balance_inertia): principal moments %.4g, %.4g, %.4g kg "
                      "m^2 -> %.4g each\n",
                      b.link.c_str(), p[0], p[1], p[2], b.balanced_kg_m2);
        out += buf;
    }
    std::snprintf(buf, sizeof buf,
                  "  integrator    %s, accuracy %g: %lld steps, %lld realizations\n"
                  "  time          %.2f s simulated in %.2f s wall (%.1fx real time)\n",
                  toString(r.spec.simulation.integrator), r.spec.simulation.accuracy, r.stats.steps,
                  r.stats.realizations, r.simTime_s, r.stats.wallTime_s,
                  r.simTime_s / std::max(r.stats.wallTime_s, 1e-9));
    return out + buf;
}

// The bench's summary: its own fields first, as it always had them, then a mechanism's shape
// (the one actuator, and the worst), so that a reader of summaries needs no branch for it.
struct BenchRun {
    const ScenarioSpec& s;
    std::string controller;
    const TrackingIndexes& m;
    double uMaxRun_V;
    const std::vector<std::string>& signalNames;
    const std::vector<double>& finalSignals;
    double simTime_s;
    const RunStatistics& stats;
};

nlohmann::ordered_json benchJson(const BenchRun& r) {
    const ScenarioSpec& s = r.s;
    const TrackingIndexes& m = r.m;
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["scenario_file"] = s.sourceFile;
    j["controller"] = r.controller;
    j["trajectory"] = toString(s.trajectory.type);
    j["trajectory_frequency_rad_per_s"] = s.trajectory.frequency_rad_per_s;
    j["Ts_s"] = s.controller.samplePeriod_s;
    j["index_window_s"] = {m.windowStart_s, m.windowEnd_s};
    addIndexes(j, m);
    j["u_max_run_V"] = r.uMaxRun_V;
    nlohmann::ordered_json a;
    a["controller"] = r.controller;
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

std::string benchTable(const BenchRun& r) {
    const TrackingIndexes& m = r.m;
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
                  r.s.name.c_str(), r.controller.c_str(), toString(r.s.trajectory.type), m.windowStart_s, m.windowEnd_s,
                  m.Me_m * 1e3, m.mu_m * 1e3, m.sigma_m * 1e3, m.uMax_V, r.uMaxRun_V, 100.0 * m.saturatedFraction,
                  toString(r.s.simulation.integrator), r.s.simulation.accuracy, r.stats.steps, r.stats.realizations,
                  r.simTime_s, r.stats.wallTime_s, r.simTime_s / std::max(r.stats.wallTime_s, 1e-9));
    return buf;
}

BenchRun benchRun(const RunResult& r) {
    return {r.spec,        r.spec.controller.name(), r.indexes,   r.uMaxRun_V,
            r.signalNames, r.finalSignals,           r.simTime_s, r.stats};
}

BenchRun benchRun(const MechanismRunResult& r) {
    const ActuatorRunResult& a = r.actuators.front();
    return {*r.spec.bench, r.spec.actuators.front().controller.name(),
            a.indexes,     a.uMaxRun_V,
            a.signalNames, a.finalSignals,
            r.simTime_s,   r.stats};
}

} // namespace

nlohmann::ordered_json summaryJson(const MechanismRunResult& r) {
    return r.spec.bench ? benchJson(benchRun(r)) : mechanismJson(r);
}

nlohmann::ordered_json summaryJson(const RunResult& r) { return benchJson(benchRun(r)); }

std::string summaryTable(const MechanismRunResult& r) {
    return r.spec.bench ? benchTable(benchRun(r)) : mechanismTable(r);
}

std::string summaryTable(const RunResult& r) { return benchTable(benchRun(r)); }

void writeSummary(const std::filesystem::path& dir, const MechanismRunResult& r) {
    writeTextFile(dir / "summary.json", jsonFileText(summaryJson(r)));
}

void writeSummary(const std::filesystem::path& dir, const RunResult& r) {
    writeTextFile(dir / "summary.json", jsonFileText(summaryJson(r)));
}

} // namespace hydrosim
