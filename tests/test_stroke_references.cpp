// SPDX-License-Identifier: Apache-2.0
// A mechanism actuator's own stroke reference (<reference><stroke actuator=...>, docs/mechanisms.md
// "References"), checked against what does not share its code:
//   - the bench as hydrosim runs it (run/Simulation's runScenario: the slider made in code,
//     run/BenchMechanism) and the same bench written as a mechanism file, a URDF slider of the
//     bench's 30 kg with its plant and cylinder mounted along it, tracking the same stroke: the
//     file's reader and mounts against the code's, which must agree to the bit (against
//     model/BenchSystem itself: tests/test_bench_mechanism.cpp);
//   - the reference column against the atan-sine closed form of docs/design/plant.md, shifted by the
//     stroke at the initial pose (0.5 m - mid_length, from the geometry);
//   - bad <stroke> elements: the message names the file, line, element and what was expected;
//   - a cylinder on a prismatic joint (<actuator joint=...>): the bench's again, to the bit; a lift's
//     static force against its weight m g, its effective mass against m, its stroke against the
//     joint's coordinate; bad joint mounts.
#include "CliHarness.h"

#include <hydrosim/input/InputError.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/report/MechanismFrameRecorder.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hydrosim;

namespace {

const std::string kSource = HYDROSIM_SOURCE_DIR;

// The bench's load on a prismatic joint along Ground's x whose frame sits 0.5 m out: the rod eye
// at the link's origin is 0.5 m from a barrel pin at Ground's origin at q = 0, the bench's own
// geometry (BenchSystem::kMidLength_m). The inertia only has to be valid: the slider only translates.
const char* kSliderUrdf = R"(<?xml version="1.0"?>
<robot name="slider">
  <link name="world"/>
  <link name="load">
    <inertial><mass value="30"/><inertia ixx="30" ixy="0" ixz="0" iyy="30" iyz="0" izz="30"/></inertial>
  </link>
  <joint name="slide" type="prismatic">
    <origin xyz="0.5 0 0"/>
    <parent link="world"/><child link="load"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.05" upper="0.05" effort="1e4" velocity="1"/>
  </joint>
</robot>
)";

// The cylinder between two stations on the slider's line, the bench's geometry.
const std::string kOnStations = R"x(mid_length="0.5 m">
    <barrel link="world" x="0 m" y="0 m" z="0 m"/>
    <rod link="load" x="0 m" y="0 m" z="0 m"/>)x";
// The cylinder on the slider's joint: the same line, found from the joint (mid-stroke at q = 0).
const std::string kOnJoint = R"x(joint="slide">
    <!-- mounted on its prismatic joint: no barrel or rod -->
    <!-- -->)x";

// scenarios/normal_pi.xml as a mechanism: its plant file, controller, sensor, trajectory (now the
// actuator's stroke reference) and simulation; no gravity, as on the bench. mount: the rest of the
// <actuator> tag and two lines, its stations (kOnStations, kOnJoint).
std::string benchAsMechanism(const std::string& mount, const std::string& strokeElement) {
    return R"x(<?xml version="1.0" encoding="UTF-8"?>
<scenario name="slider_pi">
  <mechanism urdf="slider.urdf">
    <gravity x="0 m/s2" y="0 m/s2" z="0 m/s2"/>
  </mechanism>
  <actuator name="cylinder" )x" +
           mount + R"x(
    <plant file=")x" +
           kSource + R"x(/scenarios/models/bench_default.xml"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="1500 V/m" ki="500 V/(m*s)"/>
    </controller>
    <sensor quantization="5 nm" noise_std="0 m" delay_samples="0"/>
  </actuator>
  <reference>
)x" + strokeElement +
           R"x(
  </reference>
  <simulation duration="50 s" integrator="rk3" accuracy="3e-3" output_interval="1 ms" seed="1"/>
</scenario>
)x";
}

