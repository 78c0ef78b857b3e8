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

// The last output row an actuator's recorder gave: what the output handler reads.
class LatestRow : public RowSink {
public:
    void begin(const std::vector<std::string>&, double, double) override {}
    bool row(const SampleRecord& r, const double*) override {
        last = r;
        return true;
    }
    SampleRecord last;
};

// One output row every outputEvery samples, after every controller has sampled.
class OutputRows {
public:
    OutputRows(const MechanismSystem& m, long outputEvery, const std::vector<LatestRow>& latest,
               const std::vector<MechanismObserver*>& observers, std::size_t columns)
        : m_(m), every_(outputEvery), latest_(latest), observers_(observers), values_(columns) {}

    bool operator()(const State& s, long sample) {
        if (sample % every_ != 0) return true;
        m_.system().realize(s, Stage::Position);
        const double t = s.getTime();
        double* v = values_.data();
        *v++ = t;
        for (const LatestRow& a : latest_) {
            const SampleRecord& r = a.last;
            for (double x :
                 {r.y_m, r.ref.x_m, r.error_m, r.command_V, r.plant.P1_Pa, r.plant.P2_Pa, r.plant.frictionForce_N})
                *v++ = x;
        }
        m_.jointValues(s, v);
        m_.circuitValues(s, v + m_.jointColumns().size());
        for (MechanismObserver* o : observers_)
            if (!o->row(m_, s, values_.data())) {
                failed = true;
                failedAt_s = t;
                return false;
            }
        return true;
    }

    bool failed = false;
    double failedAt_s = 0;

private:
    const MechanismSystem& m_;
    long every_;
    const std::vector<LatestRow>& latest_;
    const std::vector<MechanismObserver*>& observers_;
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

// What a run leaves: its result, each actuator's recorder and the first controller's last signals.
struct Finished {
    MechanismRunResult result;
    std::vector<std::shared_ptr<RunRecorder>> recorders;
    std::vector<double> finalSignals;
};

// bench: the scenario a bench mechanism (benchAsMechanism) was made from. Its one recorder then
// sees it whole and keeps its rows unless options.rowSinks take them, as the bench's always has,
// and its failures are not labelled with the actuator's name.
Finished runOn(const MechanismSpec& spec, const RunOptions& options, const std::vector<MechanismObserver*>& observers,
               const ScenarioSpec* bench) {
    const auto wall0 = std::chrono::steady_clock::now();
    const std::size_t n = spec.actuators.size();
    if (n != 1 && !options.rowSinks.empty())
        throw std::invalid_argument("runMechanism: RunOptions::rowSinks are for a one-actuator mechanism's rows");
    if (bench && (n != 1 || !observers.empty()))
        throw std::invalid_argument("runScenario: one actuator and no observers for the bench");
    // Each actuator as the bench's recorder sees it: its cylinder, controller, sensor and the run.
    std::vector<ScenarioSpec> views(n);
    std::vector<LatestRow> latest(n);
    std::vector<std::shared_ptr<RunRecorder>> recorders;
    std::vector<std::shared_ptr<SampleSink>> sinks;
    std::vector<RunRecorder*> watched;
    std::vector<std::string> labels;
    if (!bench) {
        // Every actuator's recorder reserves as much (the window and the sample clock are the run's).
        ScenarioSpec first;
        first.controller = spec.actuators.front().controller;
        first.simulation = spec.simulation;
        checkMemoryFits("the actuators' recorders of the index window", n,
                        RunRecorder::reservedBytes(first, spec.period_s(), false), spec.sourceFile);
    }
    if (bench) {
        recorders.push_back(std::make_shared<RunRecorder>(*bench, options.showProgress, options.rowSinks));
        sinks.push_back(recorders.back());
        watched.push_back(recorders.back().get());
        labels.push_back("");
    }
    for (std::size_t i = 0; !bench && i < n; ++i) {
        const MechanismActuatorSpec& a = spec.actuators[i];
        ScenarioSpec& v = views[i];
        v.name = spec.name;
        v.sourceFile = spec.sourceFile;
        v.plant = a.plant;
        v.controller = a.controller;
        v.sensor = a.sensor;
        v.simulation = spec.simulation;
        std::vector<RowSink*> rowSinks{&latest[i]};
        rowSinks.insert(rowSinks.end(), options.rowSinks.begin(), options.rowSinks.end());
        recorders.push_back(
            std::make_shared<RunRecorder>(v, spec.period_s(), options.showProgress && i == 0, rowSinks));
        sinks.push_back(recorders.back());
        watched.push_back(recorders.back().get());
        labels.push_back("actuator '" + a.name + "': ");
    }
    MechanismSystem mechanism(spec, sinks, options.makeController);
    const std::vector<std::string> columns = mechanismColumns(mechanism);
    for (MechanismObserver* o : observers) o->begin(mechanism, columns);
    const long outputEvery =
        std::max(1L, std::lround(spec.simulation.outputInterval_s / spec.actuators.front().controller.samplePeriod_s));
    auto output = std::make_shared<OutputRows>(mechanism, outputEvery, latest, observers, columns.size());
    if (!bench) mechanism.onSample([output](const State& s, long sample) { return (*output)(s, sample); });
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
        for (const auto& [name, value] : mechanism.controller(i).signals())
            if (name == "payload_hat_kg") a.payloadEstimate_kg = value;
        r.actuators.push_back(a);
    }
    r.worst = worstOf(r.actuators);
    if (EnergyLedger* ledger = mechanism.energyLedger()) r.energy = ledger->energy();
    r.simTime_s = run.simTime_s;
    r.stats = run.stats;
    r.stats.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    f.finalSignals.resize(mechanism.controller(0).signalNames().size());
    mechanism.controller(0).signalValues(f.finalSignals.data());
    f.recorders = std::move(recorders);
    return f;
}

} // namespace

std::vector<std::string> mechanismColumns(const MechanismSystem& m) {
    std::vector<std::string> columns{"t"};
    for (const MechanismActuatorSpec& a : m.spec().actuators)
        for (const char* c : kActuatorColumns) columns.push_back(a.name + "." + c);
    for (const std::string& j : m.jointColumns()) columns.push_back(j);
    for (const std::string& c : m.circuitColumns()) columns.push_back(c);
    return columns;
}

MechanismRunResult runMechanism(const MechanismSpec& spec, const RunOptions& options,
                                const std::vector<MechanismObserver*>& observers) {
    return runOn(spec, options, observers, nullptr).result;
}

RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options) {
    Finished f = runOn(benchAsMechanism(spec), options, {}, &spec);
    RunRecorder& recorder = *f.recorders.front();
    const ActuatorRunResult& a = f.result.actuators.front();
    RunResult r;
    r.spec = spec;
    r.simTime_s = f.result.simTime_s;
    r.indexes = a.indexes;
    r.uMaxRun_V = a.uMaxRun_V;
    r.rows = std::move(recorder.rows());
    r.signalNames = std::move(recorder.signalNames());
    if (options.rowSinks.empty()) r.signalValues = std::move(recorder.signalValues());
    r.finalSignals = std::move(f.finalSignals);
    r.stats = f.result.stats;
    return r;
}

} // namespace hydrosim
