// Transitional: the composed controllers against the monolithic classes they replace, bit for bit.
#include <hydrosim/control/ControllerFactory.h>
#include <hydrosim/control/ESOController.h>
#include <hydrosim/control/OFALuGreController.h>
#include <hydrosim/model/AtanSineTrajectory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace hydrosim;

namespace {

void expectSameCommands(Controller& a, Controller& b) {
    AtanSineTrajectory ref{0.01, 3.14, 1.0};
    const double Ts = 5e-4;
    double u = 0;
    ASSERT_EQ(a.signalNames(), b.signalNames());
    std::vector<double> sa(a.signalNames().size()), sb(sa.size());
    for (int k = 0; k < 20000; ++k) {
        ControllerInput in;
        in.t_s = k * Ts;
        in.ref = ref.sample(in.t_s);
        in.y_m = ref.sample(in.t_s - 0.004).x_m + 2e-6 * std::sin(37.0 * in.t_s);
        in.uApplied_V = std::clamp(u, -10.0, 10.0);
        const double ua = a.update(in), ub = b.update(in);
        if (std::isnan(ua) && std::isnan(ub)) return;  // this open-loop feed can drive a combination unstable
        ASSERT_EQ(std::memcmp(&ua, &ub, sizeof ua), 0) << "sample " << k << ": " << ua << " vs " << ub;
        a.signalValues(sa.data());
        b.signalValues(sb.data());
        for (std::size_t i = 0; i < sa.size(); ++i) ASSERT_EQ(std::memcmp(&sa[i], &sb[i], sizeof(double)), 0) << "sample " << k << " signal " << i << " u " << ua << " " << ub << " x2 " << sa[3] << " " << sb[3];
        u = ua;
    }
}

ControllerComposition arcOf(const OFALuGreParameters& p) {
    ControllerComposition c;
    c.name = p.frictionCompensation ? "OFALuGre" : "OFAC";
    if (p.stateObserver == OFALuGreParameters::StateObserver::ESO) {
        c.estimator = ESOEstimatorParameters{p.esoOmega0_rad_per_s};
    } else {
        PaperEstimatorParameters e;
        e.omega0_rad_per_s = p.omega0_rad_per_s;
        e.omega1_m_per_s2 = p.omega1_m_per_s2;
        e.k4s_per_s = p.k4s_per_s;
        e.velocityRate = p.velocityRate == OFALuGreParameters::VelocityRate::Observer
                             ? PaperEstimatorParameters::VelocityRate::Observer
                             : PaperEstimatorParameters::VelocityRate::Measured;
        c.estimator = e;
    }
    const FrictionVelocity v = p.frictionFromReference ? FrictionVelocity::Reference : FrictionVelocity::Estimate;
    if (p.frictionCompensation) c.friction = LuGreCompensationParameters{v, p.observer, p.nominalFriction};
    else c.friction = ViscousCompensationParameters{v};
    if (p.adaptation) c.adaptation = ProjectionAdaptationParameters{p.thetaMin, p.thetaMax, p.theta0, p.gamma};
    else c.adaptation = FrozenAdaptationParameters{p.theta0};
    if (std::isfinite(p.frictionBandwidth_rad_per_s)) c.bandLimit = BandLimitParameters{p.frictionBandwidth_rad_per_s};
    c.law = ARCLawParameters{p.k1_per_s, p.k2s_per_s, p.k3s_V_s2_per_m};
    return c;
}

} // namespace

TEST(CompositionEquivalence, ARCVariants) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    for (int variant = 0; variant < 16; ++variant) {
        OFALuGreParameters p;
        p.frictionCompensation = variant & 1;
        p.stateObserver = (variant & 2) ? OFALuGreParameters::StateObserver::ESO : OFALuGreParameters::StateObserver::Paper;
        p.frictionFromReference = variant & 4;
        p.adaptation = !(variant & 8);
        p.k1_per_s = 120;
        p.k2s_per_s = 150;
        p.k3s_V_s2_per_m = 0.022;
        p.esoOmega0_rad_per_s = 1000;
        for (double band : {double(INFINITY), 600.0})
            for (auto rate : {OFALuGreParameters::VelocityRate::Observer, OFALuGreParameters::VelocityRate::Measured}) {
                p.frictionBandwidth_rad_per_s = band;
                p.velocityRate = rate;
                SCOPED_TRACE("variant " + std::to_string(variant) + " band " + std::to_string(band));
                OFALuGreController old(p, m, 5e-4);
                auto composed = makeController(arcOf(p), m, 5e-4);
                expectSameCommands(old, *composed);
            }
    }
}

TEST(CompositionEquivalence, ESOC) {
    const HydraulicDesignModel m(ActuatorParameters{}, 30.0);
    for (double w : {200.0, 800.0}) {
        ESOCParameters p;
        p.observer.omega0_rad_per_s = w;
        ESOController old(p, m, 5e-4);
        ControllerComposition c = *namedComposition("ESOC");
        c.estimator = ESOEstimatorParameters{w};
        auto composed = makeController(c, m, 5e-4);
        expectSameCommands(old, *composed);
    }
}
