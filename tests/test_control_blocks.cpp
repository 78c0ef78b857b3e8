// SPDX-License-Identifier: Apache-2.0
// The blocks a composed controller is made of (control/estimators, control/friction,
// control/adaptation, control/laws), each against its header's equation evaluated independently
// here; the composition rules (compositionError); and the composed controller's state as
// copyable values (copy mid-run, reset).
#include "ComposedHarness.h"

#include <hydrosim/control/friction/NoFriction.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace hydrosim;
using hydrosim::testing::Feed;
using hydrosim::testing::makeComposed;

namespace {

constexpr double kTs = 5e-4;

// The design model's c1, c2 and g (HydraulicDesignModel.h, paper Eq. 7-8) for the double rod,
// written out from the formulas.
struct DesignFormulas {
    double c1, c2, gain; // gain: g / sqrt(drop)
    double mass, area, Ps;
    explicit DesignFormulas(const HydraulicDesignModel& m)
        : c1(4 * m.area_m2 * m.area_m2 * m.bulkModulus_Pa / (m.mass_kg * m.totalVolume_m3)),
          c2(4 * m.bulkModulus_Pa * m.leakage_m3_per_s_Pa / m.totalVolume_m3),
          gain(4 * m.area_m2 * m.bulkModulus_Pa * m.flowGain_m3_per_s_V_sqrtPa / (m.mass_kg * m.totalVolume_m3)),
          mass(m.mass_kg), area(m.area_m2), Ps(m.supplyPressure_Pa) {}
    // Away from the 1 % floor on the drop (the tests' x3 keep PL under a tenth of Ps).
    double g(double u, double x3) const {
        const double PL = x3 * mass / area;
        return gain * std::sqrt(Ps - (u >= 0 ? PL : -PL));
    }
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

FrictionArguments<DirectionalScalar> seededArguments(const std::array<double, 7>& at, const std::array<double, 7>& dir,
                                                     double s, bool withDirection) {
    auto arg = [&](int i) { return withDirection ? seeded(at[i], dir[i]) : seeded(at[i] + s * dir[i], 0.0); };
    return {arg(0), arg(1), arg(2), arg(3), arg(4), arg(5), arg(6)};
}

} // namespace

// ---- estimators ---------------------------------------------------------------------------

// x^3' = g(u, x^3) u - c1 x^2 - c2 x^3 - k4s (x^3 - a2) with u, x^2, a2 (and g's root) held is
// linear in x^3: x^3(Ts) = x^3(0) e^(-lambda Ts) + (f / lambda)(1 - e^(-lambda Ts)),
// lambda = c2 + k4s, f = g u - c1 x^2 + k4s a2.
TEST(PaperStateEstimator, PressureEstimateAcrossASampleIsTheExponentialSolutionWithItsInputsHeld) {
    const HydraulicDesignModel m;
    const DesignFormulas d(m);
    const PaperEstimatorParameters p;
    PaperStateEstimator e(p, m, kTs);
    e.start(1e-3, 0.0, 0.0);
    // 20 samples of a 20 mm/s motion with a held 0.5 V and a2 = 3 m/s^2: x^2 and x^3 move off zero.
    for (int k = 1; k <= 20; ++k) e.advance(1e-3 + 0.02 * k * kTs, k * kTs, HeldSample{0.5, 0.0, 3.0});
    const double x3 = e.pressureAcceleration(), x2 = e.velocity();
    ASSERT_GT(std::abs(x3), 1.0);
    ASSERT_GT(std::abs(x2), 1e-3);
    for (const double u : {-0.7, 0.4}) {
        PaperStateEstimator step = e;
        const double a2 = -4.0;
        step.advance(1e-3 + 0.02 * 21 * kTs, 21 * kTs, HeldSample{u, 0.0, a2});
        const double lambda = d.c2 + p.k4s_per_s, f = d.g(u, x3) * u - d.c1 * x2 + p.k4s_per_s * a2;
        const double decay = std::exp(-lambda * kTs);
        const double expected = x3 * decay + f / lambda * (1 - decay);
        // Rounding only: a few ulps of the terms' size.
        EXPECT_NEAR(step.pressureAcceleration(), expected, 1e-13 * (std::abs(x3) + std::abs(f) / lambda))
            << "u = " << u;
        EXPECT_GT(std::abs(expected - x3), 0.1) << "the sample moved x^3";
    }
}

// VelocityRate::Observer is the paper's computable part p'; Measured adds w0 (y' - x^2) with y'
// the measured rate (y_k - y_k-1)/Ts over the last sample.
TEST(PaperStateEstimator, VelocityRateIsTheObserversPRateOrItWithTheMeasuredRate) {
    const HydraulicDesignModel m;
    PaperEstimatorParameters observer, measured;
    observer.velocityRate = PaperEstimatorParameters::VelocityRate::Observer;
    measured.velocityRate = PaperEstimatorParameters::VelocityRate::Measured;
    PaperStateEstimator a(observer, m, kTs), b(measured, m, kTs);
    auto y = [](int k) { return 2e-3 * std::sin(40.0 * k * kTs); };
    a.start(y(0), 0.0, 0.0);
    b.start(y(0), 0.0, 0.0);
    double largest = 0;
    for (int k = 1; k <= 200; ++k) {
        const HeldSample held{0.3 * std::cos(30.0 * k * kTs), 0.0, 1.0};
        a.advance(y(k), k * kTs, held);
        b.advance(y(k), k * kTs, held);
        EXPECT_EQ(a.velocityRate(y(k), 5.0), a.velocityObserver().pRate()) << "k = " << k;
        // p' = w1 sgn(x~1) + (w0 - 1) x~1, x~1 = y - x^1 (VelocityObserver.h).
        const double w1 = observer.omega1_m_per_s2, error = y(k) - a.velocityObserver().position();
        EXPECT_NEAR(a.velocityObserver().pRate(),
                    w1 * ((error > 0) - (error < 0)) + (observer.omega0_rad_per_s - 1) * error,
                    1e-15 * (w1 + observer.omega0_rad_per_s * std::abs(error)));
        const double w0 = measured.omega0_rad_per_s, yRate = (y(k) - y(k - 1)) / kTs;
        const double expected = b.velocityObserver().pRate() + w0 * (yRate - b.velocity());
        EXPECT_NEAR(b.velocityRate(y(k), 5.0), expected, 1e-9 * (std::abs(expected) + w0 * std::abs(yRate)))
            << "k = " << k;
        largest = std::max(largest, std::abs(b.velocityRate(y(k), 0.0) - a.velocityRate(y(k), 0.0)));
    }
    EXPECT_GT(largest, 1e-3); // the two choices differ
}

TEST(ESOStateEstimator, VelocityRateIsTheObserversOwnDerivative) {
    const HydraulicDesignModel m;
    const ESOEstimatorParameters p{200, std::nullopt};
    ESOStateEstimator e(p, 4000.0, m, kTs);
    e.start(1e-3, 0.0, 0.0);
    for (int k = 1; k <= 30; ++k) e.advance(1e-3 + 0.01 * k * kTs, k * kTs, HeldSample{0.2, 1.5, 0.0});
    const ExtendedStateObserver::Vector4& x = e.observer().state();
    ASSERT_GT(std::abs(x(2)), 1e-3);
    const double w0 = p.omega0_rad_per_s;
    for (const double y : {x(0), x(0) + 3e-6, x(0) - 1e-5})
        for (const double f : {0.0, 2.5, -7.0}) {
            const double expected = x(2) - f + 6 * w0 * w0 * (y - x(0));
            EXPECT_NEAR(e.velocityRate(y, f), expected,
                        1e-14 * (std::abs(x(2)) + std::abs(f) + 6 * w0 * w0 * std::abs(y - x(0))))
                << "y - xh1 = " << y - x(0) << ", f = " << f;
        }
}

TEST(ESOStateEstimator, RefusesASampleThatDoesNotComeOneTsAfterTheLast) {
    const HydraulicDesignModel m;
    ESOStateEstimator e(ESOEstimatorParameters{}, 4000.0, m, kTs);
    e.start(0.0, 0.0, 0.0);
    EXPECT_THROW(e.advance(0.0, 2 * kTs, HeldSample{}), std::logic_error);
    EXPECT_NO_THROW(e.advance(0.0, kTs, HeldSample{}));
    EXPECT_NO_THROW(e.advance(0.0, 2 * kTs, HeldSample{}));
    EXPECT_THROW(e.advance(0.0, 4 * kTs, HeldSample{}), std::logic_error);
}

// ---- friction compensation -----------------------------------------------------------------

TEST(LuGreCompensation, RegressorIsTheBristleEstimatesAndTheVelocity) {
    const LuGreCompensationParameters p; // r1 = r2 = 2e-4: z^1 and z^2 part
    LuGreCompensation f(p);
    EXPECT_TRUE(f.adaptive());
    for (int k = 0; k < 10; ++k) f.advance(0.01, 0.0, 0.002, kTs);
    const std::array<double, 2> z = f.states();
    ASSERT_NE(z[0], 0.0);
    ASSERT_GT(std::abs(z[0] - z[1]), 1e-8);
    const LuGreFriction nominal(p.nominal);
    const Theta theta{8e6, 1200, 150};
    for (const double v : {0.012, -0.03, 2e-7}) {
        const FrictionCompensation::Evaluation e = f.evaluate(v, 0.05, theta);
        const double N = nominal.relaxationRate(v);
        EXPECT_EQ(e.phi[0], z[0]);
        EXPECT_NEAR(e.phi[1], v - N * z[1], 1e-15 * (std::abs(v) + std::abs(N * z[1])));
        EXPECT_EQ(e.phi[2], v);
        const double perMass = theta[0] * e.phi[0] + theta[1] * e.phi[1] + theta[2] * e.phi[2];
        EXPECT_NEAR(e.perMass, perMass,
                    1e-14 * (theta[0] * std::abs(z[0]) + theta[1] * std::abs(e.phi[1]) + theta[2] * std::abs(v)));
    }
}

TEST(LuGreCompensation, OnTheReferenceVelocityItIgnoresTheVelocityEstimate) {
    LuGreCompensationParameters p;
    p.velocity = FrictionVelocity::Reference;
    LuGreCompensation a(p), b(p), onEstimate{LuGreCompensationParameters{}};
    const double vd = 0.015, e2 = 0.003;
    for (int k = 0; k < 10; ++k) {
        a.advance(0.01, vd, e2, kTs);
        b.advance(-0.02, vd, e2, kTs);
        onEstimate.advance(vd, 0.0, e2, kTs); // the paper's, driven with x^2 = x1d'
    }
    EXPECT_EQ(a.states(), b.states());
    EXPECT_EQ(a.states(), onEstimate.states());
    EXPECT_EQ(a.stateRates(0.01, vd, e2), b.stateRates(-0.02, vd, e2));
    const Theta theta{8e6, 1200, 150};
    const FrictionCompensation::Evaluation ea = a.evaluate(0.01, vd, theta), eb = a.evaluate(-0.02, vd, theta),
                                           ee = onEstimate.evaluate(vd, 0.0, theta);
    EXPECT_EQ(ea.phi, eb.phi);
    EXPECT_EQ(ea.phi, ee.phi);
    EXPECT_EQ(ea.phi[2], vd);
    EXPECT_EQ(ea.perMass, eb.perMass);
    // The AD friction term: x^2 and its rate leave it alone.
    const std::array<double, 7> at{0.01, vd, 8e6, 1200, 150, 1e-6, 2e-6}, dir{0.3, 0.2, 1e5, 10, 2, 1e-4, -3e-4};
    std::array<double, 7> otherX2 = at, otherX2Rate = dir;
    otherX2[0] = -0.02;
    otherX2Rate[0] = -5.0;
    const DirectionalScalar fa = a.perMass(seededArguments(at, dir, 0, true)),
                            fb = a.perMass(seededArguments(otherX2, otherX2Rate, 0, true));
    EXPECT_EQ(fa.value(), fb.value());
    EXPECT_EQ(rateOf(fa), rateOf(fb));
    EXPECT_NE(rateOf(fa), 0.0);
}

// The AD friction term's derivative along its seeded direction is the central difference of its
// value along the same direction, for either velocity.
TEST(LuGreCompensation, AutoDiffPerMassEqualsACentralDifferenceAlongTheSameDirection) {
    for (const FrictionVelocity velocity : {FrictionVelocity::Estimate, FrictionVelocity::Reference}) {
        LuGreCompensationParameters p;
        p.velocity = velocity;
        const LuGreCompensation f(p);
        // x^2, x1d' [m/s]; theta; z^1, z^2 [m]; and their rates. Velocities where N(v) bends
        // (1 to 15 mm/s, the Stribeck branch) and one reversing through the series below 1e-6 m/s.
        const std::vector<std::pair<std::array<double, 7>, std::array<double, 7>>> cases = {
            {{0.012, 0.01, 8e6, 1200, 150, 1e-6, 2e-6}, {0.3, 0.2, 1e5, 10, 2, 1e-4, -3e-4}},
            {{-0.002, -0.001, -3e6, 600, 110, -4e-7, 5e-7}, {-2.0, 1.5, -2e5, 40, -1, 3e-4, 1e-4}},
            {{5e-7, 8e-7, 1e6, 900, 190, 1e-8, -1e-8}, {0.1, 0.05, 0, 0, 0, 1e-5, 1e-5}},
        };
        for (const auto& [at, dir] : cases) {
            const DirectionalScalar ad = f.perMass(seededArguments(at, dir, 0, true));
            auto along = [&](double s) { return f.perMass(seededArguments(at, dir, s, false)).value(); };
            const double h = 1e-7; // [s]: at the largest velocity rate, 2 m/s^2, v moves 0.2 um/s
            const double fd = (along(h) - along(-h)) / (2 * h);
            EXPECT_EQ(ad.value(), along(0.0));
            // Truncation h^2/6 of the third derivative (N's scale is ~1 mm/s, so ~ (2 m/s^2 h / 1 mm/s)^2
            // = 4e-8 relative) and rounding 1e-16 of terms below 100 m/s^2 over h (1e-7 m/s^3).
            EXPECT_NEAR(rateOf(ad), fd, 1e-6 * std::abs(rateOf(ad)) + 1e-6)
                << "x2 = " << at[0] << ", velocity " << int(velocity);
            EXPECT_GT(std::abs(rateOf(ad)), 1.0);
        }
    }
}

TEST(ViscousCompensation, RegressorIsTheVelocityAlone) {
    const Theta theta{8e6, 1200, 150};
    const ViscousCompensation onEstimate{ViscousCompensationParameters{FrictionVelocity::Estimate}},
        onReference{ViscousCompensationParameters{FrictionVelocity::Reference}};
    EXPECT_TRUE(onEstimate.adaptive());
    const FrictionCompensation::Evaluation e = onEstimate.evaluate(0.02, -0.01, theta),
                                           r = onReference.evaluate(0.02, -0.01, theta);
    EXPECT_EQ(e.phi, (Regressor{0.0, 0.0, 0.02}));
    EXPECT_EQ(r.phi, (Regressor{0.0, 0.0, -0.01}));
    EXPECT_DOUBLE_EQ(e.perMass, 150 * 0.02);
    EXPECT_DOUBLE_EQ(r.perMass, 150 * -0.01);
    EXPECT_EQ(onEstimate.states(), (std::array<double, 2>{0.0, 0.0}));
}

TEST(NominalFriction, IsTheESOCsViscousAndCoulombModel) {
    const NominalFrictionParameters p; // bv 4000 N s/m, fc 100 N, bs 900 s/m
    const double M = 30.0;
    const NominalFriction f(p, M);
    EXPECT_FALSE(f.adaptive());
    for (const double x2 : {0.02, -0.005})
        for (const double vd : {0.0011, -0.03, 0.0}) {
            const double coulomb = p.coulomb_N * std::atan(p.coulombShape_s_per_m * vd) / M;
            const FrictionCompensation::Evaluation e = f.evaluate(x2, vd, Theta{1, 2, 3});
            EXPECT_NEAR(e.perMass, p.viscous_Ns_per_m * x2 / M + coulomb,
                        1e-15 * (p.viscous_Ns_per_m * std::abs(x2) / M + std::abs(coulomb)));
            EXPECT_EQ(e.phi, (Regressor{0.0, 0.0, 0.0}));
            // The observer's input is the Coulomb part alone (x^2 = 0): its linear model has bv.
            EXPECT_NEAR(f.observerInput(vd, e.perMass), coulomb, 1e-15 * std::abs(coulomb));
        }
    EXPECT_EQ(f.observerViscous_Ns_per_m(), p.viscous_Ns_per_m);
}

TEST(NoFriction, IsZero) {
    const NoFriction f;
    EXPECT_FALSE(f.adaptive());
    const FrictionCompensation::Evaluation e = f.evaluate(0.02, 0.01, Theta{8e6, 1200, 150});
    EXPECT_EQ(e.perMass, 0.0);
    EXPECT_EQ(e.phi, (Regressor{0.0, 0.0, 0.0}));
    const DirectionalScalar ad =
        f.perMass(seededArguments({0.02, 0.01, 8e6, 1200, 150, 1e-6, 1e-6}, {1, 1, 1, 1, 1, 1, 1}, 0, true));
    EXPECT_EQ(ad.value(), 0.0);
    EXPECT_EQ(rateOf(ad), 0.0);
    EXPECT_EQ(f.observerViscous_Ns_per_m(), 0.0);
    EXPECT_EQ(f.observerInput(0.01, 0.0), 0.0);
}

// ---- adaptation and band limit -------------------------------------------------------------

TEST(ProjectionAdaptation, RateIsMinusGammaPhiE2InsideAndStopsOutwardAtABound) {
    const ProjectionAdaptationParameters p; // the paper's bounds, theta(0) and Gamma
    ProjectionAdaptation a(p);
    EXPECT_EQ(a.theta(), p.theta0);
    const Regressor phi{0.02, 0.01, 0.02};
    for (const double e2 : {-5.0, 5.0}) { // outward: toward theta_max, then toward theta_min
        a.reset();
        const Theta inside = a.rates(phi, e2);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(inside[i], -p.gamma[i] * phi[i] * e2) << "theta" << i + 1;
        // 20 s of steps that all push outward (theta1 needs 18000 of them from 8e6 to -1e7; theta2's
        // step, 2e7 * Ts = 1e4 1/s, is ten times its range).
        for (int k = 0; k < 40000; ++k) {
            a.advance(a.rates(phi, e2), kTs);
            for (int i = 0; i < 3; ++i) {
                ASSERT_GE(a.theta()[i], p.thetaMin[i]) << "theta" << i + 1 << " at k = " << k;
                ASSERT_LE(a.theta()[i], p.thetaMax[i]) << "theta" << i + 1 << " at k = " << k;
            }
        }
        const Theta& bound = e2 < 0 ? p.thetaMax : p.thetaMin;
        EXPECT_EQ(a.theta(), bound);
        EXPECT_EQ(a.rates(phi, e2), (Theta{0.0, 0.0, 0.0})); // outward at the bound
        const Theta inward = a.rates(phi, -e2); // inward is free
        for (int i = 0; i < 3; ++i) EXPECT_EQ(inward[i], p.gamma[i] * phi[i] * e2) << "theta" << i + 1;
    }
}

TEST(FrozenAdaptation, HoldsThetaAndHasNoRate) {
    const FrozenAdaptationParameters p{{7e6, 1000, 120}};
    FrozenAdaptation a(p);
    EXPECT_EQ(a.rates(Regressor{0.02, 0.01, 0.02}, -5.0), (Theta{0.0, 0.0, 0.0}));
    for (int k = 0; k < 100; ++k) a.advance(Theta{1e6, 1e3, 1e2}, kTs);
    EXPECT_EQ(a.theta(), p.theta0);
    a.reset();
    EXPECT_EQ(a.theta(), p.theta0);
}

// F' = w (target - F) with the target held: F(dt) = target + (F(0) - target) e^(-w dt).
TEST(BandLimit, AdvancesByTheExactFirstOrderResponse) {
    const double w = 600;
    BandLimit b(BandLimitParameters{w});
    EXPECT_EQ(b.value(), 0.0);
    b.advance(2.0, kTs);
    const double F0 = 2.0 * (1 - std::exp(-w * kTs));
    EXPECT_NEAR(b.value(), F0, 1e-15 * 2.0);
    const double target = -1.5, dt = 3e-4;
    EXPECT_NEAR(b.rate(target), w * (target - F0), 1e-13 * w * std::abs(target - F0));
    BandLimit halves = b;
    b.advance(target, dt);
    EXPECT_NEAR(b.value(), target + (F0 - target) * std::exp(-w * dt), 1e-15 * 4.0);
    // Exact, so two half steps are one step.
    halves.advance(target, dt / 2);
    halves.advance(target, dt / 2);
    EXPECT_NEAR(halves.value(), b.value(), 1e-15 * 4.0);
    b.reset();
    EXPECT_EQ(b.value(), 0.0);
    EXPECT_THROW(BandLimit(BandLimitParameters{0.0}), std::invalid_argument);
}

// ---- laws ----------------------------------------------------------------------------------

namespace {

// One set of numbers for both laws: y = 10.1 mm, x1d = 10 mm, x1d' = 20 mm/s, x^2 = 21 mm/s,
// x1d'' = 0.1 m/s^2, F/M = 5 m/s^2, x^3 = 20 m/s^2, d = 300 m/s^3, a2'c = 1000 m/s^3; with k1 = v1
// = 500 1/s both have e1 = 1e-4 m, x2eq = 0.02 - 500 * 1e-4 = -0.03 m/s, e^2 = 0.051 m/s.
struct LawPoint {
    HydraulicDesignModel m;
    DesignFormulas formulas{m};
    double y = 0.0101, xd = 0.01, vd = 0.02, x2 = 0.021, ad = 0.1, F = 5.0, x3 = 20.0, d = 300.0, a2dot = 1000.0;
    double e2 = 0.051;
    // e^2 checked; a2 returned.
    template <class Law> double alpha2(const Law& law) const {
        EXPECT_NEAR(law.velocityError(y, x2, xd, vd), e2, 1e-15);
        return law.alpha2(y, x2, xd, vd, ad, F);
    }
};

} // namespace

TEST(ARCLaw, AlphaTwoAndCommandAreTheHeadersFormulas) {
    const ARCLaw law(ARCLawParameters{500, 3000, 0.015});
    const LawPoint p;
    const HydraulicDesignModel& m = p.m;
    const DesignFormulas& d = p.formulas;
    // a2 = F/M + x1d'' - k1 (x^2 - x1d') - k2s e^2 = 5 + 0.1 - 500 * 0.001 - 3000 * 0.051 = -148.4 m/s^2.
    EXPECT_NEAR(p.alpha2(law), -148.4, 1e-11);
    // u = (c1 x^2 + c2 x^3 + a2'c - d) / g(+, x^3) - k3s (x^3 - a2), the numerator > 0.
    const double v = d.c1 * p.x2 + d.c2 * p.x3 + p.a2dot - p.d;
    ASSERT_GT(v, 0.0);
    const double expected = v / d.g(+1, p.x3) - 0.015 * (p.x3 - -148.4);
    EXPECT_NEAR(law.command(m, p.x2, p.x3, p.d, -148.4, p.a2dot), expected, 1e-12 * std::abs(v / d.g(+1, p.x3)));
}

TEST(ESOCLaw, AlphaTwoAndCommandAreTheHeadersFormulas) {
    const ESOCLaw law(ESOCLawParameters{500, 400, 200});
    const LawPoint p;
    const HydraulicDesignModel& m = p.m;
    const DesignFormulas& d = p.formulas;
    // a2 = F/M + x1d'' - v1 xh2 + v1 x1d' - v2 e^2 = 5 + 0.1 - 10.5 + 10 - 400 * 0.051 = -15.8 m/s^2.
    EXPECT_NEAR(p.alpha2(law), -15.8, 1e-12);
    // u = [c1 xh2 + c2 xh3 - xh4 + a2'c - v3 (xh3 - a2)] / g(its sign, xh3), the numerator < 0 here.
    const double numerator = d.c1 * p.x2 + d.c2 * p.x3 - p.d + p.a2dot - 200 * (p.x3 - -15.8);
    ASSERT_LT(numerator, 0.0);
    const double expected = numerator / d.g(-1, p.x3);
    EXPECT_NEAR(law.command(m, p.x2, p.x3, p.d, -15.8, p.a2dot), expected, 1e-12 * std::abs(expected));
}

// u + tau (u_k - u_k-1) / Ts, nothing added at the first sample or after a reset.
TEST(ValveLead, AddsTauTimesTheBackwardDifferenceOfTheCommand) {
    ValveLead lead(ValveLeadParameters{0.45e-3}, 0.5e-3);
    EXPECT_DOUBLE_EQ(lead.apply(1.0), 1.0);
    EXPECT_DOUBLE_EQ(lead.apply(3.0), 3.0 + 0.9 * 2.0);
    EXPECT_DOUBLE_EQ(lead.apply(2.0), 2.0 - 0.9 * 1.0);
    lead.reset();
    EXPECT_DOUBLE_EQ(lead.apply(-4.0), -4.0);
    EXPECT_DOUBLE_EQ(lead.apply(-4.0), -4.0);
    EXPECT_THROW(ValveLead(ValveLeadParameters{-1e-3}, 0.5e-3), std::invalid_argument);
}

// ---- composition ---------------------------------------------------------------------------

TEST(ControllerComposition, EachMeaninglessCombinationIsRefusedNamingTheOffendingBlock) {
    struct Case {
        const char* what;
        ControllerComposition c;
        const char* block;
    };
    using Change = void (*)(ControllerComposition&);
    auto refused = [](const char* what, const char* base, const char* block, Change change) {
        Case k{what, *namedComposition(base), block};
        change(k.c);
        return k;
    };
    const std::vector<Case> cases = {
        refused("PI with an estimator", "PI", "<estimator>",
                [](ControllerComposition& c) { c.estimator = PaperEstimatorParameters{}; }),
        refused("ESOC law with the paper estimator", "ESOC", "<estimator type=\"eso\">",
                [](ControllerComposition& c) { c.estimator = PaperEstimatorParameters{}; }),
        refused("ESOC law with lugre friction", "ESOC", "<friction",
                [](ControllerComposition& c) { c.friction = LuGreCompensationParameters{}; }),
        refused("ARC law with nominal friction", "OFALuGre", "<friction",
                [](ControllerComposition& c) {
                    c.friction = NominalFrictionParameters{};
                    c.adaptation = NoAdaptation{};
                }),
        refused("lugre friction without adaptation", "OFALuGre", "<adaptation>",
                [](ControllerComposition& c) { c.adaptation = NoAdaptation{}; }),
        refused("adaptation with no friction", "OFALuGre", "<adaptation>",
                [](ControllerComposition& c) { c.friction = NoFrictionParameters{}; }),
        refused("band limit without friction", "OFALuGre", "<band_limit>",
                [](ControllerComposition& c) {
                    c.friction = NoFrictionParameters{};
                    c.adaptation = NoAdaptation{};
                    c.bandLimit = BandLimitParameters{600};
                }),
        refused("PI with a valve lead", "PI", "<valve_lead>",
                [](ControllerComposition& c) { c.valveLead = ValveLeadParameters{0.45e-3}; }),
    };
    const HydraulicDesignModel m;
    for (const Case& k : cases) {
        const std::string why = compositionError(k.c);
        EXPECT_NE(why.find(k.block), std::string::npos) << k.what << ": \"" << why << "\"";
        try {
            makeController(k.c, m, kTs);
            ADD_FAILURE() << k.what << ": makeController accepted it";
        } catch (const std::invalid_argument& e) {
            EXPECT_FALSE(why.empty()) << k.what;
            EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << k.what << ": " << e.what();
        }
    }
}

TEST(ControllerComposition, ThePapersNamedCompositionsAreValid) {
    const HydraulicDesignModel m;
    int n = 0;
    for (const char* const* name = namedCompositionNames(); *name; ++name, ++n) {
        const std::optional<ControllerComposition> c = namedComposition(*name);
        ASSERT_TRUE(c) << *name;
        EXPECT_EQ(compositionError(*c), "") << *name;
        std::unique_ptr<Controller> made;
        EXPECT_NO_THROW(made = makeController(*c, m, kTs)) << *name;
        ASSERT_TRUE(made) << *name;
        EXPECT_EQ(made->name(), *name);
    }
    EXPECT_EQ(n, 4);
    EXPECT_FALSE(namedComposition("OFALuGreX"));
}

// ---- the composed controller's state -------------------------------------------------------

namespace {

// The paper's compositions, OFALuGre also band-limited on the ESO (the tuned scenario's blocks).
std::vector<ControllerComposition> composedControllers() {
    ControllerComposition tuned = *namedComposition("OFALuGre");
    tuned.estimator = ESOEstimatorParameters{1000, std::nullopt};
    std::get<LuGreCompensationParameters>(tuned.friction).velocity = FrictionVelocity::Reference;
    tuned.bandLimit = BandLimitParameters{600};
    tuned.law = ARCLawParameters{120, 150, 0.022};
    ControllerComposition ofalugre = *namedComposition("OFALuGre");
    std::get<ARCLawParameters>(ofalugre.law).k2s_per_s = 300;
    ControllerComposition ofac = *namedComposition("OFAC");
    std::get<ARCLawParameters>(ofac.law).k2s_per_s = 300;
    return {tuned, ofalugre, ofac, *namedComposition("ESOC")};
}

void expectSameSignals(const Controller& a, const Controller& b, int k) {
    std::vector<double> sa(a.signalNames().size()), sb(b.signalNames().size());
    ASSERT_EQ(sa.size(), sb.size());
    a.signalValues(sa.data());
    b.signalValues(sb.data());
    for (std::size_t i = 0; i < sa.size(); ++i)
        ASSERT_TRUE(sameBits(sa[i], sb[i])) << "sample " << k << " signal " << i;
}

} // namespace

// The copy continues where the original is, independently of it: fed the same inputs, the two
// give the same bits (a shared block would be advanced twice per sample and drift apart).
TEST(ComposedController, ACopyMadeMidRunGivesBitIdenticalCommands) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    const Feed f;
    for (const ControllerComposition& c : composedControllers()) {
        SCOPED_TRACE(c.name + " on " + kindName(c.estimator));
        const auto original = makeComposed(c, m, kTs);
        double u = 0;
        for (int k = 0; k < 1500; ++k) u = original->update(f.at(k, u));
        const std::unique_ptr<Controller> copy = original->clone();
        expectSameSignals(*original, *copy, 1500);
        for (int k = 1500; k < 3000; ++k) {
            const ControllerInput in = f.at(k, u);
            const double ua = original->update(in), ub = copy->update(in);
            ASSERT_TRUE(std::isfinite(ua)) << "sample " << k;
            ASSERT_TRUE(sameBits(ua, ub)) << "sample " << k << ": " << ua << " vs " << ub;
            expectSameSignals(*original, *copy, k);
            u = ua;
        }
    }
    // PI's integral travels with its clone too.
    PIController pi(PIGains{}, kTs);
    double u = 0;
    for (int k = 0; k < 100; ++k) u = pi.update(f.at(k, u));
    const std::unique_ptr<Controller> copy = pi.clone();
    for (int k = 100; k < 200; ++k) {
        const ControllerInput in = f.at(k, u);
        const double ua = pi.update(in), ub = copy->update(in);
        ASSERT_TRUE(sameBits(ua, ub)) << "sample " << k;
        u = ua;
    }
}

