// The paper-gains scenario set loads with the paper's Sect. 4 gains for each controller type.
#include <hydrosim/spec/ScenarioLoader.h>

#include <gtest/gtest.h>

using namespace hydrosim;

namespace {
const std::string kDir = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/paper_gains/";
}

TEST(PaperGainFiles, EachControllerCarriesThePapersGains) {
    for (const char* t : {"normal", "slow"}) {
        const ScenarioSpec o = loadScenario(kDir + t + "_ofalugre.xml");
        EXPECT_EQ(o.controller.type, ControllerType::OFALuGre);
        EXPECT_TRUE(o.controller.arc.frictionCompensation);
        EXPECT_EQ(o.controller.arc.k2s_per_s, 3000.0);
        EXPECT_EQ(o.controller.arc.k3s_V_s2_per_m, 0.015);
        EXPECT_EQ(o.controller.arc.gamma[1], 4e8);
        EXPECT_EQ(o.controller.arc.thetaMin[2], 100.0);
        const ScenarioSpec c = loadScenario(kDir + t + "_ofac.xml");
        EXPECT_EQ(c.controller.type, ControllerType::OFAC);
        EXPECT_FALSE(c.controller.arc.frictionCompensation);
        const ScenarioSpec e = loadScenario(kDir + t + "_esoc.xml");
        EXPECT_EQ(e.controller.type, ControllerType::ESOC);
        EXPECT_EQ(e.controller.eso.v1_per_s, 500.0);
        EXPECT_EQ(e.controller.eso.v3_per_s, 200.0);
        EXPECT_EQ(e.controller.eso.observer.omega0_rad_per_s, 200.0);
        const ScenarioSpec p = loadScenario(kDir + t + "_pi.xml");
        EXPECT_EQ(p.controller.pi.kp_V_per_m, 1500.0);
        EXPECT_EQ(o.trajectory.frequency_rad_per_s, std::string(t) == "normal" ? 3.14 : 1.256);
    }
}

TEST(PaperGainFiles, ThetaOutsideItsBoundsIsBadInput) {
    try {
        loadScenario(kDir + "normal_ofalugre.xml", {parseOverride("controller.OFALuGre.theta3.initial=250")});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("--set controller.OFALuGre.theta3.initial=250"), std::string::npos) << m;
        EXPECT_NE(m.find("initial"), std::string::npos) << m;
    }
    EXPECT_THROW(loadScenario(kDir + "normal_esoc.xml", {parseOverride("controller.ESOC.v1=-5")}), InputError);
    EXPECT_THROW(loadScenario(kDir + "normal_esoc.xml", {parseOverride("controller.PI.kp=5")}), InputError);
}