const std::string kNormalStroke =
    "    <stroke actuator=\"cylinder\" type=\"atan_sine\" amplitude=\"10 mm\" "
    "frequency=\"3.14 rad/s\" ramp_time_constant=\"1 s\"/>";

fs::path writeScenario(const std::string& name, const std::string& scenario) {
    const fs::path d = hydrosim::testing::scratch("stroke_references", name);
    std::ofstream(d / "slider.urdf") << kSliderUrdf;
    std::ofstream(d / "slider_pi.xml") << scenario;
    return d / "slider_pi.xml";
}

// One column of every output row of a mechanism run.
class ColumnRecorder : public RunObserver {
public:
    explicit ColumnRecorder(std::string column) : column_(std::move(column)) {}
    void begin(const MechanismSystem&, const std::vector<std::string>& columns, double, double) override {
        const auto at = std::find(columns.begin(), columns.end(), column_);
        ASSERT_NE(at, columns.end()) << column_;
        index_ = std::size_t(at - columns.begin());
    }
    bool row(const MechanismSystem&, const SimTK::State& s, const double* values) override {
        t_s.push_back(s.getTime());
        values_.push_back(values[index_]);
        return true;
    }
    std::vector<double> t_s, values_;

private:
    std::string column_;
    std::size_t index_ = 0;
};

// docs/design/plant.md's atan-sine reference with its ramp: A atan(sin(w t)) / (pi/4) (1 - exp(-t/tau)).
double atanSine(double t, double A, double w, double tau) {
    return A * std::atan(std::sin(w * t)) / (M_PI / 4) * (1 - std::exp(-t / tau));
}

