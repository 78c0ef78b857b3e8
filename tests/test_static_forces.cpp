// SPDX-License-Identifier: Apache-2.0
// The actuator forces that hold a mechanism at rest (run/StaticForces), against statics
// computed in the test without Simbody: the boom's moment balance, the excavator's virtual work,
// the hexapod's six-leg wrench balance at home and at a tilted pose.
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/run/StaticForces.h>
#include <hydrosim/run/UrdfMechanism.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

const std::string kMechanisms = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/";
constexpr double kDeg = M_PI / 180.0, g = 9.81;

struct Built {
    UrdfMechanism urdf;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::State state;
    explicit Built(const std::string& file, const Vec3& gravity) : urdf(loadUrdf(kMechanisms + file)) {
        urdf.addTo(matter);
        SimTK::Force::Gravity(forces, matter, gravity);
        system.realizeTopology();
        state = system.getDefaultState();
    }
    BodyStation at(const std::string& link, const Vec3& p) const {
        return {urdf.body(link).getMobilizedBodyIndex(), p};
    }
};

// The planar rotation of v by a.
std::array<double, 2> rot(double a, double x, double y) {
    return {std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y};
}

} // namespace

// Moment balance about the ground pin O: F (e x n)_z = m g x_com, with e the rod eye and n the
// unit vector from the barrel pin to it, at 30 deg.
TEST(StaticForces, BoomAgainstItsMomentBalance) {
    Built b("boom.urdf", Vec3(0, -g, 0));
    b.urdf.setQ(b.state, "boom_joint", 30 * kDeg);
    const std::vector<double> F = staticActuatorForces(
        b.system, b.state, {{b.at("world", Vec3(0.15, -0.30, 0)), b.at("boom", Vec3(0.50, -0.08, 0))}}, {0});
    const auto e = rot(30 * kDeg, 0.50, -0.08);
    const double nx = e[0] - 0.15, ny = e[1] + 0.30, l = std::hypot(nx, ny);
    const double arm = (e[0] * ny - e[1] * nx) / l, xcom = 0.5 * std::cos(30 * kDeg);
    EXPECT_NEAR(F[0], 40 * g * xcom / arm, 1e-9 * 40 * g);
    EXPECT_GT(F[0], 0) << "the cylinder pushes to hold the boom up";
}

// Virtual work: J^T F = grad V, with the planar chain's kinematics written here (boom from O,
// stick at the boom's tip, bucket at the stick's tip, relative angles), J = dl/dq and grad V by
// central differences (step 1e-6 rad: errors of 1e-12 relative).
TEST(StaticForces, ExcavatorAgainstVirtualWork) {
    Built b("excavator.urdf", Vec3(0, -g, 0));
    const double q0[3] = {30 * kDeg, -100 * kDeg, -60 * kDeg};
    for (int j = 0; j < 3; ++j) b.urdf.setQ(b.state, b.urdf.jointNames()[std::size_t(j)], q0[j]);
    const std::vector<ActuatorMount> mounts = {
        {b.at("world", Vec3(0.15, -0.30, 0)), b.at("boom", Vec3(0.50, -0.08, 0))},
        {b.at("boom", Vec3(0.45, 0.10, 0)), b.at("stick", Vec3(-0.15, 0.10, 0))},
        {b.at("stick", Vec3(0.15, 0.07, 0)), b.at("bucket", Vec3(-0.06, 0.06, 0))}};
    const std::vector<double> F = staticActuatorForces(b.system, b.state, mounts, {0, 0, 0});

    // Hand kinematics: each link's origin and absolute angle.
    struct Pose {
        double x[3], y[3], a[3];
    };
    auto pose = [](const double* q) {
        Pose p{};
        const double L[2] = {1.0, 0.7};
        p.a[0] = q[0];
        for (int k = 1; k < 3; ++k) {
            p.a[k] = p.a[k - 1] + q[k];
            p.x[k] = p.x[k - 1] + L[k - 1] * std::cos(p.a[k - 1]);
            p.y[k] = p.y[k - 1] + L[k - 1] * std::sin(p.a[k - 1]);
        }
        return p;
    };
    auto point = [&](const Pose& p, int link, double x, double y) {
        if (link < 0) return std::array<double, 2>{x, y};
        const auto r = rot(p.a[link], x, y);
        return std::array<double, 2>{p.x[link] + r[0], p.y[link] + r[1]};
    };
    auto lengths = [&](const double* q) {
        const Pose p = pose(q);
        const double m[3][6] = {
            {-1, 0.15, -0.30, 0, 0.50, -0.08}, {0, 0.45, 0.10, 1, -0.15, 0.10}, {1, 0.15, 0.07, 2, -0.06, 0.06}};
        std::array<double, 3> l{};
        for (int i = 0; i < 3; ++i) {
            const auto a = point(p, int(m[i][0]), m[i][1], m[i][2]), c = point(p, int(m[i][3]), m[i][4], m[i][5]);
            l[std::size_t(i)] = std::hypot(c[0] - a[0], c[1] - a[1]);
        }
        return l;
    };
    auto potential = [&](const double* q) {
        const Pose p = pose(q);
        const double mass[3] = {40, 20, 10}, L[3] = {1.0, 0.7, 0.3};
        double V = 0;
        for (int k = 0; k < 3; ++k) V += mass[k] * g * point(p, k, L[k] / 2, 0)[1];
        return V;
    };
    Eigen::Matrix3d J;
    Eigen::Vector3d gradV;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
        double qp[3] = {q0[0], q0[1], q0[2]}, qm[3] = {q0[0], q0[1], q0[2]};
        qp[k] += h;
        qm[k] -= h;
        const auto lp = lengths(qp), lm = lengths(qm);
        for (int i = 0; i < 3; ++i) J(i, k) = (lp[std::size_t(i)] - lm[std::size_t(i)]) / (2 * h);
        gradV(k) = (potential(qp) - potential(qm)) / (2 * h);
    }
    const Eigen::Vector3d expected = J.transpose().fullPivLu().solve(gradV);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(F[std::size_t(i)], expected(i), 1e-6 * std::abs(expected(i)) + 1e-6) << i;
}

