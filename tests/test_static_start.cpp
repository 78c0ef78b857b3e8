// SPDX-License-Identifier: Apache-2.0
// docs/design/mechanisms.md's static start on the hexapod: with the leg forces of staticActuatorForces set as
// chamber pressures (HydraulicActuator::setStaticState) and every valve closed, the platform stays
// where it is; started at P1 = P2 instead it drops onto its hydraulic springs. Internal leakage is
// off here: with it, each leg's pressure difference would leak away (the valve has no null
// leakage to balance it) and the platform would creep down (docs/plant.md).
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/run/StaticForces.h>
#include <hydrosim/run/UrdfMechanism.h>

#include "HexapodGeometry.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <memory>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

constexpr double kDeg = M_PI / 180.0, g = 9.81;

using hexapod_geometry::B;
using hexapod_geometry::P;

// The platform's largest displacement [m] over 0.3 s with the valves closed.
double drift(bool staticStart);

// The hexapod on six closed legs at its static pressures, platform at home.
struct Hexapod {
    UrdfMechanism urdf = loadUrdf(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/hexapod.urdf");
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    ActuatorParameters leg;
    std::vector<std::unique_ptr<HydraulicActuator>> legs;
    SimTK::State state;
    const Vec3 home{0, 0, 0.55};

    explicit Hexapod(bool staticStart) {
        urdf.addTo(matter);
        SimTK::Force::Gravity(forces, matter, Vec3(0, 0, -g));
        // docs/design/plant.md's bench actuator: A = 904.78 mm2, +-44 mm, Vt = 1.2e-4 m3, Ps = 10 MPa.
        leg.internalLeakage_m3_per_s_Pa = 0;
        leg.friction = FrictionModel::None;
        std::vector<ActuatorMount> mounts;
        for (int i = 0; i < 6; ++i) {
            const double lmid = (home + P(i) - B(i)).norm();
            legs.push_back(
                std::make_unique<HydraulicActuator>(forces, matter.Ground(), B(i), platform(), P(i), lmid, leg));
            mounts.push_back(
                {{matter.Ground().getMobilizedBodyIndex(), B(i)}, {platform().getMobilizedBodyIndex(), P(i)}});
        }
        system.realizeTopology();
        state = system.getDefaultState();
        urdf.jointBody("platform_joint").setQToFitTransform(state, SimTK::Transform(home));
        for (auto& l : legs) {
            l->setRestState(state);
            l->setCommand(state, 0.0);
        }
        if (!staticStart) return;
        const std::vector<double> F = staticActuatorForces(system, state, mounts, std::vector<double>(6, 0.0));
        for (int i = 0; i < 6; ++i) legs[std::size_t(i)]->setStaticState(state, F[std::size_t(i)]);
    }
    const SimTK::MobilizedBody& platform() const { return urdf.body("platform"); }
};

double driftOf(bool staticStart) {
    Hexapod h(staticStart);
    const SimTK::MobilizedBody& platform = h.platform();
    const Vec3 home = h.home;
    SimTK::RungeKuttaMersonIntegrator integ(h.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(h.system, integ);
    ts.initialize(h.state);
    double worst = 0;
    for (int k = 1; k <= 300; ++k) {
        ts.stepTo(k * 1e-3);
        worst = std::max(worst, (platform.getBodyOriginLocation(integ.getState()) - home).norm());
    }
    return worst;
}

double drift(bool staticStart) { return driftOf(staticStart); }

} // namespace

// A closed leg is a spring of stiffness k = be A^2 (1/V1 + 1/V2) = 5.5e6 N/m along itself, so
// starting at P1 = P2 the platform sinks some m g / (6 k n_z^2) = 0.12 mm and rings about it (up
// to twice that); from the static pressures nothing moves beyond the integration error.
TEST(StaticStart, AHexapodAtItsStaticPressuresStaysAtRestWithTheValvesClosed) {
    const double fromStatics = drift(true), fromEqualPressures = drift(false);
    EXPECT_LT(fromStatics, 1e-8) << "moved " << fromStatics * 1e3 << " mm";
    EXPECT_GT(fromEqualPressures, 1e-4) << "moved " << fromEqualPressures * 1e3 << " mm";
}

// The closed-valve modes of the platform: each closed leg is a spring k = be A^2 (1/V1 + 1/V2)
// = 4 be A^2 / Vt at mid-stroke along its line, so about home the platform's small motion
// x = (translation, rotation) has stiffness K = J^T k J (J's rows (n_i, r_i x n_i), r_i the
// platform point from the centre of mass) and mass M = diag(m, m, m, Ixx, Iyy, Izz): modes at
// the eigenvalues of M^-1 K, computed here. Each is excited alone (an initial velocity along its
// shape) and its frequency measured from the zero crossings of the modal velocity. The leg
// preload adds a geometric stiffness of about F/l = 900 N/m against k = 5.5e6 N/m, and the
// motion's amplitude (1e-6 m) keeps it linear: 0.2 % covers both with room.
TEST(StaticStart, TheClosedValveModesAreThoseOfTheLegStiffness) {
    Hexapod h(true);
    const double k = 4 * h.leg.bulkModulus_Pa * h.leg.area_m2 * h.leg.area_m2 / h.leg.totalVolume_m3;
    Eigen::Matrix<double, 6, 6> J, M = Eigen::Matrix<double, 6, 6>::Zero();
    for (int i = 0; i < 6; ++i) {
        const Vec3 r = P(i), n = (h.home + r - B(i)).normalize(), m = SimTK::cross(r, n);
        for (int j = 0; j < 3; ++j) {
            J(i, j) = n[j];
            J(i, 3 + j) = m[j];
        }
    }
    const double inertia[6] = {300, 300, 300, 12, 12, 24};
    for (int j = 0; j < 6; ++j) M(j, j) = inertia[j];
    const Eigen::Matrix<double, 6, 6> K = k * J.transpose() * J;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> modes(K, M);
    for (int mode = 0; mode < 6; ++mode) {
        const double expected_Hz = std::sqrt(modes.eigenvalues()(mode)) / (2 * M_PI);
        EXPECT_GT(expected_Hz, 15.0); // docs/design/mechanisms.md: between 15 and 50 Hz
        EXPECT_LT(expected_Hz, 50.0);
        const Eigen::Matrix<double, 6, 1> shape = modes.eigenvectors().col(mode); // M-normalised
        Hexapod run(true);
        SimTK::State s = run.state;
        SimTK::Vector u(6);
        const double scale = 1e-4 / shape.norm(); // about 1e-4 m/s: 1e-6 m of motion
        for (int j = 0; j < 3; ++j) {
            u[j] = scale * shape(3 + j); // Free mobilizer: angular velocity first,
            u[3 + j] = scale * shape(j); // then linear
        }
        run.urdf.setU(s, "platform_joint", u);
        SimTK::RungeKuttaMersonIntegrator integ(run.system);
        integ.setAccuracy(1e-9);
        SimTK::TimeStepper ts(run.system, integ);
        ts.initialize(s);
        auto modal = [&](const SimTK::State& st) {
            const SimTK::Vector v = run.urdf.getUVector(st, "platform_joint");
            Eigen::Matrix<double, 6, 1> x;
            for (int j = 0; j < 3; ++j) {
                x(j) = v[3 + j];
                x(3 + j) = v[j];
            }
            return shape.dot(M * x);
        };
        const double dt = 2e-5, T = 0.25;
        double previous = modal(integ.getState()), firstCrossing = -1, lastCrossing = -1;
        int crossings = 0;
        for (int step = 1; step * dt <= T; ++step) {
            ts.stepTo(step * dt);
            const double now = modal(integ.getState());
            if ((previous > 0) != (now > 0)) {
                const double t = (step - 1) * dt + dt * previous / (previous - now);
                if (firstCrossing < 0) firstCrossing = t;
                lastCrossing = t;
                ++crossings;
            }
            previous = now;
        }
        ASSERT_GE(crossings, 6) << "mode " << mode;
        const double measured_Hz = 0.5 * (crossings - 1) / (lastCrossing - firstCrossing);
        EXPECT_NEAR(measured_Hz, expected_Hz, 2e-3 * expected_Hz) << "mode " << mode;
    }
}
