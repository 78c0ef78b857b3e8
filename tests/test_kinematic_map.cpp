// SPDX-License-Identifier: Apache-2.0
// The kinematic map from mechanism coordinates to actuator lengths and their time derivatives
// (run/KinematicMap): against the closed form for the boom, against central differences
// for the hexapod, and against Simbody's own kinematics for the excavator and the hexapod.
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/run/KinematicMap.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

const std::string kMechanisms = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/";
constexpr double kDeg = M_PI / 180.0;

// docs/design/mechanisms.md's hexapod: base points on r = 0.5 m, platform points on r = 0.3 m.
Station base(int i) {
    const int k = i / 2;
    const double a = (120.0 * k + (i % 2 ? 10.0 : -10.0)) * kDeg;
    return {"world", Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), 0)};
}
Station top(int i) {
    const int k = i / 2;
    const double a = (120.0 * k + (i % 2 ? 50.0 : -50.0)) * kDeg;
    return {"platform", Vec3(0.3 * std::cos(a), 0.3 * std::sin(a), 0)};
}

} // namespace

// l^2 = |e|^2 + |b|^2 - 2 b.R(theta) e = c0 - 2 rho cos(theta - phi) for the barrel pin b on
// Ground and the rod eye e on the boom; l's derivatives follow from those of l^2 = f:
// l' = f'/(2l), l'' = (f'' - 2 l'^2)/(2l), l''' = (f''' - 6 l' l'')/(2l).
TEST(KinematicMap, BoomLengthAndDerivativesMatchTheClosedForm) {
    const UrdfMechanism boom = loadUrdf(kMechanisms + "boom.urdf");
    const KinematicMap map(boom);
    ASSERT_EQ(map.coordinateNames(), std::vector<std::string>{"boom_joint"});
    const Vec3 b(0.15, -0.30, 0), e(0.50, -0.08, 0);
    const Station barrel{"world", b}, eye{"boom", e};
    const double c0 = e.normSqr() + b.normSqr(), A = SimTK::dot(b, e), B = b[0] * (-e[1]) + b[1] * e[0];
    const double rho = std::hypot(A, B), phi = std::atan2(B, A);
    const double theta0 = 30 * kDeg, amp = 10 * kDeg, w = 2.0;
    for (double t = 0; t < 3.2; t += 0.173) {
        const double g = theta0 + amp * std::sin(w * t) - phi, g1 = amp * w * std::cos(w * t),
                     g2 = -amp * w * w * std::sin(w * t), g3 = -amp * w * w * w * std::cos(w * t);
        const double f = c0 - 2 * rho * std::cos(g), f1 = 2 * rho * std::sin(g) * g1,
                     f2 = 2 * rho * (std::cos(g) * g1 * g1 + std::sin(g) * g2),
                     f3 = 2 * rho * (-std::sin(g) * g1 * g1 * g1 + 3 * std::cos(g) * g1 * g2 + std::sin(g) * g3);
        const double l = std::sqrt(f), l1 = f1 / (2 * l), l2 = (f2 - 2 * l1 * l1) / (2 * l),
                     l3 = (f3 - 6 * l1 * l2) / (2 * l);
        const LengthSample s = map.length(barrel, eye, CoordinateSample{{g + phi}, {g1}, {g2}, {g3}});
        EXPECT_NEAR(s.l_m, l, 1e-15) << t;
        EXPECT_NEAR(s.ldot_m_per_s, l1, 1e-14) << t;
        EXPECT_NEAR(s.lddot_m_per_s2, l2, 1e-13) << t;
        EXPECT_NEAR(s.ldddot_m_per_s3, l3, 1e-12) << t;
    }
}

