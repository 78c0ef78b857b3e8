// SPDX-License-Identifier: Apache-2.0
// The controllers' design model of a single-rod cylinder (control/HydraulicDesignModel.h), each
// test against numbers computed here from docs/design/mechanisms.md's and docs/design/plant.md's equations, never from
// the model's own formulas:
//   - x3' = g u - c1 x2 - c2 x3 against A1 (P1' - alpha P2')/M from the chamber equations and the
//     valve's orifice flows, at states with P1 + P2 = Ps + Pr, mid-stroke, both signs of u;
//   - the double rod keeps the paper's c1, c2, g bit for bit, and the single-rod form with
//     alpha = 1, V1 = V2 = Vt/2 reduces to them;
//   - ESOC on the C50/30 on the bench tracks the normal trajectory far better than PI.
#include <hydrosim/control/HydraulicDesignModel.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/input/ScenarioLoader.h>

#include "C5030.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace hydrosim;

namespace {

// The C50/30 (tests/C5030.h) and what these tests add to it.
namespace c50x {
constexpr double M_kg = 30.0;
constexpr double uRated_V = 10.0;
const double V1mid = c50::V1(0); // 2.4635e-4 m3
const double V2mid = c50::V2(0); // 1.7566e-4 m3
} // namespace c50x

ActuatorParameters c5030(double Ps_Pa, double Pr_Pa, double Ci) {
    ActuatorParameters p = ::c5030();
    p.bulkModulus_Pa = c50::beta_Pa;
    p.supplyPressure_Pa = Ps_Pa;
    p.returnPressure_Pa = Pr_Pa;
    p.internalLeakage_m3_per_s_Pa = Ci;
    p.externalLeakage_m3_per_s_Pa = 0;
    return p;
}

// The rate of x3 = (P1 A1 - P2 A2)/M at mid-stroke from docs/design/mechanisms.md's chamber equations with
// docs/design/plant.md's valve at the steady spool xv = u/u_rated (plain square roots: every drop here is
// MPa, far outside the laminar region).
double directX3Rate(double P1, double P2, double v, double u, double Ps, double Pr, double Ci) {
    const double xv = u / c50x::uRated_V;
    const double Q1 = xv >= 0 ? c50::kq * xv * std::sqrt(Ps - P1) : c50::kq * xv * std::sqrt(P1 - Pr);
    const double Q2 = xv >= 0 ? c50::kq * xv * std::sqrt(P2 - Pr) : c50::kq * xv * std::sqrt(Ps - P2);
    const double P1dot = c50::beta_Pa / c50x::V1mid * (Q1 - c50::A1 * v - Ci * (P1 - P2));
    const double P2dot = c50::beta_Pa / c50x::V2mid * (-Q2 + c50::A2 * v + Ci * (P1 - P2));
    return (c50::A1 * P1dot - c50::A2 * P2dot) / c50x::M_kg;
}

struct State {
    double P1_Pa, v_m_per_s, u_V;
};

// States at mid-stroke with P2 = Ps + Pr - P1: load pressures PL = P1 - alpha P2 from -3.7 to
// +7.8 MPa (with Ps = 16 MPa, Pr = 0), small velocities, both signs of u, land drops of 4 to 12 MPa.
const State kStates[] = {
    {4e6, 0.02, 3.0}, {4e6, -0.01, -2.5}, {8e6, 0.0, 0.5}, {8e6, 0.03, -7.0}, {11e6, -0.02, 1.5}, {11e6, 0.01, -0.8},
};

} // namespace

// Without leakage the design model is exact at these states: x3' = g u - c1 x2 - c2 x3 is the
// chamber equations' A1 (P1' - alpha P2')/M up to rounding. Each term is O(1e4 m/s^3) and is
// computed in a few dozen operations, so 1e-12 of the largest term (some 1e4 ulps) is rounding
// alone, while any error of form (a wrong drop, a missing alpha, the wrong volume) is 1e-3 or
// more. With Ps and Pr both nonzero the Pr terms of the drops are checked too.
TEST(SingleRodDesignModel, TheRateOfX3IsTheChamberEquationsAtTheValvesSteadyState) {
    for (const double Pr : {0.0, 0.6e6}) {
        const double Ps = 16e6;
        const HydraulicDesignModel m(c5030(Ps, Pr, 0.0), c50x::M_kg);
        ASSERT_TRUE(m.singleRod);
        for (const State& s : kStates) {
            const double P1 = s.P1_Pa + 0.5 * Pr, P2 = Ps + Pr - P1;
            const double x3 = (c50::A1 * P1 - c50::A2 * P2) / c50x::M_kg;
            const double direct = directX3Rate(P1, P2, s.v_m_per_s, s.u_V, Ps, Pr, 0.0);
            const double gu = m.g(s.u_V, x3) * s.u_V, c1x2 = m.c1() * s.v_m_per_s, c2x3 = m.c2() * x3;
            const double scale = std::max({std::abs(gu), std::abs(c1x2), std::abs(c2x3), std::abs(direct)});
            EXPECT_NEAR(gu - c1x2 - c2x3, direct, 1e-12 * scale)
                << "Pr " << Pr << " P1 " << P1 << " v " << s.v_m_per_s << " u " << s.u_V;
            EXPECT_GT(std::abs(gu), 1e3); // the valve term is really exercised
        }
    }
}