// Six legs from B_i (Ground) to P_i (platform): sum n_i F_i = (0, 0, m g) and
// sum (R P_i) x n_i F_i = 0 about the platform origin (its centre of mass), solved here; at home
// all six carry m g / (6 n_z), docs/design/mechanisms.md's 572.9 N.
TEST(StaticForces, HexapodAgainstTheWrenchBalance) {
    Built b("hexapod.urdf", Vec3(0, 0, -g));
    auto B = [](int i) {
        const double a = (120.0 * (i / 2) + (i % 2 ? 10.0 : -10.0)) * kDeg;
        return Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), 0);
    };
    auto P = [](int i) {
        const double a = (120.0 * (i / 2) + (i % 2 ? 50.0 : -50.0)) * kDeg;
        return Vec3(0.3 * std::cos(a), 0.3 * std::sin(a), 0);
    };
    std::vector<ActuatorMount> legs;
    for (int i = 0; i < 6; ++i) legs.push_back({b.at("world", B(i)), b.at("platform", P(i))});
    struct Pose {
        SimTK::Rotation R;
        Vec3 p;
    };
    const std::vector<Pose> poses = {{SimTK::Rotation(), Vec3(0, 0, 0.55)},
                                     {SimTK::Rotation(SimTK::BodyRotationSequence, 4 * kDeg, SimTK::ZAxis, -3 * kDeg,
                                                      SimTK::YAxis, 5 * kDeg, SimTK::XAxis),
                                      Vec3(0.02, -0.01, 0.57)}};
    for (std::size_t k = 0; k < poses.size(); ++k) {
        b.urdf.jointBody("platform_joint").setQToFitTransform(b.state, SimTK::Transform(poses[k].R, poses[k].p));
        const std::vector<double> F = staticActuatorForces(b.system, b.state, legs, std::vector<double>(6, 0.0));
        Eigen::Matrix<double, 6, 6> A;
        for (int i = 0; i < 6; ++i) {
            const Vec3 r = poses[k].R * P(i), n = (poses[k].p + r - B(i)).normalize(), m = SimTK::cross(r, n);
            for (int j = 0; j < 3; ++j) {
                A(j, i) = n[j];
                A(3 + j, i) = m[j];
            }
        }
        Eigen::Matrix<double, 6, 1> W;
        W << 0, 0, 300 * g, 0, 0, 0;
        const Eigen::Matrix<double, 6, 1> expected = A.fullPivLu().solve(W);
        for (int i = 0; i < 6; ++i)
            EXPECT_NEAR(F[std::size_t(i)], expected(i), 1e-7 * 300 * g) << "pose " << k << " leg " << i;
        if (k == 0) {
            for (double f : F) EXPECT_NEAR(f, 572.9, 0.05);
        }
    }
    // Five legs cannot hold a six-degree-of-freedom platform.
    legs.pop_back();
    EXPECT_THROW(staticActuatorForces(b.system, b.state, legs, std::vector<double>(5, 0.0)), std::runtime_error);
}
