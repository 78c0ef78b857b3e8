// SPDX-License-Identifier: Apache-2.0
#include "LoadedScenario.h"

#include <hydrosim/input/InputError.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/mechanism/MechanismOutputs.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Simulation.h>

#include <cmath>

namespace hydrosim::python {

LoadedScenario::LoadedScenario(const std::string& file, const std::vector<std::string>& sets) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the scenario file: " + why);
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parseOverride(s));
    if (isMechanismScenario(text)) mechanism_ = parseMechanismScenario(text, file, overrides);
    else {
        bench_ = parseScenario(text, file, overrides);
        mechanism_ = benchAsMechanism(*bench_);
    }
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
    if (bench_) {
        ScenarioSpec spec = *bench_;
        if (!labels.empty() && !labels.front().empty()) spec.controller.composition.name = labels.front();
        options.rowSinks = {&recorder};
        const RunResult r = runScenario(spec, options);
        out.summaryJson = jsonFileText(summaryJson(r));
        out.table = summaryTable(r);
    } else {
        MechanismSpec spec = mechanism_;
        for (std::size_t i = 0; i < labels.size() && i < spec.actuators.size(); ++i)
            if (!labels[i].empty()) spec.actuators[i].controller.composition.name = labels[i];
        const MechanismRunResult r = runMechanism(spec, options, {&recorder});
        out.mechanism = true;
        out.summaryJson = jsonFileText(mechanismSummaryJson(r));
        out.table = mechanismSummaryTable(r);
    }
    out.columns = recorder.take();
    return out;
}

} // namespace hydrosim::python
