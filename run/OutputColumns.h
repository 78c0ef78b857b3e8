// SPDX-License-Identifier: Apache-2.0
#pragma once
// The columns of a run's output rows (timeseries.csv's, docs/running.md), declared once for every
// observer (run/RunObserver.h) and for rows kept in memory:
// - the bench (a MechanismSpec made by benchAsMechanism): t, x1d, y, y_meas, e [m], u [V], xv [-],
//   P1, P2 [Pa], z [m], Ff [N], u_raw [V], ydot [m/s], Q1, Q2 [m^3/s], F_stop [N], then the
//   controller's logged signals;
// - a mechanism: t, then per actuator <actuator>.s, .s_ref, .e [m], .u [V], .P1, .P2 [Pa], .Ff [N];
//   then MechanismSystem::jointColumns(); then, with a <circuit>, its circuit.Ps [Pa],
//   circuit.Q_pump, circuit.Q_relief, circuit.Q_valves [m^3/s], circuit.V_acc [m^3].
#include <hydrosim/model/ControllerEventHandler.h>

#include <cstddef>
#include <string>
#include <vector>

namespace hydrosim {

class MechanismSystem;
struct MechanismSpec;
struct RunResult;

inline constexpr const char* kBenchColumns[] = {"t",  "x1d", "y",  "y_meas", "e",    "u",  "xv", "P1",
                                                "P2", "z",   "Ff", "u_raw",  "ydot", "Q1", "Q2", "F_stop"};
inline constexpr std::size_t kBenchPlantColumns = sizeof kBenchColumns / sizeof kBenchColumns[0];
inline constexpr const char* kActuatorColumns[] = {"s", "s_ref", "e", "u", "P1", "P2", "Ff"};
inline constexpr std::size_t kActuatorColumnCount = sizeof kActuatorColumns / sizeof kActuatorColumns[0];

// The bench's columns before the controller's signals, of one sample, into out[0 .. kBenchPlantColumns).
void benchRowValues(const SampleRecord& r, double* out);
// Row i of a bench's rows kept in memory (runScenario without observers), in benchColumns(r.signalNames).
void benchRowValues(const RunResult& r, std::size_t i, double* out);
// The bench's column names with these signals after them.
std::vector<std::string> benchColumns(const std::vector<std::string>& signalNames);

// The column of actuator i's quantity, one of kActuatorColumns ("e" say): "<actuator>.e" on a
// mechanism, the bench's own name for it on a bench (s is y, s_ref is x1d; e, u, P1, P2, Ff as they
// are). Throws std::invalid_argument for another quantity.
std::string actuatorColumn(const MechanismSpec& spec, std::size_t i, const std::string& quantity);

// Where name is among columns; std::logic_error if it is not (a layout the caller does not know).
std::size_t columnOf(const std::vector<std::string>& columns, const std::string& name);

// m's columns: the bench's (with its controller's signals) or the mechanism's.
std::vector<std::string> outputColumns(const MechanismSystem& m);
// One row of them at s (Stage::Position), each actuator's values from its last sample, latest[i]
// (and for the bench its controller's signals now); out holds outputColumns(m).size().
void outputValues(const MechanismSystem& m, const SimTK::State& s, const std::vector<const SampleRecord*>& latest,
                  double* out);

} // namespace hydrosim
