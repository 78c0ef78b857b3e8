// SPDX-License-Identifier: Apache-2.0
// The single-rod (differential) cylinder of docs/design/mechanisms.md, each test against a number derived here
// from docs/design/mechanisms.md's equations and the C50/30 cylinder's literal figures, never from the program:
//   - closed valve: each chamber's compressibility invariant P + be ln V (exact, not linearised),
//     and the small oscillation at sqrt(be (A1^2/V1 + A2^2/V2) / M);
//   - full command: the steady extend and retract speeds (and their ratio) from the orifice
//     equations with Q1 = A1 v, Q2 = A2 v and the force balance;
//   - the static state P1 A1 - P2 A2 = F, P1 + P2 = Ps + Pr, and a mass held by it under gravity;
//   - the double rod as the case A1 = A2, V01 = V02 = Vt/2 - A S/2: bitwise the same run, through
//     the force element and through the command line, and bitwise docs/design/plant.md's arithmetic (so the
//     bench's timeseries stay byte-identical);
//   - each chamber's own empty stroke in the run's range check;
//   - bad plant-file input, named by file, line and attribute (exit code 2 from the command line).
#include "LoaderHarness.h"

#include "CliHarness.h"
#include "physics_bench.h"

#include <hydrosim/control/HydraulicDesignModel.h>
#include <hydrosim/control/PIController.h>
#include <hydrosim/run/RunRecorder.h>
#include <hydrosim/input/ScenarioLoader.h>

#include "C5030.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

using namespace hydrosim;
using namespace hydrosim::physics_test;
namespace fs = std::filesystem;

