// SPDX-License-Identifier: Apache-2.0
// The default numerics (Runge-Kutta 3 at the scenarios' accuracy, 3e-3, and the bristle rate cap)
// against the exact LuGre plant integrated tightly: the tracking indexes must agree.
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace hydrosim;

namespace {

struct DefaultAndExact {
    ScenarioSpec spec; // the shipped scenario, shortened
    TrackingIndexes fast, exact;
};

// The scenario over duration_s with its own numerics, and with exact LuGre (no rate cap) under
// Runge-Kutta-Merson at 1e-7.
DefaultAndExact runBoth(const std::string& scenario, double duration_s) {
    DefaultAndExact r;
    r.spec = loadScenario(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/" + scenario);
    r.spec.simulation.duration_s = duration_s;
    EXPECT_TRUE(std::isfinite(r.spec.plant.actuator.bristleRateCap_per_s));
    ScenarioSpec exact = r.spec;
    exact.plant.actuator.bristleRateCap_per_s = INFINITY;
    exact.simulation.integrator = IntegratorType::RungeKuttaMerson;
    exact.simulation.accuracy = 1e-7;
    r.fast = runScenario(r.spec).indexes;
    r.exact = runScenario(exact).indexes;
    return r;
}

} // namespace

// Two periods: the second one is taken, with the reference at full amplitude and reversals.
// Relative agreement to the default accuracy; hydrosim-bench measures 1e-5 of Me over 50 s.
TEST(Numerics, DefaultIntegrationAndBristleCapKeepTheIndexesOfTheExactPlant) {
    const DefaultAndExact r = runBoth("normal_pi.xml", 4.1);
    const TrackingIndexes &a = r.fast, &b = r.exact;
    const double tol = r.spec.simulation.accuracy;
    EXPECT_NEAR(a.Me_m, b.Me_m, tol * b.Me_m);
    EXPECT_NEAR(a.mu_m, b.mu_m, tol * b.mu_m);
    EXPECT_NEAR(a.sigma_m, b.sigma_m, tol * b.sigma_m);
    EXPECT_NEAR(a.uMax_V, b.uMax_V, tol * b.uMax_V);
}

// The same for a model-based controller on the slow trajectory, where friction is most of the
// error. Scaling the bristle rate alone (without the raised damping of LuGreFriction::capped) put
// OFAC's Me 5 % below the exact plant's at the former cap of 5000 1/s (18.54 against 19.54 um over
// 50 s), and 22 % below at 2000 1/s over the two periods of 5 s run here (15.2 against 19.6 um;
// the last period is taken). Me and sigma agree to 1 %, a twentieth of that error; mu, the mean
// of an error of about 4 um, to 2 %: the integration accuracy alone (1e-3 to 1e-2) moves it 1.3 %.
TEST(Numerics, DefaultBristleCapKeepsTheExactPlantsIndexesUnderOFACOnTheSlowTrajectory) {
    const DefaultAndExact r = runBoth("slow_ofac.xml", 10.1);
    const TrackingIndexes &a = r.fast, &b = r.exact;
    EXPECT_NEAR(a.Me_m, b.Me_m, 0.01 * b.Me_m);
    EXPECT_NEAR(a.mu_m, b.mu_m, 0.02 * b.mu_m);
    EXPECT_NEAR(a.sigma_m, b.sigma_m, 0.01 * b.sigma_m);
}
