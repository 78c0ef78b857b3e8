// SPDX-License-Identifier: Apache-2.0
// The pressure channel's identifier (control/estimators/PressureChannelIdentifier.h): its least
// squares recover a leakage coefficient and a flow-gain factor from a disturbance built as the
// header's regression says, keep them within the declared bounds, and in closed loop on the bench
// identify the plant's leakage and valve gain that the design model does not know.
#include <hydrosim/control/estimators/PressureChannelIdentifier.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/input/ScenarioLoader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace hydrosim;

namespace {

constexpr double kTs = 5e-4;

// The bench's design model (bench_default.xml: Ct = 7e-12 m^3/(s Pa)).
HydraulicDesignModel bench() {
    HydraulicDesignModel m;
    m.leakage_m3_per_s_Pa = 7e-12;
    return m;
}
double perLeakage() {
    HydraulicDesignModel unit = bench();
    unit.leakage_m3_per_s_Pa = 1;
    return unit.c2();
}

// What the observer's x4 holds with the plant's leakage Ct and flow gain (1 + rho) kt and a
// constant d0, while it runs on the estimates: x4 = D - correction, D = -kc (Ct - Ct_n) x3 +
// rho g u + d0; over the normal trajectory's cycle x3 is a friction that flips with the
// velocity's sign over an inertial swing and g u follows the velocity.
void feed(PressureChannelIdentifier& e, double Ct, double rho, double seconds) {
    const double kc = perLeakage();
    for (int k = 0; k < int(seconds / kTs); ++k) {
        const double t = k * kTs, v = std::cos(3.14 * t);
        const double x3 = 20.0 * (v >= 0 ? 1 : -1) - 8.0 * std::sin(3.14 * t), gu = 2500.0 * v;
        const double D = -kc * (Ct - 7e-12) * x3 + rho * gu + 800.0;
        e.update(x3, D - e.correction(x3, gu), gu);
    }
}

} // namespace

TEST(PressureChannelIdentifier, RecoversLeakageAndFlowGainOfTheRegressionWithinTheirBounds) {
    const PressureChannelIdentifierParameters p{2e-12, 3e-11, 0.8, 1.2, 2.0};
    PressureChannelIdentifier e(p, bench(), kTs);
    EXPECT_DOUBLE_EQ(e.leakage(), 7e-12);
    EXPECT_DOUBLE_EQ(e.flowGain(), 1.0);
    feed(e, 2e-11, 0.08, 10.0);
    EXPECT_NEAR(e.leakage(), 2e-11, 1e-3 * 2e-11);
    EXPECT_NEAR(e.flowGain(), 1.08, 1e-4);
    // The corrected design model carries them; the correction is what they add to x3'.
    const HydraulicDesignModel c = e.corrected(bench());
    EXPECT_DOUBLE_EQ(c.leakage_m3_per_s_Pa, e.leakage());
    EXPECT_DOUBLE_EQ(c.flowGain_m3_per_s_V_sqrtPa, bench().flowGain_m3_per_s_V_sqrtPa * e.flowGain());
    EXPECT_NEAR(e.correction(10.0, 1000.0), (e.flowGain() - 1) * 1000.0 - (c.c2() - bench().c2()) * 10.0, 1e-9);
    // A plant beyond the declared ranges: the estimates stay at the bounds.
    e.reset();
    feed(e, 5e-11, 0.5, 10.0);
    EXPECT_DOUBLE_EQ(e.leakage(), 3e-11);
    EXPECT_DOUBLE_EQ(e.flowGain(), 1.2);
    e.reset();
    feed(e, 0.0, -0.5, 10.0);
    EXPECT_DOUBLE_EQ(e.leakage(), 2e-12);
    EXPECT_DOUBLE_EQ(e.flowGain(), 0.8);
    // Bounds that leave out the design model's own values are refused.
    EXPECT_THROW(PressureChannelIdentifier({1e-11, 3e-11, 0.8, 1.2, 2.0}, bench(), kTs), std::invalid_argument);
    EXPECT_THROW(PressureChannelIdentifier({2e-12, 3e-11, 1.05, 1.2, 2.0}, bench(), kTs), std::invalid_argument);
}

// The tuned OFALuGre on a plant that leaks three times what the design model says
// (plant.leakage.internal = 2.1e-11 against the design's 7e-12) through a valve 8 % stronger
// (20.52 L/min rated against 19). The design model is not the plant even where their parameters
// agree (its g takes the load pressure's steady state, the valve no lag), which biases both
// estimates a little on the design's own plant; what must follow the plant is their change: from
// the design's plant to this one, Ct^ moves by the 1.4e-11 added within 5 %, and the flow gain by
// the 8 % within 1.5 percentage points. That with the friction adaptation held (Gamma = 0): adapting,
// theta^ wanders slowly over a run and drags the two estimates with it (docs/sweeps.md). And,
// adapting as shipped, the tracking error is a fraction of the one without the identifier, where
// the ESO's x4 alone must follow each jump of the leakage flow at a friction reversal.
TEST(PressureChannelIdentifier, OnTheBenchItFindsTheLeakageAndValveGainTheDesignModelDoesNotKnow) {
    auto scenario = [&](bool perturbed, bool identify, bool adapt) {
        std::vector<Override> sets;
        if (perturbed)
            sets = {parseOverride("plant.leakage.internal=2.1e-11 m3/(s*Pa)"),
                    parseOverride("plant.valve.rated_flow=20.52 L/min")};
        ScenarioSpec s = loadScenario(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/normal_ofalugre.xml", sets);
        s.simulation.duration_s = 12.0;
        auto& eso = std::get<ESOEstimatorParameters>(s.controller.composition.estimator);
        eso.identify.reset();
        if (identify) eso.identify = PressureChannelIdentifierParameters{2e-12, 3e-11, 0.8, 1.2, 2.0};
        if (!adapt) std::get<ProjectionAdaptationParameters>(s.controller.composition.adaptation).gamma = {0, 0, 0, 0};
        return s;
    };
    const RunResult nominal = runScenario(scenario(false, true, false)),
                    held = runScenario(scenario(true, true, false));
    ASSERT_EQ(held.spec.plant.actuator.internalLeakage_m3_per_s_Pa, 2.1e-11);
    ASSERT_EQ(held.spec.designPlant.actuator.internalLeakage_m3_per_s_Pa, 7e-12);
    auto final = [](const RunResult& r, const char* name) {
        const auto at = std::find(r.signalNames.begin(), r.signalNames.end(), name);
        EXPECT_NE(at, r.signalNames.end()) << name;
        return at == r.signalNames.end() ? NAN : r.finalSignals.at(at - r.signalNames.begin());
    };
    const char* Ct = "leakage_hat_m3_per_s_Pa";
    EXPECT_NEAR(final(held, Ct) - final(nominal, Ct), 1.4e-11, 0.05 * 1.4e-11);
    EXPECT_NEAR(final(held, "flow_gain_hat") / final(nominal, "flow_gain_hat"), 20.52 / 19.0, 0.015);
    // The bias on the design's own plant: a few per cent.
    EXPECT_NEAR(final(nominal, Ct), 7e-12, 0.05 * 7e-12);
    EXPECT_NEAR(final(nominal, "flow_gain_hat"), 1.0, 0.01);

    const RunResult with = runScenario(scenario(true, true, true)), without = runScenario(scenario(true, false, true));
    EXPECT_EQ(std::count(without.signalNames.begin(), without.signalNames.end(), "flow_gain_hat"), 0);
    EXPECT_LT(with.indexes.Me_m, 0.3 * without.indexes.Me_m);
}
