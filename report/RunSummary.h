// SPDX-License-Identifier: Apache-2.0
#pragma once
// A run's summary.json and the table `hydrosim run` prints, for any scenario: per actuator its
// controller, Ts, the tracking indexes over the last reference period (Me_mm, mu_mm, sigma_mm,
// u_max_V, saturated_fraction), u_max_run_V and design mass (a mechanism's also its effective
// mass, static force, mid-stroke length, payload estimate and lowest chamber pressure), the worst
// of each index, a <circuit>'s energy, the run's statistics. A bench's summary (a MechanismSpec
// made by benchAsMechanism, or runScenario's RunResult) keeps the bench's own fields before that
// shape: scenario, controller, trajectory, Ts, its indexes at the top level, estimates_end (the
// controller's signals at the end), the integrator and the bristle rate cap.
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/Simulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace hydrosim {

nlohmann::ordered_json summaryJson(const MechanismRunResult& r);
nlohmann::ordered_json summaryJson(const RunResult& r);
// A readable table for the terminal (mm, V, kg, N).
std::string summaryTable(const MechanismRunResult& r);
std::string summaryTable(const RunResult& r);
// dir/summary.json; throws OutputError.
void writeSummary(const std::filesystem::path& dir, const MechanismRunResult& r);
void writeSummary(const std::filesystem::path& dir, const RunResult& r);

} // namespace hydrosim
