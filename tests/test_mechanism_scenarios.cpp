// SPDX-License-Identifier: Apache-2.0
// The shipped mechanism scenarios (scenarios/mechanisms/*_pi.xml) end to end, against numbers
// computed in this file from docs/design/mechanisms.md's geometry and never from the code under test:
//   - the boom's first timeseries.csv row at its hand-statics chamber pressures;
//   - the boom's closed-valve oscillation at sqrt(k_h r^2 / I_O);
//   - summary.json's effective masses, I_O / r^2 for the boom and (J_i M^-1 J_i^T)^-1 per hexapod leg;
//   - the hexapod's static leg forces at a tilted initial pose, J^T F = W solved here;
//   - the excavator's and hexapod's output columns, summary fields, first row and kinematics of
//     a later row, determinism and the pictures;
//   - bad mechanism input through `hydrosim run`: exit code 2 and a message naming file, line,
//     element and attribute.
#include "CliHarness.h"
#include "HexapodGeometry.h"

#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/report/MechanismFrameRecorder.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hydrosim;
using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;
using SimTK::Vec3;

namespace {

const std::string kSource = HYDROSIM_SOURCE_DIR;
const std::string kMechanisms = kSource + "/scenarios/mechanisms/";
const std::string kModels = kSource + "/scenarios/models/";
constexpr double kDeg = M_PI / 180.0, g = 9.81;

fs::path scratch(const std::string& name) { return hydrosim::testing::scratch("mechscen", name); }
void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// ---- docs/design/mechanisms.md's numbers, written here ---------------------------------------------------

// C50/30: bore 50 mm, rod 30 mm, stroke 200 mm, V01 = V02 = 5e-5 m3, Ps = 16 MPa, Pr = 0; the
// bench's bulk modulus 2e8 Pa (docs/design/plant.md).
constexpr double kBore = 0.050, kRod = 0.030, kStroke = 0.200, kV0 = 5e-5, kPs = 16e6, kBeta = 2e8;
const double kA1 = 0.25 * M_PI * kBore * kBore, kA2 = kA1 - 0.25 * M_PI * kRod * kRod;

// The planar rotation of (x, y) by a.
std::array<double, 2> rot(double a, double x, double y) {
    return {std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y};
}

// The boom: pin O at the origin, 40 kg with its centre of mass 0.5 m out, I_cm = 3.3333 kg m^2;
// cylinder from (0.15, -0.30) on Ground to (0.50, -0.08) on the boom.
namespace boom {
constexpr double m = 40, d = 0.5, Icm = 3.3333, q0 = 30 * kDeg;
constexpr double IO = Icm + m * d * d;
std::array<double, 2> eye(double q) { return rot(q, 0.50, -0.08); }
double length(double q) {
    const auto e = eye(q);
    return std::hypot(e[0] - 0.15, e[1] + 0.30);
}
// The moment arm dl/dq = (e x n)_z, n the unit vector from the barrel pin to the rod eye.
double arm(double q) {
    const auto e = eye(q);
    const double nx = e[0] - 0.15, ny = e[1] + 0.30, l = std::hypot(nx, ny);
    return (e[0] * ny - e[1] * nx) / l;
}
// The cylinder force that holds the boom at q: F r = m g d cos q.
double staticForce(double q) { return m * g * d * std::cos(q) / arm(q); }
} // namespace boom

// The excavator: boom from O, stick at the boom's tip (1.0, 0), bucket at the stick's (0.7, 0),
// relative angles; pins per cylinder (link index, -1 for Ground).
namespace excavator {
const double q0[3] = {30 * kDeg, -100 * kDeg, -60 * kDeg};
struct Mount {
    int barrelLink;
    double bx, by;
    int rodLink;
    double rx, ry;
};
const Mount mounts[3] = {
    {-1, 0.15, -0.30, 0, 0.50, -0.08}, {0, 0.45, 0.10, 1, -0.15, 0.10}, {1, 0.15, 0.07, 2, -0.06, 0.06}};
std::array<double, 3> lengths(const double* q) {
    double x[3] = {0, 0, 0}, y[3] = {0, 0, 0}, a[3];
    const double L[2] = {1.0, 0.7};
    a[0] = q[0];
    for (int k = 1; k < 3; ++k) {
        a[k] = a[k - 1] + q[k];
        x[k] = x[k - 1] + L[k - 1] * std::cos(a[k - 1]);
        y[k] = y[k - 1] + L[k - 1] * std::sin(a[k - 1]);
    }
    auto point = [&](int link, double px, double py) {
        if (link < 0) return std::array<double, 2>{px, py};
        const auto r = rot(a[link], px, py);
        return std::array<double, 2>{x[link] + r[0], y[link] + r[1]};
    };
    std::array<double, 3> l{};
    for (int i = 0; i < 3; ++i) {
        const Mount& m = mounts[i];
        const auto b = point(m.barrelLink, m.bx, m.by), e = point(m.rodLink, m.rx, m.ry);
        l[std::size_t(i)] = std::hypot(e[0] - b[0], e[1] - b[1]);
    }
    return l;
}
} // namespace excavator

// The hexapod: B_i on Ground (r = 0.5 m at 120k -+ 10 deg), P_i on the platform (r = 0.3 m at
// 120k -+ 50 deg); 300 kg, inertia diag(12, 12, 24) about its origin, the centre of mass.
namespace hexapod {
using ::hexapod_geometry::B; // tests/HexapodGeometry.h
using ::hexapod_geometry::P;
// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll), written out.
Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
    Eigen::Matrix3d Rx, Ry, Rz;
    Rx << 1, 0, 0, 0, std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll);
    Ry << std::cos(pitch), 0, std::sin(pitch), 0, 1, 0, -std::sin(pitch), 0, std::cos(pitch);
    Rz << std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1;
    return Rz * Ry * Rx;
}
Eigen::Vector3d e3(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
// Row i: (n_i, r_i x n_i), r_i = R P_i the platform point from the centre of mass in Ground.
Eigen::Matrix<double, 6, 6> jacobian(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    Eigen::Matrix<double, 6, 6> J;
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d r = R * e3(P(i)), n = (p + r - e3(B(i))).normalized(), m = r.cross(n);
        J.block<1, 3>(i, 0) = n.transpose();
        J.block<1, 3>(i, 3) = m.transpose();
    }
    return J;
}
double legLength(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, int i) {
    return (p + R * e3(P(i)) - e3(B(i))).norm();
}
// The hexapod scenario with six legs of models/bench_default.xml and initial-pose lines.
std::string scenario(const std::string& poseLines) {
    std::string s =
        "<scenario name=\"tilted\">\n"
        "  <mechanism urdf=\"" +
        kMechanisms +
        "hexapod.urdf\">\n"
        "    <gravity x=\"0 m/s2\" y=\"0 m/s2\" z=\"-9.81 m/s2\"/>\n"
        "    <initial_pose>\n" +
        poseLines +
        "    </initial_pose>\n"
        "  </mechanism>\n";
    char buf[512];
    for (int i = 0; i < 6; ++i) {
        std::snprintf(
            buf, sizeof buf,
            "  <actuator name=\"leg%d\">\n"
            "    <plant file=\"%sbench_default.xml\"/>\n"
            "    <barrel link=\"world\" x=\"%.17g m\" y=\"%.17g m\" z=\"0 m\"/>\n"
            "    <rod link=\"platform\" x=\"%.17g m\" y=\"%.17g m\" z=\"0 m\"/>\n"
            "    <controller type=\"PI\" Ts=\"0.5 ms\"><law kp=\"1500 V/m\" ki=\"30000 V/(m*s)\"/></controller>\n"
            "  </actuator>\n",
            i + 1, kModels.c_str(), B(i)[0], B(i)[1], P(i)[0], P(i)[1]);
        s += buf;
    }
    return s +
           "  <simulation duration=\"2 s\" integrator=\"rk3\" accuracy=\"1e-3\" output_interval=\"1 ms\" seed=\"1\"/>\n"
           "</scenario>\n";
}
} // namespace hexapod

// ---- timeseries.csv --------------------------------------------------------------------------

struct Csv {
    std::string header;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::size_t col(const std::string& name) const {
        const auto it = std::find(columns.begin(), columns.end(), name);
        if (it == columns.end()) throw std::runtime_error("no column " + name);
        return std::size_t(it - columns.begin());
    }
    double at(std::size_t row, const std::string& name) const { return rows.at(row).at(col(name)); }
};

Csv readCsv(const fs::path& p) {
    Csv c;
    std::istringstream in(slurp(p));
    std::getline(in, c.header);
    std::stringstream h(c.header);
    for (std::string name; std::getline(h, name, ',');) c.columns.push_back(name);
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::stringstream l(line);
        for (std::string v; std::getline(l, v, ',');) row.push_back(std::strtod(v.c_str(), nullptr));
        c.rows.push_back(std::move(row));
    }
    return c;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
}

