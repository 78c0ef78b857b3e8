// SPDX-License-Identifier: Apache-2.0
// The shipped tuned controllers on the default plant and the paper's normal trajectory: each
// tracks, none saturates, and friction compensation is what separates OFALuGre from OFAC.
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

using namespace hydrosim;

namespace {
TrackingIndexes run(const std::string& name) {
    ScenarioSpec s = loadScenario(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/" + name + ".xml");
    s.simulation.duration_s = 6.0; // the last period, 4.0 .. 6.0 s, is at full amplitude
    return runScenario(s).indexes;
}
} // namespace

TEST(ClosedLoop, TunedOFALuGreBeatsOFACAndBothBeatPIByAnOrderOfMagnitude) {
    const TrackingIndexes pi = run("normal_pi"), ofac = run("normal_ofac"), ofalugre = run("normal_ofalugre");
    // PI's error is its velocity lag, u/kp with u ~ 1 V for 40 mm/s: ~0.67 mm. A model-based
    // controller that compensates flow and friction removes that lag; an order of magnitude is
    // the least it must show.
    EXPECT_NEAR(pi.Me_m, 0.67e-3, 0.05e-3);
    EXPECT_LT(ofac.Me_m, 0.1 * pi.Me_m);
    EXPECT_LT(ofalugre.Me_m, ofac.Me_m);
    EXPECT_LT(ofalugre.mu_m, ofac.mu_m);
    for (const TrackingIndexes* m : {&pi, &ofac, &ofalugre}) {
        EXPECT_LT(m->saturatedFraction, 0.01);
        EXPECT_LT(m->uMax_V, 2.0); // the paper's inputs stayed within about 2 V
    }
}