namespace {

// The closed valve of an order-0 spool passes no flow at all (Q = kq * 0 * ...); with no friction
// and no leakage the rod and the two chambers are a pure mass and two gas-like springs.
ActuatorParameters closedC5030() {
    ActuatorParameters p = c5030();
    p.valve.order = 0;
    p.friction = FrictionModel::None;
    p.internalLeakage_m3_per_s_Pa = 0;
    p.externalLeakage_m3_per_s_Pa = 0;
    return p;
}

void expectContains(const std::string& message, std::initializer_list<const char*> parts) {
    EXPECT_FALSE(message.empty()) << "no error";
    for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

} // namespace

// ---- the force element ------------------------------------------------------------------------

// Closed valve, a constant 3 kN pushing the rod out from rest at mid-stroke: the rod rings on the
// chambers' compressibility. With no flow and no leakage P1' = -be A1 s'/V1 and P2' = +be A2 s'/V2,
// whose exact solutions are P1(s) = P1(0) - be ln(V1(s)/V1(0)), P2(s) = P2(0) - be ln(V2(s)/V2(0)).
// Tolerance 1 Pa: the integration at accuracy 1e-10 on P/Ps (16 MPa) over ~10^4 steps stays
// within it, while the linearised law -be A1 ds/V1(0) is off by be (A1 ds/V1)^2/2 ~ 9 kPa at the
// ~1.2 mm swing, and using A1 for the rod side (or A2 for the cap) by ~0.7 MPa.
TEST(SingleRod, ClosedValveChambersFollowTheirExactCompressibilityInvariants) {
    const double Fe = 3000;
    Bench b(closedC5030(), 30.0, false, [Fe](double) { return Fe; });
    PreciseRun run(b.system, b.initialState(0.0), 1e-10);
    const ActuatorReadout r0 = b.read(run.state());
    // Rest: P1 A1 = P2 A2 with P1 + P2 = Ps + Pr.
    const double P10 = c50::Ps_Pa * c50::A2 / (c50::A1 + c50::A2), P20 = c50::Ps_Pa * c50::A1 / (c50::A1 + c50::A2);
    EXPECT_NEAR(r0.P1_Pa, P10, 1e-9 * c50::Ps_Pa);
    EXPECT_NEAR(r0.P2_Pa, P20, 1e-9 * c50::Ps_Pa);
    double err1 = 0, err2 = 0, sMax = 0;
    for (int k = 1; k <= 100; ++k) {
        const ActuatorReadout r = b.read(run.stepTo(1e-3 * k));
        const double s = r.stroke_m;
        err1 = std::max(err1, std::abs(r.P1_Pa - (P10 - c50::beta_Pa * std::log(c50::V1(s) / c50::V1(0)))));
        err2 = std::max(err2, std::abs(r.P2_Pa - (P20 - c50::beta_Pa * std::log(c50::V2(s) / c50::V2(0)))));
        sMax = std::max(sMax, s);
    }
    // The swing 2 Fe / k, k = be (A1^2/V1 + A2^2/V2) ~ 4.9e6 N/m: ~1.2 mm. The check means something.
    EXPECT_GT(sMax, 0.8e-3);
    EXPECT_LT(err1, 1.0) << "cap-side invariant";
    EXPECT_LT(err2, 1.0) << "rod-side invariant";
}

// Closed valve, a 1 mm/s push at mid-stroke, where the rest pressures are in equilibrium: the rod
// rings at sqrt(be (A1^2/V1 + A2^2/V2) / M), V at mid-stroke (the chambers as two springs
// be A^2/V in parallel). The swing v0/w ~ 2.5 um changes the volumes by ~2e-5, so 1e-4 relative
// bounds the nonlinearity; the period is measured over ~6 periods from interpolated crossings.
TEST(SingleRod, SmallOscillationsRingAtTheTwoChamberHydraulicFrequency) {
    const double M = 30.0, v0 = 1e-3, dt = 2e-5;
    const double expected =
        std::sqrt(c50::beta_Pa * (c50::A1 * c50::A1 / c50::V1(0) + c50::A2 * c50::A2 / c50::V2(0)) / M); // ~405 rad/s
    EXPECT_NEAR(closedC5030().hydraulicNaturalFrequency(M), expected, 1e-12 * expected);
    EXPECT_NEAR(closedC5030().hydraulicNaturalFrequency(M, 0.0), expected, 1e-12 * expected);
    // Off mid-stroke the same formula with V1(s), V2(s).
    const double s1 = 0.06;
    EXPECT_NEAR(closedC5030().hydraulicNaturalFrequency(M, s1),
                std::sqrt(c50::beta_Pa * (c50::A1 * c50::A1 / c50::V1(s1) + c50::A2 * c50::A2 / c50::V2(s1)) / M),
                1e-12 * expected);

    Bench b(closedC5030(), M);
    PreciseRun run(b.system, b.initialState(0.0, v0), 1e-10);
    std::vector<double> crossings;
    double sPrev = 0;
    for (int k = 1; k * dt <= 0.1 + 1e-12; ++k) {
        const double s = b.read(run.stepTo(k * dt)).stroke_m;
        if (k > 1 && ((sPrev < 0 && s >= 0) || (sPrev > 0 && s <= 0)))
            crossings.push_back((k - 1) * dt + dt * sPrev / (sPrev - s));
        sPrev = s;
    }
    ASSERT_GE(crossings.size(), 8u);
    const double w = M_PI * double(crossings.size() - 1) / (crossings.back() - crossings.front());
    EXPECT_NEAR(w, expected, 1e-4 * expected);
}

namespace {

// Rod speed [m/s] after 0.55 s at command u from rest at s0: ideal valve, viscous friction c only,
// no leakage. The rod stays clear of the end stops (checked).
double speedAfterRun(double u_V, double s0, double c_Ns_per_m) {
    ActuatorParameters p = c5030();
    p.valve.order = 0;
    p.friction = FrictionModel::Viscous;
    p.lugre.sigma2_Ns_per_m = c_Ns_per_m;
    p.internalLeakage_m3_per_s_Pa = 0;
    p.externalLeakage_m3_per_s_Pa = 0;
    Bench b(p, 30.0);
    SimTK::State s = b.initialState(s0);
    b.actuator.setCommand(s, u_V);
    PreciseRun run(b.system, s, 1e-9);
    const ActuatorReadout r = b.read(run.stepTo(0.55));
    EXPECT_LT(std::abs(r.stroke_m), c50::stroke_m / 2) << "the run reached an end stop";
    EXPECT_EQ(r.endStopForce_N, 0.0);
    return r.strokeRate_m_per_s;
}

} // namespace

// Full command, no load but viscous friction c: in steady motion Q1 = A1 v and Q2 = A2 v
// (docs/design/mechanisms.md's P1', P2' = 0), and the valve's orifices set the drops:
//   extend  (xv = 1):  Ps - P1 = (A1 v/kq)^2,  P2 - Pr = (A2 v/kq)^2
//   retract (xv = -1): P1 - Pr = (A1 w/kq)^2,  Ps - P2 = (A2 w/kq)^2,  w = -v
// With the force balance P1 A1 - P2 A2 = c v this is a (A1^3 + A2^3)/kq^2 v^2 + c v - (Ps A1 - Pr A2)
// = 0 (extend), and the same with Ps A2 - Pr A1 for w (retract). c = 4000 N s/m damps the
// hydraulic ringing at c/2M = 67 1/s; the slower transient is the chambers' common pressure level,
// which settles through the valve's flow-pressure gain at be (dQ/dP)/V ~ 20-40 1/s
// (dQ/dP = kq/(2 sqrt(dp)) per land). After 0.55 s both are below 1e-7 of the speed (the speed's
// deviation is ~1e-6 at 0.4 s), so 1e-6 relative bounds them and the integration at 1e-9.
// Without friction the ratio would be sqrt(A1/A2) = 1.25.
TEST(SingleRod, FullCommandExtendsAndRetractsAtTheOrificeEquationsSpeeds) {
    using namespace c50;
    const double c = 4000;
    const double a = (A1 * A1 * A1 + A2 * A2 * A2) / (kq * kq);
    auto root = [&](double b) { return (-c + std::sqrt(c * c + 4 * a * b)) / (2 * a); };
    const double vExtend = root(Ps_Pa * A1 - Pr_Pa * A2), vRetract = -root(Ps_Pa * A2 - Pr_Pa * A1);
    // The drops stay far outside the laminar region (0.3 bar), where sroot is the exact root.
    ASSERT_GT((A2 * vExtend / kq) * (A2 * vExtend / kq), 100 * 3e4);

    const double extend = speedAfterRun(10.0, -0.095, c), retract = speedAfterRun(-10.0, 0.095, c);
    EXPECT_NEAR(extend, vExtend, 1e-6 * vExtend); // ~0.301 m/s
    EXPECT_NEAR(retract, vRetract, 1e-6 * -vRetract); // ~-0.241 m/s
    EXPECT_NEAR(extend / -retract, vExtend / -vRetract, 1e-6);
    EXPECT_GT(extend / -retract, 1.2); // the differential cylinder is visibly faster out than in

    // The frictionless figures the time-scale check uses: v = kq xv sqrt((Ps A1 - Pr A2)/(A1^3 + A2^3))
    // and sqrt((Ps A2 - Pr A1)/(A1^3 + A2^3)), ratio sqrt(A1/A2) at Pr = 0.
    const ActuatorParameters p = c5030();
    const double out = kq * std::sqrt(Ps_Pa * A1 / (A1 * A1 * A1 + A2 * A2 * A2));
    const double in = kq * std::sqrt(Ps_Pa * A2 / (A1 * A1 * A1 + A2 * A2 * A2));
    EXPECT_NEAR(p.noLoadExtendSpeed_m_per_s(), out, 1e-12 * out);
    EXPECT_NEAR(p.noLoadRetractSpeed_m_per_s(), in, 1e-12 * in);
    EXPECT_NEAR(out / in, std::sqrt(A1 / A2), 1e-12);
    EXPECT_EQ(p.noLoadSpeed_m_per_s(), p.noLoadExtendSpeed_m_per_s());
}

// setStaticState(F): P1 A1 - P2 A2 = F and P1 + P2 = Ps + Pr (docs/design/mechanisms.md "Static initial
// pressures"), to rounding (1e-12 of Ps A1 and Ps); the double rod at F = 0 is exactly docs/design/plant.md's
// P1 = P2 = (Ps + Pr)/2.
TEST(SingleRod, StaticStateSetsThePressureForceWithThePressureSumOfTheValve) {
    for (const double Pr : {0.0, 1e6}) {
        ActuatorParameters p = c5030();
        p.returnPressure_Pa = Pr;
        Bench b(p, 30.0);
        for (const double F : {-20000.0, -3000.0, 0.0, 5000.0, 30000.0}) {
            SimTK::State s = b.initialState(0.02);
            b.actuator.setStaticState(s, F);
            const ActuatorReadout r = b.read(s);
            EXPECT_NEAR(r.P1_Pa * c50::A1 - r.P2_Pa * c50::A2, F, 1e-12 * c50::Ps_Pa * c50::A1) << F;
            EXPECT_NEAR(r.P1_Pa + r.P2_Pa, c50::Ps_Pa + Pr, 1e-12 * c50::Ps_Pa) << F;
            EXPECT_NEAR(r.pressureForce_N, F, 1e-12 * c50::Ps_Pa * c50::A1) << F;
            EXPECT_NEAR(r.actuatorForce_N, F, 1e-12 * c50::Ps_Pa * c50::A1) << "at rest: no friction, no stop";
            EXPECT_EQ(r.spool, 0.0);
            EXPECT_EQ(r.command_V, 0.0);
        }
    }
    Bench d(ActuatorParameters{}, 30.0);
    SimTK::State s = d.initialState();
    d.actuator.setStaticState(s, 0.0);
    const ActuatorReadout r = d.read(s);
    EXPECT_EQ(r.P1_Pa, 5e6);
    EXPECT_EQ(r.P2_Pa, 5e6);
    d.actuator.setStaticState(s, 1000.0); // double rod: P1 - P2 = F/A
    EXPECT_NEAR(d.read(s).loadPressure_Pa, 1000.0 / 904.78e-6, 1e-12 * 1e7);
}

namespace {

// A 500 kg mass on a vertical C50/30 (the slider axis +x up, gravity along -x) with the bench's
// LuGre friction and second-order valve at zero command, no leakage; max |s| over 1 s [m].
double sinkUnderGravity(bool staticPressures) {
    const double M = 500, g = 9.81;
    ActuatorParameters p = c5030();
    p.internalLeakage_m3_per_s_Pa = 0;
    p.externalLeakage_m3_per_s_Pa = 0;
    Bench b(p, M);
    SimTK::Force::Gravity(b.forces, b.matter, SimTK::UnitVec3(-1, 0, 0), g);
    b.system.realizeTopology();
    SimTK::State s = b.initialState(0.0);
    if (staticPressures) b.actuator.setStaticState(s, M * g); // the cylinder carries the weight
    PreciseRun run(b.system, s, 1e-9);
    double worst = 0;
    for (int k = 1; k <= 100; ++k) worst = std::max(worst, std::abs(b.read(run.stepTo(0.01 * k)).stroke_m));
    return worst;
}

} // namespace

// Held by its static pressures the mass stays at rest: every force on it balances to rounding
// (~1e-12 N against a hydraulic stiffness of ~5e6 N/m), so 1 nm is the integration's margin.
// Started at the rest pressures instead it sinks by about 2 M g / k ~ 2 mm (at least 0.5 mm
// with the friction's 300 N breakaway): the check can tell.
TEST(SingleRod, AMassUnderGravityStaysAtRestOnItsStaticPressures) {
    EXPECT_LT(sinkUnderGravity(true), 1e-9);
    EXPECT_GT(sinkUnderGravity(false), 0.5e-3);
}

// The double rod is the single rod with A1 = A2 = A and V01 = V02 = Vt/2 - A S/2. With figures
// exact in binary (A = 2^-10 m2, S = 2^-4 m, Vt = 2^-13 m3, so V0 = 2^-15 m3 and V0 + A S/2 = Vt/2
// exactly) the two descriptions must give the same doubles at every step of a driven run.
TEST(SingleRod, TheDoubleRodIsTheEqualAreaCaseBitForBit) {
    ActuatorParameters d;
    d.area_m2 = std::ldexp(1.0, -10);
    d.stroke_m = std::ldexp(1.0, -4);
    d.totalVolume_m3 = std::ldexp(1.0, -13);
    ActuatorParameters sr = d;
    sr.cylinder = CylinderType::SingleRod;
    sr.capArea_m2 = sr.annulusArea_m2 = d.area_m2;
    sr.capDeadVolume_m3 = sr.rodDeadVolume_m3 = 0.5 * d.totalVolume_m3 - d.area_m2 * 0.5 * d.stroke_m;
    ASSERT_EQ(sr.capDeadVolume_m3 + sr.capArea_m2 * (0.5 * sr.stroke_m), 0.5 * d.totalVolume_m3);
    auto load = [](double t) { return 400.0 * std::sin(40.0 * t); };
    Bench a(d, 30.0, false, load), b(sr, 30.0, false, load);
    SimTK::State sa = a.initialState(0.003), sb = b.initialState(0.003);
    a.actuator.setCommand(sa, 0.5);
    b.actuator.setCommand(sb, 0.5);
    PreciseRun ra(a.system, sa, 1e-6), rb(b.system, sb, 1e-6);
    for (int k = 0; k <= 200; ++k) {
        const ActuatorReadout x = a.read(ra.stepTo(1e-3 * k)), y = b.read(rb.stepTo(1e-3 * k));
        ASSERT_EQ(x.stroke_m, y.stroke_m) << k;
        ASSERT_EQ(x.strokeRate_m_per_s, y.strokeRate_m_per_s) << k;
        ASSERT_EQ(x.P1_Pa, y.P1_Pa) << k;
        ASSERT_EQ(x.P2_Pa, y.P2_Pa) << k;
        ASSERT_EQ(x.Q1_m3_per_s, y.Q1_m3_per_s) << k;
        ASSERT_EQ(x.Q2_m3_per_s, y.Q2_m3_per_s) << k;
        ASSERT_EQ(x.bristle_m, y.bristle_m) << k;
        ASSERT_EQ(x.spool, y.spool) << k;
        ASSERT_EQ(x.pressureForce_N, y.pressureForce_N) << k;
        ASSERT_EQ(x.actuatorForce_N, y.actuatorForce_N) << k;
    }
    // The run moved: the comparison is of a trajectory, not of a state at rest.
    EXPECT_GT(std::abs(a.read(ra.state()).stroke_m - 0.003), 1e-3);
}

// The bench's results stay unchanged only if the double rod's arithmetic does: the general element
// must produce, for A1 = A2 = A, exactly docs/design/plant.md's doubles in its order of operations (as
// the double-rod element computed them): V1,2 = Vt/2 +- A s, P1' = be/V1 (Q1 - A s' - Ci(P1 - P2)
// - Ce P1), P2' = be/V2 (-Q2 + A s' + Ci(P1 - P2) - Ce P2) on the states P/Ps, and the force
// (P1 - P2) A - Ff - F_stop + Fe. Compared bit for bit at random states (which a rewrite as
// P1 A1 - P2 A2, or V01 + A1 (S/2 + s), would miss in the last bit at most of them).
TEST(SingleRod, TheDoubleRodKeepsPlantMdsArithmeticBitForBit) {
    ActuatorParameters p; // the bench, docs/design/plant.md
    p.externalLeakage_m3_per_s_Pa = 3e-13;
    const double Fe = 123.456;
    Bench b(p, 30.0, false, [Fe](double) { return Fe; });
    SimTK::State s = b.initialState();
    {
        b.system.realize(s, SimTK::Stage::Velocity);
        const ActuatorReadout r = b.actuator.getReadout(s);
        EXPECT_EQ(r.P1_Pa, 0.5 * (10e6 + 0.0)); // docs/design/plant.md's rest state, exactly
        EXPECT_EQ(r.P2_Pa, 0.5 * (10e6 + 0.0));
    }
    const double Ps = p.supplyPressure_Pa, A = p.area_m2, be = p.bulkModulus_Pa, Vt = p.totalVolume_m3;
    const double Ci = p.internalLeakage_m3_per_s_Pa, Ce = p.externalLeakage_m3_per_s_Pa;
    SimTK::Random::Uniform rnd(-1, 1);
    rnd.setSeed(7);
    for (int k = 0; k < 200; ++k) {
        b.rod.setQ(s, 0.04 * rnd.getValue());
        b.rod.setU(s, 0.05 * rnd.getValue());
        b.actuator.setChamberPressures(s, Ps * (0.5 + 0.45 * rnd.getValue()), Ps * (0.5 + 0.45 * rnd.getValue()));
        b.actuator.setBristle(s, 1e-7 * rnd.getValue());
        b.actuator.setSpool(s, rnd.getValue(), 100 * rnd.getValue());
        b.actuator.setCommand(s, 10 * rnd.getValue());
        b.system.realize(s, SimTK::Stage::Acceleration);
        const ActuatorReadout r = b.actuator.getReadout(s);
        const double x = r.stroke_m, v = r.strokeRate_m_per_s, P1 = r.P1_Pa, P2 = r.P2_Pa;
        const double V1 = std::max(0.5 * Vt + A * x, 1e-3 * (0.5 * Vt));
        const double V2 = std::max(0.5 * Vt - A * x, 1e-3 * (0.5 * Vt));
        const double leak = Ci * (P1 - P2);
        // The bench's only Z variables are the actuator's, P1/Ps and P2/Ps first.
        const SimTK::Vector& zdot = s.getZDot();
        ASSERT_EQ(zdot[0], be / V1 * (r.Q1_m3_per_s - A * v - leak - Ce * P1) / Ps) << k;
        ASSERT_EQ(zdot[1], be / V2 * (-r.Q2_m3_per_s + A * v + leak - Ce * P2) / Ps) << k;
        ASSERT_EQ(r.actuatorForce_N, (P1 - P2) * A - r.frictionForce_N - r.endStopForce_N + Fe) << k;
    }
}

// The force element refuses what the single rod's geometry makes no sense of.
TEST(SingleRod, TheForceElementRefusesAnImpossibleSingleRod) {
    auto build = [](const ActuatorParameters& p) { Bench b(p, 30.0); };
    ActuatorParameters p = c5030();
    EXPECT_NO_THROW(build(p));
    p.annulusArea_m2 = 1.01 * p.capArea_m2;
    EXPECT_THROW(build(p), std::invalid_argument);
    p = c5030();
    p.capDeadVolume_m3 = 0;
    EXPECT_THROW(build(p), std::invalid_argument);
    p = c5030();
    p.rodDeadVolume_m3 = -1e-6;
    EXPECT_THROW(build(p), std::invalid_argument);
    p = c5030();
    p.hydraulics = HydraulicsModel::LoadPressure;
    EXPECT_THROW(build(p), std::invalid_argument);
    // The controllers' design model has a single-rod form (tests/test_single_rod_design_model.cpp).
    EXPECT_TRUE(HydraulicDesignModel(c5030(), 30.0).singleRod);
    EXPECT_FALSE(HydraulicDesignModel(ActuatorParameters{}, 30.0).singleRod);
}

// ---- the run's range check ----------------------------------------------------------------------

// Each chamber empties at its own stroke: the cap side at s = -(S/2 + V01/A1) = -125.46 mm, the rod
// side at s = S/2 + V02/A2 = +139.79 mm (a single area would put both at the same |s|).
TEST(SingleRod, TheRangeCheckEmptiesEachChamberAtItsOwnStroke) {
    ScenarioSpec spec;
    spec.plant.actuator = c5030();
    PIController pi(PIGains{}, spec.controller.samplePeriod_s);
    const double capEmpty = -(c50::stroke_m / 2 + c50::V01_m3 / c50::A1);
    const double rodEmpty = c50::stroke_m / 2 + c50::V02_m3 / c50::A2;
    auto failsAt = [&](double stroke) {
        RunRecorder rec(spec, false);
        SampleRecord r;
        r.plant.stroke_m = stroke;
        r.plant.P1_Pa = r.plant.P2_Pa = 5e6;
        const bool ok = rec.record(r, pi);
        if (!ok) {
            EXPECT_NE(rec.failure().find("empties a chamber"), std::string::npos) << rec.failure();
        }
        return !ok;
    };
    EXPECT_FALSE(failsAt(capEmpty * 0.999));
    EXPECT_TRUE(failsAt(capEmpty * 1.001));
    EXPECT_FALSE(failsAt(-capEmpty * 1.01)); // the rod side is not yet empty there
    EXPECT_FALSE(failsAt(rodEmpty * 0.999));
    EXPECT_TRUE(failsAt(rodEmpty * 1.001));
}

// ---- plant files --------------------------------------------------------------------------------

namespace {

const std::string kSourceDir = HYDROSIM_SOURCE_DIR;
const std::string kFile = "inline/sr.xml";

// A scenario with an inline single-rod plant; the cylinder is on line 4.
std::string scenarioWith(const std::string& cylinder, const std::string& controller = "PI") {
    const std::string gains = controller == "PI" ? R"x(<law kp="1500 V/m" ki="500 V/(m*s)"/>)x" : "";
    return R"(<scenario name="sr">
  <plant>
    <mechanics mass="30 kg"/>
    )" + cylinder +
           R"(
    <supply Ps="16 MPa" Pr="0 Pa"/>
  </plant>
  <trajectory type="atan_sine" amplitude="10 mm" frequency="3.14 rad/s"/>
  <controller type=")" +
           controller + R"(" Ts="0.5 ms">)" + gains + R"(</controller>
  <simulation duration="5 s"/>
</scenario>
)";
}