std::vector<std::string> actuatorColumns(const std::string& a) {
    std::vector<std::string> c;
    for (const char* x : {"s", "s_ref", "e", "u", "P1", "P2", "Ff"}) c.push_back(a + "." + x);
    return c;
}

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

// A successful run of a shipped mechanism scenario into dir/out.
Result runShipped(const std::string& file, const fs::path& dir, const std::string& out, const std::string& sets) {
    return runHydrosim("run " + kMechanisms + file + " --out " + (dir / out).string() + " " + sets, dir);
}

} // namespace

// ---- 1. the boom's static start ----------------------------------------------------------------

// Moment balance about O, m g d cos 30 deg = F r, with r = (e x n)_z from the pins, gives the
// cylinder force F; P1 A1 - P2 A2 = F and P1 + P2 = Ps + Pr (Pr = 0) give
// P1 = (F + Ps A2) / (A1 + A2). The first row is the initial state itself (t = 0, nothing
// integrated yet), so it differs from these only by rounding and the CSV's 10 significant
// digits: 5e-4 Pa at 8 MPa. 0.01 Pa allows that; a wrong arm, sum or area is off by kPa.
// summary.json gives the same F and the mid-stroke length l(30 deg).
TEST(MechanismScenarios, BoomFirstRowIsAtTheHandStaticPressures) {
    const fs::path d = scratch("boom_static");
    const Result r = runShipped("boom_pi.xml", d, "o", "--set simulation.duration=4");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Csv csv = readCsv(d / "o/timeseries.csv");
    ASSERT_GT(csv.rows.size(), 1u);
    EXPECT_EQ(csv.at(0, "t"), 0.0);

    const double F = boom::staticForce(boom::q0);
    const double P1 = (F + kPs * kA2) / (kA1 + kA2), P2 = kPs - P1;
    EXPECT_NEAR(F, 582.2, 0.1); // 40 kg * 9.81 * 0.433 m over a 0.2918 m arm
    EXPECT_NEAR(csv.at(0, "boom.P1"), P1, 0.01);
    EXPECT_NEAR(csv.at(0, "boom.P2"), P2, 0.01);
    EXPECT_NEAR(csv.at(0, "boom.P1") * kA1 - csv.at(0, "boom.P2") * kA2, F, 1e-4);
    EXPECT_NEAR(csv.at(0, "boom.s"), 0.0, 1e-12) << "mid-stroke at the initial pose";
    EXPECT_NEAR(csv.at(0, "boom_joint.q"), boom::q0, 1e-9);

    const nlohmann::json j = readJson(d / "o/summary.json");
    const nlohmann::json& a = j["actuators"]["boom"];
    EXPECT_NEAR(a["static_force_N"].get<double>(), F, 1e-9 * F);
    EXPECT_NEAR(a["mid_length_m"].get<double>(), boom::length(boom::q0), 1e-12);
}

