// SPDX-License-Identifier: Apache-2.0
// ESOC (docs/design/controllers.md "ESOC", Yao, Jiao, Ma, IEEE TIE 2014): the extended state observer alone
// (exact discretisation, convergence at the rate its poles give), the AutoDiff derivative of the
// virtual control, the control law, and the closed loop on the default Simbody plant. The
// controller is the ESOC composition (control/ControllerComposition: <estimator type="eso">,
// <friction type="nominal">, <law type="esoc">) built by makeController.
#include "ComposedHarness.h"

#include <hydrosim/control/estimators/ExtendedStateObserver.h>
#include <hydrosim/control/HydraulicDesignModel.h>
#include <hydrosim/control/Sensor.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/model/AtanSineTrajectory.h>
#include <hydrosim/model/ControllerEventHandler.h>
#include <hydrosim/run/Metrics.h>
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/model/BenchSystem.h>

#include <Eigen/Eigenvalues>
#include <hydrosim/forces/SimbodyAbi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace hydrosim;
using hydrosim::testing::Feed;
using hydrosim::testing::makeComposed;

namespace {

using Vec4 = ::Eigen::Matrix<double, 4, 1>;

// The continuous observer of docs/design/controllers.md written out again here, independently of
// ExtendedStateObserver: xh' = A0 xh + phi(xh) + G u + H (y - xh1), with g(u, xh3) frozen at gFrozen
// and the reference velocity at v1d (the two inputs the discretisation holds over a period).
Vec4 continuousObserver(const Vec4& x, double y, double v1d, double gu, double w0, const HydraulicDesignModel& m,
                        const ESOParameters& p) {
    const double e = y - x(0);
    const double phi2 =
        -(p.nominalViscous_Ns_per_m * x(1) + p.nominalCoulomb_N * std::atan(p.coulombShape_s_per_m * v1d)) / m.mass_kg;
    Vec4 d;
    d << x(1) + 4 * w0 * e, x(2) + phi2 + 6 * w0 * w0 * e,
        x(3) - m.c1() * x(1) - m.c2() * x(2) + gu + 4 * w0 * w0 * w0 * e, w0 * w0 * w0 * w0 * e;
    return d;
}

// Classic RK4 of x' = f(t, x) from t0 over T in n steps.
Vec4 rk4(const std::function<Vec4(double, const Vec4&)>& f, Vec4 x, double t0, double T, int n) {
    const double h = T / n;
    for (int i = 0; i < n; ++i) {
        const double t = t0 + i * h;
        const Vec4 k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1), k3 = f(t + h / 2, x + h / 2 * k2),
                   k4 = f(t + h, x + h * k3);
        x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return x;
}

constexpr double kTs = 0.5e-3;

} // namespace

// (1a) One period of the exact discretisation is the continuous solution for y linear between
// the samples, u held, g and the atan frozen at t_k: compared with a fine RK4 of the ODE above.
TEST(ExtendedStateObserver, ExactDiscretisationEqualsTheContinuousSolutionAtTheSamples) {
    const HydraulicDesignModel m;
    const ESOParameters p;
    ExtendedStateObserver eso(p, m, kTs);
    Vec4 x0;
    x0 << 1e-3, 0.01, 2.0, -50.0;
    eso.initialize(x0, 1.2e-3);
    Vec4 ref = x0;
    double yk = 1.2e-3, maxErr[4] = {0, 0, 0, 0}, scale[4] = {0, 0, 0, 0};
    for (int k = 0; k < 60; ++k) {
        const double t = k * kTs;
        const double yNext = 1e-3 + 5e-3 * std::sin(20 * (t + kTs)) + 2e-4 * std::cos(700 * (t + kTs));
        const double v1d = 0.04 * std::cos(3 * t);
        const double u = (k < 30 ? 0.8 : -0.6) * std::sin(50 * t); // both signs of g's root
        const double gu = m.g(u, ref(2)) * u; // frozen at t_k
        const auto f = [&](double s, const Vec4& x) {
            return continuousObserver(x, yk + (yNext - yk) * (s - t) / kTs, v1d, gu, p.omega0_rad_per_s, m, p);
        };
        ref = rk4(f, ref, t, kTs, 400);
        eso.advance(yNext, v1d, u);
        yk = yNext;
        for (int i = 0; i < 4; ++i) {
            maxErr[i] = std::max(maxErr[i], std::abs(eso.state()(i) - ref(i)));
            scale[i] = std::max(scale[i], std::abs(ref(i)));
        }
    }
    // RK4 at h = Ts/400 with |lambda| h < 2e-3 errs by ~1e-13 relative; allow 1e-9.
    for (int i = 0; i < 4; ++i) EXPECT_LT(maxErr[i], 1e-9 * scale[i]) << "state " << i + 1 << ", scale " << scale[i];
    EXPECT_GT(scale[3], 10.0); // the run did move every state
}

