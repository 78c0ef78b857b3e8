// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/RunRecorder.h>

#include <hydrosim/physics/Fluid.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hydrosim {

namespace {
constexpr double kCavitationMargin_Pa = 1e5; // one atmosphere
// With entrained air: the absolute pressure below which oil boils (docs/design/circuits.md) [Pa].
constexpr double kVapourFloor_Pa = 1e3;
} // namespace

RunRecorder::RunRecorder(const ScenarioSpec& spec, bool showProgress, bool keepRows)
    : RunRecorder(spec, spec.trajectory.period_s(), showProgress, keepRows) {}

namespace {

// The samples the index window keeps, and a few more (computeIndexes takes the window's first).
std::size_t windowSamples(const ScenarioSpec& spec, double period) {
    const double Ts = spec.controller.samplePeriod_s;
    return std::size_t(std::min(spec.simulation.duration_s, period + 5 * Ts) / Ts) + 2;
}

} // namespace

double RunRecorder::reservedBytes(const ScenarioSpec& spec, double period, bool keepsRows) {
    const double rows = keepsRows ? spec.simulation.duration_s / spec.simulation.outputInterval_s + 2 : 0.0;
    return double(windowSamples(spec, period)) * sizeof(ErrorSample) + rows * sizeof(SampleRecord);
}

RunRecorder::RunRecorder(const ScenarioSpec& spec, double period, bool showProgress, bool keepRows)
    : spec_(spec), progress_(showProgress),
      outputEvery_(std::max(1L, std::lround(spec.simulation.outputInterval_s / spec.controller.samplePeriod_s))),
      keepRows_(keepRows) {
    const double Ts = spec.controller.samplePeriod_s;
    // Samples come at k Ts for k = 0 .. lastSample, before the end of the run.
    const long lastSample = std::max(0L, long(std::ceil(spec.simulation.duration_s / Ts * (1 - 1e-12))) - 1);
    lastRow_s_ = double(lastSample / outputEvery_ * outputEvery_) * Ts;
    // The indexes need the last period before the last sample; a few samples more leave the
    // window's first sample to computeIndexes, and memory follows the period, not the duration.
    keepErrorsFrom_s_ = double(lastSample) * Ts - period - 4 * Ts;
    errors_.reserve(windowSamples(spec, period));
    if (keepRows_) rows_.reserve(std::size_t(lastSample / outputEvery_) + 2);
}

std::string RunRecorder::tooStiff(const ScenarioSpec& spec) {
    return std::string("the plant is too stiff for ") + toString(spec.simulation.integrator) +
           " at this accuracy (check masses, bulk modulus, stiffnesses, damping and the bristle rate cap)";
}

void RunRecorder::limitWallTime(double maxWall_s, std::chrono::steady_clock::time_point start) {
    maxWall_s_ = maxWall_s;
    wallStart_ = start;
}

bool RunRecorder::record(const SampleRecord& r, const Controller& c) {
    if (!check(r)) return false;
    if (std::isfinite(maxWall_s_) && count_ % kStepWindow == 0) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
        if (wall > maxWall_s_) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "stopped after %.3g s of wall time (--max-wall %g s), %.4g s of %.4g s simulated", wall,
                          maxWall_s_, r.t_s, spec_.simulation.duration_s);
            return fail(r.t_s, buf);
        }
    }
    if (integrator_) {
        // Checked at every sample against the window's whole budget, so a run that is too stiff
        // stops after at most kMaxStepsPerSample * kStepWindow steps, not at the window's end.
        const long long attempts = integrator_->getNumStepsAttempted();
        if (count_ % kStepWindow == 0) {
            attemptsAtWindowStart_ = attempts;
            windowStart_s_ = r.t_s;
        } else if (attempts - attemptsAtWindowStart_ > kMaxStepsPerSample * kStepWindow) {
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "the integrator took %lld steps in the %ld samples since t = %.6f s, beyond its budget of "
                          "%ld a sample over %ld samples: ",
                          attempts - attemptsAtWindowStart_, count_ % kStepWindow, windowStart_s_, kMaxStepsPerSample,
                          kStepWindow);
            return fail(r.t_s, buf + tooStiff(spec_));
        }
    }
    if (r.t_s >= keepErrorsFrom_s_) errors_.push_back({r.t_s, r.error_m, r.command_V, r.saturated});
    uMax_ = std::max(uMax_, std::abs(r.command_V));
    if (count_ % outputEvery_ == 0) last_ = r;
    if (keepRows_ && count_ % outputEvery_ == 0) {
        if (count_ == 0) {
            signalNames_ = c.signalNames();
            signalValues_.reserve(rows_.capacity() * signalNames_.size());
        }
        rows_.push_back(r);
        const std::size_t at = signalValues_.size();
        signalValues_.resize(at + signalNames_.size());
        c.signalValues(signalValues_.data() + at);
    }
    ++count_;
    if (progress_ && count_ % 2000 == 0) {
        std::fprintf(stderr, "\r  %s: t = %6.2f / %.2f s (%3.0f%%)", spec_.name.c_str(), r.t_s,
                     spec_.simulation.duration_s, 100.0 * r.t_s / spec_.simulation.duration_s);
        std::fflush(stderr);
    }
    return true;
}