TEST(ComposedController, ResetGivesTheCommandsOfAFreshController) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    const Feed f;
    for (const ControllerComposition& c : composedControllers()) {
        SCOPED_TRACE(c.name + " on " + kindName(c.estimator));
        const auto used = makeComposed(c, m, kTs);
        std::vector<double> firstRun;
        double u = 0;
        for (int k = 0; k < 1500; ++k) firstRun.push_back(u = used->update(f.at(k, u)));
        // Used on another feed (a shifted reference) so that its state is not the fresh run's.
        const Feed other{AtanSineReference(0.005, 6.0, 0.5)};
        for (int k = 1500; k < 2000; ++k) u = used->update(other.at(k, u));
        used->reset();
        const auto fresh = makeComposed(c, m, kTs);
        double uf = 0;
        for (int k = 0; k < 1500; ++k) {
            const ControllerInput in = f.at(k, uf);
            const double a = used->update(in), b = fresh->update(in);
            ASSERT_TRUE(sameBits(a, b)) << "sample " << k << ": " << a << " vs " << b;
            ASSERT_TRUE(sameBits(a, firstRun[k])) << "sample " << k;
            uf = b;
        }
    }
}

// A valve lead changes nothing but the command that leaves the controller: fed the same inputs
// (the command held the one actually applied, that of the controller with the lead), the
// controller without it gives the law's u, and the one with it u + tau du/dt of those u.
TEST(ComposedController, AValveLeadShapesTheLawsCommandAndNothingElse) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    const Feed f;
    for (ControllerComposition c : composedControllers()) {
        SCOPED_TRACE(c.name + " on " + kindName(c.estimator));
        ControllerComposition led = c;
        led.valveLead = ValveLeadParameters{0.3e-3};
        const auto plain = makeComposed(c, m, kTs), withLead = makeComposed(led, m, kTs);
        double u = 0, lawLast = 0;
        for (int k = 0; k < 2000; ++k) {
            const ControllerInput in = f.at(k, u);
            const double law = plain->update(in), out = withLead->update(in);
            const double expected = law + (k == 0 ? 0.0 : 0.6 * (law - lawLast));
            ASSERT_NEAR(out, expected, 1e-12 * (1 + std::abs(expected))) << "sample " << k;
            expectSameSignals(*plain, *withLead, k);
            lawLast = law;
            u = out;
        }
    }
}