const std::string kC5030 =
    R"(<cylinder type="single_rod" bore="50 mm" rod="30 mm" stroke="200 mm" dead_volume_cap="5e-5 m3" dead_volume_rod="5e-5 m3"/>)";

std::string errorOf(const std::string& xml, const std::vector<Override>& overrides = {}) {
    return hydrosim::testing::loadErrorOf(xml, kFile, overrides);
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

} // namespace

// The double rod's dead volumes, V01 = V02 = Vt/2 - A S/2 (docs/design/mechanisms.md), from the
// bench's Vt = 1.2e-4 m3, A = 904.78 mm2, S = 88 mm.
TEST(SingleRodGeometry, DoubleRodDeadVolumesAreHalfTheVolumeLessHalfTheStroke) {
    const ActuatorParameters a;
    const double V0 = 0.6e-4 - 904.78e-6 * 0.044; // 2.0190e-5 m3
    EXPECT_NEAR(a.deadVolume1_m3(), V0, 1e-18);
    EXPECT_NEAR(a.deadVolume2_m3(), V0, 1e-18);
}

// Both area forms read to docs/design/mechanisms.md's figures (A1 = 1963.50 mm2, A2 = 1256.64 mm2).
TEST(SingleRodFiles, BoreAndRodOrTheTwoAreasGiveTheCylinder) {
    const ScenarioSpec s = parseScenario(scenarioWith(kC5030), kFile);
    const ActuatorParameters& a = s.plant.actuator;
    EXPECT_EQ(a.cylinder, CylinderType::SingleRod);
    EXPECT_NEAR(a.area1_m2(), 1963.50e-6, 0.005e-6);
    EXPECT_NEAR(a.area2_m2(), 1256.64e-6, 0.005e-6);
    EXPECT_NEAR(a.area1_m2(), c50::A1, 1e-15);
    EXPECT_NEAR(a.area2_m2(), c50::A2, 1e-15);
    EXPECT_EQ(a.stroke_m, 0.2);
    EXPECT_EQ(a.deadVolume1_m3(), 5e-5);
    EXPECT_EQ(a.deadVolume2_m3(), 5e-5);
    EXPECT_NEAR(a.chamber1MidVolume_m3(), c50::V1(0), 1e-18);
    EXPECT_NEAR(a.chamber2MidVolume_m3(), c50::V2(0), 1e-18);

    const ScenarioSpec t = parseScenario(
        scenarioWith(
            R"(<cylinder type="single_rod" area1="1963.5 mm2" area2="1256.6 mm2" stroke="200 mm" dead_volume_cap="5e-5 m3" dead_volume_rod="4e-5 m3"/>)"),
        kFile);
    EXPECT_EQ(t.plant.actuator.area1_m2(), 1963.5e-6);
    EXPECT_EQ(t.plant.actuator.area2_m2(), 1256.6e-6);
    EXPECT_EQ(t.plant.actuator.deadVolume2_m3(), 4e-5);
    // Equal areas are the double rod written as a single rod: allowed.
    EXPECT_EQ(
        errorOf(scenarioWith(
            R"(<cylinder type="single_rod" area1="900 mm2" area2="900 mm2" dead_volume_cap="2e-5 m3" dead_volume_rod="2e-5 m3"/>)")),
        "");
}