// With the C50/30's internal leakage Ci = 7e-12 m^3/(s Pa) the model's leakage term -c2 x3 stands
// for -(A1 be Ci/M)(1/V1 + alpha/V2)(P1 - P2) with P1 - P2 replaced by PL = P1 - alpha P2, so the
// model exceeds the chamber equations by exactly (A1 be Ci/M)(1/V1 + alpha/V2)(alpha - 1) P2
// (bounded by 7.06e-4 * 0.36 * 16e6 = 4.1e3 m/s^3 in magnitude for P2 <= Ps); everything else
// agrees to rounding as above.
TEST(SingleRodDesignModel, WithLeakageTheOnlyDifferenceIsTheLeakageTermsLoadPressure) {
    const double Ps = 16e6, Pr = 0.0, Ci = 7e-12, alpha = c50::A2 / c50::A1;
    const HydraulicDesignModel m(c5030(Ps, Pr, Ci), c50x::M_kg);
    const double leakGain = c50::A1 * c50::beta_Pa * Ci / c50x::M_kg * (1 / c50x::V1mid + alpha / c50x::V2mid);
    EXPECT_NEAR(leakGain, 7.06e-4, 0.01e-4);
    for (const State& s : kStates) {
        const double P1 = s.P1_Pa, P2 = Ps + Pr - P1;
        const double x3 = (c50::A1 * P1 - c50::A2 * P2) / c50x::M_kg;
        const double direct = directX3Rate(P1, P2, s.v_m_per_s, s.u_V, Ps, Pr, Ci);
        const double model = m.g(s.u_V, x3) * s.u_V - m.c1() * s.v_m_per_s - m.c2() * x3;
        const double predicted = leakGain * (alpha - 1) * P2; // -1.4e3 .. -3.2e3 m/s^3 here
        const double scale = std::max(std::abs(model), std::abs(direct));
        EXPECT_NEAR(model - direct, predicted, 1e-12 * std::max(scale, 1e4)) << "P1 " << P1 << " u " << s.u_V;
        EXPECT_LE(std::abs(model - direct), leakGain * (1 - alpha) * Ps);
        EXPECT_GT(std::abs(model - direct), 1e3);
    }
}

// The double rod keeps the paper's formulas (docs/design/controllers.md "Notation"), written here, bit for
// bit, for the default model and for a double rod from ActuatorParameters with a return pressure
// and external leakage; the default model's single-rod fields are the paper's double rod.
TEST(SingleRodDesignModel, TheDoubleRodKeepsThePapersFormulasBitForBit) {
    auto paper = [](const HydraulicDesignModel& m, double A, double be, double M, double Vt, double Ct, double kt,
                    double PsMinusPr) {
        EXPECT_FALSE(m.singleRod);
        EXPECT_EQ(m.c1(), 4.0 * A * A * be / (M * Vt));
        EXPECT_EQ(m.c2(), 4.0 * be * Ct / Vt);
        for (const double x3 : {-2e5, -3e4, 0.0, 1.7e4, 2e5, 1e6})
            for (const double u : {-1.0, 1.0}) {
                const double PL = x3 * M / A;
                const double root = std::sqrt(std::max(PsMinusPr - (u >= 0 ? PL : -PL), 0.01 * PsMinusPr));
                EXPECT_EQ(m.g(u, x3), 4.0 * A * be * kt / (M * Vt) * root) << x3 << " " << u;
            }
    };
    const HydraulicDesignModel def;
    paper(def, 904.78e-6, 2e8, 30.0, 1.2e-4, 7e-12, 1.1969e-8, 10e6);
    EXPECT_EQ(def.areaRatio, 1.0);
    EXPECT_EQ(def.volume1_m3, 0.5 * 1.2e-4);
    EXPECT_EQ(def.volume2_m3, 0.5 * 1.2e-4);
    EXPECT_EQ(def.returnPressure_Pa, 0.0);

    ActuatorParameters a;
    a.area_m2 = 700e-6;
    a.totalVolume_m3 = 0.9e-4;
    a.supplyPressure_Pa = 12e6;
    a.returnPressure_Pa = 0.4e6;
    a.externalLeakage_m3_per_s_Pa = 2e-12;
    const HydraulicDesignModel m(a, 45.0);
    // The paper's kt = 19 L/min / (10 V sqrt(70 bar)) (docs/design/plant.md "Parameters").
    EXPECT_NEAR(a.valve.paperFlowGain(), 19.0 / 60000.0 / (10.0 * std::sqrt(70e5)), 1e-12 * 1.2e-8);
    paper(m, 700e-6, 2e8, 45.0, 0.9e-4, 7e-12 + 0.5 * 2e-12, a.valve.paperFlowGain(), 11.6e6);
}

