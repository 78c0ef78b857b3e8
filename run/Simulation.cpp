#include <hydrosim/run/Simulation.h>

#include <hydrosim/run/IntegratorFailure.h>
#include <hydrosim/run/RunRecorder.h>
#include <hydrosim/run/ScenarioSystem.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

using namespace SimTK;

namespace hydrosim {

namespace {

std::string formatTime(double t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.6f s", t);
    return buf;
}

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

SimulationFailure::SimulationFailure(double t, const std::string& why, std::string details)
    : std::runtime_error("simulation failed at " + formatTime(t) + ": " + why), t_s_(t), reason_(why),
      details_(std::move(details)) {}

RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options) {
    const auto wall0 = std::chrono::steady_clock::now();
    const auto recorderPtr = std::make_shared<RunRecorder>(spec, options.showProgress, options.rowSinks);
    RunRecorder& recorder = *recorderPtr;
    ScenarioSystem scenario(spec, recorderPtr);
    State s = scenario.makeInitialState();

    IntegratorPtr integ = makeIntegrator(spec.simulation.integrator, scenario.system());
    integ->setAccuracy(spec.simulation.accuracy);
    integ->setFinalTime(spec.simulation.duration_s);
    TimeStepper stepper(scenario.system(), *integ);
    recorder.watch(*integ);
    recorder.limitWallTime(options.maxWall_s, options.wallStart.value_or(wall0));
    // The recorder bounds the steps per sample on average; this bounds them between two samples,
    // where a plant far too stiff would otherwise never reach the next one. The stepper then
    // returns at every sample, which changes nothing in the integration.
    integ->setInternalStepLimit(RunRecorder::kMaxStepsBetweenSamples);
    stepper.setReportAllSignificantStates(true);
    try {
        stepper.initialize(s);
        while (!integ->isSimulationOver() && integ->getTime() < spec.simulation.duration_s) {
            if (stepper.stepTo(spec.simulation.duration_s) == Integrator::ReachedStepLimit) {
                recorder.endProgress();
                throw SimulationFailure(integ->getTime(),
                                        "the integrator took more than " +
                                            std::to_string(RunRecorder::kMaxStepsBetweenSamples) +
                                            " steps between two samples: " + RunRecorder::tooStiff(spec));
            }
        }
    } catch (const SimulationFailure&) {
        throw;
    } catch (const std::exception& e) {
        recorder.endProgress();
        throw SimulationFailure(integ->getTime(), "the integrator gave up: " + integratorFailureInWords(e.what(), spec.simulation),
                                e.what());
    }
    recorder.endProgress();
    if (!recorder.failure().empty()) throw SimulationFailure(recorder.failureTime_s(), recorder.failure());
    if (integ->getTime() < spec.simulation.duration_s * (1 - 1e-12))
        throw SimulationFailure(integ->getTime(), "the integrator stopped early: " +
                                                      (integ->isSimulationOver()
                                                           ? Integrator::getTerminationReasonString(integ->getTerminationReason())
                                                           : std::string("no reason given")));

    RunResult r;
    r.spec = spec;
    r.simTime_s = integ->getTime();
    r.indexes = computeIndexes(recorder.errors(), spec.trajectory.period_s());
    r.uMaxRun_V = recorder.uMax_V();
    r.rows = std::move(recorder.rows());
    r.signalNames = std::move(recorder.signalNames());
    if (options.rowSinks.empty()) r.signalValues = std::move(recorder.signalValues());
    r.stats.steps = integ->getNumStepsTaken();
    r.stats.stepsAttempted = integ->getNumStepsAttempted();
    r.stats.realizations = integ->getNumRealizations();
    r.stats.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

} // namespace hydrosim
