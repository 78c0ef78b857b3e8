// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs a mechanism scenario (run/MechanismSystem) to its end: each actuator's samples checked and
// recorded by its own RunRecorder (the bench's checks: pressures, volumes, finite values, the
// step budget, the wall time), the indexes per actuator over the reference's last period, and one
// output row per output interval handed to observers as the run goes, with the state, so that
// they can write timeseries.csv or draw the mechanism. The bench's runs (run/Simulation.h's
// runScenario, defined here) are this run of the bench as its one-slider mechanism
// (run/BenchMechanism), its one recorder seeing the bench's scenario and giving the bench's rows.
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Metrics.h>
#include <hydrosim/run/Simulation.h>

#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

// Every output interval, after every controller has sampled.
class MechanismObserver {
public:
    virtual ~MechanismObserver() = default;
    // Before the first row: the columns (mechanismColumns).
    virtual void begin(const MechanismSystem& m, const std::vector<std::string>& columns) = 0;
    // One row: values[0 .. columns.size()), the state realized to Stage::Position. Return false
    // to stop the run (an output that cannot take more); keep the reason to report it.
    virtual bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) = 0;
};

// The per-actuator columns, in this order after "t": <actuator>.s, .s_ref, .e [m], .u [V], .P1,
// .P2 [Pa], .Ff [N]; then MechanismSystem::jointColumns(); then, with a <circuit>, its
// circuit.Ps [Pa], circuit.Q_pump, circuit.Q_relief, circuit.Q_valves [m^3/s], circuit.V_acc [m^3].
inline constexpr const char* kActuatorColumns[] = {"s", "s_ref", "e", "u", "P1", "P2", "Ff"};
std::vector<std::string> mechanismColumns(const MechanismSystem& m);

struct ActuatorRunResult {
    std::string name;
    TrackingIndexes indexes; // last reference period
    double uMaxRun_V = 0; // peak |u| over the whole run
    double effectiveMass_kg = 0, designMass_kg = 0, staticForce_N = 0, midLength_m = 0;
    // The controller's payload estimate m^_p at the end [kg], for one that adapts a payload.
    std::optional<double> payloadEstimate_kg;
    // With entrained air (the plant's fluid.air_fraction > 0): the lowest absolute chamber pressure
    // of the run [Pa], how near vacuum an overrunning load took it.
    std::optional<double> minChamberPressureAbsolute_Pa;
};

struct MechanismRunResult {
    MechanismSpec spec;
    std::vector<ActuatorRunResult> actuators;
    // The worst of each index over the actuators (its window the common one).
    TrackingIndexes worst;
    double simTime_s = 0;
    RunStatistics stats;
    // Where a <circuit>'s pump work went over the run (physics/CircuitEnergy.h); none without one.
    std::optional<CircuitEnergy> energy;
};

// Throws SimulationFailure ("actuator 'boom': P1 = ... at t = ..."), InputError for a reference
// that leaves a stroke or a pose no actuator set can hold.
// options.rowSinks (for a one-actuator mechanism only) receive its actuator's rows as the bench's do.
MechanismRunResult runMechanism(const MechanismSpec& spec, const RunOptions& options = {},
                                const std::vector<MechanismObserver*>& observers = {});

} // namespace hydrosim