// A sled on a planar joint (its coordinates slide.x, slide.y, slide.angle) held by two cylinders
// whose rod eyes meet at its centre of mass: the static start's forces against the two-force
// balance F_l d_l + F_p d_p = (0, m g) solved here, the first row at the initial pose, and a
// planar joint's angle, which no cylinder turns, staying where it started.
TEST(MechanismScenarios, APlanarSledStartsAtItsStaticForcesAndKeepsItsAngle) {
    const fs::path d = scratch("planar");
    write(d / "sled.urdf", R"(<robot name="sled">
  <link name="world"/>
  <link name="sled">
    <inertial><mass value="20"/><inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/></inertial>
  </link>
  <joint name="slide" type="planar">
    <parent link="world"/>
    <child link="sled"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
)");
    const std::string actuator = "    <plant file=\"" + kModels + "c50_30.xml\"/>\n" +
                                 "    <controller type=\"PI\" Ts=\"0.5 ms\"><law kp=\"500 V/m\" ki=\"5000 V/(m*s)\"/>"
                                 "</controller>\n";
    write(d / "sled.xml",
          "<scenario name=\"sled\">\n"
          "  <mechanism urdf=\"sled.urdf\">\n"
          "    <gravity x=\"0 m/s2\" y=\"-9.81 m/s2\" z=\"0 m/s2\"/>\n"
          "    <initial_pose>\n"
          "      <coordinate name=\"slide.x\" value=\"0.02 m\"/>\n"
          "      <coordinate name=\"slide.y\" value=\"-0.01 m\"/>\n"
          "      <coordinate name=\"slide.angle\" value=\"0.1 rad\"/>\n"
          "    </initial_pose>\n"
          "  </mechanism>\n"
          "  <actuator name=\"lift\">\n" +
              actuator +
              "    <barrel link=\"world\" x=\"0 m\" y=\"-0.6 m\" z=\"0 m\"/>\n"
              "    <rod link=\"sled\" x=\"0 m\" y=\"0 m\" z=\"0 m\"/>\n"
              "  </actuator>\n"
              "  <actuator name=\"push\">\n" +
              actuator +
              "    <barrel link=\"world\" x=\"-0.6 m\" y=\"0 m\" z=\"0 m\"/>\n"
              "    <rod link=\"sled\" x=\"0 m\" y=\"0 m\" z=\"0 m\"/>\n"
              "  </actuator>\n"
              "  <reference>\n"
              "    <coordinate name=\"slide.y\" type=\"atan_sine\" amplitude=\"5 mm\" "
              "frequency=\"6.2832 rad/s\" ramp_time_constant=\"0.2 s\"/>\n"
              "  </reference>\n"
              "  <simulation duration=\"1 s\" integrator=\"rk3\" accuracy=\"1e-3\" "
              "output_interval=\"1 ms\" seed=\"1\"/>\n"
              "</scenario>\n");
    const Result r = runHydrosim("run " + (d / "sled.xml").string() + " --out " + (d / "o").string(), d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Csv csv = readCsv(d / "o/timeseries.csv");
    EXPECT_NEAR(csv.at(0, "slide.x"), 0.02, 1e-12);
    EXPECT_NEAR(csv.at(0, "slide.y"), -0.01, 1e-12);
    EXPECT_NEAR(csv.at(0, "slide.angle"), 0.1, 1e-12);
    // Nothing turns the sled: both forces pass through its centre of mass, on the joint's axis.
    EXPECT_NEAR(csv.at(csv.rows.size() - 1, "slide.angle"), 0.1, 1e-9);
    // The balance at the centre (0.02, -0.01): d_l from (0, -0.6), d_p from (-0.6, 0).
    const double lx = 0.02, ly = 0.59, px = 0.62, py = -0.01, nl = std::hypot(lx, ly), np = std::hypot(px, py);
    const double a = lx / nl, b = px / np, c = ly / nl, e = py / np, mg = 20 * 9.81;
    const double det = a * e - b * c, Fl = (0 * e - b * mg) / det, Fp = (a * mg - c * 0) / det;
    const nlohmann::json j = readJson(d / "o/summary.json");
    EXPECT_NEAR(j["actuators"]["lift"]["static_force_N"].get<double>(), Fl, 1e-9 * mg);
    EXPECT_NEAR(j["actuators"]["push"]["static_force_N"].get<double>(), Fp, 1e-9 * mg);
    EXPECT_NEAR(Fl, 196.3, 0.1); // nearly m g, the lift nearly vertical
}

// ---- 2. the boom's closed-valve frequency --------------------------------------------------------

// With the PI gains at zero the valve stays centred (u = 0, xv = 0, no flow), and with friction
// and internal leakage off (external leakage is 0 in the C50/30) nothing damps the closed
// cylinder: the boom kicked at 1e-3 rad/s (5.6e-6 rad of swing) rings about its static pose.
// Closed chambers are springs k_h = be (A1^2/V1 + A2^2/V2) along the cylinder (mid-stroke:
// V1 = V01 + A1 S/2, V2 = V02 + A2 S/2), seen by the boom as k_h r^2 about O with inertia
// I_O = I_cm + m d^2: omega = sqrt(k_h r^2 / I_O), 177.41 rad/s (28.24 Hz).
// The exact linearisation of I_O q'' = -m g d cos q + F(q) r(q) about the static pose,
// F = F0 - k_h r dq, r = r0 + r' dq, gives the stiffness K = k_h r^2 - m g d sin q0 - F0 r'(q0):
// gravity's -98.1 N m and the preload's (the arm turning with the boom, F0 = 582 N) +68.8 N m,
// r' by central differences of the hand arm, against k_h r^2 = 4.197e5 N m. So the closed form
// holds to half their magnitudes' sum, 2.0e-4 (plus 1e-5 for the measurement), and the exact
// one (3.5e-5 below the closed form) to 1e-6: zero crossings of a 1e-9-accurate integration
// sampled at 2e-5 s over 6.5 periods time the period far better than that (2e-11 here).
TEST(MechanismScenarios, BoomClosedValveRingsAtTheHydraulicStiffnessOverThePivotInertia) {
    MechanismSpec spec =
        loadMechanismScenario(kMechanisms + "boom_pi.xml",
                              {{"actuator[boom].controller.law.kp", "0"}, {"actuator[boom].controller.law.ki", "0"}});
    ASSERT_EQ(spec.actuators.size(), 1u);
    ASSERT_EQ(std::get<PIGains>(spec.actuators[0].controller.composition.law).kp_V_per_m, 0.0);
    ASSERT_EQ(std::get<PIGains>(spec.actuators[0].controller.composition.law).ki_V_per_m_s, 0.0);
    ActuatorParameters& p = spec.actuators[0].plant.actuator;
    ASSERT_EQ(p.externalLeakage_m3_per_s_Pa, 0.0);
    p.friction = FrictionModel::None;
    p.internalLeakage_m3_per_s_Pa = 0;

    MechanismSystem m(spec, {nullptr});
    SimTK::State s = m.makeInitialState();
    m.urdf().setU(s, "boom_joint", 1e-3);
    SimTK::RungeKuttaMersonIntegrator integ(m.system());
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(m.system(), integ);
    ts.initialize(s);
    const double dt = 2e-5, T = 0.25;
    double previous = m.urdf().getU(integ.getState(), "boom_joint"), first = -1, last = -1, peak = 0, lateMax = 0,
           maxCommand = 0;
    int crossings = 0;
    for (int step = 1; step * dt <= T + 1e-12; ++step) {
        ts.stepTo(step * dt);
        const double now = m.urdf().getU(integ.getState(), "boom_joint");
        if ((previous > 0) != (now > 0)) {
            const double t = (step - 1) * dt + dt * previous / (previous - now);
            if (first < 0) first = t;
            last = t;
            ++crossings;
        }
        peak = std::max(peak, std::abs(now));
        if (step * dt > T - 0.05) lateMax = std::max(lateMax, std::abs(now));
        maxCommand = std::max(maxCommand, std::abs(m.actuator(0).getCommand(integ.getState())));
        previous = now;
    }
    ASSERT_GE(crossings, 8);
    EXPECT_EQ(maxCommand, 0.0) << "the valve must stay closed";
    const double measured = M_PI * (crossings - 1) / (last - first); // rad/s: half a period between crossings

    const double V1 = kV0 + kA1 * kStroke / 2, V2 = kV0 + kA2 * kStroke / 2;
    const double kh = kBeta * (kA1 * kA1 / V1 + kA2 * kA2 / V2), r = boom::arm(boom::q0);
    const double Kh = kh * r * r, closedForm = std::sqrt(Kh / boom::IO);
    const double h = 1e-5, rPrime = (boom::arm(boom::q0 + h) - boom::arm(boom::q0 - h)) / (2 * h);
    const double gravity = -boom::m * g * boom::d * std::sin(boom::q0), preload = -boom::staticForce(boom::q0) * rPrime;
    const double corrected = std::sqrt((Kh + gravity + preload) / boom::IO);
    const double bound = 0.5 * (std::abs(gravity) + std::abs(preload)) / Kh;
    EXPECT_LT(bound, 1e-3);
    EXPECT_NEAR(measured, closedForm, (bound + 1e-5) * closedForm)
        << "closed form " << closedForm << " rad/s, corrected " << corrected << ", measured " << measured;
    EXPECT_NEAR(measured, corrected, 1e-6 * corrected) << "closed form " << closedForm << " rad/s";
    // Undamped: the velocity amplitude of the last 50 ms is that of the kick.
    EXPECT_NEAR(lateMax, peak, 0.01 * peak);
    EXPECT_NEAR(peak, 1e-3, 1e-5);
}

// ---- 3. effective masses in summary.json ----------------------------------------------------------

// One actuator on one joint: the boom's u is q', the cylinder's rate r q', so the mass it sees
// along its line is I_O / r^2 (156.6 kg). summary.json holds the double to 17 digits.
TEST(MechanismScenarios, BoomEffectiveMassIsThePivotInertiaOverTheArmSquared) {
    const fs::path d = scratch("boom_meff");
    const Result r = runShipped("boom_pi.xml", d, "o", "--set simulation.duration=4");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = readJson(d / "o/summary.json");
    const double arm = boom::arm(boom::q0), expected = boom::IO / (arm * arm);
    EXPECT_NEAR(expected, 156.6, 0.1);
    EXPECT_NEAR(j["actuators"]["boom"]["effective_mass_kg"].get<double>(), expected, 1e-9 * expected);
    EXPECT_NEAR(j["actuators"]["boom"]["design_mass_kg"].get<double>(), expected, 1e-9 * expected)
        << "no design_mass in the file: the design model takes the effective mass";
}

// Each leg alone: (J_i M^-1 J_i^T)^-1 with J_i = (n_i, r_i x n_i) (translation then rotation,
// Ground's axes, r_i from the centre of mass) and M = diag(300, 300, 300, 12, 12, 24), all at
// home. The same run's output columns (RunObserver's order: t, each leg's seven, then the
// floating joint's x .. yaw) and its first row (home, every stroke 0) are checked as well, and
// static_force_N against m g / (6 n_z) (every leg alike at home), and a later row against the
// hand kinematics of its pose columns and of the reference pose.
TEST(MechanismScenarios, HexapodLegEffectiveMassesColumnsAndFirstRow) {
    const fs::path d = scratch("hexapod");
    const Result r = runShipped("hexapod_pi.xml", d, "o", "--set simulation.duration=2");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = readJson(d / "o/summary.json");
    const Eigen::Vector3d home(0, 0, 0.55);
    const Eigen::Matrix<double, 6, 6> J = hexapod::jacobian(Eigen::Matrix3d::Identity(), home);
    Eigen::Matrix<double, 6, 1> diag;
    diag << 300, 300, 300, 12, 12, 24;
    const Eigen::Matrix<double, 6, 6> Minv = diag.cwiseInverse().asDiagonal();
    for (int i = 0; i < 6; ++i) {
        const std::string name = "leg" + std::to_string(i + 1);
        ASSERT_TRUE(j["actuators"].contains(name)) << name;
        const double expected = 1.0 / (J.row(i) * Minv * J.row(i).transpose())(0, 0);
        EXPECT_NEAR(j["actuators"][name]["effective_mass_kg"].get<double>(), expected, 1e-9 * expected) << name;
        const double nz = J(i, 2), F = 300 * g / (6 * nz);
        EXPECT_NEAR(j["actuators"][name]["static_force_N"].get<double>(), F, 1e-9 * F) << name;
        EXPECT_NEAR(j["actuators"][name]["mid_length_m"].get<double>(),
                    hexapod::legLength(Eigen::Matrix3d::Identity(), home, i), 1e-12)
            << name;
    }

    const Csv csv = readCsv(d / "o/timeseries.csv");
    std::vector<std::string> expected{"t"};
    for (int i = 1; i <= 6; ++i)
        for (const std::string& c : actuatorColumns("leg" + std::to_string(i))) expected.push_back(c);
    for (const char* c : {"x", "y", "z", "roll", "pitch", "yaw"})
        expected.push_back(std::string("platform_joint.") + c);
    EXPECT_EQ(csv.header, joined(expected));
    ASSERT_EQ(csv.rows.size(), 2000u) << "one row per 1 ms over 2 s, t = 0 .. 1.999";
    const double pose0[6] = {0, 0, 0.55, 0, 0, 0};
    const char* axes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(csv.at(0, std::string("platform_joint.") + axes[k]), pose0[k], 1e-12) << axes[k];
    for (int i = 1; i <= 6; ++i) EXPECT_NEAR(csv.at(0, "leg" + std::to_string(i) + ".s"), 0.0, 1e-12) << i;

    // A later row (t = 1.5 s): each leg's s is |p + R P_i - B_i| - l_mid from the row's own pose
    // columns (R from roll, pitch, yaw as URDF's Rz Ry Rx), and s_ref that of the reference pose,
    // z = 0.55 m + 20 mm f(t), roll = 2 deg f(t), f = atan(sin wt)(1 - e^(-t/tau))/(pi/4). The
    // CSV's 10 digits: 1e-9 m.
    const std::size_t k = 1500;
    const double t = csv.at(k, "t");
    EXPECT_NEAR(t, 1.5, 1e-12);
    double pose[6];
    for (int c = 0; c < 6; ++c) pose[c] = csv.at(k, std::string("platform_joint.") + axes[c]);
    EXPECT_GT(std::abs(pose[3]), 0.5 * kDeg) << "the platform has rolled";
    const Eigen::Matrix3d R = hexapod::rpy(pose[3], pose[4], pose[5]);
    const Eigen::Vector3d p(pose[0], pose[1], pose[2]);
    const double f = std::atan(std::sin(3.14159 * t)) * (1 - std::exp(-t / 0.5)) / (M_PI / 4);
    const Eigen::Matrix3d Rref = hexapod::rpy(2 * kDeg * f, 0, 0);
    const Eigen::Vector3d pref(0, 0, 0.55 + 0.020 * f);
    for (int i = 0; i < 6; ++i) {
        const std::string leg = "leg" + std::to_string(i + 1);
        const double lmid = hexapod::legLength(Eigen::Matrix3d::Identity(), home, i);
        EXPECT_NEAR(csv.at(k, leg + ".s"), hexapod::legLength(R, p, i) - lmid, 1e-9) << leg;
        EXPECT_NEAR(csv.at(k, leg + ".s_ref"), hexapod::legLength(Rref, pref, i) - lmid, 1e-9) << leg;
    }
}

// ---- 4. hexapod statics at a tilted initial pose -------------------------------------------------

// initial_pose roll 3 deg, pitch -2 deg, yaw 4 deg, x 10 mm, z 0.56 m: the loader's mid-stroke
// lengths are the legs at that pose, |p + R P_i - B_i| with URDF's R = Rz Ry Rx (a body-fixed
// order instead would be off by about 1e-4 m), and MechanismSystem's static forces solve the
// wrench balance J^T F = W, W = (0, 0, m g, 0, 0, 0) at the centre of mass (gravity's force, no
// moment about it), here with Eigen. Both sides are exact up to rounding: 1e-7 m g covers the
// conditioning of J (as test_static_forces).
TEST(MechanismScenarios, HexapodStaticLegForcesAtATiltedInitialPoseSolveTheWrenchBalance) {
    const std::string poseLines =
        "      <coordinate name=\"platform_joint.x\" value=\"10 mm\"/>\n"
        "      <coordinate name=\"platform_joint.z\" value=\"0.56 m\"/>\n"
        "      <coordinate name=\"platform_joint.roll\" value=\"3 deg\"/>\n"
        "      <coordinate name=\"platform_joint.pitch\" value=\"-2 deg\"/>\n"
        "      <coordinate name=\"platform_joint.yaw\" value=\"4 deg\"/>\n";
    const MechanismSpec spec = parseMechanismScenario(hexapod::scenario(poseLines), "inline/tilted.xml");
    ASSERT_EQ(spec.actuators.size(), 6u);
    const Eigen::Matrix3d R = hexapod::rpy(3 * kDeg, -2 * kDeg, 4 * kDeg);
    const Eigen::Vector3d p(0.010, 0, 0.56);
    for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(spec.actuators[std::size_t(i)].midLength_m, hexapod::legLength(R, p, i), 1e-12) << "leg " << i + 1;

    MechanismSystem m(spec, std::vector<std::shared_ptr<SampleSink>>(6));
    const Eigen::Matrix<double, 6, 6> J = hexapod::jacobian(R, p);
    Eigen::Matrix<double, 6, 1> W;
    W << 0, 0, 300 * g, 0, 0, 0;
    const Eigen::Matrix<double, 6, 1> F = J.transpose().fullPivLu().solve(W);
    double spread = 0;
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(m.staticForce_N(std::size_t(i)), F(i), 1e-7 * 300 * g) << "leg " << i + 1;
        spread = std::max(spread, std::abs(F(i) - F(0)));
    }
    EXPECT_GT(spread, 10.0) << "the tilt shares the weight unevenly, so the pose matters";
    // The initial state carries them as chamber pressures: (P1 - P2) A = F for the double rod.
    SimTK::State s = m.makeInitialState();
    m.system().realize(s, SimTK::Stage::Velocity); // the actuators' readouts need it
    for (int i = 0; i < 6; ++i) {
        const HydraulicActuator& a = m.actuator(std::size_t(i));
        EXPECT_NEAR((a.getP1(s) - a.getP2(s)) * 904.78e-6, F(i), 1e-6 * 300 * g) << "leg " << i + 1;
        EXPECT_NEAR(a.getP1(s) + a.getP2(s), 10e6, 1e-6) << "leg " << i + 1;
    }
}