// The InputError a scenario gives, loaded and built as a run builds it; "" if none.
std::string inputErrorOf(const fs::path& file) {
    try {
        const MechanismSpec spec = loadMechanismScenario(file.string());
        MechanismSystem m(spec, std::vector<std::shared_ptr<SampleSink>>(spec.actuators.size()));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

// The two integrate the same equations in the same order with the same error weights (a slider's
// velocity against 1 mm/s): the same numbers to the bit, at every output row of the first 6 s. A
// reference, sign, mid-stroke length, weight or plant wired differently moves them.
void expectTheBench(const std::string& mount) {
    const std::vector<Override> sets = {parseOverride("simulation.duration=6 s")};
    const RunResult bench = runScenario(loadScenario(kSource + "/scenarios/normal_pi.xml", sets));
    const fs::path file =
        writeScenario(mount == kOnJoint ? "bench_joint" : "bench", benchAsMechanism(mount, kNormalStroke));
    ColumnRecorder e("cylinder.e"), ref("cylinder.s_ref");
    const MechanismRunResult mechanism = runMechanism(loadMechanismScenario(file.string(), sets), {}, {&e, &ref});

    ASSERT_EQ(bench.rows.size(), e.values_.size());
    ASSERT_GT(bench.rows.size(), 5000u);
    for (std::size_t k = 0; k < bench.rows.size(); ++k) {
        ASSERT_EQ(bench.rows[k].t_s, e.t_s[k]) << k;
        ASSERT_EQ(bench.rows[k].ref.x_m, ref.values_[k]) << "t = " << e.t_s[k];
        ASSERT_EQ(bench.rows[k].error_m, e.values_[k]) << "t = " << e.t_s[k];
    }
    const ActuatorRunResult& a = mechanism.actuators.at(0);
    EXPECT_EQ(a.indexes.Me_m, bench.indexes.Me_m);
    EXPECT_GT(bench.indexes.Me_m, 5e-4); // PI's lag, so that the comparison is of something
    EXPECT_EQ(a.effectiveMass_kg, 30.0);
    EXPECT_EQ(a.staticForce_N, 0.0);
    EXPECT_EQ(a.midLength_m, 0.5);
}

TEST(StrokeReferences, TheBenchAsAOneSliderMechanismTracksAsTheBenchDoes) { expectTheBench(kOnStations); }

// On its joint the cylinder's line is found from the joint (L = 0.5 m back from the joint frame
// along the axis: the bench's barrel pin at Ground's origin), so the numbers are the bench's again.
TEST(JointActuators, TheBenchsCylinderOnItsPrismaticJointIsTheBench) { expectTheBench(kOnJoint); }

// mid_length 0.49 m puts the slider's initial stroke at 0.5 - 0.49 = 10 mm: the reference starts
// there, as the coordinates' references start at the initial pose.
TEST(StrokeReferences, TheReferenceIsTheStrokeAtTheInitialPosePlusTheOffset) {
    const fs::path file = writeScenario(
        "shifted", benchAsMechanism(std::string("mid_length=\"0.49 m\"") + kOnStations.substr(kOnStations.find('>')),
                                    kNormalStroke));
    ColumnRecorder ref("cylinder.s_ref"), s("cylinder.s");
    const MechanismRunResult r = runMechanism(
        loadMechanismScenario(file.string(), {parseOverride("simulation.duration=2.1 s")}), {}, {&ref, &s});
    ASSERT_GT(ref.values_.size(), 2000u);
    EXPECT_NEAR(s.values_.front(), 0.010, 1e-12);
    for (std::size_t k = 0; k < ref.values_.size(); ++k)
        ASSERT_NEAR(ref.values_[k], 0.010 + atanSine(ref.t_s[k], 0.010, 3.14, 1.0), 1e-15) << "t = " << ref.t_s[k];
    EXPECT_LT(r.worst.Me_m, 2e-3);
}

TEST(StrokeReferenceErrors, AnUnknownActuatorListsTheActuators) {
    const std::string m = inputErrorOf(
        writeScenario("unknown", benchAsMechanism(kOnStations, "    <stroke actuator=\"boom\" type=\"constant\"/>")));
    EXPECT_NE(m.find("slider_pi.xml:16: <stroke> attribute 'actuator': expected one of the actuators 'cylinder', got "
                     "'boom'"),
              std::string::npos)
        << m;
}

TEST(StrokeReferenceErrors, AnActuatorTwiceIsRefused) {
    const std::string m =
        inputErrorOf(writeScenario("twice", benchAsMechanism(kOnStations, kNormalStroke + "\n" + kNormalStroke)));
    EXPECT_NE(m.find("slider_pi.xml:17: <stroke> attribute 'actuator': expected each actuator once in <reference>"),
              std::string::npos)
        << m;
}

// 50 mm asked of the bench's +-44 mm: refused before the run, naming the <stroke>, the actuator,
// the stroke asked for and the first instant where it is beyond the end stops, of the 20,001
// evenly spaced over the 50 s that the check looks at (every output interval, at most 20,001).
TEST(StrokeReferenceErrors, AStrokeReferenceBeyondTheStrokeNamesItsElementAndWhen) {
    const std::string m = inputErrorOf(writeScenario(
        "beyond", benchAsMechanism(kOnStations,
                                   "    <stroke actuator=\"cylinder\" type=\"atan_sine\" amplitude=\"50 mm\" "
                                   "frequency=\"3.14 rad/s\" ramp_time_constant=\"1 s\"/>")));
    double t = 0;
    for (int k = 0; k <= 20000 && std::abs(atanSine(t = 50.0 * k / 20000, 0.050, 3.14, 1.0)) < 0.044; ++k) {}
    char tail[96];
    std::snprintf(tail, sizeof tail, "got s = %.4g mm at t = %.4g s", atanSine(t, 0.050, 3.14, 1.0) * 1e3, t);
    EXPECT_NE(m.find("slider_pi.xml:16: <stroke>: expected a stroke reference within the stroke +-44 mm of actuator "
                     "'cylinder', " +
                     std::string(tail)),
              std::string::npos)
        << m;
}

TEST(StrokeReferenceErrors, ACoordinateReferenceNoActuatorFollowsIsRefused) {
    const std::string m = inputErrorOf(writeScenario(
        "unfollowed",
        benchAsMechanism(kOnStations, kNormalStroke + "\n    <coordinate name=\"slide\" type=\"constant\"/>")));
    EXPECT_NE(m.find("slider_pi.xml:15: <reference>: expected <coordinate> references only where an actuator follows "
                     "them, got a <stroke> for every actuator"),
              std::string::npos)
        << m;
}

namespace {

// A 200 kg carriage on a prismatic joint whose frame is turned a quarter turn about z, so that its
// axis (the joint frame's x) is Ground's y, straight up; gravity along -y.
const char* kLiftUrdf = R"(<?xml version="1.0"?>
<robot name="lift">
  <link name="world"/>
  <link name="carriage">
    <inertial><origin xyz="0.1 0 0"/><mass value="200"/>
      <inertia ixx="5" ixy="0" ixz="0" iyy="5" iyz="0" izz="5"/></inertial>
  </link>
  <joint name="lift" type="prismatic">
    <origin xyz="0.3 1.0 0" rpy="0 0 1.5707963267948966"/>
    <parent link="world"/><child link="carriage"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1e5" velocity="1"/>
  </joint>
</robot>
)";

fs::path writeLift(const std::string& name, const std::string& actuator) {
    const fs::path d = hydrosim::testing::scratch("joint_actuators", name);
    std::ofstream(d / "lift.urdf") << kLiftUrdf;
    std::ofstream(d / "lift.xml") << R"x(<?xml version="1.0" encoding="UTF-8"?>
<scenario name="lift">
  <mechanism urdf="lift.urdf">
    <gravity x="0 m/s2" y="-9.81 m/s2" z="0 m/s2"/>
    <initial_pose><coordinate name="lift" value="20 mm"/></initial_pose>
  </mechanism>
)x" + actuator + R"x(
  <reference>
    <coordinate name="lift" type="sine" amplitude="10 mm" frequency="3 rad/s"/>
  </reference>
  <simulation duration="2.2 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
</scenario>
)x";
    return d / "lift.xml";
}

std::string liftActuator(const std::string& attributes, const std::string& stations = "") {
    return R"x(  <actuator name="cyl" )x" + attributes + R"x(>
    <plant file=")x" +
           kSource + R"x(/scenarios/models/c50_30.xml"/>
)x" + stations +
           R"x(    <controller type="PI" Ts="0.5 ms"><law kp="1200 V/m" ki="20000 V/(m*s)"/></controller>
  </actuator>)x";
}

} // namespace

