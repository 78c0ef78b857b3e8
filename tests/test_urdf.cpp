// SPDX-License-Identifier: Apache-2.0
// URDF mechanisms (run/UrdfMechanism), each test against numbers computed here by hand,
// not with the class's own frame arithmetic:
//   - a pendulum whose axis is given in a rotated joint frame and whose centre of mass and inertia
//     frame are offset and rotated: its small-amplitude period is 2 pi sqrt(I_pivot/(m g d));
//   - a chain of revolute, prismatic and fixed joints with offsets, rpy and oblique, negative and
//     unnormalised axes: every link frame in Ground against products of hand-built matrices;
//   - a floating joint falls freely (acceleration g, no rotation), a planar one stays in its plane;
//   - the reference files of docs/design/mechanisms.md: pin and centre-of-mass positions at the initial
//     angles, masses and inertias;
//   - bad files: every error is one line naming the file, the line and the element.
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/run/UrdfMechanism.h>
#include <hydrosim/input/ScenarioLoader.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace hydrosim;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kReferenceDir = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/";

// ---- hand-built rotations: plain 3x3 arrays ----------------------------------------------------
using M3 = std::array<std::array<double, 3>, 3>;
using V3 = std::array<double, 3>;

M3 mul(const M3& a, const M3& b) {
    M3 c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
    return c;
}
V3 mul(const M3& a, const V3& v) {
    V3 r{};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
    return r;
}
M3 transpose(const M3& a) {
    M3 t{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
    return t;
}
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 scale(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 normalised(const V3& a) { return scale(a, 1 / std::sqrt(dot(a, a))); }

M3 Rx(double a) { return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}}; }
M3 Ry(double a) { return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}}; }
M3 Rz(double a) { return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }
// URDF's rpy: fixed axes x, y, z in that order.
M3 rpy(double r, double p, double y) { return mul(Rz(y), mul(Ry(p), Rx(r))); }
// Rodrigues: a turn by angle about the unit vector k (right-hand rule).
M3 turn(const V3& k, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
    return {{{c + k[0] * k[0] * v, k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s},
             {k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v, k[1] * k[2] * v - k[0] * s},
             {k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v}}};
}
// A unit quaternion (w, x, y, z) as a rotation matrix.
M3 fromQuaternion(double w, double x, double y, double z) {
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

struct Pose {
    M3 R;
    V3 p;
};
Pose compose(const Pose& a, const Pose& b) { return {mul(a.R, b.R), add(a.p, mul(a.R, b.p))}; }
const M3 kIdentity = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

void expectPose(const SimTK::Transform& X, const Pose& want, double tol, const std::string& what) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(X.p()[i], want.p[i], tol) << what << " position " << i;
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(X.R().asMat33()(i, j), want.R[i][j], tol) << what << " R(" << i << "," << j << ")";
    }
}

// A Simbody system around a URDF file, with gravity.
struct Rig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    UrdfMechanism mechanism;
    SimTK::State state;

    Rig(UrdfMechanism m, const SimTK::Vec3& gravity) : mechanism(std::move(m)) {
        if (gravity.norm() > 0) SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(gravity), gravity.norm());
        mechanism.addTo(matter, &forces);
        system.realizeTopology();
        state = system.getDefaultState();
        system.realizeModel(state);
    }
    const SimTK::Transform& frame(const std::string& link) {
        system.realize(state, SimTK::Stage::Position);
        return mechanism.body(link).getBodyTransform(state);
    }
};

// Integrates from rig.state at a fixed accuracy, reporting every dt.
void integrate(Rig& rig, double duration, double dt, const std::function<void(const SimTK::State&)>& report) {
    SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
    integrator.setAccuracy(1e-10);
    SimTK::TimeStepper stepper(rig.system, integrator);
    stepper.initialize(rig.state);
    report(integrator.getState());
    for (int n = 1; n * dt <= duration + 1e-12; ++n) {
        stepper.stepTo(n * dt);
        report(integrator.getState());
    }
}

std::string inertial(const std::string& originAttributes = "xyz=\"0 0 0\"", double mass = 1.0,
                     const std::string& inertia = "ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"") {
    return "<inertial><origin " + originAttributes + "/><mass value=\"" + std::to_string(mass) + "\"/><inertia " +
           inertia + "/></inertial>";
}