// ---- 5. outputs ------------------------------------------------------------------------------------

// The excavator run twice: the header exactly, summary.json's per-actuator indexes and the worst
// as their maximum, the first row (strokes 0, joints at 30, -100, -60 deg), a later row's strokes
// and stroke references against the hand kinematics of its joint columns and of the reference
// q0 + A atan(sin wt)(1 - e^(-t/tau))/(pi/4), byte-identical timeseries.csv, and the pictures.
// The CSV's 10 digits bound the row checks: 1e-10 rad in q moves l by < 1e-10 m, so 1e-9 m.
TEST(MechanismScenarios, ExcavatorOutputsColumnsSummaryRowsAndDeterminism) {
    const fs::path d = scratch("excavator");
    const Result a = runShipped("excavator_pi.xml", d, "a", "--set simulation.duration=4");
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const Result b = runShipped("excavator_pi.xml", d, "b", "--set simulation.duration=4");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const std::string csvA = slurp(d / "a/timeseries.csv");
    EXPECT_EQ(csvA, slurp(d / "b/timeseries.csv")) << "the same run must give the same bytes";

    const Csv csv = readCsv(d / "a/timeseries.csv");
    std::vector<std::string> expected{"t"};
    for (const char* act : {"boom", "stick", "bucket"})
        for (const std::string& c : actuatorColumns(act)) expected.push_back(c);
    for (const char* jn : {"boom_joint.q", "stick_joint.q", "bucket_joint.q"}) expected.push_back(jn);
    EXPECT_EQ(csv.header,
              "t,boom.s,boom.s_ref,boom.e,boom.u,boom.P1,boom.P2,boom.Ff,stick.s,stick.s_ref,stick.e,stick.u,stick.P1,"
              "stick.P2,stick.Ff,bucket.s,bucket.s_ref,bucket.e,bucket.u,bucket.P1,bucket.P2,bucket.Ff,boom_joint.q,"
              "stick_joint.q,bucket_joint.q");
    EXPECT_EQ(csv.header, joined(expected));
    ASSERT_EQ(csv.rows.size(), 4000u);
    for (const auto& row : csv.rows) ASSERT_EQ(row.size(), expected.size());

    // The first row: the initial pose at mid-stroke, the reference still at it.
    const char* names[3] = {"boom", "stick", "bucket"};
    const char* joints[3] = {"boom_joint.q", "stick_joint.q", "bucket_joint.q"};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(csv.at(0, std::string(names[i]) + ".s"), 0.0, 1e-12) << names[i];
        EXPECT_NEAR(csv.at(0, std::string(names[i]) + ".s_ref"), 0.0, 1e-12) << names[i];
        EXPECT_NEAR(csv.at(0, joints[i]), excavator::q0[i], 1e-9) << joints[i];
    }

    // A later row (t = 2.5 s): s = l(q) - l(q0) from its own joint columns, s_ref from the
    // reference's joint angles, e = s - s_ref.
    const std::size_t k = 2500;
    const double t = csv.at(k, "t");
    EXPECT_NEAR(t, 2.5, 1e-12);
    const std::array<double, 3> l0 = excavator::lengths(excavator::q0);
    double q[3], qref[3];
    const double amplitude[3] = {10 * kDeg, -10 * kDeg, -10 * kDeg}, w = 1.5708, tau = 0.5;
    for (int i = 0; i < 3; ++i) {
        q[i] = csv.at(k, joints[i]);
        qref[i] = excavator::q0[i] + amplitude[i] * std::atan(std::sin(w * t)) * (1 - std::exp(-t / tau)) / (M_PI / 4);
    }
    const std::array<double, 3> l = excavator::lengths(q), lref = excavator::lengths(qref);
    for (int i = 0; i < 3; ++i) {
        const std::string n = names[i];
        EXPECT_NEAR(csv.at(k, n + ".s"), l[std::size_t(i)] - l0[std::size_t(i)], 1e-9) << n;
        EXPECT_NEAR(csv.at(k, n + ".s_ref"), lref[std::size_t(i)] - l0[std::size_t(i)], 1e-9) << n;
        EXPECT_GT(std::abs(csv.at(k, n + ".s_ref")), 1e-3) << n << ": the reference has moved";
        EXPECT_NEAR(csv.at(k, n + ".e"), csv.at(k, n + ".s") - csv.at(k, n + ".s_ref"), 1e-9) << n;
    }

    // summary.json: per actuator the indexes, and the worst their maximum.
    const nlohmann::json j = readJson(d / "a/summary.json");
    ASSERT_TRUE(j.contains("actuators") && j.contains("worst"));
    EXPECT_EQ(j["actuators"].size(), 3u);
    for (const char* key : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"}) {
        double worst = -1;
        for (const char* n : names) {
            ASSERT_TRUE(j["actuators"][n].contains(key)) << n << " " << key;
            const double v = j["actuators"][n][key].get<double>();
            EXPECT_TRUE(std::isfinite(v) && v >= 0) << n << " " << key;
            worst = std::max(worst, v);
        }
        ASSERT_TRUE(j["worst"].contains(key)) << key;
        EXPECT_EQ(j["worst"][key].get<double>(), worst) << key;
    }
    // Me and mu over summary.json's window from the CSV's boom.e: its 1 ms rows are every other
    // 0.5 ms sample, so max |e| can only be below the samples' Me (and within 5 %: |e| changes
    // little in 0.5 ms), and their mean within 1 % of mu (the trapezoidal mean of the samples).
    const double w0 = j["index_window_s"][0].get<double>(), w1 = j["index_window_s"][1].get<double>();
    // The window ends at the last 0.5 ms sample, 3.9995 s, and reaches back one period 2 pi / w =
    // 3.99999 s, to before t = 0: it starts at the first sample.
    EXPECT_NEAR(w1, 4.0 - 0.5e-3, 1e-9);
    EXPECT_EQ(w0, 0.0);
    double maxE = 0, sumE = 0;
    int count = 0;
    for (const auto& row : csv.rows)
        if (row[0] >= w0 - 1e-9 && row[0] <= w1 + 1e-9) {
            const double e = std::abs(row[csv.col("boom.e")]);
            maxE = std::max(maxE, e);
            sumE += e;
            ++count;
        }
    ASSERT_GT(count, 3000);
    const double Me = j["actuators"]["boom"]["Me_mm"].get<double>() * 1e-3,
                 mu = j["actuators"]["boom"]["mu_mm"].get<double>() * 1e-3;
    EXPECT_GE(Me, maxE * (1 - 1e-9));
    EXPECT_LE(Me, 1.05 * maxE);
    EXPECT_NEAR(mu, sumE / count, 0.01 * mu);

    // The pictures.
    const std::string gif = slurp(d / "a/animation.gif"), png = slurp(d / "a/pose.png");
    EXPECT_EQ(gif.substr(0, 6), "GIF89a");
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// ---- 6. bad input ----------------------------------------------------------------------------------

