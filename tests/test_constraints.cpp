// SPDX-License-Identifier: Apache-2.0
// Constraints that a URDF tree cannot say without help (issue 19; docs/mechanisms.md "Constraints"):
//   - <mimic>: a coupled pair moves with q2 = m q1 + o to the integrator's constraint tolerance;
//   - <dynamics friction>: a slider coasting to rest stops where Coulomb friction stops it;
//   - a scenario's <constraint>: a four-bar closed by a ball moves on its loop equation (the
//     rocker's angle from the crank's by the circle intersection);
//   - the shipped closed-loop machine (excavator_fourbar): its static start against virtual work,
//     and its closed-valve modes against M^-1 K, both computed here from the file's geometry with
//     planar kinematics of the test's own, not from Simbody.
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/run/JointFriction.h>
#include <hydrosim/run/MechanismLoadModel.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/PoseAssembly.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/run/StaticForces.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

constexpr double kDeg = M_PI / 180.0, g = 9.81;

std::string message(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

// A bar link along its x: mass m, centre at (cx, 0, 0), I_zz = I_yy = izz.
std::string bar(const std::string& name, double m, double cx, double izz) {
    return "<link name='" + name + "'><inertial><origin xyz='" + std::to_string(cx) + " 0 0'/><mass value='" +
           std::to_string(m) + "'/><inertia ixx='1e-4' ixy='0' ixz='0' iyy='" + std::to_string(izz) +
           "' iyz='0' izz='" + std::to_string(izz) + "'/></inertial></link>";
}

std::string pin(const std::string& name, const std::string& parent, const std::string& child, const std::string& xyz,
                const std::string& extra = "") {
    return "<joint name='" + name + "' type='revolute'><origin xyz='" + xyz + "'/><parent link='" + parent +
           "'/><child link='" + child + "'/><axis xyz='0 0 1'/><limit lower='-7' upper='7' effort='1' velocity='1'/>" +
           extra + "</joint>";
}

struct Built {
    UrdfMechanism urdf;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::State state;
    explicit Built(UrdfMechanism u, const Vec3& gravity = Vec3(0, -g, 0)) : urdf(std::move(u)) {
        urdf.addTo(matter, &forces);
        SimTK::Force::Gravity(forces, matter, gravity);
        system.realizeTopology();
        state = system.getDefaultState();
        system.realizeModel(state);
    }
};

// Integrates b from b.state for T seconds, calling each(state) every millisecond.
void integrate(Built& b, double T, const std::function<void(const SimTK::State&)>& each, double accuracy = 1e-9) {
    SimTK::RungeKuttaMersonIntegrator integ(b.system);
    integ.setAccuracy(accuracy);
    integ.setConstraintTolerance(kConstraintTolerance);
    SimTK::TimeStepper ts(b.system, integ);
    ts.initialize(b.state);
    for (int k = 1; k <= int(std::lround(T * 1e3)); ++k) {
        ts.stepTo(k * 1e-3);
        each(integ.getState());
    }
}

} // namespace

// ---- <mimic> ------------------------------------------------------------------------------------

// Two pendulums on pins 1 m apart, the second's angle coupled to the first's by <mimic multiplier=
// -0.5 offset=0.2>: the assembled start puts it at -0.5 q1 + 0.2, and as the pair swings under
// gravity (a rad and more) the relation holds to the constraint tolerance (Simbody projects the
// state onto it after every step; being linear, it holds to rounding).
TEST(Mimic, ACoupledPairMovesAsItsMultiplierAndOffsetSay) {
    const std::string text = "<robot name='pair'><link name='world'/>" + bar("a", 1.0, 0.3, 0.03) +
                             bar("b", 2.0, 0.2, 0.02) + pin("ja", "world", "a", "0 0 0") +
                             pin("jb", "world", "b", "1 0 0", "<mimic joint='ja' multiplier='-0.5' offset='0.2'/>") +
                             "</robot>";
    const UrdfMechanism urdf = parseUrdf(text, "pair.urdf");
    ASSERT_TRUE(urdf.isConstrained());
    const std::vector<double> pose = assemblePose(urdf, {0.3, 0.0}, {true, false});
    EXPECT_DOUBLE_EQ(pose[0], 0.3);
    EXPECT_NEAR(pose[1], -0.5 * 0.3 + 0.2, 1e-12);

    Built b(urdf);
    b.urdf.setCoordinates(b.state, pose);
    double worst = 0, lowest = pose[0], highest = pose[0];
    integrate(b, 1.0, [&](const SimTK::State& s) {
        const double q1 = b.urdf.getQ(s, "ja"), q2 = b.urdf.getQ(s, "jb");
        worst = std::max(worst, std::abs(q2 - (-0.5 * q1 + 0.2)));
        lowest = std::min(lowest, q1);
        highest = std::max(highest, q1);
    });
    EXPECT_LT(worst, 5 * kConstraintTolerance);
    EXPECT_GT(highest - lowest, 1.0) << "the pair hardly moved";
}