// The period of the pivot's swing from q = amplitude at rest, over duration: the mean spacing of
// the downward zero crossings of q, linearly interpolated (q is nearly straight there); NaN
// (failing any comparison) without five of them.
double swingPeriod(Rig& rig, double amplitude, double duration) {
    rig.mechanism.setQ(rig.state, "pivot", amplitude);
    std::vector<double> crossings;
    double tPrev = 0, qPrev = amplitude;
    integrate(rig, duration, 1e-3, [&](const SimTK::State& s) {
        const double q = rig.mechanism.getQ(s, "pivot");
        if (qPrev > 0 && q <= 0) crossings.push_back(tPrev + (s.getTime() - tPrev) * qPrev / (qPrev - q));
        tPrev = s.getTime();
        qPrev = q;
    });
    if (crossings.size() < 5) return NAN;
    return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

// ---- the pendulum ------------------------------------------------------------------------------

TEST(Urdf, PendulumInRotatedFramesSwingsWithThePeriodOfItsPivotInertia) {
    // The joint frame is rolled by 90 deg, so its y axis (the URDF axis, given unnormalised) is
    // Ground's z and its z axis Ground's -y: the centre of mass at (0, 0, d) in the link frame
    // hangs straight down at q = 0. The inertia frame is turned by an arbitrary rpy, with products.
    const double m = 2.5, d = 0.4, g = 9.81;
    const double roll = 0.3, pitch = -0.5, yaw = 0.7;
    const M3 I_I = {{{0.05, 0.01, 0.0}, {0.01, 0.08, -0.005}, {0.0, -0.005, 0.11}}};
    const std::string urdf = R"(<robot name="pendulum">
  <link name="world"/>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 0.4" rpy="0.3 -0.5 0.7"/>
      <mass value="2.5"/>
      <inertia ixx="0.05" ixy="0.01" ixz="0" iyy="0.08" iyz="-0.005" izz="0.11"/>
    </inertial>
  </link>
  <joint name="pivot" type="revolute">
    <origin xyz="0.1 0.2 0.3" rpy="1.5707963267948966 0 0"/>
    <parent link="world"/>
    <child link="bob"/>
    <axis xyz="0 2 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/>
  </joint>
</robot>
)";
    // The pivot inertia by hand: the central inertia turned into the link frame, about the axis
    // (the link's y), plus m d^2 for the centre of mass at distance d from the axis.
    const M3 R = rpy(roll, pitch, yaw);
    const M3 I_L = mul(R, mul(I_I, transpose(R)));
    const V3 axis = {0, 1, 0};
    const double I_axis_cm = dot(axis, mul(I_L, axis));
    const double I_pivot = I_axis_cm + m * d * d;
    const double T_expected = 2 * kPi * std::sqrt(I_pivot / (m * g * d));
    // The test would see an unrotated inertia frame or a lost offset: both change T by far more
    // than its tolerance.
    ASSERT_GT(std::abs(I_axis_cm - I_I[1][1]), 0.01 * I_axis_cm);

    Rig rig(parseUrdf(urdf, "inline/pendulum.urdf"), SimTK::Vec3(0, -g, 0));
    const double amplitude = 0.02, T = swingPeriod(rig, amplitude, 5.5 * T_expected);
    // Finite amplitude lengthens the period by theta0^2/16 = 2.5e-5.
    EXPECT_NEAR(T / T_expected, 1 + amplitude * amplitude / 16, 2e-5) << "T " << T << " s, expected " << T_expected;
    // It swings in Ground's x-y plane about the pivot (0.1, 0.2, 0.3).
    rig.mechanism.setQ(rig.state, "pivot", 0.0);
    rig.system.realize(rig.state, SimTK::Stage::Position);
    const SimTK::Vec3 com = rig.mechanism.body("bob").findMassCenterLocationInGround(rig.state);
    EXPECT_NEAR(com[0], 0.1, 1e-12);
    EXPECT_NEAR(com[1], 0.2 - d, 1e-12);
    EXPECT_NEAR(com[2], 0.3, 1e-12);
}

// A bob at (0, y, 0) of its link, hanging from a continuous pivot about Ground's z at the origin:
// its mass, each principal moment, and what the joint element holds besides its axis.
std::string hangingBob(const std::string& y, const std::string& mass, const std::string& moment,
                       const std::string& joint) {
    return "<robot name=\"bob\">\n  <link name=\"world\"/>\n  <link name=\"bob\">\n    <inertial>\n"
           "      <origin xyz=\"0 " +
           y + " 0\"/>\n      <mass value=\"" + mass +
           "\"/>\n"
           "      <inertia ixx=\"" +
           moment + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + moment + "\" iyz=\"0\" izz=\"" + moment +
           "\"/>\n    </inertial>\n  </link>\n  <joint name=\"pivot\" type=\"continuous\">\n"
           "    <parent link=\"world\"/>\n    <child link=\"bob\"/>\n    <axis xyz=\"0 0 1\"/>\n    " +
           joint + "\n  </joint>\n</robot>\n";
}

// A point mass (no inertia at all, the limit the triangle inequality allows) on a weightless arm:
// the simple pendulum, T = 2 pi sqrt(l / g).
TEST(Urdf, APointMassSwingsAsTheSimplePendulum) {
    const double l = 0.7, g = 9.81;
    const std::string urdf = hangingBob("-0.7", "1.5", "0", "");
    Rig rig(parseUrdf(urdf, "inline/simple.urdf"), SimTK::Vec3(0, -g, 0));
    const double amplitude = 0.02, T_expected = 2 * kPi * std::sqrt(l / g);
    const double T = swingPeriod(rig, amplitude, 5.5 * T_expected);
    EXPECT_NEAR(T / T_expected, 1 + amplitude * amplitude / 16, 2e-5) << "T " << T << " s, expected " << T_expected;
}

// ---- frames ------------------------------------------------------------------------------------

// world -j1 (revolute)-> l1 -j2 (prismatic)-> l2 -j3 (fixed)-> l3 (massless), every joint with an
// offset and an rpy.
std::string chain(const std::string& axis1, const std::string& axis2) {
    return R"(<robot name="chain">
  <link name="world"/>
  <link name="l1">)" +
           inertial("xyz=\"0.1 0 0\"") + R"(</link>
  <link name="l2">)" +
           inertial() + R"(</link>
  <link name="l3"/>
  <joint name="j1" type="revolute">
    <origin xyz="0.5 -0.2 0.3" rpy="0.1 0.2 0.3"/>
    <parent link="world"/><child link="l1"/>
    <axis xyz=")" +
           axis1 + R"("/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <origin xyz="0 0.3 0.1" rpy="-0.4 0.25 1.1"/>
    <parent link="l1"/><child link="l2"/>
    <axis xyz=")" +
           axis2 + R"("/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="fixed">
    <origin xyz="0.1 0 -0.05" rpy="0.7853981633974483 0 0"/>
    <parent link="l2"/><child link="l3"/>
  </joint>
</robot>
)";
}

