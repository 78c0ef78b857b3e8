// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/MechanismSimulation.h>

#include <hydrosim/physics/Fluid.h>
#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/MemoryLimit.h>
#include <hydrosim/run/RunRecorder.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

using namespace SimTK;

namespace hydrosim {

namespace {

// One output row every outputEvery samples, after every controller has sampled.
class OutputRows {
public:
    OutputRows(const MechanismSystem& m, long outputEvery, const std::vector<std::shared_ptr<RunRecorder>>& recorders,
               const std::vector<RunObserver*>& observers, std::size_t columns)
        : m_(m), every_(outputEvery), observers_(observers), values_(columns) {
        for (const auto& r : recorders) latest_.push_back(&r->lastRowSample());
    }

    bool operator()(const State& s, long sample) {
        if (sample % every_ != 0) return true;
        m_.system().realize(s, Stage::Position);
        outputValues(m_, s, latest_, values_.data());
        for (RunObserver* o : observers_)
            if (!o->row(m_, s, values_.data())) {
                failed = true;
                failedAt_s = s.getTime();
                return false;
            }
        return true;
    }

    bool failed = false;
    double failedAt_s = 0;

private:
    const MechanismSystem& m_;
    long every_;
    std::vector<const SampleRecord*> latest_;
    const std::vector<RunObserver*>& observers_;
    std::vector<double> values_;
};

TrackingIndexes worstOf(const std::vector<ActuatorRunResult>& actuators) {
    TrackingIndexes w = actuators.front().indexes;
    for (const ActuatorRunResult& a : actuators) {
        const TrackingIndexes& i = a.indexes;
        w.Me_m = std::max(w.Me_m, i.Me_m);
        w.mu_m = std::max(w.mu_m, i.mu_m);
        w.sigma_m = std::max(w.sigma_m, i.sigma_m);
        w.uMax_V = std::max(w.uMax_V, i.uMax_V);
        w.saturatedFraction = std::max(w.saturatedFraction, i.saturatedFraction);
    }
    return w;
}

} // namespace

namespace {

// What a run leaves: its result and each actuator's recorder.
struct Finished {
    MechanismRunResult result;
    std::vector<std::shared_ptr<RunRecorder>> recorders;
};

// A bench mechanism's (spec.bench) one recorder sees the bench's scenario whole, as the bench's
// always has, and its failures are not labelled with the actuator's name; keepRows: its recorder
// keeps the rows for runScenario's result.
Finished runOn(const MechanismSpec& spec, const RunOptions& options, const std::vector<RunObserver*>& observers,
               bool keepRows) {
    const auto wall0 = std::chrono::steady_clock::now();
    const std::size_t n = spec.actuators.size();
    if (spec.bench && n != 1) throw std::invalid_argument("runMechanism: a bench has one actuator");
    // Each actuator as the bench's recorder sees it: its cylinder, controller, sensor and the run.
    std::vector<ScenarioSpec> views(n);
    std::vector<std::shared_ptr<RunRecorder>> recorders;
    std::vector<std::shared_ptr<SampleSink>> sinks;
    std::vector<RunRecorder*> watched;
    std::vector<std::string> labels;
    if (!spec.bench) {
        // Every actuator's recorder reserves as much (the window and the sample clock are the run's).
        ScenarioSpec first;
        first.controller = spec.actuators.front().controller;
        first.simulation = spec.simulation;
        checkMemoryFits("the actuators' recorders of the index window", n,
                        RunRecorder::reservedBytes(first, spec.period_s(), false), spec.sourceFile);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const MechanismActuatorSpec& a = spec.actuators[i];
        ScenarioSpec& v = views[i];
        if (spec.bench) {
            // The bench's own, with the controller the mechanism spec gives (a caller may rename it).
            v = *spec.bench;
            v.controller = a.controller;
            recorders.push_back(std::make_shared<RunRecorder>(v, options.showProgress, keepRows));
            labels.push_back("");
        } else {
            v.name = spec.name;
            v.sourceFile = spec.sourceFile;
            v.plant = a.plant;
            v.controller = a.controller;
            v.sensor = a.sensor;
            v.simulation = spec.simulation;
            recorders.push_back(
                std::make_shared<RunRecorder>(v, spec.period_s(), options.showProgress && i == 0, false));
            labels.push_back("actuator '" + a.name + "': ");
        }
        sinks.push_back(recorders.back());
        watched.push_back(recorders.back().get());
    }
    MechanismSystem mechanism(spec, sinks, options.makeController);
    const std::vector<std::string> columns = outputColumns(mechanism);
    for (RunObserver* o : observers) o->begin(mechanism, columns, 0.0, recorders.front()->lastRow_s());
    const long outputEvery =
        std::max(1L, std::lround(spec.simulation.outputInterval_s / spec.actuators.front().controller.samplePeriod_s));
    auto output = std::make_shared<OutputRows>(mechanism, outputEvery, recorders, observers, columns.size());
    mechanism.onSample([output](const State& s, long sample) { return (*output)(s, sample); });
    const State initial = mechanism.makeInitialState();
    Integration run;
    try {
        std::function<void(const State&)> afterEveryStep;
        if (EnergyLedger* ledger = mechanism.energyLedger())
            afterEveryStep = [ledger](const State& s) { ledger->at(s); };
        run = integrate(mechanism.system(), initial, spec.simulation, watched, labels, options, wall0, afterEveryStep);
    } catch (const SimulationFailure&) {
        // An output that refused a row stopped the run: that is the reason, not the early stop.
        if (output->failed) throw SimulationFailure(output->failedAt_s, "an output file cannot take more rows");
        throw;
    }

    Finished f;
    MechanismRunResult& r = f.result;
    r.spec = spec;
    for (std::size_t i = 0; i < n; ++i) {
        ActuatorRunResult a;
        a.name = spec.actuators[i].name;
        a.indexes = computeIndexes(recorders[i]->errors(), spec.period_s());
        a.uMaxRun_V = recorders[i]->uMax_V();
        a.effectiveMass_kg = mechanism.effectiveMass_kg(i);
        a.designMass_kg = mechanism.designMass_kg(i);
        a.staticForce_N = mechanism.staticForce_N(i);
        a.midLength_m = spec.actuators[i].midLength_m;
        if (spec.actuators[i].plant.actuator.airFraction > 0)
            a.minChamberPressureAbsolute_Pa = recorders[i]->minChamberPressure_Pa() + kAtmosphere_Pa;
        const Controller& c = mechanism.controller(i);
        a.signalNames = c.signalNames();
        a.finalSignals.resize(a.signalNames.size());
        c.signalValues(a.finalSignals.data());
        for (std::size_t k = 0; k < a.signalNames.size(); ++k)
            if (a.signalNames[k] == "payload_hat_kg") a.payloadEstimate_kg = a.finalSignals[k];
        r.actuators.push_back(a);
    }
    r.worst = worstOf(r.actuators);
    if (EnergyLedger* ledger = mechanism.energyLedger()) r.energy = ledger->energy();
    r.simTime_s = run.simTime_s;
    r.stats = run.stats;
    r.stats.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    f.recorders = std::move(recorders);
    return f;
}

} // namespace

MechanismRunResult runMechanism(const MechanismSpec& spec, const RunOptions& options,
                                const std::vector<RunObserver*>& observers) {
    return runOn(spec, options, observers, false).result;
}

RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options, const std::vector<RunObserver*>& observers) {
    Finished f = runOn(benchAsMechanism(spec), options, observers, observers.empty());
    RunRecorder& recorder = *f.recorders.front();
    const ActuatorRunResult& a = f.result.actuators.front();
    RunResult r;
    r.spec = spec;
    r.simTime_s = f.result.simTime_s;
    r.indexes = a.indexes;
    r.uMaxRun_V = a.uMaxRun_V;
    r.rows = std::move(recorder.rows());
    r.signalNames = a.signalNames;
    r.signalValues = std::move(recorder.signalValues());
    r.finalSignals = a.finalSignals;
    r.stats = f.result.stats;
    return r;
}

} // namespace hydrosim