// The cylinder on the joint holds the carriage's weight, m g = 1962 N along +y, at its static
// start; its effective mass is the carriage's; its stroke is the joint's coordinate less its
// initial value (mid-stroke there) at every output row, and its reference the joint's.
TEST(JointActuators, ALiftsCylinderHoldsItsWeightAndItsStrokeIsTheJointCoordinate) {
    const fs::path file = writeLift("weight", liftActuator("joint=\"lift\""));
    ColumnRecorder s("cyl.s"), sRef("cyl.s_ref"), q("lift.q");
    const MechanismRunResult r = runMechanism(loadMechanismScenario(file.string()), {}, {&s, &sRef, &q});
    const ActuatorRunResult& a = r.actuators.at(0);
    EXPECT_NEAR(a.staticForce_N, 200 * 9.81, 1e-9 * 200 * 9.81);
    EXPECT_NEAR(a.effectiveMass_kg, 200, 1e-9 * 200);
    ASSERT_GT(q.values_.size(), 2000u);
    for (std::size_t k = 0; k < q.values_.size(); ++k) {
        ASSERT_NEAR(s.values_[k], q.values_[k] - 0.020, 1e-12) << "t = " << q.t_s[k];
        ASSERT_NEAR(sRef.values_[k], 0.010 * std::sin(3 * q.t_s[k]), 1e-12) << "t = " << q.t_s[k];
    }
    EXPECT_LT(r.worst.Me_m, 2e-3); // it tracks
}