TEST(Urdf, ChainOfRevolutePrismaticAndFixedJointsPlacesEveryLinkFrameAsUrdfDefinesIt) {
    const struct {
        std::string text1, text2;
        V3 axis1, axis2;
    } axes[] = {{"1 1 0", "0 0 -2", {1, 1, 0}, {0, 0, -2}},
                {"0 0 -1", "-1 0 0", {0, 0, -1}, {-1, 0, 0}}, // the half-turn cases
                {"0 0 1", "1 0 0", {0, 0, 1}, {1, 0, 0}}, // the mobilizers' own axes
                {"0.2 -0.5 0.8", "0 3 0", {0.2, -0.5, 0.8}, {0, 3, 0}}};
    for (const auto& a : axes) {
        Rig rig(parseUrdf(chain(a.text1, a.text2), "inline/chain.urdf"), SimTK::Vec3(0));
        ASSERT_EQ(rig.mechanism.jointNames(), (std::vector<std::string>{"j1", "j2", "j3"}));
        EXPECT_TRUE(rig.mechanism.link("l3").massless);
        const V3 k1 = normalised(a.axis1), k2 = normalised(a.axis2);
        for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, std::pair{0.7, 0.15}, std::pair{-1.2, -0.3}}) {
            rig.mechanism.setQ(rig.state, "j1", q1);
            rig.mechanism.setQ(rig.state, "j2", q2);
            const Pose l1 = compose({rpy(0.1, 0.2, 0.3), {0.5, -0.2, 0.3}}, {turn(k1, q1), {0, 0, 0}});
            const Pose l2 = compose(l1, compose({rpy(-0.4, 0.25, 1.1), {0, 0.3, 0.1}}, {kIdentity, scale(k2, q2)}));
            const Pose l3 = compose(l2, {rpy(kPi / 4, 0, 0), {0.1, 0, -0.05}});
            const std::string at =
                "axes " + a.text1 + " / " + a.text2 + ", q " + std::to_string(q1) + ", " + std::to_string(q2) + ": ";
            expectPose(rig.frame("l1"), l1, 1e-12, at + "l1");
            expectPose(rig.frame("l2"), l2, 1e-12, at + "l2");
            expectPose(rig.frame("l3"), l3, 1e-12, at + "l3");
            EXPECT_DOUBLE_EQ(rig.mechanism.getQ(rig.state, "j1"), q1);
        }
    }
}

TEST(Urdf, RootLinkOtherThanWorldIsWeldedToGroundAndWorldIsGround) {
    const std::string fixedBase = R"(<robot name="arm">
  <link name="base">)" + inertial() +
                                  R"(</link>
  <link name="arm">)" + inertial() +
                                  R"(</link>
  <joint name="shoulder" type="continuous">
    <origin xyz="0 0 0.5"/>
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
)";
    Rig rig(parseUrdf(fixedBase, "inline/arm.urdf"), SimTK::Vec3(0, 0, -9.81));
    EXPECT_FALSE(rig.mechanism.rootIsGround());
    EXPECT_EQ(rig.mechanism.rootLink(), "base");
    EXPECT_NE(rig.mechanism.body("base").getMobilizedBodyIndex(), SimTK::GroundIndex);
    expectPose(rig.frame("base"), {kIdentity, {0, 0, 0}}, 0, "base");
    EXPECT_EQ(rig.matter.getNumMobilities(), 1); // the base adds none
    expectPose(rig.frame("arm"), {kIdentity, {0, 0, 0.5}}, 0, "arm");

    // A root link without <inertial> (common in URDF files: "base_link") is a massless frame.
    std::string masslessBase = fixedBase;
    masslessBase.replace(masslessBase.find("<link name=\"base\">"),
                         std::string("<link name=\"base\">").size() + inertial().size(), "<link name=\"base\">");
    Rig frameBase(parseUrdf(masslessBase, "inline/arm.urdf"), SimTK::Vec3(0, 0, -9.81));
    EXPECT_TRUE(frameBase.mechanism.link("base").massless);
    frameBase.system.realize(frameBase.state, SimTK::Stage::Acceleration);
    EXPECT_TRUE(std::isfinite(frameBase.mechanism.body("arm").getBodyAngularAcceleration(frameBase.state).norm()));

    Rig grounded(parseUrdf(chain("0 0 1", "1 0 0"), "inline/chain.urdf"), SimTK::Vec3(0));
    EXPECT_TRUE(grounded.mechanism.rootIsGround());
    EXPECT_EQ(grounded.mechanism.body("world").getMobilizedBodyIndex(), SimTK::GroundIndex);
    EXPECT_EQ(grounded.matter.getNumBodies(), 4); // Ground, l1, l2, l3
}

// ---- floating and planar -----------------------------------------------------------------------