// The shipped plant file of the C50/30: docs/design/mechanisms.md's cylinder and supply, the bench's valve,
// fluid, leakage and LuGre friction (as bench_default.xml has them).
TEST(SingleRodFiles, TheShippedC5030PlantIsMechanismsMdsCylinderOnTheBenchsValve) {
    const PlantSpec p = loadPlant(kSourceDir + "/scenarios/models/c50_30.xml");
    const PlantSpec bench = loadPlant(kSourceDir + "/scenarios/models/bench_default.xml");
    const ActuatorParameters &a = p.actuator, &b = bench.actuator;
    EXPECT_EQ(a.cylinder, CylinderType::SingleRod);
    EXPECT_EQ(a.hydraulics, HydraulicsModel::TwoChamber);
    EXPECT_NEAR(a.area1_m2(), c50::A1, 1e-15);
    EXPECT_NEAR(a.area2_m2(), c50::A2, 1e-15);
    EXPECT_EQ(a.stroke_m, 0.2);
    EXPECT_EQ(a.capDeadVolume_m3, 5e-5);
    EXPECT_EQ(a.rodDeadVolume_m3, 5e-5);
    EXPECT_EQ(a.supplyPressure_Pa, 16e6);
    EXPECT_EQ(a.returnPressure_Pa, 0.0);
    EXPECT_EQ(a.bulkModulus_Pa, b.bulkModulus_Pa);
    EXPECT_EQ(a.internalLeakage_m3_per_s_Pa, b.internalLeakage_m3_per_s_Pa);
    EXPECT_EQ(a.externalLeakage_m3_per_s_Pa, b.externalLeakage_m3_per_s_Pa);
    EXPECT_EQ(a.valve.order, b.valve.order);
    EXPECT_EQ(a.valve.ratedFlow_m3_per_s, b.valve.ratedFlow_m3_per_s);
    EXPECT_EQ(a.valve.ratedDrop_Pa, b.valve.ratedDrop_Pa);
    EXPECT_EQ(a.valve.naturalFrequency_rad_per_s, b.valve.naturalFrequency_rad_per_s);
    EXPECT_EQ(a.valve.dampingRatio, b.valve.dampingRatio);
    EXPECT_EQ(a.valve.laminarDrop_Pa, b.valve.laminarDrop_Pa);
    EXPECT_EQ(a.friction, FrictionModel::LuGre);
    EXPECT_EQ(a.lugre.fs_N, b.lugre.fs_N);
    EXPECT_EQ(a.lugre.fc_N, b.lugre.fc_N);
    EXPECT_EQ(a.lugre.sigma0_N_per_m, b.lugre.sigma0_N_per_m);
    EXPECT_EQ(a.lugre.sigma1_Ns_per_m, b.lugre.sigma1_Ns_per_m);
    EXPECT_EQ(a.lugre.sigma2_Ns_per_m, b.lugre.sigma2_Ns_per_m);
    EXPECT_EQ(a.bristleRateCap_per_s, b.bristleRateCap_per_s);
}