// The single-rod form at alpha = 1, V1 = V2 = Vt/2 is the double rod's model in exact arithmetic
// (a different code path, so equal to rounding): A = 2^-10 m2, S = 62.5 mm, Vt = 2^-13 m3 and
// V01 = V02 = Vt/2 - A S/2 = 2^-15 m3 are exact in binary. And an actually single rod differs.
TEST(SingleRodDesignModel, AtEqualAreasTheSingleRodFormIsTheDoubleRods) {
    ActuatorParameters d;
    d.area_m2 = 976.5625e-6;
    d.stroke_m = 0.0625;
    d.totalVolume_m3 = 1.220703125e-4;
    d.supplyPressure_Pa = 14e6;
    d.returnPressure_Pa = 0.5e6;
    ActuatorParameters s = d;
    s.cylinder = CylinderType::SingleRod;
    s.capArea_m2 = s.annulusArea_m2 = d.area_m2;
    s.capDeadVolume_m3 = s.rodDeadVolume_m3 = 3.0517578125e-5;
    const HydraulicDesignModel md(d, 30.0), ms(s, 30.0);
    ASSERT_FALSE(md.singleRod);
    ASSERT_TRUE(ms.singleRod);
    EXPECT_EQ(ms.volume1_m3, 0.5 * d.totalVolume_m3);
    EXPECT_NEAR(ms.c1(), md.c1(), 1e-14 * md.c1());
    EXPECT_NEAR(ms.c2(), md.c2(), 1e-14 * md.c2());
    for (const double x3 : {-1e6, -3e4, 0.0, 2e4, 3e5, 1e6}) // 1e6 m/s^2 is beyond Ps: the floor
        for (const double u : {-1.0, 1.0}) EXPECT_NEAR(ms.g(u, x3), md.g(u, x3), 1e-14 * md.g(u, x3)) << x3 << " " << u;

    s.annulusArea_m2 = 0.9 * s.capArea_m2;
    const HydraulicDesignModel other(s, 30.0);
    EXPECT_GT(std::abs(other.c1() / md.c1() - 1), 1e-2);
    EXPECT_GT(std::abs(other.g(-1.0, 0.0) / md.g(-1.0, 0.0) - 1), 1e-2); // retracting: alpha Ps - Pr of 14 MPa
}

// ---- closed loop --------------------------------------------------------------------------------

namespace {

// The paper's normal trajectory on the C50/30 (scenarios/models/c50_30.xml: the bench's 30 kg,
// Ps = 16 MPa), as scenarios/normal_esoc.xml and normal_pi.xml run it, for 6 s: the last period,
// 4.0 .. 6.0 s, is at full amplitude.
TrackingIndexes runOnC5030(const std::string& name, const std::string& controller) {
    const std::string xml = R"(<scenario name=")" + name + R"(">
  <plant file="models/c50_30.xml"/>
  <trajectory type="atan_sine" amplitude="10 mm" frequency="3.14 rad/s" ramp_time_constant="1 s"/>
  )" + controller + R"(
  <sensor quantization="5 nm" noise_std="0 m" delay_samples="0"/>
  <simulation duration="6 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
</scenario>
)";
    const ScenarioSpec s = parseScenario(xml, std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/c50_30_test.xml");
    EXPECT_EQ(s.plant.actuator.cylinder, CylinderType::SingleRod);
    return runScenario(s).indexes;
}

} // namespace

// ESOC (the paper's gains of normal_esoc.xml) on the single rod: no divergence (runScenario would
// throw), and a last-period max error far below PI's (normal_pi.xml's gains). Measured (6 s):
// ESOC Me = 0.0754 mm (mu 0.0145 mm, |u| <= 2.28 V), PI Me = 1.198 mm (mu 0.546 mm): a ratio of
// 0.063, asserted below 0.1. PI's error is its velocity lag, as on the double-rod bench (0.67 mm
// there; the larger A1 of the C50/30 needs more flow for the same speed).
TEST(SingleRodDesignModel, ESOCTracksTheC5030FarBetterThanPI) {
    const TrackingIndexes esoc = runOnC5030("c50_30_esoc", R"(<controller type="ESOC" Ts="0.5 ms">
    <estimator type="eso" omega0="200 rad/s"/>
    <friction type="nominal" viscous="4000 N*s/m" coulomb="100 N" coulomb_shape="900 s/m"/>
    <law type="esoc" v1="500 1/s" v2="400 1/s" v3="200 1/s"/>
  </controller>)");
    const TrackingIndexes pi = runOnC5030(
        "c50_30_pi", R"x(<controller type="PI" Ts="0.5 ms"><law kp="1500 V/m" ki="500 V/(m*s)"/></controller>)x");
    std::printf("C50/30, last period: ESOC Me %.4f mm mu %.4f mm u_max %.3f V; PI Me %.4f mm mu %.4f mm\n",
                esoc.Me_m * 1e3, esoc.mu_m * 1e3, esoc.uMax_V, pi.Me_m * 1e3, pi.mu_m * 1e3);
    EXPECT_GT(pi.Me_m, 0.1e-3);
    EXPECT_LT(esoc.Me_m, 0.1 * pi.Me_m);
    EXPECT_LT(esoc.saturatedFraction, 0.01);
}
