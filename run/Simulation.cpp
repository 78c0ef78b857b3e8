#include <hydrosim/run/Simulation.h>

#include <hydrosim/run/ScenarioSystem.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

using namespace SimTK;

namespace hydrosim {

namespace {

std::string formatTime(double t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.6f s", t);
    return buf;
}

// Collects samples, checks each one against the model's range, shows progress.
class RunRecorder : public SampleSink {
public:
    RunRecorder(const ScenarioSpec& spec, bool progress)
        : spec_(spec), progress_(progress),
          outputEvery_(std::max(1L, std::lround(spec.simulation.outputInterval_s / spec.controller.samplePeriod_s))) {
        const std::size_t n = std::size_t(spec.simulation.duration_s / spec.controller.samplePeriod_s) + 2;
        errors_.reserve(n);
        rows_.reserve(n / outputEvery_ + 2);
    }

    bool record(const SampleRecord& r, const Controller& c) override {
        if (!check(r)) return false;
        errors_.push_back({r.t_s, r.error_m, r.command_V, r.saturated});
        uMax_ = std::max(uMax_, std::abs(r.command_V));
        if (count_ % outputEvery_ == 0) {
            rows_.push_back(r);
            std::vector<double> values;
            auto sig = c.signals();
            if (signalNames_.empty()) for (auto& [name, v] : sig) signalNames_.push_back(name);
            for (auto& [name, v] : sig) values.push_back(v);
            signalRows_.push_back(std::move(values));
        }
        ++count_;
        if (progress_ && count_ % 2000 == 0) {
            std::fprintf(stderr, "\r  %s: t = %6.2f / %.2f s (%3.0f%%)", spec_.name.c_str(), r.t_s,
                         spec_.simulation.duration_s, 100.0 * r.t_s / spec_.simulation.duration_s);
            std::fflush(stderr);
        }
        return true;
    }

    const std::string& failure() const { return failure_; }
    double failureTime() const { return failureTime_; }
    std::vector<ErrorSample>& errors() { return errors_; }
    std::vector<SampleRecord>& rows() { return rows_; }
    std::vector<std::string>& signalNames() { return signalNames_; }
    std::vector<std::vector<double>>& signalRows() { return signalRows_; }
    double uMax() const { return uMax_; }
    void endProgress() const { if (progress_) std::fprintf(stderr, "\r%70s\r", ""); }

private:
    bool fail(double t, const std::string& why) {
        failure_ = why;
        failureTime_ = t;
        return false;
    }

    // The model's range of validity: finite values, pressures inside [Pr - Ps, 3 Ps] (there is
    // no cavitation or relief valve in it), chambers with positive volume.
    bool check(const SampleRecord& r) {
        const ActuatorParameters& a = spec_.plant.actuator;
        const ActuatorReadout& p = r.plant;
        char buf[256];
        const double vals[] = {p.stroke_m, p.strokeRate_m_per_s, p.P1_Pa, p.P2_Pa, p.spool, p.bristle_m, p.frictionForce_N};
        const char* names[] = {"stroke", "stroke rate", "P1", "P2", "spool", "bristle state z", "friction force"};
        for (int i = 0; i < 7; ++i)
            if (!std::isfinite(vals[i])) return fail(r.t_s, std::string(names[i]) + " is not finite");
        if (!std::isfinite(r.commandRaw_V))
            return fail(r.t_s, "the " + c_name() + " controller's command is not finite (" +
                                   std::to_string(r.commandRaw_V) + " V)");
        const double lo = a.returnPressure_Pa - a.supplyPressure_Pa, hi = 3.0 * a.supplyPressure_Pa;
        for (auto [name, P] : {std::pair{"P1", p.P1_Pa}, std::pair{"P2", p.P2_Pa}})
            if (P < lo || P > hi) {
                std::snprintf(buf, sizeof buf, "%s = %.4g MPa is outside [%.4g, %.4g] MPa, the range the model is valid in",
                              name, P * 1e-6, lo * 1e-6, hi * 1e-6);
                return fail(r.t_s, buf);
            }
        if (std::abs(p.stroke_m) * a.area_m2 >= a.midVolume_m3()) {
            std::snprintf(buf, sizeof buf, "stroke %.4g mm empties a chamber (end stops %s)", p.stroke_m * 1e3,
                          a.endStops.enabled ? "failed to hold the rod" : "are disabled");
            return fail(r.t_s, buf);
        }
        return true;
    }
    std::string c_name() const { return toString(spec_.controller.type); }