void RunRecorder::endProgress() const {
    if (progress_) std::fprintf(stderr, "\r%70s\r", "");
}

bool RunRecorder::fail(double t, const std::string& why) {
    failure_ = why;
    failureTime_ = t;
    return false;
}

// There is no cavitation or relief valve in the model, hence the pressure range.
bool RunRecorder::check(const SampleRecord& r) {
    const ActuatorParameters& a = spec_.plant.actuator;
    const ActuatorReadout& p = r.plant;
    char buf[256];
    const double vals[] = {p.stroke_m, p.strokeRate_m_per_s, p.P1_Pa, p.P2_Pa, p.spool, p.bristle_m, p.frictionForce_N};
    const char* names[] = {"stroke", "stroke rate", "P1", "P2", "spool", "bristle state z", "friction force"};
    for (int i = 0; i < 7; ++i)
        if (!std::isfinite(vals[i])) return fail(r.t_s, std::string(names[i]) + " is not finite");
    if (!std::isfinite(r.commandRaw_V))
        return fail(r.t_s, std::string("the ") + spec_.controller.name() + " controller's command is not finite (" +
                               std::to_string(r.commandRaw_V) + " V)");
    // A chamber more than one atmosphere below the return line would cavitate (the oil cannot be
    // pulled below vapour pressure); far above supply, only a missing relief valve holds it. With
    // entrained air the chamber's modulus falls with its pressure, which then stays above zero
    // absolute: only below the floor where the oil itself would boil does the run stop.
    const double lo = a.returnPressure_Pa - kCavitationMargin_Pa, hi = 3.0 * a.supplyPressure_Pa;
    for (auto [name, P] : {std::pair{"P1", p.P1_Pa}, std::pair{"P2", p.P2_Pa}}) {
        pMin_ = std::min(pMin_, P);
        if (a.airFraction > 0) {
            if (P + kAtmosphere_Pa < kVapourFloor_Pa) {
                std::snprintf(buf, sizeof buf,
                              "%s = %.4g kPa absolute is below %.4g kPa: the oil would boil (vaporous cavitation), "
                              "which the entrained-air model does not describe",
                              name, (P + kAtmosphere_Pa) * 1e-3, kVapourFloor_Pa * 1e-3);
                return fail(r.t_s, buf);
            }
        } else if (P < lo) {
            std::snprintf(buf, sizeof buf,
                          "%s = %.4g MPa is below Pr - 1 bar = %.4g MPa: the oil would cavitate, which the model "
                          "does not describe (is the load beyond what the cylinder can hold?)",
                          name, P * 1e-6, lo * 1e-6);
            return fail(r.t_s, buf);
        }
        if (P > hi) {
            std::snprintf(buf, sizeof buf,
                          "%s = %.4g MPa is above 3 Ps = %.4g MPa, beyond the model's range (it has no relief valve)",
                          name, P * 1e-6, hi * 1e-6);
            return fail(r.t_s, buf);
        }
    }
    // V1 = V1mid + A1 s, V2 = V2mid - A2 s (double rod: Vt/2 +- A s), whatever the hydraulics model.
    if (!(a.geometricVolume1_m3(p.stroke_m) > 0 && a.geometricVolume2_m3(p.stroke_m) > 0)) {
        std::snprintf(buf, sizeof buf, "stroke %.4g mm empties a chamber (end stops %s)", p.stroke_m * 1e3,
                      a.endStops.enabled ? "failed to hold the rod" : "are disabled");
        return fail(r.t_s, buf);
    }
    return true;
}

} // namespace hydrosim
