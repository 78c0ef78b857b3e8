// SPDX-License-Identifier: Apache-2.0
// The paper-gains scenario set loads with the paper's Sect. 4 gains for each controller type.
#include <hydrosim/input/ScenarioLoader.h>

#include <gtest/gtest.h>

#include <cctype>

using namespace hydrosim;

namespace {
const std::string kDir = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/paper_gains/";
}

TEST(PaperGainFiles, EachControllerCarriesThePapersGains) {
    for (const char* t : {"normal", "slow"}) {
        const ScenarioSpec o = loadScenario(kDir + t + "_ofalugre.xml");
        // Each file is the paper's composition of its name with the paper's parameters: the
        // blocks it writes out are the defaults of namedComposition, field for field.
        for (const char* name : {"OFALuGre", "OFAC", "ESOC", "PI"}) {
            std::string file = name;
            for (char& ch : file) ch = char(std::tolower(static_cast<unsigned char>(ch)));
            const ScenarioSpec s = loadScenario(kDir + t + "_" + file + ".xml");
            SCOPED_TRACE(file);
            const ControllerComposition& c = s.controller.composition;
            const ControllerComposition paper = *namedComposition(name);
            EXPECT_EQ(c.name, name);
            EXPECT_EQ(c.estimator.index(), paper.estimator.index());
            EXPECT_EQ(c.friction.index(), paper.friction.index());
            EXPECT_EQ(c.adaptation.index(), paper.adaptation.index());
            EXPECT_EQ(c.law.index(), paper.law.index());
            EXPECT_FALSE(c.bandLimit.has_value());
            if (const auto* a = std::get_if<ARCLawParameters>(&c.law)) {
                EXPECT_EQ(a->k1_per_s, 500.0);
                EXPECT_EQ(a->k2s_per_s, 3000.0);
                EXPECT_EQ(a->k3s_V_s2_per_m, 0.015);
                const auto& p = std::get<ProjectionAdaptationParameters>(c.adaptation);
                EXPECT_EQ(p.gamma[1], 4e8);
                EXPECT_EQ(p.thetaMin[2], 100.0);
                const auto& e = std::get<PaperEstimatorParameters>(c.estimator);
                EXPECT_EQ(e.velocityRate, PaperEstimatorParameters::VelocityRate::Observer);
                EXPECT_EQ(e.k4s_per_s, 400.0);
            }
            if (const auto* l = std::get_if<LuGreCompensationParameters>(&c.friction)) {
                EXPECT_EQ(l->velocity, FrictionVelocity::Estimate);
                EXPECT_EQ(l->observer.r1, 2e-4);
            }
            if (const auto* e = std::get_if<ESOCLawParameters>(&c.law)) {
                EXPECT_EQ(e->v1_per_s, 500.0);
                EXPECT_EQ(e->v3_per_s, 200.0);
                EXPECT_EQ(std::get<ESOEstimatorParameters>(c.estimator).omega0_rad_per_s, 200.0);
                EXPECT_EQ(std::get<NominalFrictionParameters>(c.friction).viscous_Ns_per_m, 4000.0);
            }
            if (const auto* p = std::get_if<PIGains>(&c.law)) {
                EXPECT_EQ(p->kp_V_per_m, 1500.0);
            }
        }
        EXPECT_EQ(o.trajectory.frequency_rad_per_s, std::string(t) == "normal" ? 3.14 : 1.256);
    }
}

TEST(PaperGainFiles, ThetaOutsideItsBoundsIsBadInput) {
    try {
        loadScenario(kDir + "normal_ofalugre.xml", {parseOverride("controller.adaptation.theta3.initial=250")});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("--set controller.adaptation.theta3.initial=250"), std::string::npos) << m;
        EXPECT_NE(m.find("initial"), std::string::npos) << m;
    }
    EXPECT_THROW(loadScenario(kDir + "normal_esoc.xml", {parseOverride("controller.law.v1=-5")}), InputError);
    EXPECT_THROW(loadScenario(kDir + "normal_esoc.xml", {parseOverride("controller.law.kp=5")}), InputError);
}