// The sweeps' frozen-adaptation comparison (scenarios/sweeps/uncertainty_*_frozen.xml) sets
// Gamma = 0 on the projection: that is <adaptation type="frozen">, bit for bit, while the same
// composition with its Gamma gives other commands (its theta_hat moves).
TEST(ComposedController, ProjectionWithZeroGammaIsTheFrozenAdaptationBitForBit) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    const Feed f;
    for (ControllerComposition c : composedControllers()) {
        auto* projection = std::get_if<ProjectionAdaptationParameters>(&c.adaptation);
        if (!projection) continue;
        SCOPED_TRACE(c.name + " on " + kindName(c.estimator));
        ControllerComposition zero = c, frozen = c;
        std::get<ProjectionAdaptationParameters>(zero.adaptation).gamma = {0.0, 0.0, 0.0};
        frozen.adaptation = FrozenAdaptationParameters{projection->theta0};
        const auto a = makeComposed(zero, m, kTs), b = makeComposed(frozen, m, kTs), adapting = makeComposed(c, m, kTs);
        double u = 0, uAdapting = 0;
        bool differs = false;
        for (int k = 0; k < 3000; ++k) {
            const ControllerInput in = f.at(k, u);
            const double ua = a->update(in), ub = b->update(in);
            ASSERT_TRUE(sameBits(ua, ub)) << "sample " << k << ": " << ua << " vs " << ub;
            expectSameSignals(*a, *b, k);
            uAdapting = adapting->update(in);
            differs = differs || !sameBits(ua, uAdapting);
            u = ua;
        }
        EXPECT_TRUE(differs) << "the adapting controller gave the frozen one's commands";
        EXPECT_NE(adapting->theta(), b->theta());
    }
}

