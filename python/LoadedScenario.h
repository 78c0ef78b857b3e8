// SPDX-License-Identifier: Apache-2.0
#pragma once
// A scenario file loaded as `hydrosim run` loads it (the bench's or a mechanism's, with --set
// overrides and the same checks and InputErrors), and its runs, for the Python module
// (python/Module.cpp): each run's columns in memory, its summary.json and its table as the command
// writes them. No Python here: the module adapts it.
#include "ColumnRecorder.h"

#include <hydrosim/run/ControllerMaker.h>
#include <hydrosim/run/MechanismSpec.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrosim::python {

// A run stopped because its caller asked (LoadedScenario::run's keepGoing).
class RunInterrupted : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RunOutput {
    bool mechanism = false;
    ColumnTable columns; // timeseries.csv's
    std::string summaryJson; // summary.json's text
    std::string table; // what `hydrosim run` prints
};

class LoadedScenario {
public:
    // sets: "PATH=VALUE" as --set takes them.
    LoadedScenario(const std::string& file, const std::vector<std::string>& sets);

    bool isMechanism() const { return !mechanism_.bench; }
    const std::string& name() const { return mechanism_.name; }
    const std::string& sourceFile() const { return mechanism_.sourceFile; }
    double duration_s() const { return mechanism_.simulation.duration_s; }
    std::vector<std::string> actuatorNames() const;
    // Actuator i's <controller>; std::out_of_range past the last.
    const ControllerSpec& controller(std::size_t i) const { return mechanism_.actuators.at(i).controller; }
    // The design model actuator i's model-based controller takes in a run (the mechanism built at
    // its initial pose); the default model where its controller is a PI.
    HydraulicDesignModel designModel(std::size_t i) const;

    // One run. maker may put other controllers in place of the file's (run/ControllerMaker.h);
    // labels[i], where given and not empty, names actuator i's controller in the outputs;
    // keepGoing, if set, is asked now and then whether to go on (ColumnRecorder). Throws
    // SimulationFailure as `hydrosim run` stops, RunInterrupted where keepGoing said no.
    RunOutput run(const ControllerMaker& maker = {}, const std::vector<std::string>& labels = {},
                  const std::function<bool()>& keepGoing = {}) const;

private:
    RunOutput runWith(ColumnRecorder& recorder, const ControllerMaker& maker,
                      const std::vector<std::string>& labels) const;

    MechanismSpec mechanism_; // a bench's is its one slider (MechanismSpec::bench)
};

} // namespace hydrosim::python