TEST(SingleRodFiles, BadCylindersAreNamedByFileLineAndAttribute) {
    // Both area forms.
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", R"(rod="30 mm" area1="1963.5 mm2")"))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'area1'", "<cylinder> attribute 'bore'", "not both"});
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", R"(area2="1256 mm2")"))),
                   {"inline/sr.xml:4", "'area2'", "'bore'", "not both"});
    // Rod as wide as the bore, and an annulus larger than the cap side.
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", R"(rod="50 mm")"))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'rod'", "a diameter < bore = 0.05 m", "got '50 mm'"});
    expectContains(
        errorOf(scenarioWith(
            R"(<cylinder type="single_rod" area1="900 mm2" area2="901 mm2" dead_volume_cap="2e-5 m3" dead_volume_rod="2e-5 m3"/>)")),
        {"inline/sr.xml:4", "<cylinder> attribute 'area2'", "<= area1", "got '901 mm2'"});
    // Half of an area form.
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", ""))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'rod' is required for a single_rod cylinder"});
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(bore="50 mm" rod="30 mm")", ""))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'bore' is required", "area1 and area2"});
    // The reduced plant is the double rod's.
    expectContains(errorOf(scenarioWith(replaced(kC5030, "<cylinder", R"(<cylinder model="load_pressure")"))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'model'", "two_chamber", "'load_pressure'",
                    "<cylinder> attribute 'type'"});
    // Dead volumes: > 0, and required.
    expectContains(
        errorOf(scenarioWith(replaced(kC5030, R"(dead_volume_cap="5e-5 m3")", R"(dead_volume_cap="-1e-5 m3")"))),
        {"inline/sr.xml:4", "<cylinder> attribute 'dead_volume_cap'", "> 0", "got '-1e-5 m3'"});
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(dead_volume_rod="5e-5 m3")", R"(dead_volume_rod="0 m3")"))),
                   {"inline/sr.xml:4", "'dead_volume_rod'", "> 0"});
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(dead_volume_rod="5e-5 m3")", ""))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'dead_volume_rod' is required"});
    // An unknown attribute.
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", R"(rod="30 mm" piston="50 mm")"))),
                   {"inline/sr.xml:4", "unknown attribute 'piston' on <cylinder>", "bore", "dead_volume_cap"});
    // The other type's geometry.
    expectContains(
        errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", R"(rod="30 mm" total_volume="1e-4 m3")"))),
        {"inline/sr.xml:4", "<cylinder> attribute 'total_volume'", "no total_volume on a single_rod cylinder"});
    expectContains(errorOf(scenarioWith(replaced(kC5030, R"(rod="30 mm")", R"(rod="30 mm" area="900 mm2")"))),
                   {"inline/sr.xml:4", "<cylinder> attribute 'area'", "no area on a single_rod"});
    expectContains(errorOf(scenarioWith(R"(<cylinder area="900 mm2" bore="50 mm"/>)")),
                   {"inline/sr.xml:4", "<cylinder> attribute 'bore'", "no bore on a double_rod cylinder",
                    "<cylinder> attribute 'type' at inline/sr.xml:4 is the default"});
    // Every controller drives a single rod (the design model has its single-rod form).
    for (const char* c : {"PI", "OFALuGre", "OFAC", "ESOC"}) EXPECT_EQ(errorOf(scenarioWith(kC5030, c)), "") << c;
    // Switching the bench's double rod to a single rod with --set: its area is blamed on the --set.
    expectContains(
        errorOf(scenarioWith(R"(<cylinder area="900 mm2"/>)"), {parseOverride("plant.cylinder.type=single_rod")}),
        {"--set plant.cylinder.type=single_rod", "no area on a single_rod"});
}