// (1b) With the design model's linear coupling made negligible (a 3e9 kg load, no leakage:
// c1 = 1.8e-3 1/s^2, bv/M = 1.3e-6 1/s, c2 = 0), the error dynamics are A0 - H e1^T, whose
// characteristic polynomial is (s + w0)^4 for H = [4w0, 6w0^2, 4w0^3, w0^4]. An unknown constant
// disturbance D (xt4(0) = D, the rest exact, plant at rest so that y is exactly piecewise linear)
// then leaves, in closed form,
//   xt1(t) = D t^3 e^(-w0 t) / 6,   xt4(t) = D e^(-tau) (1 + tau + tau^2/2 + tau^3/6),  tau = w0 t,
// so after 10/w0 the disturbance estimate is within e^-10 (1 + 10 + 50 + 166.7) = 1.03 % of D.
TEST(ExtendedStateObserver, ErrorDecaysLikeTheFourFoldPoleWhenTheModelCouplingVanishes) {
    HydraulicDesignModel m;
    m.mass_kg = 3e9;
    m.leakage_m3_per_s_Pa = 0;
    ESOParameters p;
    const double w0 = p.omega0_rad_per_s, D = 1000.0, y0 = 2e-3;
    ExtendedStateObserver eso(p, m, kTs);
    Vec4 x0;
    x0 << y0, 0, 0, -D; // the truth is at rest with x4 = 0: xt = x - xh = [0, 0, 0, D]
    eso.initialize(x0, y0);
    const double xt1Peak = D * 27 / (w0 * w0 * w0) * std::exp(-3.0) / 6; // at t = 3/w0
    for (int k = 1; k <= 200; ++k) { // 100 ms = 20/w0
        eso.advance(y0, 0.0, 0.0);
        const double t = k * kTs, tau = w0 * t;
        const double xt1 = y0 - eso.state()(0), xt4 = 0.0 - eso.state()(3);
        EXPECT_NEAR(xt1, D * t * t * t * std::exp(-tau) / 6, 1e-6 * xt1Peak) << "t = " << t;
        EXPECT_NEAR(xt4, D * std::exp(-tau) * (1 + tau + tau * tau / 2 + tau * tau * tau / 6), 1e-6 * D) << "t = " << t;
        if (k == 100) {
            EXPECT_LT(std::abs(xt4), 0.0104 * D) << "after 10/w0";
        }
    }
}