TEST(Mimic, RefusalsSayFileLineAndWhatIsExpected) {
    const auto with = [](const std::string& mimic, const std::string& jointType = "revolute") {
        return "<robot name='r'><link name='world'/>" + bar("a", 1, 0.3, 0.03) + bar("b", 1, 0.3, 0.03) +
               pin("ja", "world", "a", "0 0 0") + "\n<joint name='jb' type='" + jointType +
               "'><parent link='world'/><child link='b'/><axis xyz='0 0 1'/>"
               "<limit lower='-1' upper='1' effort='1' velocity='1'/>\n" +
               mimic + "</joint></robot>";
    };
    EXPECT_EQ(message([&] { parseUrdf(with("<mimic joint='nowhere'/>"), "r.urdf"); }),
              "r.urdf:3: <mimic> of joint 'jb' attribute 'joint': expected another revolute, continuous or "
              "prismatic joint of the file (ja), got 'nowhere'");
    EXPECT_EQ(message([&] { parseUrdf(with("<mimic joint='jb'/>"), "r.urdf"); }),
              "r.urdf:3: <mimic> of joint 'jb' attribute 'joint': expected another revolute, continuous or "
              "prismatic joint of the file (ja), got 'jb'");
    EXPECT_EQ(message([&] { parseUrdf(with("<mimic joint='ja'/>", "fixed"), "r.urdf"); }),
              "r.urdf:3: <mimic> of joint 'jb': expected none on a fixed joint: a <mimic> couples one coordinate "
              "(revolute, continuous or prismatic)");
    // A cycle of two: each follows the other.
    const std::string cycle = "<robot name='r'><link name='world'/>" + bar("a", 1, 0.3, 0.03) + bar("b", 1, 0.3, 0.03) +
                              "\n" + pin("ja", "world", "a", "0 0 0", "<mimic joint='jb'/>") + "\n" +
                              pin("jb", "world", "b", "1 0 0", "<mimic joint='ja'/>") + "</robot>";
    EXPECT_EQ(message([&] { parseUrdf(cycle, "r.urdf"); }),
              "r.urdf:2: <mimic> of joint 'ja': expected a chain of <mimic>s that ends at a joint that follows "
              "none, got a cycle: ja, jb, ja");
    // A lock cannot hold one of a coupled pair.
    UrdfMechanism pair = parseUrdf(with("<mimic joint='ja'/>"), "r.urdf");
    EXPECT_EQ(message([&] { pair.lock("ja", 0.1); }), "UrdfMechanism::lock: joint 'jb' mimics joint 'ja'");
    EXPECT_EQ(message([&] { pair.lock("jb", 0.1); }), "UrdfMechanism::lock: joint 'jb' follows a <mimic>");
}

// ---- <dynamics friction> -------------------------------------------------------------------------

// A 2 kg slider on a level guide, launched at v0 = 0.5 m/s against f_c = 3 N of Coulomb friction,
// decelerates at f_c/m = 1.5 m/s^2 and stops after t = m v0 / f_c = 1/3 s, at x = m v0^2 / (2 f_c)
// = 1/12 m. The regularization (tanh over u_s = 1 mm/s) acts only in the last u_s of speed, where it
// adds about u_s^2 m / f_c = 0.7 um: 5 um covers it and the integration.
TEST(JointFriction, ACoastingSliderStopsWhereCoulombFrictionStopsIt) {
    const std::string text =
        "<robot name='s'><link name='world'/>" + bar("block", 2.0, 0.0, 0.01) +
        "<joint name='guide' type='prismatic'><parent link='world'/><child link='block'/><axis xyz='1 0 0'/>"
        "<limit lower='-1' upper='1' effort='1' velocity='1'/><dynamics friction='3'/></joint></robot>";
    const UrdfMechanism urdf = parseUrdf(text, "s.urdf");
    EXPECT_EQ(urdf.joint("guide").friction, 3.0);
    Built b(urdf, Vec3(0, -g, 0)); // gravity across the guide
    b.urdf.setU(b.state, "guide", 0.5);
    double u300 = 0, x = 0, u = 0;
    integrate(b, 0.6, [&](const SimTK::State& s) {
        if (std::abs(s.getTime() - 0.3) < 1e-9) u300 = b.urdf.getU(s, "guide");
        x = b.urdf.getQ(s, "guide");
        u = b.urdf.getU(s, "guide");
    });
    EXPECT_NEAR(u300, 0.5 - 1.5 * 0.3, 1e-6);
    EXPECT_NEAR(x, 0.5 * 2.0 * 0.25 / 3.0, 5e-6);
    EXPECT_LT(std::abs(u), 1e-6) << "still moving at 0.6 s";
}