TEST(Urdf, FloatingJointFallsFreelyWithoutTurning) {
    // Joint frame offset and turned, centre of mass offset, inertia frame turned with products:
    // none of it may make a body released at rest turn or fall other than at g.
    const std::string urdf = R"(<robot name="drop">
  <link name="world"/>
  <link name="box">
    <inertial>
      <origin xyz="0.2 -0.1 0.05" rpy="0.4 0.3 -0.6"/>
      <mass value="3"/>
      <inertia ixx="0.2" ixy="0.02" ixz="-0.01" iyy="0.3" iyz="0.03" izz="0.4"/>
    </inertial>
  </link>
  <joint name="free" type="floating">
    <origin xyz="1 2 3" rpy="0.2 0.1 -0.3"/>
    <parent link="world"/><child link="box"/>
  </joint>
</robot>
)";
    const double g = 9.81;
    Rig rig(parseUrdf(urdf, "inline/drop.urdf"), SimTK::Vec3(0, 0, -g));
    const UrdfJoint& j = rig.mechanism.joint("free");
    EXPECT_EQ(j.numQ, 7);
    EXPECT_EQ(j.numU, 6);
    EXPECT_EQ(rig.mechanism.numQ(rig.state, "free"), 7);
    EXPECT_EQ(rig.mechanism.numU(rig.state, "free"), 6);
    const Pose X_GJ = {rpy(0.2, 0.1, -0.3), {1, 2, 3}};
    expectPose(rig.frame("box"), X_GJ, 1e-12, "q = 0: the joint frame");

    // q = (quaternion w x y z, position), both in the joint frame.
    const double h = 0.5 * 0.8, w = std::cos(h), s = std::sin(h);
    const V3 k = normalised({1, -2, 0.5});
    SimTK::Vector q(7);
    q[0] = w, q[1] = s * k[0], q[2] = s * k[1], q[3] = s * k[2], q[4] = 0.3, q[5] = -0.4, q[6] = 0.5;
    rig.mechanism.setQ(rig.state, "free", q);
    const Pose X_G0 = compose(X_GJ, {fromQuaternion(q[0], q[1], q[2], q[3]), {0.3, -0.4, 0.5}});
    expectPose(rig.frame("box"), X_G0, 1e-12, "the pose set");
    EXPECT_THROW(rig.mechanism.setQ(rig.state, "free", SimTK::Vector(6, 0.0)), InputError);
    EXPECT_THROW(rig.mechanism.setQ(rig.state, "free", 0.1), InputError);

    const double t = 0.8;
    SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
    integrator.setAccuracy(1e-10);
    SimTK::TimeStepper stepper(rig.system, integrator);
    stepper.initialize(rig.state);
    stepper.stepTo(t);
    const SimTK::State& end = integrator.getState();
    rig.system.realize(end, SimTK::Stage::Acceleration);
    const SimTK::MobilizedBody& box = rig.mechanism.body("box");
    const Pose fallen = {X_G0.R, add(X_G0.p, {0, 0, -0.5 * g * t * t})};
    expectPose(box.getBodyTransform(end), fallen, 1e-9, "after the fall");
    const SimTK::Vec3 a = box.getBodyOriginAcceleration(end);
    EXPECT_NEAR(a[0], 0, 1e-9);
    EXPECT_NEAR(a[1], 0, 1e-9);
    EXPECT_NEAR(a[2], -g, 1e-9);
    EXPECT_LT(box.getBodyAngularVelocity(end).norm(), 1e-12);
}

TEST(Urdf, PlanarJointKeepsTheMotionInThePlaneNormalToItsAxis) {
    const std::string urdf = R"(<robot name="slab">
  <link name="world"/>
  <link name="slab">
    <inertial>
      <origin xyz="0.1 0.2 -0.1" rpy="0.5 0 0.2"/>
      <mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.25"/>
    </inertial>
  </link>
  <joint name="glide" type="planar">
    <origin xyz="0.5 0 1" rpy="0.3 0.4 0.5"/>
    <parent link="world"/><child link="slab"/>
    <axis xyz="1 1 1"/>
  </joint>
</robot>
)";
    Rig rig(parseUrdf(urdf, "inline/slab.urdf"), SimTK::Vec3(0, -9.81, 0));
    EXPECT_EQ(rig.mechanism.joint("glide").numQ, 3);
    const V3 n = mul(rpy(0.3, 0.4, 0.5), normalised({1, 1, 1})); // the plane's normal in Ground
    // Gravity has a component in the plane, and one across it that the joint must hold.
    ASSERT_GT(std::abs(n[1]), 0.1);
    ASSERT_LT(std::abs(n[1]), 0.9);
    SimTK::Vector u(3);
    u[0] = 2.0, u[1] = 0.5, u[2] = -0.3;
    rig.mechanism.setU(rig.state, "glide", u);
    const SimTK::Transform X0 = rig.frame("slab");
    double maxOut = 0, maxTilt = 0, travelled = 0;
    integrate(rig, 1.0, 0.01, [&](const SimTK::State& s) {
        rig.system.realize(s, SimTK::Stage::Position);
        const SimTK::Transform& X = rig.mechanism.body("slab").getBodyTransform(s);
        const SimTK::Vec3 dp = X.p() - X0.p();
        const V3 d = {dp[0], dp[1], dp[2]};
        maxOut = std::max(maxOut, std::abs(dot(d, n)));
        travelled = std::max(travelled, std::sqrt(dot(d, d)));
        // Turned about n only: the relative rotation leaves n where it was.
        const SimTK::Mat33 Rrel = X.R().asMat33() * ~X0.R().asMat33();
        const SimTK::Vec3 n1 = Rrel * SimTK::Vec3(n[0], n[1], n[2]);
        maxTilt = std::max(maxTilt, (n1 - SimTK::Vec3(n[0], n[1], n[2])).norm());
    });
    EXPECT_LT(maxOut, 1e-9);
    EXPECT_LT(maxTilt, 1e-9);
    EXPECT_GT(travelled, 0.5); // it moved, in the plane

    // With the axis along the joint frame's z, the translations are along the frame's x and y
    // and the angle about its z.
    const std::string flat = R"(<robot name="flat">
  <link name="world"/>
  <link name="slab">)" + inertial() +
                             R"(</link>
  <joint name="glide" type="planar">
    <parent link="world"/><child link="slab"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
)";
    Rig f(parseUrdf(flat, "inline/flat.urdf"), SimTK::Vec3(0));
    SimTK::Vector q(3);
    q[0] = 0.6, q[1] = 0.3, q[2] = -0.4;
    f.mechanism.setQ(f.state, "glide", q);
    expectPose(f.frame("slab"), {Rz(0.6), {0.3, -0.4, 0}}, 1e-12, "planar q");
}