// (1c) On the default design model the model's own linear terms move the observer's poles: the
// error dynamics are xt' = F xt with F = A0 + [-bv/M at (2,2), -c1 at (3,2), -c2 at (3,3)] - H e1^T,
//   det(sI - F) = s [(s + h1)((s + a)(s + c2) + c1) + h2 (s + c2) + h3] + h4,   a = bv/M,
// and since c1 = 1.82e5 1/s^2 exceeds 6 w0^2 = 2.4e5 / 1.3, the constant term h4 = w0^4 over the
// s-coefficient h1 (c1 + a c2) + h2 c2 + h3 puts a slow real pole near
//   lambda_s ~ -w0^4 / (4 w0 (c1 + a c2) + 6 w0^2 c2 + 4 w0^3) = -8.3 1/s  (exact: -8.47 1/s),
// not at -w0 = -200 1/s: an error in xh4 is "explained" by a velocity error xt2 ~ xt4/c1 through the
// hydraulic spring and is integrated out only through w0^4 xt1. Checked on an exact trajectory of
// the design model: steady motion at V with u = 0 and the constant disturbance x4 = c1 V + c2 x3
// that holds it, y linear in t (so the first-order hold is exact), observer started at [y0, 0, 0, 0].
TEST(ExtendedStateObserver, OnTheDefaultModelTheHydraulicCouplingLeavesASlowErrorMode) {
    const HydraulicDesignModel m;
    const ESOParameters p;
    const double w0 = p.omega0_rad_per_s, V = 0.02, y0 = -1e-3;
    const double a = p.nominalViscous_Ns_per_m / m.mass_kg;
    const double x3 =
        (p.nominalViscous_Ns_per_m * V + p.nominalCoulomb_N * std::atan(p.coulombShape_s_per_m * V)) / m.mass_kg;
    const double x4 = m.c1() * V + m.c2() * x3;
    auto truth = [&](double t) {
        Vec4 x;
        x << y0 + V * t, V, x3, x4;
        return x;
    };
    // The truth is a solution of the design model (u = 0): x' = [V, 0, 0, 0].
    const Vec4 rate0 = continuousObserver(truth(0), truth(0)(0), V, 0.0, w0, m, p);
    EXPECT_NEAR(rate0(1), 0.0, 1e-12);
    EXPECT_NEAR(rate0(2), 0.0, 1e-9);

    ExtendedStateObserver eso(p, m, kTs);
    Vec4 xh0;
    xh0 << y0, 0, 0, 0;
    eso.initialize(xh0, y0);

    // The error ODE xt' = F xt written from the formulas above, integrated by RK4.
    ::Eigen::Matrix4d F;
    const double h1 = 4 * w0, h2 = 6 * w0 * w0, h3 = 4 * w0 * w0 * w0, h4 = w0 * w0 * w0 * w0;
    F << -h1, 1, 0, 0, -h2, -a, 1, 0, -h3, -m.c1(), -m.c2(), 1, -h4, 0, 0, 0;
    Vec4 xt = truth(0) - xh0;
    const Vec4 xt0 = xt;
    std::vector<Vec4> errors;
    for (int k = 1; k <= 800; ++k) { // 0.4 s
        const double t = k * kTs;
        eso.advance(truth(t)(0), V, 0.0);
        xt = rk4([&](double, const Vec4& x) -> Vec4 { return F * x; }, xt, t - kTs, kTs, 50);
        const Vec4 got = truth(t) - eso.state();
        errors.push_back(got);
        for (int i = 0; i < 4; ++i)
            ASSERT_NEAR(got(i), xt(i), 1e-9 * std::abs(xt0(3)) / std::pow(w0, 3 - i)) << "t = " << t;
    }

    // The slow pole: computed, estimated from the characteristic polynomial, and seen in the run.
    const ::Eigen::Vector4cd ev = ::Eigen::EigenSolver<::Eigen::Matrix4d>(F).eigenvalues();
    double slow = -1e9;
    for (int i = 0; i < 4; ++i)
        if (std::abs(ev(i).imag()) < 1e-9) slow = std::max(slow, ev(i).real());
    const double estimate = -h4 / (h1 * (m.c1() + a * m.c2()) + h2 * m.c2() + h3);
    EXPECT_NEAR(slow, -8.47, 0.01);
    EXPECT_NEAR(slow / estimate, 1.0, 0.05);
    for (int i = 0; i < 4; ++i) EXPECT_LT(ev(i).real(), 0.0); // stable, so the error does vanish
    // After 0.1 s the fast modes (Re < -200 1/s) have gone (< e^-20): the error decays at lambda_s.
    const Vec4 e1 = errors[199], e2 = errors[799]; // t = 0.1 s, 0.4 s
    EXPECT_NEAR(e2(3) / e1(3), std::exp(slow * 0.3), 1e-3 * std::exp(slow * 0.3));
    EXPECT_NEAR(e2(1) / e1(1), std::exp(slow * 0.3), 1e-3 * std::exp(slow * 0.3));
    // So after 10/w0 the disturbance estimate is nowhere near the 1 % of a 4-fold pole at -w0.
    EXPECT_GT(std::abs(errors[99](3)), 0.3 * std::abs(xt0(3)));
}