    const ScenarioSpec& spec_;
    bool progress_;
    long outputEvery_;
    long count_ = 0;
    double uMax_ = 0;
    std::vector<ErrorSample> errors_;
    std::vector<SampleRecord> rows_;
    std::vector<std::string> signalNames_;
    std::vector<std::vector<double>> signalRows_;
    std::string failure_;
    double failureTime_ = 0;
};

using IntegratorPtr = std::unique_ptr<Integrator, void (*)(Integrator*)>;

template <class I> IntegratorPtr makeOne(const System& s) {
    return IntegratorPtr(new I(s), [](Integrator* p) { delete static_cast<I*>(p); });
}

IntegratorPtr makeIntegrator(IntegratorType t, const System& s) {
    switch (t) {
    case IntegratorType::RungeKuttaMerson: return makeOne<RungeKuttaMersonIntegrator>(s);
    case IntegratorType::RungeKutta3: return makeOne<RungeKutta3Integrator>(s);
    case IntegratorType::RungeKutta2: return makeOne<RungeKutta2Integrator>(s);
    case IntegratorType::CPodes: return makeOne<CPodesIntegrator>(s);
    case IntegratorType::Verlet: return makeOne<VerletIntegrator>(s);
    }
    throw std::logic_error("makeIntegrator: unknown integrator");
}

} // namespace

SimulationFailure::SimulationFailure(double t, const std::string& why)
    : std::runtime_error("simulation failed at " + formatTime(t) + ": " + why), t_s_(t) {}

RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options) {
    const auto wall0 = std::chrono::steady_clock::now();
    RunRecorder recorder(spec, options.showProgress);
    ScenarioSystem scenario(spec, &recorder);
    State s = scenario.makeInitialState();

    IntegratorPtr integ = makeIntegrator(spec.simulation.integrator, scenario.system());
    integ->setAccuracy(spec.simulation.accuracy);
    integ->setFinalTime(spec.simulation.duration_s);
    TimeStepper stepper(scenario.system(), *integ);
    try {
        stepper.initialize(s);
        stepper.stepTo(spec.simulation.duration_s);
    } catch (const std::exception& e) {
        recorder.endProgress();
        throw SimulationFailure(integ->getTime(), std::string("the integrator stopped: ") + e.what());
    }
    recorder.endProgress();
    if (!recorder.failure().empty()) throw SimulationFailure(recorder.failureTime(), recorder.failure());
    if (integ->getTime() < spec.simulation.duration_s * (1 - 1e-12))
        throw SimulationFailure(integ->getTime(), "the integrator stopped early: " +
                                                      (integ->isSimulationOver()
                                                           ? Integrator::getTerminationReasonString(integ->getTerminationReason())
                                                           : std::string("no reason given")));

    RunResult r;
    r.spec = spec;
    r.simTime_s = integ->getTime();
    r.indexes = computeIndexes(recorder.errors(), spec.trajectory.period_s());
    r.uMaxRun_V = recorder.uMax();
    r.rows = std::move(recorder.rows());
    r.signalNames = std::move(recorder.signalNames());
    r.signalRows = std::move(recorder.signalRows());
    r.stats.steps = integ->getNumStepsTaken();
    r.stats.stepsAttempted = integ->getNumStepsAttempted();
    r.stats.realizations = integ->getNumRealizations();
    r.stats.errorTestFailures = integ->getNumErrorTestFailures();
    r.stats.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

} // namespace hydrosim