namespace {

// The excavator with all three cylinders from models/c50_30.xml, by absolute paths; each line's
// number is its index + 1 below.
std::vector<std::string> badBase() {
    const std::string plant = "    <plant file=\"" + kModels + "c50_30.xml\"/>";
    const std::string controller =
        "    <controller type=\"PI\" Ts=\"0.5 ms\"><law kp=\"500 V/m\" ki=\"20000 V/(m*s)\"/></controller>";
    return {
        "<scenario name=\"bad\">", // 1
        "  <mechanism urdf=\"" + kMechanisms + "excavator.urdf\">", // 2
        "    <gravity x=\"0 m/s2\" y=\"-9.81 m/s2\" z=\"0 m/s2\"/>", // 3
        "    <initial_pose>", // 4
        "      <coordinate name=\"boom_joint\" value=\"30 deg\"/>", // 5
        "      <coordinate name=\"stick_joint\" value=\"-100 deg\"/>", // 6
        "      <coordinate name=\"bucket_joint\" value=\"-60 deg\"/>", // 7
        "    </initial_pose>", // 8
        "  </mechanism>", // 9
        "  <actuator name=\"boom\">", // 10
        plant, // 11
        "    <barrel link=\"world\" x=\"0.15 m\" y=\"-0.30 m\" z=\"0 m\"/>", // 12
        "    <rod link=\"boom\" x=\"0.50 m\" y=\"-0.08 m\" z=\"0 m\"/>", // 13
        controller, // 14
        "  </actuator>", // 15
        "  <actuator name=\"stick\">", // 16
        plant, // 17
        "    <barrel link=\"boom\" x=\"0.45 m\" y=\"0.10 m\" z=\"0 m\"/>", // 18
        "    <rod link=\"stick\" x=\"-0.15 m\" y=\"0.10 m\" z=\"0 m\"/>", // 19
        controller, // 20
        "  </actuator>", // 21
        "  <actuator name=\"bucket\">", // 22
        plant, // 23
        "    <barrel link=\"stick\" x=\"0.15 m\" y=\"0.07 m\" z=\"0 m\"/>", // 24
        "    <rod link=\"bucket\" x=\"-0.06 m\" y=\"0.06 m\" z=\"0 m\"/>", // 25
        controller, // 26
        "  </actuator>", // 27
        "  <reference>", // 28
        "    <coordinate name=\"boom_joint\" type=\"atan_sine\" amplitude=\"10 deg\" frequency=\"1.5708 rad/s\" "
        "ramp_time_constant=\"0.5 s\"/>", // 29
        "    <coordinate name=\"stick_joint\" type=\"atan_sine\" amplitude=\"-10 deg\" frequency=\"1.5708 rad/s\" "
        "ramp_time_constant=\"0.5 s\"/>", // 30
        "  </reference>", // 31
        "  <simulation duration=\"4 s\" integrator=\"rk3\" accuracy=\"1e-3\" output_interval=\"1 ms\" seed=\"1\"/>", // 32
        "</scenario>", // 33
    };
}

std::string text(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

// Line n (from 1) replaced.
std::string with(int n, const std::string& line) {
    std::vector<std::string> lines = badBase();
    lines.at(std::size_t(n - 1)) = line;
    return text(lines);
}

// The base without the bucket's <actuator> (lines 22-27) and the bucket's reference.
std::vector<std::string> withoutTheBucketCylinder() {
    std::vector<std::string> lines = badBase();
    lines.erase(lines.begin() + 21, lines.begin() + 27);
    lines.erase(std::remove_if(lines.begin(), lines.end(),
                               [](const std::string& l) {
                                   return l.find("bucket_joint") != std::string::npos &&
                                          l.find("type=") != std::string::npos;
                               }),
                lines.end());
    return lines;
}

struct BadRun {
    fs::path dir, file;
    Result result;
};

// Writes the scenario into a fresh folder as bad.xml and runs it; expects exit code 2, one line
// on stderr, "hydrosim: error: " then the message, and nothing written.
BadRun runBad(const std::string& name, const std::string& scenario, const std::string& sets = "") {
    BadRun b;
    b.dir = scratch("bad_" + name);
    b.file = b.dir / "bad.xml";
    write(b.file, scenario);
    b.result = runHydrosim("run " + b.file.string() + " --out " + (b.dir / "o").string() + " " + sets, b.dir);
    EXPECT_EQ(b.result.exitCode, 2) << b.result.err;
    EXPECT_EQ(std::count(b.result.err.begin(), b.result.err.end(), '\n'), 1) << b.result.err;
    EXPECT_EQ(b.result.err.rfind("hydrosim: error: ", 0), 0u) << b.result.err;
    EXPECT_FALSE(fs::exists(b.dir / "o/timeseries.csv"));
    EXPECT_FALSE(fs::exists(b.dir / "o/summary.json"));
    return b;
}

// The message without "hydrosim: error: " and the newline.
std::string messageOf(const BadRun& b) {
    const std::string prefix = "hydrosim: error: ";
    std::string m = b.result.err.rfind(prefix, 0) == 0 ? b.result.err.substr(prefix.size()) : b.result.err;
    if (!m.empty() && m.back() == '\n') m.pop_back();
    return m;
}

std::string at(const BadRun& b, int line) { return b.file.string() + ":" + std::to_string(line); }

} // namespace

// The base the variants change is good: it loads and builds (its reference within every stroke).
// A model-based controller per actuator: the excavator under ESOC, each on the single-rod design
// model with its actuator's effective mass, against the same arm under PI. ESOC's feedforward of
// the reference's derivatives removes the lag a PI must leave (measured: worst Me 0.054 mm
// against 0.328 mm, the boom's 0.009 against 0.328); the assertion keeps a factor 2 of margin on
// each ratio. The design masses are the effective masses of the summary, and every index is finite.
TEST(MechanismScenarios, EsocOnEveryActuatorOfTheExcavatorTracksFarBetterThanPI) {
    const MechanismRunResult pi = runMechanism(loadMechanismScenario(kMechanisms + "excavator_pi.xml"));
    const MechanismRunResult esoc = runMechanism(loadMechanismScenario(kMechanisms + "excavator_esoc.xml"));
    ASSERT_EQ(esoc.actuators.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const ActuatorRunResult &e = esoc.actuators[i], &p = pi.actuators[i];
        EXPECT_EQ(e.designMass_kg, e.effectiveMass_kg) << e.name;
        EXPECT_LT(e.indexes.Me_m, 0.5 * p.indexes.Me_m) << e.name;
        EXPECT_LT(e.indexes.mu_m, 0.5 * p.indexes.mu_m) << e.name;
        EXPECT_EQ(e.indexes.saturatedFraction, 0.0) << e.name;
    }
    EXPECT_LT(esoc.worst.Me_m, 0.3 * pi.worst.Me_m);
    EXPECT_LT(esoc.actuators[0].indexes.Me_m, 0.1 * pi.actuators[0].indexes.Me_m);
}

TEST(MechanismScenarioErrors, TheBaseScenarioIsGood) {
    const MechanismSpec spec = parseMechanismScenario(text(badBase()), "inline/bad.xml");
    ASSERT_EQ(spec.actuators.size(), 3u);
    EXPECT_NO_THROW({ MechanismSystem m(spec, std::vector<std::shared_ptr<SampleSink>>(3)); });
}

TEST(MechanismScenarioErrors, AnUnknownBarrelLinkListsTheUrdfsLinks) {
    const BadRun b = runBad("link", with(12, "    <barrel link=\"chassis\" x=\"0.15 m\" y=\"-0.30 m\" z=\"0 m\"/>"));
    EXPECT_EQ(messageOf(b), at(b, 12) + ": <barrel> attribute 'link': expected one of the links of " + kMechanisms +
                                "excavator.urdf: 'world', 'boom', 'stick', 'bucket', got 'chassis'");
}

TEST(MechanismScenarioErrors, AnUnknownReferenceCoordinateListsTheMechanismsCoordinates) {
    const BadRun b =
        runBad("coordinate", with(30,
                                  "    <coordinate name=\"elbow_joint\" type=\"atan_sine\" amplitude=\"-10 deg\" "
                                  "frequency=\"1.5708 rad/s\" ramp_time_constant=\"0.5 s\"/>"));
    EXPECT_EQ(messageOf(b), at(b, 30) +
                                ": <coordinate> attribute 'name': expected one of the mechanism's coordinates "
                                "'boom_joint', 'stick_joint', 'bucket_joint', got 'elbow_joint'");
}

TEST(MechanismScenarioErrors, TwoActuatorsOfOneNameNameBoth) {
    const BadRun b = runBad("same_name", with(16, "  <actuator name=\"boom\">"));
    EXPECT_EQ(messageOf(b),
              at(b, 16) + ": <actuator> attribute 'name': expected a name no other <actuator> has ('boom' is at " +
                  at(b, 10) + "), got 'boom'");
}

TEST(MechanismScenarioErrors, ASecondControllerInOneActuatorIsADuplicateElement) {
    std::vector<std::string> lines = badBase();
    lines.insert(lines.begin() + 20,
                 "    <controller type=\"PI\" Ts=\"0.5 ms\"><law kp=\"1 V/m\" ki=\"0 V/(m*s)\"/></controller>");
    const BadRun b = runBad("two_controllers", text(lines)); // the second is line 21, the first line 20
    EXPECT_EQ(messageOf(b),
              at(b, 21) + ": duplicate element <controller> in <actuator> (the first is at " + at(b, 20) + ")");
}

TEST(MechanismScenarioErrors, ControllersWithDifferentSamplePeriodsNameBothTs) {
    const BadRun b = runBad(
        "ts",
        with(26, "    <controller type=\"PI\" Ts=\"1 ms\"><law kp=\"500 V/m\" ki=\"20000 V/(m*s)\"/></controller>"));
    const std::string m = messageOf(b);
    EXPECT_EQ(
        m.rfind(at(b, 26) +
                    ": <controller> attribute 'Ts': expected the Ts of the first actuator's controller, 0.0005 s: a "
                    "mechanism's controllers sample together (",
                0),
        0u)
        << m;
    EXPECT_NE(m.find("<controller> attribute 'Ts' at " + at(b, 14) + " is '0.5 ms'"), std::string::npos) << m;
    EXPECT_EQ(m.substr(m.size() - std::string("got '1 ms'").size()), "got '1 ms'") << m;
}

// 60 deg on the boom's joint asks its cylinder for some 0.3 m of its +-100 mm. The message names
// the actuator, its line, the <reference>'s line, and the first instant (of the run's output
// intervals, 1 ms) where the hand kinematics leave the stroke, with the stroke asked for there.
TEST(MechanismScenarioErrors, AReferenceThatLeavesAStrokeNamesTheActuatorAndWhen) {
    const BadRun b =
        runBad("stroke", with(29,
                              "    <coordinate name=\"boom_joint\" type=\"atan_sine\" amplitude=\"60 deg\" "
                              "frequency=\"1.5708 rad/s\" ramp_time_constant=\"0.5 s\"/>"));
    const double l0 = boom::length(boom::q0);
    int k = 0;
    double s = 0;
    for (; k <= 4000; ++k) {
        const double t = k * 1e-3;
        s = boom::length(boom::q0 +
                         60 * kDeg * std::atan(std::sin(1.5708 * t)) * (1 - std::exp(-t / 0.5)) / (M_PI / 4)) -
            l0;
        if (std::abs(s) >= 0.1) break;
    }
    ASSERT_LE(k, 4000);
    char tail[96];
    std::snprintf(tail, sizeof tail, "got s = %.4g mm at t = %.4g s", s * 1e3, k * 1e-3);
    EXPECT_EQ(messageOf(b), at(b, 28) + ": <reference>: expected a motion that keeps actuator 'boom' (" + at(b, 10) +
                                ") within its stroke +-100 mm, " + tail);
}

TEST(MechanismScenarioErrors, AMissingUrdfFileIsNamedWithTheAttribute) {
    const BadRun b = runBad("urdf", with(2, "  <mechanism urdf=\"nosuch.urdf\">"));
    const std::string m = messageOf(b);
    const std::string resolved = (b.dir / "nosuch.urdf").string();
    EXPECT_EQ(
        m.rfind(at(b, 2) + ": <mechanism> attribute 'urdf': expected a readable URDF file (" + resolved + ": ", 0), 0u)
        << m;
    EXPECT_EQ(m.substr(m.size() - std::string("), got 'nosuch.urdf'").size()), "), got 'nosuch.urdf'") << m;
}

// mid_length 0.45 m against the boom cylinder's 0.5792 m at 30 deg: s = +129.2 mm, beyond +-100 mm.
TEST(MechanismScenarioErrors, AMidLengthThatPutsTheInitialPoseOutsideTheStroke) {
    const BadRun b = runBad("mid_length", with(10, "  <actuator name=\"boom\" mid_length=\"0.45 m\">"));
    char got[64];
    std::snprintf(got, sizeof got, "got s = %.4g mm there", (boom::length(boom::q0) - 0.45) * 1e3);
    EXPECT_EQ(messageOf(b), at(b, 10) +
                                ": <actuator> attribute 'mid_length': expected a mid-stroke length that puts the "
                                "initial pose within the stroke +-100 mm of actuator 'boom', " +
                                got);
}

// Without the bucket's cylinder nothing holds the bucket: the message names its joint, the unit
// and the torque gravity leaves there, m g times the centre of mass's horizontal offset (the 10 kg,
// 0.3 m bucket of docs/design/mechanisms.md at 30 - 100 - 60 = -130 deg from Ground's x), and the
// remedies.
TEST(MechanismScenarioErrors, AJointNoActuatorHoldsIsNamedWithItsLoad) {
    std::vector<std::string> lines = withoutTheBucketCylinder();
    const BadRun b = runBad("unheld", text(lines));
    const double xCom = 0.15 * std::cos(-130 * M_PI / 180), torque = -10 * 9.81 * xCom; // about +9.46 N m
    char value[32];
    std::snprintf(value, sizeof value, "%.4g", torque);
    const std::string m = messageOf(b);
    EXPECT_EQ(m.rfind(b.file.string() + ": the actuators cannot hold the mechanism at rest at its initial pose", 0), 0u)
        << m;
    EXPECT_NE(m.find("leave " + std::string(value) + " N*m at joint 'bucket_joint' unbalanced ("), std::string::npos)
        << m;
    EXPECT_EQ(m.find("boom_joint"), std::string::npos) << "the held joints are not named: " << m;
    EXPECT_NE(m.find("add an <actuator> whose length changes with those coordinates"), std::string::npos) << m;
}

// Pins closer at mid-stroke than half the stroke: bad input with file and line (it was exit 1,
// from the force element's constructor).
TEST(MechanismScenarioErrors, AMidLengthWithinHalfTheStrokeIsBadInput) {
    const BadRun b = runBad("short", with(10, "  <actuator name=\"boom\" mid_length=\"0.08 m\">"));
    EXPECT_EQ(messageOf(b), at(b, 10) +
                                ": <actuator> attribute 'mid_length': expected a mid-stroke length > half the stroke "
                                "of actuator 'boom': its barrel pin and rod eye are 80 mm apart at mid-stroke, not "
                                "more than half its stroke, 100 mm");
}

// A lock holds a joint at its initial value: the excavator without its bucket cylinder, the
// bucket locked, runs; the bucket's angle stays at -60 deg to the last digit, and the boom's and
// the stick's static forces are the full excavator's (the bucket cylinder's length depends on the
// bucket's angle alone, so its force enters no other coordinate's balance). A reference on a
// locked joint is bad input.
TEST(MechanismScenarios, ALockedJointHoldsItsInitialValue) {
    std::vector<std::string> lines = withoutTheBucketCylinder();
    lines.insert(lines.begin() + 8, "    <lock joint=\"bucket_joint\"/>"); // after </initial_pose>
    const fs::path d = scratch("lock");
    write(d / "locked.xml", text(lines));
    write(d / "full.xml", text(badBase()));
    const Result locked = runHydrosim("run " + (d / "locked.xml").string() + " --out " + (d / "l").string(), d);
    ASSERT_EQ(locked.exitCode, 0) << locked.err;
    const Result full = runHydrosim("run " + (d / "full.xml").string() + " --out " + (d / "f").string(), d);
    ASSERT_EQ(full.exitCode, 0) << full.err;
    const Csv csv = readCsv(d / "l/timeseries.csv");
    for (std::size_t r = 0; r < csv.rows.size(); r += 500)
        EXPECT_EQ(csv.at(r, "bucket_joint.q"), csv.at(0, "bucket_joint.q")) << "row " << r;
    EXPECT_NEAR(csv.at(0, "bucket_joint.q"), -60 * M_PI / 180, 1e-9);
    const nlohmann::json l = readJson(d / "l/summary.json"), f = readJson(d / "f/summary.json");
    for (const char* a : {"boom", "stick"})
        EXPECT_NEAR(l["actuators"][a]["static_force_N"].get<double>(),
                    f["actuators"][a]["static_force_N"].get<double>(),
                    1e-9 * std::abs(f["actuators"][a]["static_force_N"].get<double>()))
            << a;

    std::vector<std::string> referenced = lines;
    referenced.insert(referenced.end() - 3,
                      "    <coordinate name=\"bucket_joint\" type=\"constant\" amplitude=\"1 deg\"/>");
    const BadRun b = runBad("lock_reference", text(referenced));
    EXPECT_NE(messageOf(b).find("expected a coordinate no <lock> holds ('bucket_joint' is locked at its initial value"),
              std::string::npos)
        << messageOf(b);
}

// A boom cylinder whose line passes 2 mm from the boom's pivot (its rod eye at 30 deg is at
// (0.473, 0.181) m; the barrel on the far side of the pivot, just off that line): holding the arm
// would take a force of hundreds of kN, beyond the C50/30's 31 kN at 16 MPa. Bad input, before the
// run; it ran into exit 3 at 1e15 MPa.
TEST(MechanismScenarioErrors, AMomentArmNearZeroIsAPoseTheCylinderCannotHold) {
    const BadRun b = runBad("arm", with(12, "    <barrel link=\"world\" x=\"-0.5605 m\" y=\"-0.2122 m\" z=\"0 m\"/>"));
    const std::string m = messageOf(b);
    EXPECT_NE(m.find(":10: actuator 'boom' would need "), std::string::npos) << m;
    EXPECT_NE(m.find("beyond what its cylinder gives at Ps (-2.011e+04 to 3.142e+04 N)"), std::string::npos) << m;
}

namespace {

// boom_pi.xml with n copies of its one actuator (a0, a1, ...), its relative files made absolute,
// without its <expect>: a mechanism too large to run in a test's time.
fs::path manyBooms(const fs::path& d, int n) {
    std::string boom = slurp(kMechanisms + "boom_pi.xml");
    for (const char* rel : {"urdf=\"boom.urdf\"", "file=\"../models/"}) {
        const std::string r = rel;
        const std::string abs = r.substr(0, r.find('"') + 1) + (r[0] == 'u' ? kMechanisms + "boom.urdf\"" : kModels);
        for (std::size_t at; (at = boom.find(r)) != std::string::npos;) boom.replace(at, r.size(), abs);
    }
    const std::size_t e = boom.find("<expect"), ee = boom.find("</expect>");
    boom.erase(e, ee + 9 - e);
    const std::size_t a = boom.find("<actuator name=\"boom\""), b = boom.find("</actuator>", a) + 11;
    const std::string one = boom.substr(a, b - a);
    std::string many;
    for (int i = 0; i < n; ++i) {
        std::string x = one;
        x.replace(x.find("name=\"boom\""), 11, "name=\"a" + std::to_string(i) + "\"");
        many += x + "\n";
    }
    boom.replace(a, b - a, many);
    write(d / "many.xml", boom);
    return d / "many.xml";
}

// No staging folder (.o.tmpPID) beside the output folder o, and no o.
void expectNothingLeft(const fs::path& d) {
    for (const auto& entry : fs::directory_iterator(d))
        EXPECT_EQ(entry.path().filename().string().find(".o."), std::string::npos) << entry.path();
    EXPECT_FALSE(fs::exists(d / "o"));
}

} // namespace

// A run whose recorders alone would not fit what the process may allocate is refused before it
// starts, naming the count, and leaves nothing: 20,000 boom cylinders keep 8007 samples of 32 B
// each for the index window (5.1 GB) under a 4 GB address-space limit. It died in the allocator
// (exit 134, nothing said, its staging folder left). AddressSanitizer's shadow memory cannot run
// under such a limit at all.
TEST(MechanismScenarioErrors, ARunTooLargeForTheMemoryLimitIsRefusedBeforeItStarts) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer does not run under ulimit -v";
#endif
    const fs::path d = scratch("memory");
    const fs::path many = manyBooms(d, 20000);
    const Result r = runHydrosim("run " + many.string() + " --out " + (d / "o").string(), d, "ulimit -v 4000000;");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("the run would reserve 5.12 GB for the actuators' recorders of the index window (20000 of "
                         "256 kB each)"),
              std::string::npos)
        << r.err;
    expectNothingLeft(d);
}

