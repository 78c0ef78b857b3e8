// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs a scenario to its end with the chosen Simbody integrator, records the controller's samples,
// watches for divergence, and computes the tracking indexes over the reference's last period.
#include <hydrosim/model/ControllerEventHandler.h>
#include <hydrosim/run/ControllerMaker.h>
#include <hydrosim/run/Metrics.h>
#include <hydrosim/run/RunObserver.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <chrono>
#include <functional>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrosim {

// The simulation left the model's range or the integrator gave up; what() says when and why.
// The integrator's tolerance on constraint errors (loop closures, <mimic> couplers) [m or rad].
constexpr double kConstraintTolerance = 1e-8;

class SimulationFailure : public std::runtime_error {
public:
    // details: what the integrator itself said (Simbody's exception text, several lines), if any.
    SimulationFailure(double t_s, const std::string& why, std::string details = "");
    double time_s() const { return t_s_; } // when [s]
    const std::string& reason() const { return reason_; } // why, without the time
    const std::string& details() const { return details_; }

private:
    double t_s_;
    std::string reason_, details_;
};

struct RunOptions {
    bool showProgress = false; // a progress line on stderr (only worth it on a terminal)
    // Stop with a SimulationFailure once the run has taken this much wall time [s]; infinity =
    // no limit. Unlike the step budget this depends on the machine, so it is only an option.
    double maxWall_s = INFINITY;
    // Where that wall time counts from (a command that runs several, like compare, gives its own
    // start); by default the run's start.
    std::optional<std::chrono::steady_clock::time_point> wallStart;
    // If set, it may make each actuator's controller in place of the scenario's (run/ControllerMaker.h).
    ControllerMaker makeController;
};

struct RunStatistics {
    long long steps = 0, stepsAttempted = 0, realizations = 0;
    double wallTime_s = 0;
};

struct RunResult {
    ScenarioSpec spec;
    std::vector<SampleRecord> rows; // one per output interval (none when observers took them)
    std::vector<std::string> signalNames; // the controller's logged signals
    std::vector<double> signalValues; // row-major, signalNames.size() per row of rows
    std::vector<double> finalSignals; // the signals at the run's last sample (with or without observers)
    const double* signalRow(std::size_t row) const { return signalValues.data() + row * signalNames.size(); }
    TrackingIndexes indexes; // last reference period
    double uMaxRun_V = 0; // peak |u| over the whole run
    double simTime_s = 0;
    RunStatistics stats;
};

// A bench scenario's run: its bench as the mechanism with one slider (run/BenchMechanism) on the
// mechanisms' system and run (runMechanism, run/MechanismSimulation.h), with the bench's result.
// Its rows go to the observers as the run goes (run/RunObserver.h; one that refuses a row stops
// the run: SimulationFailure) or, without any, are kept in RunResult::rows and signalValues.
RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options = {},
                      const std::vector<RunObserver*>& observers = {});

class RunRecorder;

struct Integration {
    double simTime_s = 0;
    RunStatistics stats; // wallTime_s from wall0 to the end of the integration
};
// Integrates system from initial to sim.duration_s with sim's integrator, its samples going to
// the recorders (each watching the integrator's budget and the wall time). Throws
// SimulationFailure for the first failure in time, its reason prefixed by that recorder's label
// ("actuator 'boom': "; "" for the bench's one). afterEveryStep, if given, sees the state at the
// start and after every internal step of the integrator (which then returns at each).
Integration integrate(SimTK::MultibodySystem& system, const SimTK::State& initial, const SimulationSpec& sim,
                      const std::vector<RunRecorder*>& recorders, const std::vector<std::string>& labels,
                      const RunOptions& options, std::chrono::steady_clock::time_point wall0,
                      const std::function<void(const SimTK::State&)>& afterEveryStep = {});

} // namespace hydrosim