// ---- the reference mechanisms ------------------------------------------------------------------

double deg(double d) { return d * kPi / 180; }

// A link's mass, its centre of mass in its frame, and its central inertia about z.
void expectMass(const UrdfMechanism& m, const std::string& link, double mass, const V3& com, const V3& centralMoments) {
    const SimTK::MassProperties& mp = m.link(link).massProperties;
    EXPECT_NEAR(mp.getMass(), mass, 1e-12) << link;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(mp.getMassCenter()[i], com[i], 1e-12) << link << " com " << i;
    const SimTK::Inertia central = mp.calcCentralInertia();
    for (int i = 0; i < 3; ++i) {
        if (!std::isnan(centralMoments[i])) {
            EXPECT_NEAR(central.getMoments()[i], centralMoments[i], 1e-12) << link << " moment " << i;
        }
    }
    EXPECT_NEAR(central.getProducts().norm(), 0, 1e-12) << link;
}

void expectNear(const SimTK::Vec3& got, const V3& want, double tol, const std::string& what) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " " << i;
}

TEST(Urdf, ReferenceBoomHasMechanismsMdGeometryAndMass) {
    const UrdfMechanism boom = loadUrdf(kReferenceDir + "boom.urdf");
    ASSERT_EQ(boom.jointNames(), std::vector<std::string>{"boom_joint"});
    EXPECT_EQ(boom.joint("boom_joint").numQ, 1);
    expectMass(boom, "boom", 40, {0.5, 0, 0}, {NAN, 3.3333, 3.3333});

    Rig rig(boom, SimTK::Vec3(0, -9.81, 0));
    const double q1 = deg(30);
    rig.mechanism.setQ(rig.state, "boom_joint", q1);
    rig.system.realize(rig.state, SimTK::Stage::Position);
    const SimTK::MobilizedBody& b = rig.mechanism.body("boom");
    const double c = std::cos(q1), s = std::sin(q1);
    expectNear(b.getBodyOriginLocation(rig.state), {0, 0, 0}, 1e-15, "pin O");
    expectNear(b.findMassCenterLocationInGround(rig.state), {0.5 * c, 0.5 * s, 0}, 1e-12, "boom COM");
    // The cylinder's rod eye (0.50, -0.08) in boom coordinates.
    expectNear(b.findStationLocationInGround(rig.state, SimTK::Vec3(0.5, -0.08, 0)),
               {0.5 * c + 0.08 * s, 0.5 * s - 0.08 * c, 0}, 1e-12, "rod eye");
    // The gravity torque about the pin is m g x_com: the file's mass acts where docs/design/mechanisms.md says.
    rig.system.realize(rig.state, SimTK::Stage::Dynamics);
    SimTK::Vector_<SimTK::SpatialVec> bodyForces = rig.system.getRigidBodyForces(rig.state, SimTK::Stage::Dynamics);
    SimTK::Vector generalized;
    rig.matter.multiplyBySystemJacobianTranspose(rig.state, bodyForces, generalized);
    EXPECT_NEAR(generalized[0], -40 * 9.81 * 0.5 * c, 1e-9);
}

TEST(Urdf, ReferenceExcavatorAtItsInitialAnglesPlacesPinsAndCentresOfMassAsHandKinematics) {
    const UrdfMechanism arm = loadUrdf(kReferenceDir + "excavator.urdf");
    ASSERT_EQ(arm.jointNames(), (std::vector<std::string>{"boom_joint", "stick_joint", "bucket_joint"}));
    const struct {
        const char* link;
        double mass, length;
    } bars[] = {{"boom", 40, 1.0}, {"stick", 20, 0.7}, {"bucket", 10, 0.3}};
    for (const auto& bar : bars) {
        const double I = bar.mass * bar.length * bar.length / 12;
        expectMass(arm, bar.link, bar.mass, {bar.length / 2, 0, 0}, {NAN, I, I});
    }
    Rig rig(arm, SimTK::Vec3(0, -9.81, 0));
    const double q1 = deg(30), q2 = deg(-100), q3 = deg(-60);
    rig.mechanism.setQ(rig.state, "boom_joint", q1);
    rig.mechanism.setQ(rig.state, "stick_joint", q2);
    rig.mechanism.setQ(rig.state, "bucket_joint", q3);
    rig.system.realize(rig.state, SimTK::Stage::Position);
    // Absolute angles and pins by hand.
    const double a1 = q1, a2 = q1 + q2, a3 = q1 + q2 + q3;
    const V3 O = {0, 0, 0};
    const V3 stickPin = {std::cos(a1), std::sin(a1), 0};
    const V3 bucketPin = add(stickPin, {0.7 * std::cos(a2), 0.7 * std::sin(a2), 0});
    const V3 tip = add(bucketPin, {0.3 * std::cos(a3), 0.3 * std::sin(a3), 0});
    const auto& mech = rig.mechanism;
    expectNear(mech.body("boom").getBodyOriginLocation(rig.state), O, 1e-15, "boom pin");
    expectNear(mech.body("stick").getBodyOriginLocation(rig.state), stickPin, 1e-12, "stick pin");
    expectNear(mech.body("bucket").getBodyOriginLocation(rig.state), bucketPin, 1e-12, "bucket pin");
    expectNear(mech.body("bucket").findStationLocationInGround(rig.state, SimTK::Vec3(0.3, 0, 0)), tip, 1e-12,
               "bucket tip");
    expectNear(mech.body("boom").findMassCenterLocationInGround(rig.state), scale(stickPin, 0.5), 1e-12, "boom COM");
    expectNear(mech.body("stick").findMassCenterLocationInGround(rig.state),
               add(stickPin, {0.35 * std::cos(a2), 0.35 * std::sin(a2), 0}), 1e-12, "stick COM");
    expectNear(mech.body("bucket").findMassCenterLocationInGround(rig.state),
               add(bucketPin, {0.15 * std::cos(a3), 0.15 * std::sin(a3), 0}), 1e-12, "bucket COM");
    // The stick's angle in Ground is the sum of the first two.
    const SimTK::Mat33 R = mech.body("stick").getBodyRotation(rig.state).asMat33();
    EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), a2, 1e-12);
}

