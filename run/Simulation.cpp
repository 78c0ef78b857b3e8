// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/Simulation.h>

#include <hydrosim/run/IntegratorFailure.h>
#include <hydrosim/run/RunRecorder.h>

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

Integration integrate(SimTK::MultibodySystem& system, const SimTK::State& initial, const SimulationSpec& sim,
                      const std::vector<RunRecorder*>& recorders, const std::vector<std::string>& labels,
                      const RunOptions& options, std::chrono::steady_clock::time_point wall0,
                      const std::function<void(const State&)>& afterEveryStep) {
    if (recorders.empty() || labels.size() != recorders.size())
        throw std::invalid_argument("integrate: one label per recorder, at least one");
    State s = initial;
    IntegratorPtr integ = makeIntegrator(sim.integrator, system);
    integ->setAccuracy(sim.accuracy);
    // Loop closures and <mimic> couplers held to a micrometre-scale tolerance (m or rad) of their
    // own, not to the relative accuracy (Simbody's default), which for 1e-3 would let a linkage
    // come apart by a millimetre. Systems without constraints keep Simbody's default, which also
    // governs their quaternions.
    if (system.getMatterSubsystem().getNumConstraints() > 0) integ->setConstraintTolerance(kConstraintTolerance);
    integ->setFinalTime(sim.duration_s);
    TimeStepper stepper(system, *integ);
    for (RunRecorder* r : recorders) {
        r->watch(*integ);
        r->limitWallTime(options.maxWall_s, options.wallStart.value_or(wall0));
    }
    RunRecorder& first = *recorders.front();
    // The recorders bound the steps per sample on average; this bounds them between two samples,
    // where a plant far too stiff would otherwise never reach the next one. The stepper then
    // returns at every sample, which changes nothing in the integration.
    integ->setInternalStepLimit(RunRecorder::kMaxStepsBetweenSamples);
    stepper.setReportAllSignificantStates(true);
    if (afterEveryStep) integ->setReturnEveryInternalStep(true);
    try {
        stepper.initialize(s);
        if (afterEveryStep) afterEveryStep(integ->getState());
        while (!integ->isSimulationOver() && integ->getTime() < sim.duration_s) {
            const Integrator::SuccessfulStepStatus status = stepper.stepTo(sim.duration_s);
            if (afterEveryStep) afterEveryStep(integ->getState());
            if (status == Integrator::ReachedStepLimit) {
                first.endProgress();
                throw SimulationFailure(integ->getTime(),
                                        "the integrator took more than " +
                                            std::to_string(RunRecorder::kMaxStepsBetweenSamples) +
                                            " steps between two samples: " + RunRecorder::tooStiff(first.spec()));
            }
        }
    } catch (const SimulationFailure&) {
        throw;
    } catch (const std::exception& e) {
        first.endProgress();
        throw SimulationFailure(integ->getTime(), "the integrator gave up: " + integratorFailureInWords(e.what(), sim),
                                e.what());
    }
    first.endProgress();
    // The first failure in time; a sample that stopped the run is the last of every recorder.
    const RunRecorder* failed = nullptr;
    std::size_t failedAt = 0;
    for (std::size_t i = 0; i < recorders.size(); ++i)
        if (!recorders[i]->failure().empty() && (!failed || recorders[i]->failureTime_s() < failed->failureTime_s())) {
            failed = recorders[i];
            failedAt = i;
        }
    if (failed) throw SimulationFailure(failed->failureTime_s(), labels[failedAt] + failed->failure());
    if (integ->getTime() < sim.duration_s * (1 - 1e-12))
        throw SimulationFailure(
            integ->getTime(),
            "the integrator stopped early: " +
                (integ->isSimulationOver() ? Integrator::getTerminationReasonString(integ->getTerminationReason())
                                           : std::string("no reason given")));
    Integration out;
    out.simTime_s = integ->getTime();
    out.stats.steps = integ->getNumStepsTaken();
    out.stats.stepsAttempted = integ->getNumStepsAttempted();
    out.stats.realizations = integ->getNumRealizations();
    out.stats.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
}

} // namespace hydrosim
