// MECHANISMS.md's static start on the hexapod: with the leg forces of staticActuatorForces set as
// chamber pressures (P1 - P2 = F/A, P1 + P2 = Ps + Pr) and every valve closed, the platform stays
// where it is; started at P1 = P2 instead it drops onto its hydraulic springs. Internal leakage is
// off here: with it, each leg's pressure difference would leak away (the valve has no null
// leakage to balance it) and the platform would creep down (README "The plant").
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/mechanism/StaticForces.h>
#include <hydrosim/mechanism/UrdfMechanism.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

constexpr double kDeg = M_PI / 180.0, g = 9.81;

Vec3 B(int i) {
    const double a = (120.0 * (i / 2) + (i % 2 ? 10.0 : -10.0)) * kDeg;
    return Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), 0);
}
Vec3 P(int i) {
    const double a = (120.0 * (i / 2) + (i % 2 ? 50.0 : -50.0)) * kDeg;
    return Vec3(0.3 * std::cos(a), 0.3 * std::sin(a), 0);
}

// The platform's largest displacement [m] over 0.3 s with the valves closed.
double drift(bool staticStart) {
    UrdfMechanism urdf = UrdfMechanism::load(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/hexapod.urdf");
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    urdf.addTo(matter);
    SimTK::Force::Gravity(forces, matter, Vec3(0, 0, -g));
    ActuatorParameters leg;  // PLANT.md's bench actuator: A = 904.78 mm2, +-44 mm, Vt = 1.2e-4 m3, Ps = 10 MPa
    leg.internalLeakage_m3_per_s_Pa = 0;
    leg.friction = FrictionModel::None;
    const SimTK::MobilizedBody& platform = urdf.body("platform");
    const Vec3 home(0, 0, 0.55);
    std::vector<std::unique_ptr<HydraulicActuator>> legs;
    std::vector<ActuatorMount> mounts;
    for (int i = 0; i < 6; ++i) {
        const double lmid = (home + P(i) - B(i)).norm();
        legs.push_back(std::make_unique<HydraulicActuator>(forces, matter.Ground(), B(i), platform, P(i), lmid, leg));
        mounts.push_back({{matter.Ground().getMobilizedBodyIndex(), B(i)}, {platform.getMobilizedBodyIndex(), P(i)}});
    }
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    urdf.jointBody("platform_joint").setQToFitTransform(s, SimTK::Transform(home));
    for (auto& l : legs) {
        l->setRestState(s);
        l->setCommand(s, 0.0);
    }
    if (staticStart) {
        const std::vector<double> F = staticActuatorForces(system, s, mounts, std::vector<double>(6, 0.0));
        for (int i = 0; i < 6; ++i) {
            const double dP = F[std::size_t(i)] / leg.area_m2, sum = leg.supplyPressure_Pa + leg.returnPressure_Pa;
            legs[std::size_t(i)]->setChamberPressures(s, 0.5 * (sum + dP), 0.5 * (sum - dP));
        }
    }
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    double worst = 0;
    for (int k = 1; k <= 300; ++k) {
        ts.stepTo(k * 1e-3);
        worst = std::max(worst, (platform.getBodyOriginLocation(integ.getState()) - home).norm());
    }
    return worst;
}

} // namespace

// A closed leg is a spring of stiffness k = be A^2 (1/V1 + 1/V2) = 5.5e6 N/m along itself, so
// starting at P1 = P2 the platform sinks some m g / (6 k n_z^2) = 0.12 mm and rings about it (up
// to twice that); from the static pressures nothing moves beyond the integration error.
TEST(StaticStart, AHexapodAtItsStaticPressuresStaysAtRestWithTheValvesClosed) {
    const double fromStatics = drift(true), fromEqualPressures = drift(false);
    EXPECT_LT(fromStatics, 1e-8) << "moved " << fromStatics * 1e3 << " mm";
    EXPECT_GT(fromEqualPressures, 1e-4) << "moved " << fromEqualPressures * 1e3 << " mm";
}