TEST(Urdf, ReferenceHexapodIsAFreePlatformWithMechanismsMdMass) {
    const UrdfMechanism hexapod = loadUrdf(kReferenceDir + "hexapod.urdf");
    ASSERT_EQ(hexapod.jointNames(), std::vector<std::string>{"platform_joint"});
    EXPECT_EQ(hexapod.joint("platform_joint").type, UrdfJointType::Floating);
    expectMass(hexapod, "platform", 300, {0, 0, 0}, {12, 12, 24});
    Rig rig(hexapod, SimTK::Vec3(0, 0, -9.81));
    SimTK::Vector home(7, 0.0);
    home[0] = 1, home[6] = 0.55;
    rig.mechanism.setQ(rig.state, "platform_joint", home);
    expectPose(rig.frame("platform"), {kIdentity, {0, 0, 0.55}}, 1e-15, "home pose");
    EXPECT_EQ(rig.matter.getNumMobilities(), 6);
}

// ---- bad input ---------------------------------------------------------------------------------

std::string errorOf(const std::string& urdf, const std::string& file = "inline/bad.urdf") {
    try {
        parseUrdf(urdf, file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void expectOneLineWith(const std::string& message, std::initializer_list<const char*> parts) {
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

// A two-link robot: line 3 is <link name="a">, 4 what it holds, 6 the <joint>, 7 its <parent>,
// 8 its <child>, 9 its <axis>.
std::string twoLinks(const std::string& jointType = "continuous", const std::string& parent = "world",
                     const std::string& child = "a", const std::string& axis = "0 0 1",
                     const std::string& linkA = inertial()) {
    return "<robot name=\"r\">\n"
           "  <link name=\"world\"/>\n"
           "  <link name=\"a\">\n"
           "    " +
           linkA +
           "\n"
           "  </link>\n"
           "  <joint name=\"j\" type=\"" +
           jointType +
           "\">\n"
           "    <parent link=\"" +
           parent +
           "\"/>\n"
           "    <child link=\"" +
           child +
           "\"/>\n"
           "    <axis xyz=\"" +
           axis +
           "\"/>\n"
           "  </joint>\n"
           "</robot>\n";
}

TEST(UrdfErrors, EachNamesTheFileTheLineAndTheElement) {
    ASSERT_EQ(errorOf(twoLinks()), "(no error)");
    expectOneLineWith(errorOf("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n"),
                      {"inline/bad.urdf:2: malformed XML: an element is closed by another element's end tag"});
    expectOneLineWith(errorOf(twoLinks("spherical")),
                      {"inline/bad.urdf:6: <joint name='j'> attribute 'type': expected one of revolute, continuous, "
                       "prismatic, fixed, floating, planar, got 'spherical'"});
    expectOneLineWith(errorOf(twoLinks("continuous", "nope")),
                      {"inline/bad.urdf:7: <parent> of joint 'j' attribute 'link': expected the name of a link "
                       "(world, a), got 'nope'"});
    expectOneLineWith(errorOf(twoLinks("continuous", "world", "nope")),
                      {"inline/bad.urdf:8: <child> of joint 'j' attribute 'link': expected the name of a link "
                       "(world, a), got 'nope'"});
    expectOneLineWith(errorOf(twoLinks("continuous", "world", "a", "0 0 0")),
                      {"inline/bad.urdf:9: <axis> of joint 'j' attribute 'xyz': expected a non-zero direction, "
                       "got '0 0 0'"});
    for (const char* mass : {"0", "-1"}) {
        const std::string link =
            "<inertial><mass value=\"" + std::string(mass) +
            "\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>";
        expectOneLineWith(
            errorOf(twoLinks("continuous", "world", "a", "0 0 1", link)),
            {"inline/bad.urdf:4: <mass> of link 'a' attribute 'value': expected a mass > 0 (kg): a joint moves "
             "this link (0 only for the root or a link under a fixed joint), got '",
             (std::string(mass) + "'").c_str()});
    }
    // Moments breaking the triangle inequality (3 > 1 + 1; principal moments 0, 1, 2 of a tensor
    // with products), and negative ones.
    for (const char* inertia :
         {R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3")", R"(ixx="1" ixy="1" ixz="0" iyy="1" iyz="0" izz="1")",
          R"(ixx="-1" ixy="0" ixz="0" iyy="-1" iyz="0" izz="-1")"}) {
        const std::string link = "<inertial><mass value=\"1\"/><inertia " + std::string(inertia) + "/></inertial>";
        expectOneLineWith(errorOf(twoLinks("continuous", "world", "a", "0 0 1", link)),
                          {"inline/bad.urdf:4: <inertia> of link 'a': expected a physically valid inertia"});
    }
    // Massless under a moving joint.
    expectOneLineWith(
        errorOf(twoLinks("continuous", "world", "a", "0 0 1", "")),
        {"inline/bad.urdf:3: <link name='a'>: expected an <inertial> element", "continuous joint 'j' at line 6"});
    // ... but fine under a fixed one.
    EXPECT_EQ(errorOf(twoLinks("fixed", "world", "a", "0 0 1", "")), "(no error)");
}

// balanceInertia: moments breaking the triangle inequality (1, 1, 3 about the centre of mass,
// and principal 0, 1, 2 of a tensor with products) become their mean, the trace kept, and the
// reader says what it changed; without it the refusal names the option; a negative moment stays
// refused with it.
TEST(Urdf, BalanceInertiaReplacesMomentsBreakingTheTriangleInequalityByTheirMean) {
    struct Case {
        const char* inertia;
        SimTK::Vec3 principal;
    };
    for (const Case& c : {Case{R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3")", {1, 1, 3}},
                          Case{R"(ixx="1" ixy="1" ixz="0" iyy="1" iyz="0" izz="1")", {0, 1, 2}}}) {
        const std::string link = "<inertial><origin xyz=\"0.3 0 0\"/><mass value=\"2\"/><inertia " +
                                 std::string(c.inertia) + "/></inertial>";
        const std::string urdf = twoLinks("continuous", "world", "a", "0 0 1", link);
        const std::string refused = errorOf(urdf);
        EXPECT_NE(refused.find("; balance_inertia=\"true\" in the scenario's <mechanism> replaces them by their mean"),
                  std::string::npos)
            << refused;
        std::vector<UrdfInertiaBalance> balanced;
        const UrdfMechanism m = parseUrdf(urdf, "inline/bad.urdf", UrdfOptions{true}, &balanced);
        const double mean = (c.principal[0] + c.principal[1] + c.principal[2]) / 3;
        ASSERT_EQ(balanced.size(), 1u);
        EXPECT_EQ(balanced[0].link, "a");
        EXPECT_EQ(balanced[0].where, "inline/bad.urdf:4");
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(balanced[0].principalMoments_kg_m2[k], c.principal[k], 1e-12);
        EXPECT_NEAR(balanced[0].balanced_kg_m2, mean, 1e-12);
        // About the centre of mass (0.3, 0, 0): mean times the identity; the mass and its centre as given.
        const SimTK::MassProperties& mp = m.link("a").massProperties;
        EXPECT_EQ(mp.getMass(), 2.0);
        EXPECT_NEAR(mp.getMassCenter()[0], 0.3, 1e-15);
        const SimTK::Inertia central = mp.calcCentralInertia();
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(central.toMat33()(r, k), r == k ? mean : 0.0, 1e-12);
    }
    const std::string negative =
        "<inertial><mass value=\"1\"/><inertia ixx=\"-1\" ixy=\"0\" ixz=\"0\" iyy=\"-1\" iyz=\"0\" "
        "izz=\"-1\"/></inertial>";
    try {
        parseUrdf(twoLinks("continuous", "world", "a", "0 0 1", negative), "inline/bad.urdf", UrdfOptions{true});
        ADD_FAILURE() << "a negative moment was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected a physically valid inertia"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find("balance_inertia"), std::string::npos) << e.what();
    }
}

// <dynamics damping> is a linear damper on the joint: I q'' + c q' + m g d q = 0 for small
// swings, whose envelope decays as exp(-c t / (2 I)).
TEST(Urdf, JointDampingDecaysAPendulumAtItsClosedFormRate) {
    const double m = 2.5, d = 0.4, Icm = 0.1, c = 0.1, g = 9.81;
    const double I = Icm + m * d * d, sigma = c / (2 * I);
    const std::string urdf = hangingBob("-0.4", "2.5", "0.1", "<dynamics damping=\"0.1\" friction=\"0\"/>");
    Rig rig(parseUrdf(urdf, "inline/damped.urdf"), SimTK::Vec3(0, -g, 0));
    rig.mechanism.setQ(rig.state, "pivot", 0.02);
    // The peaks of q (a parabola through each sampled maximum and its neighbours), and a straight
    // line through their logarithms: its slope is -sigma.
    std::vector<double> t, q;
    integrate(rig, 8.0, 1e-3, [&](const SimTK::State& s) {
        t.push_back(s.getTime());
        q.push_back(rig.mechanism.getQ(s, "pivot"));
    });
    std::vector<double> pt, plog;
    for (std::size_t i = 1; i + 1 < q.size(); ++i)
        if (q[i] > q[i - 1] && q[i] >= q[i + 1] && q[i] > 0) {
            const double a = 0.5 * (q[i - 1] - 2 * q[i] + q[i + 1]), b = 0.5 * (q[i + 1] - q[i - 1]);
            const double shift = -b / (2 * a);
            pt.push_back(t[i] + shift * 1e-3);
            plog.push_back(std::log(q[i] + b * shift + a * shift * shift));
        }
    ASSERT_GE(pt.size(), 4u);
    const double n = double(pt.size());
    double st = 0, sl = 0, stt = 0, stl = 0;
    for (std::size_t k = 0; k < pt.size(); ++k) {
        st += pt[k];
        sl += plog[k];
        stt += pt[k] * pt[k];
        stl += pt[k] * plog[k];
    }
    const double slope = (n * stl - st * sl) / (n * stt - st * st);
    EXPECT_NEAR(-slope / sigma, 1.0, 2e-3) << "decay rate " << -slope << " 1/s, expected " << sigma;
    // A planar joint's damping has no one coordinate to act on; a negative one is no damper.
    expectOneLineWith(errorOf(twoLinks("continuous", "world", "a", "0 0 1\"/><dynamics damping=\"-1")),
                      {"<dynamics> of joint 'j' attribute 'damping': expected a damping >= 0"});
}

// A slender rod (principal moments 0, I, I: on the triangle inequality's limit) is accepted, as
// is a mass of 0 on the root and on a frame under a fixed joint (both then frames, as with no
// <inertial>); a mass of 0 on a link a joint moves is not.
TEST(Urdf, LimitInertiasAndZeroMassFramesAreAccepted) {
    const std::string rod =
        inertial("xyz=\"0.5 0 0\"", 2.0, R"(ixx="0" ixy="0" ixz="0" iyy="0.1667" iyz="0" izz="0.1667")");
    EXPECT_EQ(errorOf(twoLinks("continuous", "world", "a", "0 0 1", rod)), "(no error)");
    const std::string zero =
        inertial("xyz=\"0 0 0\"", 0.0, R"(ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03")");
    EXPECT_EQ(errorOf(twoLinks("fixed", "world", "a", "0 0 1", zero)), "(no error)");
    // The root (not world, so welded to Ground) with a mass of 0, as kuka_iiwa's description has it.
    const std::string rooted = "<robot name=\"r\">\n  <link name=\"base\">" + zero + "</link>\n  <link name=\"a\">" +
                               inertial() +
                               "</link>\n  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child "
                               "link=\"a\"/><axis xyz=\"0 0 1\"/></joint>\n</robot>\n";
    EXPECT_EQ(errorOf(rooted), "(no error)");
    expectOneLineWith(errorOf(twoLinks("continuous", "world", "a", "0 0 1", zero)),
                      {"inline/bad.urdf:4: <mass> of link 'a' attribute 'value': expected a mass > 0 (kg): a joint "
                       "moves this link"});
}

TEST(UrdfErrors, TheTreeMustHaveOneRootAndEveryLinkOneParent) {
    const std::string twoParents = R"(<robot name="r">
  <link name="world"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="world"/><child link="a"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j3" type="continuous">
    <parent link="world"/>
    <child link="b"/>
  </joint>
</robot>
)";
    expectOneLineWith(errorOf(twoParents),
                      {"inline/bad.urdf:9: <child> of joint 'j3' attribute 'link': expected a link no other joint has "
                       "as its child (URDF is a tree), but joint 'j2' at line 6 has, got 'b'"});
    const std::string twoRoots = R"(<robot name="r">
  <link name="world"/>
  <link name="a"/>
</robot>
)";
    expectOneLineWith(errorOf(twoRoots), {"inline/bad.urdf:3: <link name='a'>: expected one root link",
                                          "link 'world' at line 2 is one too"});
    const std::string cycle = R"(<robot name="r">
  <link name="world"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="b"/><child link="a"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/></joint>
</robot>
)";
    expectOneLineWith(errorOf(cycle), {"inline/bad.urdf:5: <joint name='j1'>: expected a tree",
                                       "cycle of joints that does not reach the root link 'world'"});
    const std::string duplicate = "<robot name=\"r\">\n  <link name=\"world\"/>\n  <link name=\"world\"/>\n</robot>\n";
    expectOneLineWith(errorOf(duplicate), {"inline/bad.urdf:3: <link> attribute 'name': expected a name no other "
                                           "link has (the link at line 2 has it), got 'world'"});
    const std::string worldWithMass = R"(<robot name="r">
  <link name="world">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
</robot>
)";
    expectOneLineWith(errorOf(worldWithMass), {"inline/bad.urdf:3: <inertial> of link 'world': expected none"});
}