// The load-time time-scale check takes the single rod's hydraulic frequency
// sqrt(be (A1^2/V1 + A2^2/V2) / M) and leakage rate be Ci (1/V1 + 1/V2) at the initial stroke.
TEST(SingleRodFiles, TheTimeScaleCheckUsesBothChambersAreasAndVolumes) {
    const ScenarioSpec ok = parseScenario(scenarioWith(kC5030), kFile);
    const PlantTimeScales t = plantTimeScales(ok.plant);
    const double M = 30, Ci = 7e-12;
    const double w = std::sqrt(c50::beta_Pa * (c50::A1 * c50::A1 / c50::V1(0) + c50::A2 * c50::A2 / c50::V2(0)) / M);
    EXPECT_NEAR(t.hydraulic_rad_per_s, w, 1e-12 * w); // ~405 rad/s
    const double leak = c50::beta_Pa * Ci * (1 / c50::V1(0) + 1 / c50::V2(0));
    EXPECT_NEAR(t.leakage_per_s, leak, 1e-12 * leak);

    // 1 nm from the cap with a dead volume of 1e-12 m3 and the stiffest liquid: the chamber rings
    // far beyond the step budget, and the initial stroke, which moved the frequency most, is blamed.
    std::vector<Override> o;
    for (const char* set :
         {"plant.fluid.bulk_modulus=1e10", "plant.mechanics.initial_stroke=-99.999999 mm", "plant.leakage.internal=0"})
        o.push_back(parseOverride(set));
    const std::string stiff =
        errorOf(scenarioWith(replaced(kC5030, R"(dead_volume_cap="5e-5 m3")", R"(dead_volume_cap="1e-12 m3")")), o);
    const double s0 = -0.099999999, V1 = 1e-12 + c50::A1 * (c50::stroke_m / 2 + s0), V2 = c50::V2(s0);
    char expected[64];
    std::snprintf(expected, sizeof expected, "is %.3g rad/s",
                  std::sqrt(1e10 * (c50::A1 * c50::A1 / V1 + c50::A2 * c50::A2 / V2) / M)); // ~6.6e7
    expectContains(stiff, {"--set plant.mechanics.initial_stroke=-99.999999 mm:",
                           "the hydraulic natural frequency sqrt(be (A1^2/V1 + A2^2/V2)/M) at the initial stroke",
                           expected, "<fluid> attribute 'bulk_modulus' at --set plant.fluid.bulk_modulus=1e10"});
}