TEST(JointFriction, ANegativeFrictionIsRefusedWithFileAndLine) {
    const std::string text = "<robot name='s'><link name='world'/>" + bar("block", 2.0, 0.0, 0.01) +
                             "\n<joint name='guide' type='prismatic'><parent link='world'/><child link='block'/>"
                             "<limit lower='-1' upper='1' effort='1' velocity='1'/>\n<dynamics friction='-1'/>"
                             "</joint></robot>";
    EXPECT_EQ(message([&] { parseUrdf(text, "s.urdf"); }),
              "s.urdf:3: <dynamics> of joint 'guide' attribute 'friction': expected a friction >= 0 (N*m on a "
              "revolute joint, N on a prismatic one), got '-1'");
}

// ---- loop closures -------------------------------------------------------------------------------

namespace {

using P2 = std::array<double, 2>;
P2 rot(double a, const P2& v) {
    return {std::cos(a) * v[0] - std::sin(a) * v[1], std::sin(a) * v[0] + std::cos(a) * v[1]};
}
P2 operator+(const P2& a, const P2& b) { return {a[0] + b[0], a[1] + b[1]}; }
P2 operator-(const P2& a, const P2& b) { return {a[0] - b[0], a[1] - b[1]}; }
double norm(const P2& a) { return std::hypot(a[0], a[1]); }
double angleOf(const P2& a) { return std::atan2(a[1], a[0]); }

// The point at distance ra from a and rb from b, on the left of a -> b (left = true) or right.
P2 circles(const P2& a, double ra, const P2& b, double rb, bool left) {
    const P2 d = b - a;
    const double l = norm(d), x = (ra * ra - rb * rb + l * l) / (2 * l), h = std::sqrt(ra * ra - x * x);
    const P2 e{d[0] / l, d[1] / l}, n{-e[1], e[0]};
    const double sign = left ? 1 : -1;
    return {a[0] + x * e[0] + sign * h * n[0], a[1] + x * e[1] + sign * h * n[1]};
}

// A crank-rocker four-bar in the x-y plane: ground pivots O2 = (0, 0) and O4 = (0.4, 0), crank 0.1 m,
// coupler 0.35 m (pinned at the crank's tip), rocker 0.3 m; the coupler's far end is balled to the
// rocker's tip. Its URDF is the tree world -> crank -> coupler, world -> rocker.
constexpr double kCrank = 0.1, kCoupler = 0.35, kRocker = 0.3, kGround = 0.4;

std::string fourBarUrdf() {
    return "<robot name='fourbar'><link name='world'/>" + bar("crank", 0.5, 0.05, 5e-4) +
           bar("coupler", 1.0, 0.175, 0.0102) + bar("rocker", 0.8, 0.15, 0.006) +
           pin("crank_joint", "world", "crank", "0 0 0") + pin("coupler_joint", "crank", "coupler", "0.1 0 0") +
           pin("rocker_joint", "world", "rocker", "0.4 0 0") + "</robot>";
}

UrdfMechanism closedFourBar() {
    UrdfMechanism urdf = parseUrdf(fourBarUrdf(), "fourbar.urdf");
    LoopClosure c;
    c.name = "coupler_to_rocker";
    c.link1 = "coupler";
    c.frame1 = SimTK::Transform(Vec3(kCoupler, 0, 0));
    c.link2 = "rocker";
    c.frame2 = SimTK::Transform(Vec3(kRocker, 0, 0));
    urdf.close(c);
    return urdf;
}

// The loop equation solved for the rocker's absolute angle from the crank's (the branch with the
// coupler above the line crank tip -> rocker pivot), and the coupler's angle relative to the crank.
std::pair<double, double> fourBarAngles(double crank) {
    const P2 A = rot(crank, {kCrank, 0}), O4{kGround, 0};
    const P2 B = circles(A, kCoupler, O4, kRocker, /*left=*/false);
    return {angleOf(B - O4), angleOf(B - A) - crank};
}

} // namespace