// (2) alpha2c' from AutoDiff is the derivative of alpha2 along the direction it is seeded with:
// at every sample of a run, with the Coulomb atan steep (|x1d'| ~ 1/900 m/s, near the reversals)
// and flat.
TEST(ESOC, AlphaRateFromAutoDiffEqualsACentralDifference) {
    const HydraulicDesignModel m;
    const ControllerComposition p = *namedComposition("ESOC");
    const double bs = std::get<NominalFrictionParameters>(p.friction).coulombShape_s_per_m;
    const auto c = makeComposed(p, m, kTs);
    Feed f;
    double u = 0, largest = 0;
    int steep = 0, flat = 0;
    for (int k = 0; k < 4000; ++k) {
        const ControllerInput in = f.at(k, u);
        u = c->update(in);
        const double ad = c->lastAlpha2Rate();
        const double h = 1e-6; // [s] along the direction
        const double fd = (c->alpha2Along(h) - c->alpha2Along(-h)) / (2 * h);
        // Truncation h^2 f'''/6 and rounding 1e-16 |alpha2| / h are both below 1e-7 of the rate here.
        EXPECT_NEAR(ad, fd, 1e-6 * std::abs(ad) + 1e-6) << "k = " << k << ", x1d' = " << in.ref.v_m_per_s;
        const double slope = bs * std::abs(in.ref.v_m_per_s);
        if (slope > 0.5 && slope < 2) ++steep;
        if (slope > 20) ++flat;
        largest = std::max(largest, std::abs(ad));
    }
    EXPECT_GT(steep, 3);
    EXPECT_GT(flat, 3);
    EXPECT_GT(largest, 1.0);
}

