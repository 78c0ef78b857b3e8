// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs a mechanism scenario (run/MechanismSystem) to its end: each actuator's samples checked and
// recorded by its own RunRecorder (the bench's checks: pressures, volumes, finite values, the
// step budget, the wall time), the indexes per actuator over the reference's last period, and one
// output row per output interval handed to observers (run/RunObserver.h) as the run goes, with
// the state, so that they can write timeseries.csv or draw the mechanism. A bench scenario is this
// run of its one-slider mechanism (run/BenchMechanism): its one recorder sees the bench's scenario
// and its rows have the bench's columns (run/OutputColumns.h); run/Simulation.h's runScenario,
// defined here, is that run with the bench's result.
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Metrics.h>
#include <hydrosim/run/OutputColumns.h>
#include <hydrosim/run/RunObserver.h>
#include <hydrosim/run/Simulation.h>

#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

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
    // Its controller's logged signals at the run's last sample (an adaptation's end, say).
    std::vector<std::string> signalNames;
    std::vector<double> finalSignals;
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

// Any scenario: a mechanism, or a bench made a mechanism by benchAsMechanism. Throws
// SimulationFailure ("actuator 'boom': P1 = ... at t = ..."; the bench's without the label),
// InputError for a reference that leaves a stroke or a pose no actuator set can hold.
MechanismRunResult runMechanism(const MechanismSpec& spec, const RunOptions& options = {},
                                const std::vector<RunObserver*>& observers = {});

} // namespace hydrosim