// mid_length is the joint's coordinate at mid-stroke: with 0 m, the stroke at the initial 20 mm is
// 20 mm.
TEST(JointActuators, MidLengthIsTheJointCoordinateAtMidStroke) {
    const fs::path file = writeLift("mid", liftActuator("joint=\"lift\" mid_length=\"0 m\""));
    ColumnRecorder s("cyl.s"), q("lift.q");
    runMechanism(loadMechanismScenario(file.string(), {parseOverride("simulation.duration=2.1 s")}), {}, {&s, &q});
    ASSERT_FALSE(q.values_.empty());
    EXPECT_NEAR(s.values_.front(), 0.020, 1e-12);
    for (std::size_t k = 0; k < q.values_.size(); ++k) ASSERT_NEAR(s.values_[k], q.values_[k], 1e-12);
}

TEST(JointActuatorErrors, AJointThatIsNotPrismaticListsThePrismaticOnes) {
    const std::string m = inputErrorOf(writeLift("revolute", liftActuator("joint=\"elbow\"")));
    EXPECT_NE(m.find("lift.xml:7: <actuator> attribute 'joint': expected one of the mechanism's prismatic joints not "
                     "locked 'lift', got 'elbow'"),
              std::string::npos)
        << m;
}

TEST(JointActuatorErrors, AJointAndStationsTogetherAreRefused) {
    const std::string m = inputErrorOf(writeLift(
        "both", liftActuator("joint=\"lift\"", "    <barrel link=\"world\" x=\"0 m\" y=\"0 m\" z=\"0 m\"/>\n")));
    EXPECT_NE(
        m.find("lift.xml:9: <barrel> in an <actuator joint='lift'>: expected either joint= or <barrel> and <rod>, "
               "not both"),
        std::string::npos)
        << m;
}

// <mechanism balance_inertia="true"> on a carriage whose moments about its centre of mass are 1, 1
// and 5 kg m^2 (5 > 1 + 1): it runs, with 7/3 each, and the summary and the run's table say so.
TEST(JointActuators, ABalancedInertiaIsReportedInTheSummaryAndTheTable) {
    std::string urdf = kLiftUrdf;
    urdf.replace(urdf.find(R"(ixx="5")"), 7, R"(ixx="1")");
    urdf.replace(urdf.find(R"(iyy="5")"), 7, R"(iyy="1")");
    const fs::path file = writeLift("balanced", liftActuator("joint=\"lift\""));
    std::ofstream(file.parent_path() / "lift.urdf") << urdf;
    EXPECT_NE(inputErrorOf(file).find("balance_inertia"), std::string::npos);
    std::string scenario = hydrosim::testing::slurp(file.string());
    scenario.replace(scenario.find("<mechanism urdf=\"lift.urdf\">"), 29,
                     "<mechanism urdf=\"lift.urdf\" balance_inertia=\"true\">");
    std::ofstream(file) << scenario;
    const MechanismRunResult r =
        runMechanism(loadMechanismScenario(file.string(), {parseOverride("simulation.duration=2.1 s")}));
    const auto j = summaryJson(r);
    ASSERT_EQ(j["inertia_balanced"].size(), 1u) << j.dump();
    EXPECT_EQ(j["inertia_balanced"][0]["link"], "carriage");
    EXPECT_NEAR(j["inertia_balanced"][0]["balanced_kg_m2"].get<double>(), 7.0 / 3, 1e-12);
    EXPECT_NE(summaryTable(r).find("inertia       link 'carriage' balanced (balance_inertia): principal "
                                   "moments 1, 1, 5 kg m^2 -> 2.333 each"),
              std::string::npos)
        << summaryTable(r);
    EXPECT_NEAR(r.actuators.at(0).staticForce_N, 200 * 9.81, 1e-9 * 200 * 9.81); // the weight, as before
}