// The command is the law of docs/design/controllers.md with the observer's state, its own xh2', and alpha2c' by
// central differences of alpha2 written out here; reset() restores the first-sample behaviour.
TEST(ESOC, CommandIsTheControlLawWithTheObserversOwnDerivative) {
    HydraulicDesignModel m;
    m.flowGain_m3_per_s_V_sqrtPa = ActuatorParameters().valve.paperFlowGain();
    const ControllerComposition p = *namedComposition("ESOC");
    const double w0 = std::get<ESOEstimatorParameters>(p.estimator).omega0_rad_per_s;
    const NominalFrictionParameters& o = std::get<NominalFrictionParameters>(p.friction);
    const ESOCLawParameters& law = std::get<ESOCLawParameters>(p.law);
    const auto c = makeController(p, m, kTs);
    EXPECT_EQ(c->name(), "ESOC");
    const AtanSineTrajectory ref(0.01, 3.14, 1.0);
    auto run = [&](std::vector<double>& commands) {
        c->reset();
        double uHeld = 0;
        for (int k = 0; k < 400; ++k) {
            ControllerInput in;
            in.t_s = k * kTs;
            in.ref = ref.sample(in.t_s);
            in.y_m = in.ref.x_m + 3e-5 * std::sin(40 * in.t_s); // a plausible tracking error
            in.uApplied_V = uHeld;
            const double u = c->update(in);
            commands.push_back(u);
            uHeld = std::clamp(u, -10.0, 10.0);
            const auto sig = c->signals();
            ASSERT_EQ(sig.size(), 4u);
            EXPECT_EQ(sig[0].first, "eso_x1_m");
            EXPECT_EQ(sig[1].first, "eso_x2_m_per_s");
            EXPECT_EQ(sig[2].first, "eso_x3_m_per_s2");
            EXPECT_EQ(sig[3].first, "eso_x4_m_per_s3");
            if (k == 0) {
                EXPECT_EQ(sig[0].second, in.y_m); // the observer starts at [y0, 0, 0, 0]
                EXPECT_EQ(sig[3].second, 0.0);
            }
            const double x1 = sig[0].second, x2 = sig[1].second, x3 = sig[2].second, x4 = sig[3].second;
            const double x2dot =
                x3 -
                (o.viscous_Ns_per_m * x2 + o.coulomb_N * std::atan(o.coulombShape_s_per_m * in.ref.v_m_per_s)) /
                    m.mass_kg +
                6 * w0 * w0 * (in.y_m - x1);
            // alpha2 at the sample's arguments moved by s along (x1d, x1d', x1d'', y, xh2) ->
            // (x1d', x1d'', x1d''', xh2, xh2').
            auto alpha2 = [&](double s) {
                const double xd = in.ref.x_m + s * in.ref.v_m_per_s, vd = in.ref.v_m_per_s + s * in.ref.a_m_per_s2,
                             ad = in.ref.a_m_per_s2 + s * in.ref.j_m_per_s3, y = in.y_m + s * x2, xh2 = x2 + s * x2dot;
                const double z1 = y - xd, x2eq = vd - law.v1_per_s * z1;
                return (o.viscous_Ns_per_m * xh2 + o.coulomb_N * std::atan(o.coulombShape_s_per_m * vd)) / m.mass_kg +
                       ad - law.v1_per_s * xh2 + law.v1_per_s * vd - law.v2_per_s * (xh2 - x2eq);
            };
            const double h = 1e-6;
            const double a2 = alpha2(0.0), a2dot = (alpha2(h) - alpha2(-h)) / (2 * h);
            const double num = m.c1() * x2 + m.c2() * x3 - x4 + a2dot - law.v3_per_s * (x3 - a2);
            const double expected = num / m.g(num, x3);
            EXPECT_NEAR(u, expected, 1e-6 * std::abs(expected) + 1e-9) << "k = " << k;
        }
    };
    std::vector<double> first, second;
    run(first);
    run(second);
    EXPECT_EQ(first, second);
    ControllerInput late;
    late.t_s = 0.5; // not one period after the last sample
    EXPECT_THROW(c->update(late), std::logic_error);
}

namespace {

struct ClosedLoopResult {
    TrackingIndexes indexes;
    std::size_t samples = 0;
};

struct Collect : SampleSink {
    std::vector<ErrorSample> samples;
    bool record(const SampleRecord& r, const Controller&) override {
        samples.push_back({r.t_s, r.error_m, r.command_V, r.saturated});
        return std::isfinite(r.commandRaw_V);
    }
};

// The scenario's bench (model/BenchSystem) around the ESOC composition given here,
// run by RK3 at the scenario's accuracy with a TimeStepper.
ClosedLoopResult runDefaultPlant(const ControllerComposition& esoc, double duration_s) {
    using namespace SimTK;
    ScenarioSpec spec; // defaults: the default plant, the normal trajectory, Ts = 0.5 ms, RK3 at 1e-3
    BenchParameters bp;
    bp.mass_kg = spec.plant.mass_kg;
    bp.initialStroke_m = spec.plant.initialStroke_m;
    bp.actuator = spec.plant.actuator;
    const HydraulicDesignModel design(bp.actuator, bp.mass_kg);
    const auto sink = std::make_shared<Collect>();
    BenchSystem bench(
        bp,
        std::make_shared<AtanSineTrajectory>(spec.trajectory.amplitude_m, spec.trajectory.frequency_rad_per_s,
                                             spec.trajectory.rampTimeConstant_s),
        std::shared_ptr<Controller>(makeController(esoc, design, spec.controller.samplePeriod_s)),
        std::make_shared<Sensor>(spec.sensor, spec.simulation.seed), spec.controller.samplePeriod_s, sink);
    MultibodySystem& system = bench.system();
    State s = bench.makeInitialState();

    RungeKutta3Integrator integ(system);
    integ.setAccuracy(spec.simulation.accuracy);
    integ.setFinalTime(duration_s);
    TimeStepper stepper(system, integ);
    stepper.initialize(s);
    stepper.stepTo(duration_s);
    EXPECT_NEAR(integ.getTime(), duration_s, 1e-9);
    ClosedLoopResult r;
    r.samples = sink->samples.size();
    r.indexes = computeIndexes(sink->samples, spec.trajectory.period_s());
    return r;
}

} // namespace