// ---- blocks made elsewhere (ControllerFactory's BlockOverrides, what Python's blocks use) -------

// A composition's own blocks, made apart and given back, run as the ones it builds; another
// estimator given in their place is the one that runs; blocks a composition lacks are refused.
TEST(ControllerFactory, BlocksGivenInPlaceOfTheCompositionsOwnRunAsThem) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    const Feed f;
    for (const ControllerComposition& c : composedControllers()) {
        SCOPED_TRACE(c.name + " on " + kindName(c.estimator));
        const auto built = makeController(c, m, kTs);
        const auto given =
            makeController(c, m, kTs, BlockOverrides{makeStateEstimator(c, m, kTs), makeAdaptation(c, m)});
        ControllerComposition slower = c;
        if (auto* eso = std::get_if<ESOEstimatorParameters>(&slower.estimator)) eso->omega0_rad_per_s *= 0.5;
        if (auto* paper = std::get_if<PaperEstimatorParameters>(&slower.estimator)) paper->omega0_rad_per_s *= 0.5;
        const auto other = makeController(c, m, kTs, BlockOverrides{makeStateEstimator(slower, m, kTs), nullptr});
        double u = 0, largestDifference = 0;
        for (int k = 0; k < 3000; ++k) {
            const ControllerInput in = f.at(k, u);
            const double ua = built->update(in), ub = given->update(in), uo = other->update(in);
            ASSERT_TRUE(sameBits(ua, ub)) << "sample " << k << ": " << ua << " vs " << ub;
            largestDifference = std::max(largestDifference, std::abs(uo - ua));
            u = ua;
        }
        EXPECT_GT(largestDifference, 1e-6) << "the estimator given in its place did not run";
    }
    const ControllerComposition pi = *namedComposition("PI"), esoc = *namedComposition("ESOC"),
                                ofalugre = *namedComposition("OFALuGre");
    try {
        makeController(pi, m, kTs, BlockOverrides{makeStateEstimator(esoc, m, kTs), nullptr});
        ADD_FAILURE() << "a PI took an estimator";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "controller 'PI': a PI law has no estimator or adaptation to replace");
    }
    try {
        makeController(esoc, m, kTs, BlockOverrides{nullptr, makeAdaptation(ofalugre, m)});
        ADD_FAILURE() << "ESOC's fixed friction model took an adaptation";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "controller 'ESOC': its friction model is fixed (no <adaptation>), so there is no "
                     "adaptation to replace");
    }
}