// Assembled from the crank's angle alone, the coupler's and the rocker's angles are the loop
// equation's (the guesses pick its branch); swinging under gravity for a second, over more than
// a radian, the rocker follows the crank as the loop equation says, to the constraint tolerance
// over the link lengths (a position error e moves an angle by about e / 0.1 m).
TEST(LoopClosure, AFourBarMovesOnItsLoopEquation) {
    const UrdfMechanism urdf = closedFourBar();
    ASSERT_TRUE(urdf.isConstrained());
    const double crank0 = 60 * kDeg;
    const auto [rocker0, coupler0] = fourBarAngles(crank0);
    const std::vector<double> pose = assemblePose(urdf, {crank0, coupler0 + 0.1, rocker0 - 0.1}, {true, false, false});
    EXPECT_DOUBLE_EQ(pose[0], crank0);
    EXPECT_NEAR(pose[1], coupler0, 1e-9);
    EXPECT_NEAR(pose[2], rocker0, 1e-9);

    Built b(urdf);
    b.urdf.setCoordinates(b.state, pose);
    b.urdf.setU(b.state, "crank_joint", 3.0); // rad/s: a fling, then gravity
    b.system.realize(b.state, SimTK::Stage::Position);
    b.system.projectU(b.state, 1e-12);
    double worst = 0, lowest = crank0, highest = crank0;
    integrate(b, 1.0, [&](const SimTK::State& s) {
        const double crank = b.urdf.getQ(s, "crank_joint");
        const auto [rocker, coupler] = fourBarAngles(crank);
        worst = std::max({worst, std::abs(b.urdf.getQ(s, "rocker_joint") - rocker),
                          std::abs(b.urdf.getQ(s, "coupler_joint") - coupler)});
        lowest = std::min(lowest, crank);
        highest = std::max(highest, crank);
    });
    EXPECT_LT(worst, 5 * kConstraintTolerance / kCrank);
    EXPECT_GT(highest - lowest, 1.0) << "the crank hardly moved";
}

TEST(LoopClosure, UnmeetableConstraintsAndBadElementsAreRefusedWithFileAndLine) {
    // The rocker is too short to reach: the loop cannot close, whatever the free angles.
    UrdfMechanism urdf = parseUrdf(fourBarUrdf(), "fourbar.urdf");
    LoopClosure c;
    c.link1 = "coupler";
    c.frame1 = SimTK::Transform(Vec3(kCoupler, 0, 0));
    c.link2 = "rocker";
    c.frame2 = SimTK::Transform(Vec3(0.01, 0, 0));
    urdf.close(c);
    const std::string why = message([&] { assemblePose(urdf, {0.0, 0.0, 0.0}, {true, false, false}); });
    EXPECT_NE(why.find("the constraints cannot be met with the coordinates the scenario gives"), std::string::npos)
        << why;
}

// ---- the shipped closed-loop machine: excavator_fourbar ------------------------------------------

namespace {

// excavator_fourbar.urdf's geometry, as its header writes it, in planar kinematics of its own.
// Independent coordinates: the boom's angle, the stick's relative to the boom, the rocker's
// relative to the stick; the bucket's and the connecting link's follow from the loop.
struct ExcavatorFourBar {
    // Link masses [kg], centres of mass in their frames [m], I_zz about the centre [kg m^2].
    struct Link {
        double m;
        P2 com;
        double izz;
    };
    const Link boom{40, {0.5, 0}, 3.3333333333333335}, stick{20, {0.35, 0}, 0.8166666666666667},
        bucket{10, {0.15, 0}, 0.075}, rocker{2, {0.02, 0.025}, 6.833333333333333e-4},
        link{1.5, {0.044641016, -0.017679492}, 1.1526e-3};
    const P2 bucketPoint{-0.04, 0.08}, linkEnd{0.089282032, -0.035358984};

