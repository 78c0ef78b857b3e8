// SPDX-License-Identifier: Apache-2.0
#include "LoadedScenario.h"

#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>

#include <cmath>

namespace hydrosim::python {

LoadedScenario::LoadedScenario(const std::string& file, const std::vector<std::string>& sets) {
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parseOverride(s));
    mechanism_ = loadAnyScenario(file, overrides);
}

std::vector<std::string> LoadedScenario::actuatorNames() const {
    std::vector<std::string> names;
    for (const MechanismActuatorSpec& a : mechanism_.actuators) names.push_back(a.name);
    return names;
}

HydraulicDesignModel LoadedScenario::designModel(std::size_t i) const {
    if (i >= mechanism_.actuators.size()) throw std::out_of_range("no actuator " + std::to_string(i));
    const MechanismSystem built(mechanism_, std::vector<std::shared_ptr<SampleSink>>(mechanism_.actuators.size()));
    return built.designModel(i);
}

RunOutput LoadedScenario::run(const ControllerMaker& maker, const std::vector<std::string>& labels,
                              const std::function<bool()>& keepGoing) const {
    const SimulationSpec& sim = mechanism_.simulation;
    ColumnRecorder recorder(static_cast<std::size_t>(std::ceil(sim.duration_s / sim.outputInterval_s)) + 2, keepGoing);
    try {
        return runWith(recorder, maker, labels);
    } catch (const SimulationFailure& e) {
        if (recorder.interrupted()) throw RunInterrupted("interrupted at " + std::to_string(e.time_s()) + " s");
        throw;
    }
}

RunOutput LoadedScenario::runWith(ColumnRecorder& recorder, const ControllerMaker& maker,
                                  const std::vector<std::string>& labels) const {
    RunOptions options;
    options.makeController = maker;
    RunOutput out;
    MechanismSpec spec = mechanism_;
    for (std::size_t i = 0; i < labels.size() && i < spec.actuators.size(); ++i)
        if (!labels[i].empty()) spec.actuators[i].controller.composition.name = labels[i];
    const MechanismRunResult r = runMechanism(spec, options, {&recorder});
    out.mechanism = isMechanism();
    out.summaryJson = jsonFileText(summaryJson(r));
    out.table = summaryTable(r);
    out.columns = recorder.take();
    return out;
}

} // namespace hydrosim::python