// --max-wall bounds the whole process, set-up included: 20,000 boom cylinders take longer than 2 s
// to load and build (they ran on for 150 s with --max-wall 20, stuck in the set-up), and the
// watchdog ends them at the limit and its grace (0.5 s): exit 3, one line, nothing left. The
// bound is on this test's own clock around the whole command, so a slow machine's start-up (the
// shell, the loader) counts against it as well: 3 s, as the issue asks.
TEST(MechanismScenarioErrors, MaxWallEndsARunStuckInItsSetUp) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    GTEST_SKIP() << "a sanitizer's own slowness would stretch the set-up's first seconds";
#endif
    const fs::path d = scratch("max_wall_setup");
    const fs::path many = manyBooms(d, 20000);
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = runHydrosim("run " + many.string() + " --out " + (d / "o").string() + " --max-wall 2", d);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("of wall time (--max-wall 2 s)"), std::string::npos) << r.err;
    EXPECT_LT(wall, 3.0);
    expectNothingLeft(d);
}

TEST(MechanismScenarioErrors, ANegativeDesignMassIsOutOfRange) {
    const BadRun b = runBad("design_mass", with(10, "  <actuator name=\"boom\" design_mass=\"-1 kg\">"));
    EXPECT_EQ(messageOf(b), at(b, 10) + ": <actuator> attribute 'design_mass': expected a mass > 0 kg, got '-1 kg'");
}