// Leg lengths along a pose trajectory (heave 20 mm at 0.5 Hz, roll 2 deg at 0.3 Hz, yaw 1 deg at
// 0.7 Hz, sway 5 mm at 0.4 Hz): the AD derivatives against central differences of the length
// with h = 1 ms, whose truncation errors are about h^2/6 l''' ~ 1e-7 m/s, h^2/12 l'''' ~ 1e-7
// m/s2 and h^2/4 l''''' ~ 3e-6 m/s3, and whose rounding is 1e-16 l/h^k: bounds 1e-6, 1e-5, 1e-4.
TEST(KinematicMap, HexapodLegRatesMatchCentralDifferences) {
    const UrdfMechanism hexapod = loadUrdf(kMechanisms + "hexapod.urdf");
    const KinematicMap map(hexapod);
    ASSERT_EQ(map.coordinateCount(), 6u);
    EXPECT_EQ(map.coordinateNames()[5], "platform_joint.yaw");
    // The pose and its derivatives: each coordinate a + b sin(w t).
    struct Wave {
        double a, b, w;
    };
    const Wave wave[6] = {{0, 0, 1}, {0, 0.005, 0.8 * M_PI},   {0.55, 0.02, M_PI}, {0, 2 * kDeg, 0.6 * M_PI},
                          {0, 0, 1}, {0, 1 * kDeg, 1.4 * M_PI}};
    auto sample = [&](double t) {
        CoordinateSample c;
        for (const Wave& v : wave) {
            c.q.push_back(v.a + v.b * std::sin(v.w * t));
            c.qdot.push_back(v.b * v.w * std::cos(v.w * t));
            c.qddot.push_back(-v.b * v.w * v.w * std::sin(v.w * t));
            c.qdddot.push_back(-v.b * v.w * v.w * v.w * std::cos(v.w * t));
        }
        return c;
    };
    // Home: docs/design/mechanisms.md's rough number for the leg length.
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(map.length(base(i), top(i), {0, 0, 0.55, 0, 0, 0}), 0.6424, 1e-4) << i;
    const double h = 1e-3;
    for (int i = 0; i < 6; ++i) {
        for (double t = 0.1; t < 2.0; t += 0.31) {
            auto l = [&](double tt) { return map.length(base(i), top(i), sample(tt).q); };
            const LengthSample s = map.length(base(i), top(i), sample(t));
            EXPECT_NEAR(s.l_m, l(t), 1e-15);
            EXPECT_NEAR(s.ldot_m_per_s, (l(t + h) - l(t - h)) / (2 * h), 1e-6) << i << " " << t;
            EXPECT_NEAR(s.lddot_m_per_s2, (l(t + h) - 2 * l(t) + l(t - h)) / (h * h), 1e-5) << i << " " << t;
            EXPECT_NEAR(s.ldddot_m_per_s3,
                        (l(t + 2 * h) - 2 * l(t + h) + 2 * l(t - h) - l(t - 2 * h)) / (2 * h * h * h), 1e-4)
                << i << " " << t;
        }
    }
}

// The same stations through Simbody: positions from MobilizedBody::findStationLocationInGround
// at the same coordinates, and the length's rate from the stations' velocities, in the excavator
// (a chain of three pins) and the hexapod (a Free mobilizer set from the rpy pose).
TEST(KinematicMap, AgreesWithSimbodysKinematics) {
    for (const char* file : {"excavator.urdf", "hexapod.urdf"}) {
        UrdfMechanism m = loadUrdf(kMechanisms + file);
        const KinematicMap map(m);
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        m.addTo(matter);
        system.realizeTopology();
        SimTK::State s = system.getDefaultState();
        const bool hexapod = map.coordinateCount() == 6;
        CoordinateSample c;
        if (hexapod) {
            c = {{0.01, -0.02, 0.56, 3 * kDeg, -2 * kDeg, 5 * kDeg},
                 {0.1, 0.05, -0.2, 0.3, 0.1, -0.2},
                 {0, 0, 0, 0, 0, 0},
                 {0, 0, 0, 0, 0, 0}};
            const SimTK::Rotation R(SimTK::BodyRotationSequence, 5 * kDeg, SimTK::ZAxis, -2 * kDeg, SimTK::YAxis,
                                    3 * kDeg, SimTK::XAxis);
            m.jointBody("platform_joint").setQToFitTransform(s, SimTK::Transform(R, Vec3(0.01, -0.02, 0.56)));
        } else {
            c = {{30 * kDeg, -100 * kDeg, -60 * kDeg}, {0.2, -0.3, 0.5}, {0, 0, 0}, {0, 0, 0}};
            for (std::size_t j = 0; j < 3; ++j) {
                m.setQ(s, map.coordinateNames()[j], c.q[j]);
                m.setU(s, map.coordinateNames()[j], c.qdot[j]);
            }
        }
        system.realize(s, SimTK::Stage::Velocity);
        const std::vector<std::pair<Station, Station>> pairs =
            hexapod ? std::vector<std::pair<Station, Station>>{{base(0), top(0)}, {base(3), top(3)}}
                    : std::vector<std::pair<Station, Station>>{
                          {{"world", Vec3(0.15, -0.30, 0)}, {"boom", Vec3(0.50, -0.08, 0)}},
                          {{"boom", Vec3(0.45, 0.10, 0)}, {"stick", Vec3(-0.15, 0.10, 0)}},
                          {{"stick", Vec3(0.15, 0.07, 0)}, {"bucket", Vec3(-0.06, 0.06, 0)}}};
        for (const auto& [a, b] : pairs) {
            auto body = [&](const Station& st) -> const SimTK::MobilizedBody& { return m.body(st.link); };
            const Vec3 pa = body(a).findStationLocationInGround(s, a.point),
                       pb = body(b).findStationLocationInGround(s, b.point);
            EXPECT_LT((map.stationInGround(a, c.q) - pa).norm(), 1e-12) << file << " " << a.link;
            EXPECT_LT((map.stationInGround(b, c.q) - pb).norm(), 1e-12) << file << " " << b.link;
            const LengthSample l = map.length(a, b, c);
            EXPECT_NEAR(l.l_m, (pb - pa).norm(), 1e-12) << file;
            if (!hexapod) { // the Free mobilizer's u are angular velocities, not rpy rates
                const Vec3 va = body(a).findStationVelocityInGround(s, a.point),
                           vb = body(b).findStationVelocityInGround(s, b.point);
                EXPECT_NEAR(l.ldot_m_per_s, SimTK::dot(vb - va, (pb - pa).normalize()), 1e-12) << file;
            }
        }
    }
    EXPECT_THROW(KinematicMap(loadUrdf(kMechanisms + "boom.urdf")).length({"nope", Vec3(0)}, {"boom", Vec3(0)}, {0.1}),
                 std::invalid_argument);
}