    struct Pose {
        P2 comOf[5];
        double angleOf[5]; // absolute, in the order boom, stick, bucket, rocker, link
        double lengths[3]; // the cylinders', boom, stick, bucket [m]
        double q3, qc; // the bucket's angle relative to the stick, the link's relative to the rocker
    };
    Pose at(const std::array<double, 3>& th) const {
        Pose p;
        const double aBoom = th[0], aStick = th[0] + th[1], aRocker = aStick + th[2];
        const P2 stickOrigin = rot(aBoom, {1.0, 0});
        const P2 B = stickOrigin + rot(aStick, {0.7, 0});
        const P2 Rp = stickOrigin + rot(aStick, {0.62, 0.06});
        const P2 C = Rp + rot(aRocker, {0.04, 0.05});
        // D: on the circle of radius |bucketPoint| about B and of |linkEnd| about C, the branch of
        // the initial pose (D to the left of C -> B).
        const P2 D = circles(C, norm(linkEnd), B, norm(bucketPoint), /*left=*/true);
        const double aBucket = angleOf(D - B) - angleOf(bucketPoint);
        const double aLink = angleOf(D - C) - angleOf(linkEnd);
        p.q3 = aBucket - aStick;
        p.qc = aLink - aRocker;
        const P2 origins[5] = {{0, 0}, stickOrigin, B, Rp, C};
        const double angles[5] = {aBoom, aStick, aBucket, aRocker, aLink};
        const Link* links[5] = {&boom, &stick, &bucket, &rocker, &link};
        for (int i = 0; i < 5; ++i) {
            p.comOf[i] = origins[i] + rot(angles[i], links[i]->com);
            p.angleOf[i] = angles[i];
        }
        p.lengths[0] = norm(rot(aBoom, {0.50, -0.08}) - P2{0.15, -0.30});
        p.lengths[1] = norm(stickOrigin + rot(aStick, {-0.15, 0.10}) - rot(aBoom, {0.45, 0.10}));
        p.lengths[2] = norm(C - (stickOrigin + rot(aStick, {0.15, 0.07})));
        return p;
    }
    double potential(const std::array<double, 3>& th) const {
        const Pose p = at(th);
        const Link* links[5] = {&boom, &stick, &bucket, &rocker, &link};
        double V = 0;
        for (int i = 0; i < 5; ++i) V += links[i]->m * g * p.comOf[i][1];
        return V;
    }
    // The rocker's angle that puts the bucket at q3 relative to the stick (by bisection on the
    // monotonic linkage), for the pose the scenario gives by its bucket angle.
    double rockerFor(double q1, double q2, double q3) const {
        double lo = -1.0, hi = 1.0;
        const double fLo = at({q1, q2, lo}).q3 - q3;
        for (int k = 0; k < 200; ++k) {
            const double mid = 0.5 * (lo + hi), f = at({q1, q2, mid}).q3 - q3;
            ((f < 0) == (fLo < 0) ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }
};

std::string shipped(const std::string& name) {
    return std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/" + name;
}

// Central differences of f along coordinate i (and j) at th, step h.
template <class F> double d1(const F& f, std::array<double, 3> th, int i, double h = 1e-6) {
    std::array<double, 3> a = th, b = th;
    a[std::size_t(i)] += h;
    b[std::size_t(i)] -= h;
    return (f(a) - f(b)) / (2 * h);
}
template <class F> double d2(const F& f, const std::array<double, 3>& th, int i, int j, double h = 1e-4) {
    return d1([&](const std::array<double, 3>& x) { return d1(f, x, j, h); }, th, i, h);
}

} // namespace

// The loader assembles the initial pose from the boom, stick and bucket angles (the rocker's and the
// connecting link's guessed): it is the loop's. The static forces (through the ball's multipliers)
// are the virtual work's, F_i = dV/dtheta_i / (dl_i/dtheta_i) (each cylinder's length depends on one
// independent angle), to 1e-7 relative (the central differences' error); so is the controllers'
// load model p(q), at the initial pose and at two others.
TEST(ExcavatorFourBar, TheStaticStartIsTheVirtualWorks) {
    const ExcavatorFourBar x;
    const MechanismSpec spec = loadMechanismScenario(shipped("excavator_fourbar_pi.xml"));
    const KinematicMap map(*spec.urdf);
    const auto q = [&](const char* name) { return spec.initialPose[std::size_t(map.coordinateIndex(name))]; };
    EXPECT_DOUBLE_EQ(q("boom_joint"), 30 * kDeg);
    EXPECT_DOUBLE_EQ(q("bucket_joint"), -60 * kDeg);
    const double rocker = x.rockerFor(30 * kDeg, -100 * kDeg, -60 * kDeg);
    EXPECT_NEAR(q("rocker_joint"), rocker, 1e-9);
    EXPECT_NEAR(q("connecting_joint"), x.at({30 * kDeg, -100 * kDeg, rocker}).qc, 1e-9);

    const auto virtualWork = [&](const std::array<double, 3>& th) {
        std::array<double, 3> F;
        for (int i = 0; i < 3; ++i)
            F[std::size_t(i)] = d1([&](const std::array<double, 3>& t) { return x.potential(t); }, th, i) /
                                d1([&](const std::array<double, 3>& t) { return x.at(t).lengths[i]; }, th, i);
        return F;
    };
    const MechanismSystem system(spec, std::vector<std::shared_ptr<SampleSink>>(spec.actuators.size()));
    const std::array<double, 3> th0{30 * kDeg, -100 * kDeg, rocker};
    const std::array<double, 3> F0 = virtualWork(th0);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(system.staticForce_N(i), F0[i], 1e-7 * std::abs(F0[i]) + 1e-6) << spec.actuators[i].name;

    std::vector<std::pair<Station, Station>> stations;
    std::vector<double> mids;
    for (const MechanismActuatorSpec& a : spec.actuators) {
        stations.emplace_back(a.barrel, a.rod);
        mids.push_back(a.midLength_m);
    }
    MechanismLoadModel model(*spec.urdf, spec.gravity, stations, mids, std::nullopt);
    for (const std::array<double, 3>& th : {th0, std::array<double, 3>{40 * kDeg, -90 * kDeg, rocker + 0.2},
                                            std::array<double, 3>{20 * kDeg, -110 * kDeg, rocker - 0.3}}) {
        const ExcavatorFourBar::Pose p = x.at(th);
        Built b(*spec.urdf);
        b.urdf.setCoordinates(b.state, {th[0], th[1], p.q3, th[2], p.qc});
        const std::vector<LoadSample> loads = model.at(b.state.getQ());
        const std::array<double, 3> F = virtualWork(th);
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_NEAR(loads[i].force_N, F[i], 1e-7 * std::abs(F[i]) + 1e-6) << spec.actuators[i].name;
    }
}

// Closed valves, no friction, no leakage: each cylinder is a spring k_i = be (A1^2/V1 + A2^2/V2)
// along its line (V1, V2 the chambers at mid-stroke, where the start puts each). About the static
// pose, with theta the independent angles, the stiffness is K = sum k_i grad l_i grad l_i^T + the
// Hessian of V - sum F_i Hessian of l_i (gravity's and the preloads' share), the mass
// M = sum m J_c^T J_c + I_zz J_a^T J_a (J_c, J_a: each link's centre and angle per theta), all by
// differences of the planar kinematics above: modes at the eigenvalues of M^-1 K. Each is excited
// alone (the five joints' rates along its shape) and its frequency measured from the zero crossings
// of its modal velocity over 0.4 s: 1e-4 covers the crossings' linear interpolation (they agree
// to 1e-5: 13.23, 18.03 and 65.26 Hz).
TEST(ExcavatorFourBar, TheClosedValveModesAreThoseOfTheCylindersStiffness) {
    const ExcavatorFourBar x;
    const MechanismSpec spec = loadMechanismScenario(shipped("excavator_fourbar_pi.xml"));
    const double rocker = x.rockerFor(30 * kDeg, -100 * kDeg, -60 * kDeg);
    const std::array<double, 3> th0{30 * kDeg, -100 * kDeg, rocker};

    // The plant: the scenario's cylinders without friction and leakage, valves closed.
    struct Plant : Built {
        std::vector<std::unique_ptr<HydraulicActuator>> cylinders;
        std::vector<double> k, F;
        explicit Plant(const MechanismSpec& spec) : Built(*spec.urdf) {
            std::vector<ActuatorMount> mounts;
            for (const MechanismActuatorSpec& a : spec.actuators) {
                ActuatorParameters p = a.plant.actuator;
                p.friction = FrictionModel::None;
                p.internalLeakage_m3_per_s_Pa = 0;
                const SimTK::MobilizedBody &barrel = urdf.body(a.barrel.link), &rod = urdf.body(a.rod.link);
                cylinders.push_back(std::make_unique<HydraulicActuator>(forces, barrel, a.barrel.point, rod,
                                                                        a.rod.point, a.midLength_m, p));
                mounts.push_back(
                    {{barrel.getMobilizedBodyIndex(), a.barrel.point}, {rod.getMobilizedBodyIndex(), a.rod.point}});
                k.push_back(p.bulkModulus_Pa * (p.area1_m2() * p.area1_m2() / p.chamber1MidVolume_m3() +
                                                p.area2_m2() * p.area2_m2() / p.chamber2MidVolume_m3()));
            }
            system.realizeTopology();
            state = system.getDefaultState();
            system.realizeModel(state);
            urdf.setCoordinates(state, spec.initialPose);
            for (auto& c : cylinders) {
                c->setRestState(state);
                c->setCommand(state, 0.0);
            }
            F = staticActuatorForces(system, state, mounts, std::vector<double>(mounts.size(), 0.0));
            for (std::size_t i = 0; i < cylinders.size(); ++i) cylinders[i]->setStaticState(state, F[i]);
        }
    };
    const Plant reference(spec);

    Eigen::Matrix3d K = Eigen::Matrix3d::Zero(), M = Eigen::Matrix3d::Zero();
    const auto V = [&](const std::array<double, 3>& t) { return x.potential(t); };
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            K(i, j) = d2(V, th0, i, j);
            for (int c = 0; c < 3; ++c) {
                const auto l = [&](const std::array<double, 3>& t) { return x.at(t).lengths[c]; };
                K(i, j) += reference.k[std::size_t(c)] * d1(l, th0, i) * d1(l, th0, j) -
                           reference.F[std::size_t(c)] * d2(l, th0, i, j);
            }
        }
    const ExcavatorFourBar::Link* links[5] = {&x.boom, &x.stick, &x.bucket, &x.rocker, &x.link};
    for (int b = 0; b < 5; ++b) {
        Eigen::Matrix<double, 3, 3> Jc = Eigen::Matrix<double, 3, 3>::Zero(); // rows x, y, angle
        for (int i = 0; i < 3; ++i) {
            Jc(0, i) = d1([&](const std::array<double, 3>& t) { return x.at(t).comOf[b][0]; }, th0, i);
            Jc(1, i) = d1([&](const std::array<double, 3>& t) { return x.at(t).comOf[b][1]; }, th0, i);
            Jc(2, i) = d1([&](const std::array<double, 3>& t) { return x.at(t).angleOf[b]; }, th0, i);
        }
        const Eigen::Vector3d w(links[b]->m, links[b]->m, links[b]->izz);
        M += Jc.transpose() * w.asDiagonal() * Jc;
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> modes(K, M);

    for (int mode = 0; mode < 3; ++mode) {
        const double expected_Hz = std::sqrt(modes.eigenvalues()(mode)) / (2 * M_PI);
        EXPECT_GT(expected_Hz, 5.0);
        EXPECT_LT(expected_Hz, 200.0);
        const Eigen::Vector3d shape = modes.eigenvectors().col(mode); // M-normalised
        Plant run(spec);
        // The five joints' rates along the shape: the bucket's and the link's through the loop.
        const double scale = 1e-4 / shape.norm();
        std::array<double, 5> rates{};
        for (int i = 0; i < 3; ++i) {
            rates[std::size_t(i == 2 ? 3 : i)] = scale * shape(i);
            rates[2] += scale * shape(i) * d1([&](const std::array<double, 3>& t) { return x.at(t).q3; }, th0, i);
            rates[4] += scale * shape(i) * d1([&](const std::array<double, 3>& t) { return x.at(t).qc; }, th0, i);
        }
        const char* joints[5] = {"boom_joint", "stick_joint", "bucket_joint", "rocker_joint", "connecting_joint"};
        for (int j = 0; j < 5; ++j) run.urdf.setU(run.state, joints[j], rates[std::size_t(j)]);
        const Eigen::RowVector3d project = shape.transpose() * M; // modal velocity = shape^T M theta'
        double previous = 0, tPrevious = 0;
        std::vector<double> crossings;
        integrate(
            run, 0.4,
            [&](const SimTK::State& s) {
                const Eigen::Vector3d thetaDot(run.urdf.getU(s, "boom_joint"), run.urdf.getU(s, "stick_joint"),
                                               run.urdf.getU(s, "rocker_joint"));
                const double eta = project * thetaDot, t = s.getTime();
                if (previous != 0 && (eta < 0) != (previous < 0))
                    crossings.push_back(tPrevious + (t - tPrevious) * previous / (previous - eta));
                previous = eta;
                tPrevious = t;
            },
            1e-10);
        ASSERT_GE(crossings.size(), 4u) << "mode " << mode;
        const double measured_Hz = 0.5 * double(crossings.size() - 1) / (crossings.back() - crossings.front());
        EXPECT_NEAR(measured_Hz, expected_Hz, 1e-4 * expected_Hz) << "mode " << mode;
    }
}

// ---- the scenario's elements ----------------------------------------------------------------------

namespace {

// excavator_fourbar_pi.xml with one edit, read as if it were beside the shipped file.
std::string edited(const std::string& from, const std::string& to) {
    std::string text, why;
    std::ifstream in(shipped("excavator_fourbar_pi.xml"));
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("edited: no '" + from + "' in the file");
    return text.replace(at, from.size(), to);
}

std::string loaded(const std::string& text) {
    return message([&] { parseMechanismScenario(text, shipped("edited.xml")); });
}

} // namespace

TEST(LoopClosure, TheScenariosConstraintElementsAreCheckedWithFileAndLine) {
    const std::string file = shipped("edited.xml");
    // The line of the <constraint> element in the shipped file.
    EXPECT_EQ(loaded(edited("type=\"ball\"", "type=\"hinge\"")),
              file + ":19: <constraint> attribute 'type': expected one of ball, weld, point_on_line, got 'hinge'");
    EXPECT_EQ(loaded(edited("      <on link=\"bucket\" x=\"-0.04 m\" y=\"0.08 m\" z=\"0 m\"/>\n", "")),
              file + ":19: <constraint>: expected two <on> elements (link= x= y= z=), one per link it joins, got 1");
    EXPECT_EQ(loaded(edited("<on link=\"bucket\"", "<on link=\"connecting_link\"")),
              file +
                  ":19: <constraint>: expected two different links in its <on>s, got 'connecting_link' twice: a "
                  "constraint within one body holds always or never");
    // A loop the free angles cannot close: the bucket's point moved 5 cm.
    const std::string far = loaded(edited("x=\"-0.04 m\" y=\"0.08 m\"", "x=\"-0.04 m\" y=\"0.13 m\""));
    EXPECT_EQ(far.rfind(file + ":10: <mechanism>: the initial pose: the constraints cannot be met with the "
                               "coordinates the scenario gives",
                        0),
              0u)
        << far;
    // guess= where nothing is constrained; value= and guess= together.
    const std::string unconstrained = edited(
        "    <constraint name=\"bucket_linkage\" type=\"ball\">\n"
        "      <on link=\"connecting_link\" x=\"0.089282032 m\" y=\"-0.035358984 m\" z=\"0 m\"/>\n"
        "      <on link=\"bucket\" x=\"-0.04 m\" y=\"0.08 m\" z=\"0 m\"/>\n"
        "    </constraint>\n",
        "");
    EXPECT_EQ(loaded(unconstrained),
              file +
                  ":16: <coordinate> attribute 'guess': expected value=: guess= is for coordinates that "
                  "constraints (a <mimic> or a <constraint>) couple, and this mechanism has none, got '0 deg'");
    EXPECT_EQ(loaded(edited("name=\"rocker_joint\" guess=\"0 deg\"",
                            "name=\"rocker_joint\" value=\"0 deg\" guess=\"0 deg\"")),
              file +
                  ":16: <coordinate> attribute 'guess': expected value= or guess=, not both (value= holds the "
                  "coordinate, guess= starts the assembly of a constrained pose from it), got '0 deg'");
    // A motion of some coordinates does not give the others.
    EXPECT_EQ(loaded(edited("<stroke actuator=\"boom\" type=\"atan_sine\" amplitude=\"15 mm\"",
                            "<coordinate name=\"boom_joint\" type=\"atan_sine\" amplitude=\"2 deg\"")),
              file +
                  ":61: <coordinate>: expected a <stroke actuator=> reference for each actuator that moves instead: "
                  "constraints (a <mimic> or a <constraint>) couple this mechanism's coordinates, so a motion of "
                  "some of them does not give the others");
}