TEST(MechanismScenarioErrors, AnExternalLoadOnAnActuatorsPlantIsRefused) {
    const BadRun b =
        runBad("external_load",
               with(11,
                    "    <plant><cylinder model=\"two_chamber\" type=\"single_rod\" bore=\"50 mm\" rod=\"30 mm\" "
                    "stroke=\"200 mm\" dead_volume_cap=\"5e-5 m3\" dead_volume_rod=\"5e-5 m3\"/>"
                    "<supply Ps=\"16 MPa\" Pr=\"0 Pa\"/><external_load type=\"constant\" force=\"100 N\"/></plant>"));
    EXPECT_EQ(messageOf(b), at(b, 11) +
                                ": <external_load> attribute 'type': expected 'none' in a mechanism, whose loads are "
                                "its bodies and gravity, got 'constant'");
}

TEST(MechanismScenarioErrors, AnOverrideOfAMissingActuatorNamesIt) {
    const BadRun b = runBad("override", text(badBase()), "--set 'actuator[nosuch].controller.law.kp=1'");
    EXPECT_EQ(messageOf(b), "--set actuator[nosuch].controller.law.kp=1: no <actuator name=\"nosuch\"> in <scenario>");
}

// An override that matches several elements is refused naming them (it changed the first alone);
// and a long one is shown shortened in the message, not echoed whole.
TEST(MechanismScenarioErrors, AnAmbiguousOverrideNamesTheCandidatesAndALongOneIsShortened) {
    const BadRun b = runBad("ambiguous", text(badBase()), "--set 'actuator.controller.law.kp=600'");
    EXPECT_EQ(messageOf(b),
              "--set actuator.controller.law.kp=600: <scenario> has 3 <actuator> elements (boom, stick, "
              "bucket): address one by its name, actuator[NAME]");
    const BadRun r = runBad("ambiguous_ref", text(badBase()), "--set 'reference.coordinate.amplitude=1'");
    EXPECT_NE(messageOf(r).find("<reference> has 2 <coordinate> elements (boom_joint, stick_joint)"), std::string::npos)
        << messageOf(r);
    const BadRun l =
        runBad("long", text(badBase()), "--set 'actuator[boom].controller.law.kp=" + std::string(100000, '7') + "'");
    EXPECT_LT(messageOf(l).size(), 600u) << messageOf(l).substr(0, 300);
    EXPECT_NE(messageOf(l).find(" bytes)"), std::string::npos) << messageOf(l).substr(0, 300);
}