// ---- the command line ---------------------------------------------------------------------------

namespace {

void writeFile(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

std::string plantFile(const std::string& cylinder) {
    return "<plant>\n  <mechanics mass=\"30 kg\" initial_stroke=\"2 mm\"/>\n  " + cylinder +
           "\n  <supply Ps=\"10 MPa\"/>\n</plant>\n";
}

std::string scenarioFile(const std::string& plant, const std::string& controller = "PI") {
    return "<scenario name=\"sr\">\n  <plant file=\"" + plant +
           "\"/>\n  <trajectory type=\"atan_sine\" amplitude=\"10 mm\" frequency=\"3.14 rad/s\"/>\n"
           "  <controller type=\"" +
           controller +
           "\" Ts=\"0.5 ms\"/>\n"
           "  <simulation duration=\"2.1 s\" output_interval=\"1 ms\"/>\n</scenario>\n";
}

} // namespace

// The same double-rod cylinder written both ways (A = 2^-10 m2 = 976.5625 mm2, S = 62.5 mm,
// Vt = 2^-13 m3; V01 = V02 = Vt/2 - A S/2 = 2^-15 m3, all exact in binary) gives a byte-identical
// timeseries.csv through the command line.
TEST(SingleRodCli, TheDoubleRodWrittenAsASingleRodGivesTheSameTimeseriesByteForByte) {
    const fs::path d = hydrosim::testing::scratch("SingleRodCli", "DoubleRodBothWays");
    writeFile(
        d / "double.xml",
        plantFile(
            R"(<cylinder type="double_rod" area="976.5625 mm2" stroke="62.5 mm" total_volume="1.220703125e-4 m3"/>)"));
    writeFile(
        d / "single.xml",
        plantFile(
            R"(<cylinder type="single_rod" area1="976.5625 mm2" area2="976.5625 mm2" stroke="62.5 mm" dead_volume_cap="3.0517578125e-5 m3" dead_volume_rod="3.0517578125e-5 m3"/>)"));
    writeFile(d / "a.xml", scenarioFile("double.xml"));
    writeFile(d / "b.xml", scenarioFile("single.xml"));
    const hydrosim::testing::Result a =
        hydrosim::testing::runHydrosim("run " + (d / "a.xml").string() + " --out " + (d / "outa").string(), d);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const hydrosim::testing::Result b =
        hydrosim::testing::runHydrosim("run " + (d / "b.xml").string() + " --out " + (d / "outb").string(), d);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const std::string ta = hydrosim::testing::slurp(d / "outa" / "timeseries.csv"),
                      tb = hydrosim::testing::slurp(d / "outb" / "timeseries.csv");
    EXPECT_GT(std::count(ta.begin(), ta.end(), '\n'), 2000);
    EXPECT_TRUE(ta == tb) << "the two descriptions' timeseries differ";
    // And a genuinely single-rod cylinder does not: the comparison can fail.
    writeFile(
        d / "other.xml",
        plantFile(
            R"(<cylinder type="single_rod" area1="976.5625 mm2" area2="976.5 mm2" stroke="62.5 mm" dead_volume_cap="3.0517578125e-5 m3" dead_volume_rod="3.0517578125e-5 m3"/>)"));
    writeFile(d / "c.xml", scenarioFile("other.xml"));
    const hydrosim::testing::Result c =
        hydrosim::testing::runHydrosim("run " + (d / "c.xml").string() + " --out " + (d / "outc").string(), d);
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_FALSE(ta == hydrosim::testing::slurp(d / "outc" / "timeseries.csv"));
    fs::remove_all(d);
}

// The shipped C50/30 runs under PI and under ESOC; a bad single-rod plant file is exit code 2
// naming its file, line and attribute, with nothing written.
TEST(SingleRodCli, TheC5030RunsAndABadSingleRodFileIsExitCodeTwo) {
    const fs::path d = hydrosim::testing::scratch("SingleRodCli", "C5030");
    writeFile(d / "ok.xml", scenarioFile(kSourceDir + "/scenarios/models/c50_30.xml"));
    const hydrosim::testing::Result ok =
        hydrosim::testing::runHydrosim("run " + (d / "ok.xml").string() + " --out " + (d / "ok").string(), d);
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_TRUE(fs::exists(d / "ok" / "timeseries.csv"));

    writeFile(
        d / "bad_plant.xml",
        plantFile(
            R"(<cylinder type="single_rod" bore="50 mm" rod="30 mm" area1="1963.5 mm2" dead_volume_cap="5e-5 m3" dead_volume_rod="5e-5 m3"/>)"));
    writeFile(d / "bad.xml", scenarioFile("bad_plant.xml"));
    const hydrosim::testing::Result bad =
        hydrosim::testing::runHydrosim("run " + (d / "bad.xml").string() + " --out " + (d / "bad").string(), d);
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
    expectContains(bad.err, {"bad_plant.xml:3", "<cylinder> attribute 'area1'", "not both"});
    EXPECT_FALSE(fs::exists(d / "bad"));

    writeFile(d / "esoc.xml", scenarioFile(kSourceDir + "/scenarios/models/c50_30.xml", "ESOC"));
    const hydrosim::testing::Result esoc =
        hydrosim::testing::runHydrosim("run " + (d / "esoc.xml").string() + " --out " + (d / "esoc").string(), d);
    EXPECT_EQ(esoc.exitCode, 0) << esoc.err;
    EXPECT_TRUE(fs::exists(d / "esoc" / "timeseries.csv"));
    fs::remove_all(d);
}