// (3) The paper's gains on the default plant, last period of a 6 s run (t in [4.0, 6.0] s).
// Bound: the one disturbance the ESO cannot cancel is the friction the nominal 4000 v + 100 atan(900 x1d')
// misses in the velocity channel (unmatched, x4 sits in the pressure channel): up to (fs - fc)/M
// = 6.7 m/s^2 near reversals, which the backstepping error dynamics (z1 -> z2 -> z3 with gains v1, v2)
// turn quasi-statically into |z1| <= d1/(v1 v2) = 6.7 / (500 * 400) = 33 um. 50 um allows 1.5 times that
// for the transients; PI gives 670 um here. Measured (RK3 1e-3, identical at 1e-5 and for exact
// LuGre): Me = 41 um, mu = 7.2 um, peak |u| 1.02 V. What makes Me exceed the quasi-static 33 um
// are bursts of a ~80 Hz oscillation after each reversal, the hydraulic mode that the LuGre
// curve's negative (Stribeck) slope destabilises (see the next test).
TEST(ESOC, TracksTheNormalTrajectoryOnTheDefaultPlantWithThePapersGains) {
    const ClosedLoopResult r = runDefaultPlant(*namedComposition("ESOC"), 6.0);
    EXPECT_NEAR(double(r.samples), 6.0 / kTs, 1.0); // one sample every Ts from t = 0
    EXPECT_NEAR(r.indexes.windowEnd_s - r.indexes.windowStart_s, 2 * M_PI / 3.14, 1e-3);
    EXPECT_LT(r.indexes.Me_m, 50e-6);
    EXPECT_LT(r.indexes.mu_m, 10e-6);
    EXPECT_LT(r.indexes.saturatedFraction, 0.01);
    EXPECT_LT(r.indexes.uMax_V, 2.0); // the paper's rig stayed within about 2 V too
}

// The retuned set recommended for this plant (sampled at 2 kHz, 120 Hz valve, LuGre with Stribeck):
// a faster observer (w0 800: the observer's slowest error pole moves from -8.5 to -202 1/s, and in
// the bursts |xh2 - x2| drops from 14 to 3 mm/s) and a softer position loop (v1 v2 = 4e4 instead of 2e5,
// v1 + v2 = 400 instead of 900, v3 = 100), so that the linearised sampled loop with the 2nd-order
// valve stays stable down to a total friction slope of about -3000 N s/m instead of +1100 N s/m.
// Measured: Me = 16 um, mu = 2.4 um.
TEST(ESOC, RetunedGainsDampTheFrictionInducedBursts) {
    ControllerComposition retuned = *namedComposition("ESOC");
    retuned.estimator = ESOEstimatorParameters{800, std::nullopt}; // <estimator type="eso" omega0="800 rad/s">
    retuned.law = ESOCLawParameters{200, 200, 100}; // <law type="esoc" v1="200 1/s" v2="200 1/s" v3="100 1/s">
    const ClosedLoopResult r = runDefaultPlant(retuned, 6.0);
    EXPECT_LT(r.indexes.Me_m, 25e-6);
    EXPECT_LT(r.indexes.mu_m, 4e-6);
    EXPECT_LT(r.indexes.saturatedFraction, 0.01);
}
