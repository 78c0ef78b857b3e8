// The default numerics (Runge-Kutta 3 at accuracy 1e-3 and the bristle rate cap) against the
// exact LuGre plant integrated tightly: the tracking indexes must agree to the default accuracy.
#include <hydrosim/spec/ScenarioLoader.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace hydrosim;

TEST(Numerics, DefaultIntegrationAndBristleCapKeepTheIndexesOfTheExactPlant) {
    ScenarioSpec fast = loadScenario(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/normal_pi.xml");
    // Two periods: the second one is taken, with the reference at full amplitude and reversals.
    fast.simulation.duration_s = 4.1;
    ASSERT_TRUE(std::isfinite(fast.plant.actuator.bristleRateCap_per_s));
    ScenarioSpec exact = fast;
    exact.plant.actuator.bristleRateCap_per_s = INFINITY;
    exact.simulation.integrator = IntegratorType::RungeKuttaMerson;
    exact.simulation.accuracy = 1e-7;

    const TrackingIndexes a = runScenario(fast).indexes, b = runScenario(exact).indexes;
    // Relative agreement to the default accuracy (1e-3); hydrosim-bench measures ~1e-4 over 50 s.
    const double tol = fast.simulation.accuracy;
    EXPECT_NEAR(a.Me_m, b.Me_m, tol * b.Me_m);
    EXPECT_NEAR(a.mu_m, b.mu_m, tol * b.mu_m);
    EXPECT_NEAR(a.sigma_m, b.sigma_m, tol * b.sigma_m);
    EXPECT_NEAR(a.uMax_V, b.uMax_V, tol * b.uMax_V);
}

// The same for a model-based controller on the slow trajectory, where friction is most of the
// error: scaling the bristle rate alone (without the raised damping of LuGreFriction::capped) put
// OFAC's Me 5 % below the exact plant's at the former cap, 5000 1/s (18.54 against 19.54 um over
// 50 s). Two periods of
// 5 s; the last is taken (the cap at 2000 1/s with zdot scaled alone: Me 15.2 against 19.6 um).
// Me and sigma agree to 1 %, a twentieth of that error; mu, the mean of an error of about 4 um,
// to 2 %: the integration accuracy alone (1e-3 to 1e-2) moves it by 1.3 %.
TEST(Numerics, DefaultBristleCapKeepsTheExactPlantsIndexesUnderOFACOnTheSlowTrajectory) {
    ScenarioSpec fast = loadScenario(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/slow_ofac.xml");
    fast.simulation.duration_s = 10.1;
    ASSERT_TRUE(std::isfinite(fast.plant.actuator.bristleRateCap_per_s));
    ScenarioSpec exact = fast;
    exact.plant.actuator.bristleRateCap_per_s = INFINITY;
    exact.simulation.integrator = IntegratorType::RungeKuttaMerson;
    exact.simulation.accuracy = 1e-7;

    const TrackingIndexes a = runScenario(fast).indexes, b = runScenario(exact).indexes;
    EXPECT_NEAR(a.Me_m, b.Me_m, 0.01 * b.Me_m);
    EXPECT_NEAR(a.mu_m, b.mu_m, 0.02 * b.mu_m);
    EXPECT_NEAR(a.sigma_m, b.sigma_m, 0.01 * b.sigma_m);
}