TEST(UrdfErrors, WhatUrdfdomRefusesIsBlamedOnItsElementWithoutPrintingAnything) {
    // A revolute joint without <limit>, and a number that is not one: urdfdom's own checks,
    // located by the names in its messages, and its console output caught. For the number
    // urdfdom logs an error and still returns a model, with the whole <inertial> zero.
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    const std::string noLimit = errorOf(twoLinks("revolute"));
    const std::string notANumber =
        errorOf(twoLinks("continuous", "world", "a", "0 0 1",
                         "<inertial><mass value=\"1\"/><inertia ixx=\"1kg\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
                         "izz=\"1\"/></inertial>"));
    const std::string printed = testing::internal::GetCapturedStderr() + testing::internal::GetCapturedStdout();
    expectOneLineWith(noLimit, {"inline/bad.urdf:6: <joint name='j'>: urdfdom cannot read it:", "limits"});
    expectOneLineWith(notANumber, {"inline/bad.urdf:3: <link name='a'>: urdfdom cannot read it:", "ixx"});
    EXPECT_EQ(printed, "");
}

TEST(UrdfErrors, UnknownNamesSayWhichThereAre) {
    const UrdfMechanism m = parseUrdf(twoLinks(), "inline/ok.urdf");
    const auto messageOf = [](const std::function<void()>& f) -> std::string {
        try {
            f();
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    expectOneLineWith(messageOf([&] { m.link("b"); }),
                      {"inline/ok.urdf:1: <robot name='r'> has no link 'b'; its links are world, a"});
    expectOneLineWith(messageOf([&] { m.joint("k"); }),
                      {"inline/ok.urdf:1: <robot name='r'> has no joint 'k'; its joints are j"});
    Rig rig(m, SimTK::Vec3(0));
    expectOneLineWith(messageOf([&] { rig.mechanism.body("b"); }),
                      {"inline/ok.urdf:1: <robot name='r'> has no link 'b'"});
    expectOneLineWith(messageOf([&] { rig.mechanism.setQ(rig.state, "k", 0.1); }),
                      {"inline/ok.urdf:1: <robot name='r'> has no joint 'k'; its joints are j"});
    // A file that is not there, and one that is not URDF.
    expectOneLineWith(messageOf([] { loadUrdf("/nonexistent/x.urdf"); }),
                      {"/nonexistent/x.urdf: cannot read the URDF file"});
    expectOneLineWith(messageOf([] { parseUrdf("<plant/>", "inline/p.urdf"); }),
                      {"inline/p.urdf:1: expected the root element <robot>"});
}

} // namespace