// actuator[<name>].plant.* reaches into an actuator's plant file as plant.* does into the bench's,
// and an inline plant as before; the file itself is not changed.
TEST(MechanismScenarios, PlantOverridesReachIntoAnActuatorsPlantFile) {
    const std::string file = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/excavator_pi.xml";
    const MechanismSpec plain = loadMechanismScenario(file);
    const MechanismSpec m = loadMechanismScenario(file, {{"actuator[boom].plant.friction.fs", "390 N"},
                                                         {"actuator[stick].plant.fluid.bulk_modulus", "1.4e8 Pa"}});
    EXPECT_EQ(plain.actuators[0].plant.actuator.lugre.fs_N, 300.0); // c50_30.xml's
    EXPECT_EQ(m.actuators[0].plant.actuator.lugre.fs_N, 390.0); // from the file, overridden
    EXPECT_EQ(m.actuators[0].plant.actuator.lugre.fc_N, 100.0); // the rest of the file kept
    EXPECT_EQ(m.actuators[1].plant.actuator.bulkModulus_Pa, 1.4e8); // an inline plant
    EXPECT_EQ(m.actuators[2].plant.actuator.bulkModulus_Pa, plain.actuators[2].plant.actuator.bulkModulus_Pa);
    EXPECT_EQ(m.actuators[2].plant.actuator.lugre.fs_N, 300.0);
    // A value the plant file's own fields contradict is blamed on the override, citing the file.
    try {
        loadMechanismScenario(file, {{"actuator[boom].plant.friction.fs", "-3 N"}});
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "--set actuator[boom].plant.friction.fs=-3 N: expected a force >= fc = 100 N (<friction> attribute "
                  "'fc' at " +
                      std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/models/c50_30.xml:28 is '100 N'), got '-3 N'");
    }
}

// A payload the plant carries is in summary.json beside each controller's final estimate: here
// the adaptation's gain is 0, so the estimate stays at its initial value, and a controller
// without a declared payload reports none.
TEST(MechanismScenarios, SummaryReportsThePayloadBesideTheControllersEstimate) {
    const std::string file = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/boom_ofalugre.xml";
    const std::string a = "actuator[boom].controller.adaptation.payload.";
    const MechanismSpec m = loadMechanismScenario(file, {{"mechanism.payload.link", "boom"},
                                                         {"mechanism.payload.mass", "3 kg"},
                                                         {"mechanism.payload.x", "0.8 m"},
                                                         {"mechanism.payload.y", "0 m"},
                                                         {"mechanism.payload.z", "0 m"},
                                                         {a + "min", "0 kg"},
                                                         {a + "max", "10 kg"},
                                                         {a + "initial", "2.5 kg"},
                                                         {a + "gamma", "0"}});
    const nlohmann::ordered_json s = summaryJson(runMechanism(m));
    EXPECT_EQ(s["payload"]["link"], "boom");
    EXPECT_EQ(s["payload"]["mass_kg"], 3.0);
    EXPECT_NEAR(s["actuators"]["boom"]["payload_estimate_kg"].get<double>(), 2.5, 1e-12);

    const nlohmann::ordered_json plain = summaryJson(runMechanism(loadMechanismScenario(file)));
    EXPECT_FALSE(plain.contains("payload"));
    EXPECT_FALSE(plain["actuators"]["boom"].contains("payload_estimate_kg"));
}

// actuator[<name>].plant.* varies that cylinder, not its controller's design model.
TEST(MechanismScenarios, PlantOverridesLeaveTheDesignPlantAsTheFileGivesIt) {
    const MechanismSpec m = loadMechanismScenario(
        HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/excavator_pi.xml",
        {{"actuator[stick].plant.fluid.bulk_modulus", "1.4e8 Pa"}, {"actuator[boom].plant.friction.fs", "390 N"}});
    EXPECT_EQ(m.actuators[1].plant.actuator.bulkModulus_Pa, 1.4e8);
    EXPECT_EQ(m.actuators[1].designPlant.actuator.bulkModulus_Pa, 2e8);
    EXPECT_EQ(m.actuators[0].plant.actuator.lugre.fs_N, 390.0);
    EXPECT_EQ(m.actuators[0].designPlant.actuator.lugre.fs_N, 300.0);
    EXPECT_EQ(m.actuators[2].designPlant.actuator.bulkModulus_Pa, m.actuators[2].plant.actuator.bulkModulus_Pa);
}

// <design_model bulk_modulus=> sets the beta_e the controller's design model takes, not the plant's;
// PI, which has no design model, refuses it.
TEST(MechanismScenarios, ADesignModelBulkModulusChangesTheDesignPlantOnly) {
    const std::string file = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/boom_ofalugre.xml";
    const MechanismSpec m =
        loadMechanismScenario(file, {{"actuator[boom].controller.design_model.bulk_modulus", "2.6e8 Pa"}});
    EXPECT_EQ(m.actuators[0].designPlant.actuator.bulkModulus_Pa, 2.6e8);
    EXPECT_EQ(m.actuators[0].plant.actuator.bulkModulus_Pa, 2e8);
    try {
        loadMechanismScenario(HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/boom_pi.xml",
                              {{"actuator[boom].controller.design_model.bulk_modulus", "2.6e8 Pa"}});
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "--set actuator[boom].controller.design_model.bulk_modulus=2.6e8 Pa: <design_model> in a PI "
                  "controller, which has no design model");
    }
}

// Why the design model's beta_e is worth setting: the boom's OFALuGre with the gains it had before
// boom_ofalugre.xml took its design model at the stiff end (pinned here) rings on a cylinder 30 %
// stiffer than the one it was designed for, and holds its nominal accuracy on 1.4 to 2.6e8 Pa once
// designed for the stiff end (docs/sweeps.md: an underestimated pressure gain is safe, an
// overestimated one is not).
TEST(MechanismScenarios, ADesignModelAtTheStiffEndOfBulkModulusKeepsTheBoomFromRinging) {
    const std::string file = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/boom_ofalugre.xml";
    const std::vector<Override> gains{{"actuator[boom].controller.estimator.omega0", "350 rad/s"},
                                      {"actuator[boom].controller.law.k2s", "150 1/s"},
                                      {"actuator[boom].controller.law.k3s", "3e-4 V/N"}};
    auto me = [&](const std::string& plant, const std::string& design) {
        std::vector<Override> o = gains;
        o.push_back({"actuator[boom].plant.fluid.bulk_modulus", plant});
        o.push_back({"actuator[boom].controller.design_model.bulk_modulus", design});
        return runMechanism(loadMechanismScenario(file, o)).worst.Me_m;
    };
    const double nominalOnStiff = me("2.6e8 Pa", "2e8 Pa"), nominalOnNominal = me("2e8 Pa", "2e8 Pa");
    EXPECT_GT(nominalOnStiff, 1e-3) << "designed for 2e8 Pa on a 2.6e8 Pa cylinder";
    for (const char* plant : {"1.4e8 Pa", "2e8 Pa", "2.6e8 Pa"}) {
        const double stiff = me(plant, "2.6e8 Pa");
        EXPECT_LT(stiff, 1.25 * nominalOnNominal) << plant;
    }
}