// A planar joint with a tilted axis under a rotated, offset frame, and a pin below it: the map's
// coordinates <joint>.x, .y, .angle against Simbody's Planar mobilizer (q = angle, x, y) at the
// same pose, stations and the length's rate.
TEST(KinematicMap, APlanarJointAgreesWithSimbodysPlanarMobilizer) {
    const std::string urdf = R"(<robot name="sled">
  <link name="world"/>
  <link name="sled">
    <inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="arm">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="slide" type="planar">
    <origin xyz="0.1 -0.2 0.3" rpy="0.2 -0.4 0.6"/>
    <parent link="world"/>
    <child link="sled"/>
    <axis xyz="0.3 0.4 0.87"/>
  </joint>
  <joint name="hinge" type="revolute">
    <origin xyz="0.05 0.02 0"/>
    <parent link="sled"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="10"/>
  </joint>
</robot>
)";
    UrdfMechanism m = parseUrdf(urdf, "inline/sled.urdf");
    const KinematicMap map(m);
    ASSERT_EQ(map.coordinateNames(), (std::vector<std::string>{"slide.x", "slide.y", "slide.angle", "hinge"}));
    EXPECT_FALSE(map.isAngle(0));
    EXPECT_TRUE(map.isAngle(2));
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    m.addTo(matter);
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    const CoordinateSample c = {
        {0.07, -0.03, 25 * kDeg, -40 * kDeg}, {0.2, -0.1, 0.5, 0.3}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    const SimTK::MobilizedBody& sled = m.jointBody("slide");
    for (int k = 0; k < 3; ++k) {
        const std::size_t i = std::size_t(k == 0 ? 2 : k - 1); // Simbody's q0 is the angle
        sled.setOneQ(s, k, c.q[i]);
        sled.setOneU(s, k, c.qdot[i]);
    }
    m.setQ(s, "hinge", c.q[3]);
    m.setU(s, "hinge", c.qdot[3]);
    system.realize(s, SimTK::Stage::Velocity);
    const Station a{"world", Vec3(0.3, 0.1, -0.2)}, b{"arm", Vec3(0.35, -0.02, 0.01)},
        onSled{"sled", Vec3(0.1, 0.2, 0)};
    for (const Station& st : {b, onSled})
        EXPECT_LT((map.stationInGround(st, c.q) - m.body(st.link).findStationLocationInGround(s, st.point)).norm(),
                  1e-12)
            << st.link;
    const Vec3 pa = m.body("world").findStationLocationInGround(s, a.point),
               pb = m.body("arm").findStationLocationInGround(s, b.point);
    const LengthSample l = map.length(a, b, c);
    EXPECT_NEAR(l.l_m, (pb - pa).norm(), 1e-12);
    // The Planar mobilizer's u are the angle's rate and the translations' rates in F: the map's.
    const Vec3 vb = m.body("arm").findStationVelocityInGround(s, b.point);
    EXPECT_NEAR(l.ldot_m_per_s, SimTK::dot(vb, (pb - pa).normalize()), 1e-12);
}
