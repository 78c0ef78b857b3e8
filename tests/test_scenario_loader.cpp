// SPDX-License-Identifier: Apache-2.0
// Scenario/plant XML loading: shipped files, units, every class of bad input, --set overrides.
#include "CliHarness.h"

#include "LoaderHarness.h"

#include <hydrosim/sweep/Sweep.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlFile.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using namespace hydrosim;
namespace fs = std::filesystem;

namespace {

const std::string kSourceDir = HYDROSIM_SOURCE_DIR;
const std::string kFile = "inline/t.xml";

// A valid scenario with an inline plant. The tests name line numbers: keep one element per line.
const std::string kScenario = R"xml(<scenario name="t">
  <plant>
    <mechanics mass="30 kg" initial_stroke="0 mm"/>
    <cylinder model="two_chamber" area="904.78 mm2" stroke="88 mm" total_volume="1.2e-4 m3"/>
    <fluid bulk_modulus="2e8 Pa"/>
    <supply Ps="10 MPa" Pr="0 Pa"/>
    <valve order="2" rated_flow="19 L/min" rated_drop="70 bar" natural_frequency="120 Hz"/>
    <leakage internal="7e-12 m3/(s*Pa)" external="0 m3/(s*Pa)"/>
    <friction model="lugre" fs="300 N" fc="100 N" b1="500 s/m" b2="80 s/m"/>
    <end_stops enabled="true" stiffness="2e8 N/m" damping="5 s/m"/>
  </plant>
  <trajectory type="atan_sine" amplitude="10 mm" frequency="3.14 rad/s"/>
  <controller type="PI" Ts="0.5 ms">
    <law kp="1500 V/m" ki="500 V/(m*s)"/>
  </controller>
  <sensor quantization="5 nm"/>
  <simulation duration="50 s" integrator="rk_merson" accuracy="1e-5" output_interval="1 ms" seed="1"/>
</scenario>
)xml";

// kScenario with one unique piece of text replaced.
std::string with(const std::string& from, const std::string& to) {
    std::string s = kScenario;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(s.find(from, at + 1), std::string::npos) << "not unique: " << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

// The InputError message of parsing xml, or "" when it parses.
std::string errorOf(const std::string& xml, const std::vector<Override>& overrides = {}) {
    return hydrosim::testing::loadErrorOf(xml, kFile, overrides);
}

// The InputError message of loading a scenario file, or "" when it loads.
std::string loadErrorOf(const fs::path& file, const std::vector<Override>& overrides = {}) {
    try {
        loadScenario(file.string(), overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expectContains(const std::string& message, std::initializer_list<const char*> parts) {
    EXPECT_FALSE(message.empty()) << "no error";
    for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

// kScenario with <plant file="..."/> on line 2 instead of the inline plant; trajectory on line 3.
std::string withPlantFile(const std::string& file) {
    return "<scenario>\n  <plant file=\"" + file + "\"/>\n" + kScenario.substr(kScenario.find("  <trajectory"));
}

fs::path scratchDir(const std::string& name) { return hydrosim::testing::scratch("loader", name); }

void writeFile(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

} // namespace

// ---- shipped files ----------------------------------------------------------------------------

TEST(ShippedScenarios, NormalPiGivesThePlantMdNumbersInSi) {
    const ScenarioSpec s = loadScenario(kSourceDir + "/scenarios/normal_pi.xml");
    const ActuatorParameters& a = s.plant.actuator;
    EXPECT_EQ(s.name, "normal_pi");
    EXPECT_EQ(s.plant.mass_kg, 30.0);
    EXPECT_EQ(s.plant.initialStroke_m, 0.0);
    EXPECT_EQ(a.hydraulics, HydraulicsModel::TwoChamber);
    EXPECT_EQ(a.area_m2, 904.78e-6);
    EXPECT_EQ(a.stroke_m, 0.088);
    EXPECT_EQ(a.totalVolume_m3, 1.2e-4);
    EXPECT_EQ(a.bulkModulus_Pa, 2e8);
    EXPECT_EQ(a.supplyPressure_Pa, 1e7);
    EXPECT_EQ(a.returnPressure_Pa, 0.0);
    EXPECT_EQ(a.valve.order, 2);
    EXPECT_EQ(a.valve.ratedFlow_m3_per_s, 19.0 / 60000.0);
    EXPECT_EQ(a.valve.ratedDrop_Pa, 70e5);
    EXPECT_EQ(a.valve.ratedInput_V, 10.0);
    EXPECT_EQ(a.valve.maxInput_V, 10.0);
    EXPECT_EQ(a.valve.naturalFrequency_rad_per_s, 2.0 * M_PI * 120.0);
    EXPECT_EQ(a.valve.dampingRatio, 0.7);
    EXPECT_EQ(a.valve.laminarDrop_Pa, 3e4);
    EXPECT_EQ(a.internalLeakage_m3_per_s_Pa, 7e-12);
    EXPECT_EQ(a.externalLeakage_m3_per_s_Pa, 0.0);
    EXPECT_EQ(a.friction, FrictionModel::LuGre);
    EXPECT_EQ(a.lugre.fs_N, 300.0);
    EXPECT_EQ(a.lugre.fc_N, 100.0);
    EXPECT_EQ(a.lugre.b1_s_per_m, 500.0);
    EXPECT_EQ(a.lugre.b2_s_per_m, 80.0);
    EXPECT_EQ(a.lugre.b3_s_per_m, 900.0);
    EXPECT_EQ(a.lugre.sigma0_N_per_m, 2.4e8);
    EXPECT_EQ(a.lugre.sigma1_Ns_per_m, 3.6e4);
    EXPECT_EQ(a.lugre.sigma2_Ns_per_m, 4000.0);
    EXPECT_EQ(a.bristleRateCap_per_s, 2000.0);
    EXPECT_TRUE(a.endStops.enabled);
    EXPECT_EQ(a.endStops.stiffness_N_per_m, 2e8);
    EXPECT_EQ(a.endStops.damping_s_per_m, 5.0);
    EXPECT_EQ(s.plant.externalLoad.type, ExternalLoadType::None);
    EXPECT_EQ(s.trajectory.type, TrajectoryType::AtanSine);
    EXPECT_EQ(s.trajectory.amplitude_m, 0.01);
    EXPECT_EQ(s.trajectory.frequency_rad_per_s, 3.14);
    EXPECT_EQ(s.trajectory.rampTimeConstant_s, 1.0);
    EXPECT_EQ(s.controller.name(), "PI");
    EXPECT_EQ(s.controller.samplePeriod_s, 5e-4);
    EXPECT_EQ(std::get<PIGains>(s.controller.composition.law).kp_V_per_m, 1500.0);
    EXPECT_EQ(std::get<PIGains>(s.controller.composition.law).ki_V_per_m_s, 500.0);
    EXPECT_EQ(s.sensor.quantization_m, 5e-9);
    EXPECT_EQ(s.sensor.noiseStd_m, 0.0);
    EXPECT_EQ(s.sensor.delaySamples, 0);
    EXPECT_EQ(s.simulation.duration_s, 50.0);
    EXPECT_EQ(s.simulation.integrator, IntegratorType::RungeKutta3);
    EXPECT_EQ(s.simulation.accuracy, 3e-3);
    EXPECT_EQ(s.simulation.outputInterval_s, 1e-3);
    EXPECT_EQ(s.simulation.seed, 1u);
    EXPECT_EQ(fs::path(s.plant.sourceFile), fs::path(kSourceDir) / "scenarios/models/bench_default.xml");
}

TEST(ShippedScenarios, SlowPiDiffersOnlyInTheFrequency) {
    const ScenarioSpec normal = loadScenario(kSourceDir + "/scenarios/normal_pi.xml");
    const ScenarioSpec slow = loadScenario(kSourceDir + "/scenarios/slow_pi.xml");
    EXPECT_EQ(slow.name, "slow_pi");
    EXPECT_EQ(slow.trajectory.frequency_rad_per_s, 1.256);
    EXPECT_EQ(slow.trajectory.amplitude_m, normal.trajectory.amplitude_m);
    EXPECT_EQ(slow.plant.actuator.valve.ratedFlow_m3_per_s, normal.plant.actuator.valve.ratedFlow_m3_per_s);
    EXPECT_EQ(slow.simulation.duration_s, normal.simulation.duration_s);
}

// Every shipped scenario passes the load-time checks, the time scales against the step budget
// and the run's length against the reference period among them.
TEST(ShippedScenarios, EveryScenarioLoads) {
    int count = 0, mechanisms = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(kSourceDir) / "scenarios")) {
        if (e.path().extension() != ".xml" || e.path().parent_path().filename() == "models") continue;
        if (e.path().parent_path().filename() == "sweeps") { // sweep files: every sample's scenarios load
            EXPECT_NO_THROW(Sweep(e.path().string())) << e.path();
            continue;
        }
        std::string text, why;
        ASSERT_TRUE(readInputFile(e.path().string(), text, why)) << why;
        if (isMechanismScenario(text)) {
            EXPECT_NO_THROW(loadMechanismScenario(e.path().string())) << e.path();
            ++mechanisms;
        } else {
            EXPECT_EQ(loadErrorOf(e.path()), "") << e.path();
        }
        ++count;
    }
    EXPECT_GE(count, 16);
    EXPECT_GE(mechanisms, 3);
    EXPECT_NO_THROW(loadPlant(kSourceDir + "/scenarios/models/bench_default.xml"));
}

// The file and the struct defaults are both docs/design/plant.md: they must agree to the last bit.
TEST(ShippedScenarios, BenchDefaultPlantEqualsTheStructDefaults) {
    const PlantSpec p = loadPlant(kSourceDir + "/scenarios/models/bench_default.xml");
    const PlantSpec d;
    const ActuatorParameters &a = p.actuator, &b = d.actuator;
    EXPECT_EQ(p.mass_kg, d.mass_kg);
    EXPECT_EQ(a.area_m2, b.area_m2);
    EXPECT_EQ(a.totalVolume_m3, b.totalVolume_m3);
    EXPECT_EQ(a.supplyPressure_Pa, b.supplyPressure_Pa);
    EXPECT_EQ(a.valve.ratedFlow_m3_per_s, b.valve.ratedFlow_m3_per_s);
    EXPECT_EQ(a.valve.naturalFrequency_rad_per_s, b.valve.naturalFrequency_rad_per_s);
    EXPECT_EQ(a.valve.laminarDrop_Pa, b.valve.laminarDrop_Pa);
    EXPECT_EQ(a.valve.paperFlowGain(), b.valve.paperFlowGain());
    EXPECT_EQ(a.hydraulicNaturalFrequency(p.mass_kg), b.hydraulicNaturalFrequency(d.mass_kg));
    EXPECT_EQ(a.bristleRateCap_per_s, b.bristleRateCap_per_s);
    EXPECT_EQ(p.sourceFile, kSourceDir + "/scenarios/models/bench_default.xml");
}

// ---- units ------------------------------------------------------------------------------------

TEST(Units, ConvertsToSiExactlyAsTheLiteralsWould) {
    EXPECT_EQ(parseQuantity("70 bar", Dimension::Pressure), 70e5);
    EXPECT_EQ(parseQuantity("10 MPa", Dimension::Pressure), 1e7);
    EXPECT_EQ(parseQuantity("19 L/min", Dimension::Flow), 19e-3 / 60.0);
    EXPECT_EQ(parseQuantity("120 Hz", Dimension::AngularFrequency), 2.0 * M_PI * 120.0);
    EXPECT_EQ(parseQuantity("3.14 rad/s", Dimension::AngularFrequency), 3.14);
    EXPECT_EQ(parseQuantity("88 mm", Dimension::Length), 0.088);
    EXPECT_EQ(parseQuantity("  5 nm ", Dimension::Length), 5e-9);
    EXPECT_EQ(parseQuantity("904.78 mm2", Dimension::Area), 904.78e-6);
    EXPECT_EQ(parseQuantity("1.2e2 cm3", Dimension::Volume), 1.2e-4);
    EXPECT_EQ(parseQuantity("0.5 ms", Dimension::Time), 0.5e-3);
    EXPECT_EQ(parseQuantity("-2 kN", Dimension::Force), -2000.0);
    EXPECT_EQ(parseQuantity("7e-12 m5/(N*s)", Dimension::Leakage), 7e-12);
    EXPECT_EQ(parseQuantity("500 V/(m*s)", Dimension::IntegralGain), 500.0);
}

TEST(Units, ABareNumberIsSi) {
    EXPECT_EQ(parseQuantity("0.088", Dimension::Length), 0.088);
    EXPECT_EQ(parseQuantity("1e-5", Dimension::Dimensionless), 1e-5);
    EXPECT_EQ(parseQuantity("30", Dimension::Mass), 30.0);
}

TEST(Units, AWrongUnitNamesTheDimensionAndItsUnits) {
    try {
        parseQuantity("30 mm", Dimension::Mass);
        FAIL() << "accepted a length for a mass";
    } catch (const QuantityError& e) {
        EXPECT_STREQ(e.what(), "a mass in one of kg, g (a bare number is in kg)");
    }
    EXPECT_THROW(parseQuantity("1e-5 m", Dimension::Dimensionless), QuantityError);
    EXPECT_THROW(parseQuantity("3 Hz", Dimension::Time), QuantityError);
}

TEST(Units, RejectsJunkNanAndUnwantedInfinity) {
    for (const char* bad :
         {"30kgx", "abc", "", "  ", "nan", "NaN kg", "inf", "-inf kg", "0x10", "1e999", "1e308 kN", "kg 30"})
        EXPECT_THROW(parseQuantity(bad, Dimension::Mass), QuantityError) << bad;
    EXPECT_TRUE(std::isinf(parseQuantity("inf", Dimension::Rate, /*allowInfinity=*/true)));
    EXPECT_TRUE(std::isinf(parseQuantity("inf 1/s", Dimension::Rate, true)));
    EXPECT_THROW(parseQuantity("nan", Dimension::Rate, true), QuantityError);
}

TEST(Units, IntegersAreWrittenAsIntegers) {
    EXPECT_EQ(parseInteger(" 2 "), 2);
    EXPECT_EQ(parseInteger("-1"), -1);
    for (const char* bad : {"2.5", "2e0", "", "-", "2 x", "0x2", "99999999999999999999"})
        EXPECT_THROW(parseInteger(bad), QuantityError) << bad;
}

TEST(Units, RangesDescribeThemselvesInSi) {
    EXPECT_EQ(Range::positive().describe(Dimension::Mass), "> 0 kg");
    EXPECT_EQ(Range::nonNegative().describe(Dimension::Damping), ">= 0 N*s/m");
    EXPECT_EQ(Range::between(0, false, 0.1, true).describe(Dimension::Dimensionless), "in (0, 0.1]");
    EXPECT_FALSE(Range::positive().contains(0.0));
    EXPECT_TRUE(Range::positive().contains(INFINITY));
}

TEST(ScenarioSpec, PeriodAndNames) {
    TrajectorySpec t;
    t.frequency_rad_per_s = 2.0;
    EXPECT_DOUBLE_EQ(t.period_s(), M_PI);
    t.type = TrajectoryType::Constant;
    EXPECT_EQ(t.period_s(), 1.0);
    EXPECT_STREQ(toString(IntegratorType::CPodes), "cpodes");
    EXPECT_STREQ(toString(IntegratorType::RungeKuttaMerson), "rk_merson");
    EXPECT_STREQ(toString(TrajectoryType::AtanSine), "atan_sine");
}

// ---- inline scenarios: valid ------------------------------------------------------------------

TEST(ScenarioLoader, InlinePlantLoadsWithDefaultsForWhatIsNotWritten) {
    const ScenarioSpec s = parseScenario(kScenario, kFile);
    EXPECT_EQ(s.name, "t");
    EXPECT_EQ(s.sourceFile, kFile);
    EXPECT_EQ(s.plant.sourceFile, kFile);
    EXPECT_EQ(s.plant.actuator.valve.ratedFlow_m3_per_s, 19e-3 / 60.0);
    EXPECT_EQ(s.plant.actuator.lugre.sigma0_N_per_m, 2.4e8); // no attribute: default
    EXPECT_EQ(s.trajectory.rampTimeConstant_s, 1.0);
}

TEST(ScenarioLoader, NameDefaultsToTheFileStem) {
    const std::string xml = with(R"(<scenario name="t">)", "<scenario>");
    EXPECT_EQ(parseScenario(xml, "some/dir/my_case.xml").name, "my_case");
}

// The name becomes out/<name> and a plot title: it must not leave out/, nor carry what a shell or
// gnuplot would run.
TEST(ScenarioLoader, ANameThatIsNotAPlainFileNameIsBadInput) {
    for (const std::string& bad : std::vector<std::string>{"../../x", "..", ".", ".hidden", "a/b", "a\\b", "x`touch F`",
                                                           "$(id)", "a b", "", std::string(101, 'n')}) {
        const std::string m = errorOf(with(R"(<scenario name="t">)", "<scenario name=\"" + bad + "\">"));
        expectContains(m, {"inline/t.xml:1:", "<scenario> attribute 'name'", "plain name"});
    }
    for (const std::string& good : std::vector<std::string>{"normal_pi", "case-2.1+x", std::string(100, 'n')})
        EXPECT_EQ(parseScenario(with(R"(<scenario name="t">)", "<scenario name=\"" + good + "\">"), kFile).name, good);
    // Without a name attribute the file's stem must be plain too, and the message says how to fix it.
    const std::string m = errorOf(with(R"(<scenario name="t">)", "<scenario>"));
    EXPECT_EQ(m, ""); // "t" is plain
    try {
        parseScenario(with(R"(<scenario name="t">)", "<scenario>"), "dir/my case.xml");
        ADD_FAILURE() << "a stem with a space was accepted";
    } catch (const InputError& e) {
        expectContains(e.what(), {"dir/my case.xml:1:", "'my case'", "give <scenario name="});
    }
}

// ---- what tinyxml2 would pass silently, and files that are not files --------------------------

// tinyxml2 ends a value at a NUL: "5&#0; nm" read as 5 m, and text after a NUL byte was ignored.
TEST(ScenarioLoader, NulBytesAndCharacterReferencesXmlForbidsAreBadInput) {
    for (const std::string ref : {"&#0;", "&#x0;", "&#1;", "&#x1F;", "&#xFFFE;", "&#xD800;", "&#1114112;"}) {
        const std::string m =
            errorOf(with(R"(<sensor quantization="5 nm"/>)", "<sensor quantization=\"5" + ref + " nm\"/>"));
        expectContains(m, {"inline/t.xml:16:", ref.c_str(), "not a character XML allows"});
    }
    // Allowed references still read as their characters: a tab inside a value is whitespace.
    EXPECT_EQ(parseScenario(with(R"(<sensor quantization="5 nm"/>)", R"(<sensor quantization="5&#9;nm"/>)"), kFile)
                  .sensor.quantization_m,
              5e-9);
    std::string withNul = kScenario;
    withNul += std::string(1, '\0') + "<garbage/>";
    expectContains(errorOf(withNul), {"inline/t.xml:19:", "NUL byte at offset"});
    expectContains(errorOf(std::string("\xff\xfe<\0s\0")), {"inline/t.xml: is UTF-16"});
}

TEST(ScenarioLoader, DevicesPipesAndHugeFilesAreRefusedBeforeReading) {
    namespace fs = std::filesystem;
    const fs::path dir = hydrosim::testing::scratch("loader", "files");
    const std::string fifo = (dir / "pipe.xml").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const fs::path huge = dir / "huge.xml";
    { std::ofstream(huge) << "<scenario/>"; }
    fs::resize_file(huge, (16u << 20) + 1); // sparse: no 16 MiB written
    const std::vector<std::pair<std::string, std::string>> cases = {{"/dev/zero", "not a regular file"},
                                                                    {fifo, "not a regular file"},
                                                                    {dir.string(), "is a directory"},
                                                                    {huge.string(), "larger than 16 MiB"},
                                                                    {(dir / "missing.xml").string(), "No such file"}};
    for (const auto& [file, why] : cases) {
        try {
            loadScenario(file);
            ADD_FAILURE() << file << " was read";
        } catch (const InputError& e) {
            expectContains(e.what(), {file.c_str(), why.c_str()});
        }
    }
    fs::remove_all(dir);
}

// A run is held in memory and indexed over its samples: too short to index, or so long (or with
// such a delay line) that recording it would exhaust memory, is bad input, not a crash afterwards.
TEST(ScenarioLoader, RunsTooShortToIndexOrTooLargeToRecordAreBadInput) {
    const std::vector<std::pair<std::string, const char*>> cases = {
        {"simulation.duration=0.5 ms", "at least 2 sample periods"},
        {"simulation.duration=0.9 ms", "at least 2 sample periods"},
        {"simulation.duration=1e9 s", "at most 10000000 controller samples"},
        {"simulation.duration=1e300 s", "at most 10000000 controller samples"},
        {"controller.Ts=1e-9 s", "at most 10000000 controller samples"},
        {"sensor.delay_samples=2147483647", "fewer delay samples than the run has samples"},
        {"sensor.delay_samples=100000", "fewer delay samples than the run has samples"}};
    for (const auto& [set, expected] : cases)
        expectContains(errorOf(kScenario, {parseOverride(set)}), {("--set " + set).c_str(), expected});
    // Output rows: 10^7 samples allowed, but not 4x10^6 rows at 0.5 ms.
    expectContains(errorOf(kScenario, {parseOverride("simulation.duration=2000 s"),
                                       parseOverride("simulation.output_interval=0.5 ms")}),
                   {"at most 2000000 output rows"});
    // The shortest and largest runs that are allowed still load (2 samples need a reference
    // period of at most 1 ms).
    EXPECT_EQ(
        errorOf(kScenario, {parseOverride("simulation.duration=1 ms"), parseOverride("trajectory.frequency=1000 Hz")}),
        "");
    EXPECT_EQ(errorOf(kScenario, {parseOverride("simulation.duration=2000 s")}), "");
    EXPECT_EQ(errorOf(kScenario, {parseOverride("sensor.delay_samples=99999")}), "");
}

// The indexes are taken over the reference's last period: a run shorter than one is bad input,
// naming the duration and what sets the period; one period (as the message shows it) is enough.
TEST(ScenarioLoader, RunsShorterThanOneReferencePeriodAreBadInput) {
    EXPECT_EQ(errorOf(with(R"(duration="50 s")", R"(duration="2 s")")),
              "inline/t.xml:17: <simulation> attribute 'duration': expected at least one reference period 2*pi/w = "
              "2.00101 s (the indexes are taken over the last period) (<trajectory> attribute 'frequency' at "
              "inline/t.xml:12 is '3.14 rad/s'), got '2 s'");
    expectContains(errorOf(kScenario, {parseOverride("simulation.duration=0.1 s")}),
                   {"--set simulation.duration=0.1 s:", "at least one reference period 2*pi/w = 2.00101 s"});
    // An override that lengthens the period is blamed for it.
    expectContains(errorOf(kScenario, {parseOverride("trajectory.frequency=0.1 rad/s")}),
                   {"--set trajectory.frequency=0.1 rad/s: <simulation> attribute 'duration' at inline/t.xml:17",
                    "2*pi/w = 62.8319 s", "got '50 s'"});
    // A constant reference is indexed over its last second.
    expectContains(
        errorOf(kScenario, {parseOverride("trajectory.type=constant"), parseOverride("simulation.duration=0.9 s")}),
        {"--set simulation.duration=0.9 s:", "at least 1 s", "over the last second", "<trajectory> attribute 'type'"});
    EXPECT_EQ(errorOf(kScenario, {parseOverride("trajectory.type=constant"), parseOverride("simulation.duration=1 s")}),
              "");
    // Exactly one period, and the period as the message shows it.
    EXPECT_EQ(
        errorOf(kScenario, {parseOverride("trajectory.frequency=1 Hz"), parseOverride("simulation.duration=1 s")}), "");
    EXPECT_EQ(errorOf(kScenario, {parseOverride("simulation.duration=2.00101 s")}), "");
    expectContains(errorOf(kScenario, {parseOverride("simulation.duration=2.0009 s")}), {"2*pi/w = 2.00101 s"});
}

// A --set path of thousands of parts is refused before it builds as many nested elements, and a
// long override is cut in the one-line message rather than echoed whole (or twice).
TEST(ScenarioLoader, OverlongOverridesAreRefusedWithAShortMessage) {
    std::string deep;
    for (int i = 0; i < 30000; ++i) deep += "a.";
    try {
        parseOverride(deep + "b=1");
        ADD_FAILURE() << "a 30001-part path was accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        expectContains(m, {"at most 6 parts; this one has 30001", "(60003 bytes)"});
        EXPECT_LT(m.size(), 400u);
    }
    try {
        parseOverride("controller.law.kp");
        ADD_FAILURE();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.find("controller.law.kp"), m.rfind("controller.law.kp")) << "echoed twice: " << m;
    }
    EXPECT_EQ(parseOverride("controller.adaptation.theta1.min=1").path, "controller.adaptation.theta1.min");
}

// Beyond any servo hydraulics or liquid: Ps = 1e14 Pa let the rod pass 13.6 mm through the end
// stop, 1e40 froze it; a bulk modulus of 1e15 Pa ran for minutes.
TEST(ScenarioLoader, SupplyPressureAndBulkModulusHavePhysicalUpperBounds) {
    expectContains(errorOf(kScenario, {parseOverride("plant.supply.Ps=1e14")}),
                   {"--set plant.supply.Ps=1e14", "<= 1e+08 Pa"});
    expectContains(errorOf(kScenario, {parseOverride("plant.supply.Pr=2e8")}),
                   {"--set plant.supply.Pr=2e8", "in [0, 1e+08] Pa"});
    expectContains(errorOf(kScenario, {parseOverride("plant.fluid.bulk_modulus=1e15")}),
                   {"--set plant.fluid.bulk_modulus=1e15", "in (0, 1e+10] Pa"});
    EXPECT_EQ(
        errorOf(kScenario, {parseOverride("plant.supply.Ps=100 MPa"), parseOverride("plant.fluid.bulk_modulus=1e10")}),
        "");
}

// Stiffnesses and frequencies end where a rigid-body bench stops being one (1e12 N/m, 1e5 rad/s).
TEST(ScenarioLoader, StiffnessesAndFrequenciesHavePhysicalUpperBounds) {
    const std::vector<std::pair<std::string, const char*>> cases = {
        {"plant.end_stops.stiffness=1e15 N/m", "in (0, 1e+12] N/m"},
        {"plant.friction.sigma0=1e15", "in (0, 1e+12] N/m"},
        {"plant.valve.natural_frequency=1e6 rad/s", "in (0, 100000] rad/s"},
        {"plant.external_load.frequency=1e12 rad/s", "in [0, 100000] rad/s"}};
    for (const auto& [set, expected] : cases)
        expectContains(errorOf(kScenario, {parseOverride(set)}), {("--set " + set + ":").c_str(), expected});
    EXPECT_EQ(errorOf(kScenario,
                      {parseOverride("plant.end_stops.stiffness=1e12"), parseOverride("plant.friction.sigma0=1e12"),
                       parseOverride("plant.valve.natural_frequency=1e5")}),
              "");
}

// The plant's fast time scales (sqrt(k/M), rates) docs/design/plant.md's plant has, far below what a sample
// of 0.5 ms can take in 1000 explicit steps of rate*step <= 2.5.
TEST(ScenarioLoader, TheDefaultPlantsTimeScalesAreFarBelowTheStepBudget) {
    const PlantSpec p;
    const PlantTimeScales t = plantTimeScales(p);
    EXPECT_NEAR(t.hydraulic_rad_per_s, p.actuator.hydraulicNaturalFrequency(p.mass_kg), 1e-9);
    EXPECT_NEAR(t.hydraulic_rad_per_s, 426.5, 0.1); // docs/design/plant.md: about 426 rad/s
    EXPECT_NEAR(t.valve_rad_per_s, 2 * M_PI * 120, 1e-9);
    EXPECT_NEAR(t.endStop_rad_per_s, std::sqrt(2e8 / 30.0), 1e-9);
    EXPECT_NEAR(p.actuator.noLoadSpeed_m_per_s(), 0.418, 1e-3); // docs/design/plant.md: about 0.42 m/s
    EXPECT_NEAR(t.bristleUncapped_per_s, 2.4e8 * p.actuator.noLoadSpeed_m_per_s() / 100.0, 1.0);
    EXPECT_EQ(t.bristle_per_s, 2000.0);
    EXPECT_NEAR(t.preSliding_rad_per_s, std::sqrt(2.4e8 / 30.0), 1e-9);
    EXPECT_NEAR(t.viscous_per_s, 4000.0 / 30.0, 1e-9);
    EXPECT_NEAR(t.leakage_per_s, 2e8 * 7e-12 * 4.0 / 1.2e-4, 1e-12);
    EXPECT_EQ(t.load_rad_per_s, 0.0);
    for (const double rate : {t.hydraulic_rad_per_s, t.valve_rad_per_s, t.endStop_rad_per_s, t.bristle_per_s,
                              t.preSliding_rad_per_s, t.viscous_per_s, t.leakage_per_s})
        EXPECT_LE(stepsPerSample(rate, 0.5e-3), 1.0) << rate;
    // Exact LuGre (docs/running.md: --set plant.friction.bristle_rate_cap=inf) is 200 steps a sample.
    EXPECT_NEAR(stepsPerSample(t.bristleUncapped_per_s, 0.5e-3), 200.7, 0.1);
    EXPECT_EQ(errorOf(kScenario, {parseOverride("plant.friction.bristle_rate_cap=inf")}), "");
}

// A plant whose fastest time scale would take more than the run's budget of steps a sample is
// refused at load, naming the scale and the field most responsible (the one farthest from the
// default plant), instead of running into the budget (or 10^5 steps before its first sample).
TEST(ScenarioLoader, PlantsTooFastForTheStepBudgetAreBadInput) {
    const auto set = [](std::initializer_list<const char*> sets) {
        std::vector<Override> o;
        for (const char* s : sets) o.push_back(parseOverride(s));
        return errorOf(kScenario, o);
    };
    const char* budget = "a plant whose fastest time scale rk_merson can follow in at most 1000 steps per sample";
    // Through the mass: sigma2/M is the fastest with friction, the hydraulic frequency without.
    expectContains(set({"plant.mechanics.mass=1e-9 kg"}),
                   {"--set plant.mechanics.mass=1e-9 kg:", budget, "the viscous friction's rate sigma2/M is 4e+12 1/s",
                    "would need 8e+08 steps per sample of Ts = 0.0005 s",
                    "<controller> attribute 'Ts' at inline/t.xml:13", "got '1e-9 kg'"});
    expectContains(
        set({"plant.mechanics.mass=1e-9 kg", "plant.friction.model=none", "plant.end_stops.enabled=false"}),
        {"--set plant.mechanics.mass=1e-9 kg:",
         "the hydraulic natural frequency sqrt(be A^2 (1/V1 + 1/V2)/M) at the initial stroke is 7.39e+07 rad/s",
         "would need 1.48e+04 steps"});
    // The stiffest liquid in a chamber of 1e-12 m3 at the start (1 nm from the cap, 1e-12 m3 dead
    // volume): the initial stroke moved the frequency most, and the message names the others.
    const std::string stiffOil = set({"plant.fluid.bulk_modulus=1e10", "plant.cylinder.total_volume=7.9620641e-5 m3",
                                      "plant.mechanics.initial_stroke=43.999999 mm", "plant.leakage.internal=0"});
    expectContains(stiffOil,
                   {"--set plant.mechanics.initial_stroke=43.999999 mm:", "the hydraulic natural frequency",
                    "is 1.39e+07 rad/s", "<fluid> attribute 'bulk_modulus' at --set plant.fluid.bulk_modulus=1e10",
                    "<cylinder> attribute 'total_volume'"});
    // The same chamber with the default leakage empties faster than it rings.
    expectContains(set({"plant.fluid.bulk_modulus=1e10", "plant.cylinder.total_volume=7.9620641e-5 m3",
                        "plant.mechanics.initial_stroke=43.999999 mm"}),
                   {"--set plant.mechanics.initial_stroke=43.999999 mm:", "through the leakage"});
    expectContains(set({"plant.leakage.internal=1e-3"}),
                   {"--set plant.leakage.internal=1e-3:", "through the leakage", "6.67e+09 1/s"});
    expectContains(set({"plant.leakage.external=1e-3"}), {"--set plant.leakage.external=1e-3:", "through the leakage"});
    // End stops: 1e12 N/m (the bound) on a 10 g load; the stiffness is the larger cause.
    expectContains(set({"plant.end_stops.stiffness=1e12", "plant.mechanics.mass=10 g"}),
                   {"--set plant.end_stops.stiffness=1e12:", "the end-stop contact frequency sqrt(k/M) is 1e+07 rad/s",
                    "<mechanics> attribute 'mass' at --set plant.mechanics.mass=10 g"});
    EXPECT_EQ(set({"plant.end_stops.stiffness=1e12", "plant.mechanics.mass=10 g", "plant.end_stops.enabled=false"}),
              "");
    // Bristles: exact LuGre with sigma0 at its bound relaxes at up to sigma0 v/fc at the no-load
    // speed; capped, the cap is the rate.
    expectContains(set({"plant.friction.sigma0=1e12", "plant.friction.bristle_rate_cap=inf"}),
                   {"--set plant.friction.sigma0=1e12:",
                    "the bristle relaxation rate N(v) = sigma0 v/g_s(v) at the no-load speed v = 0.418 m/s, uncapped",
                    "is 4.18e+09 1/s",
                    "<friction> attribute 'bristle_rate_cap' at --set plant.friction.bristle_rate_cap=inf is 'inf'"});
    expectContains(
        set({"plant.friction.sigma0=1e12", "plant.friction.bristle_rate_cap=1e7"}),
        {"--set plant.friction.bristle_rate_cap=1e7:", "capped at bristle_rate_cap is 1e+07 1/s", "2e+03 steps"});
    EXPECT_EQ(set({"plant.friction.sigma0=1e12"}), ""); // capped at the default 2000 1/s
    EXPECT_EQ(
        set({"plant.friction.sigma0=1e12", "plant.friction.model=viscous", "plant.friction.bristle_rate_cap=inf"}), "");
    // The sample period multiplies every scale: exact LuGre at 10 ms, the default plant at 1 s
    // (where the bristles' pre-sliding frequency, 2.83e3 rad/s, is the fastest, above the cap).
    expectContains(
        set({"plant.friction.bristle_rate_cap=inf", "controller.Ts=10 ms", "simulation.output_interval=10 ms"}),
        {"--set plant.friction.bristle_rate_cap=inf:", "uncapped", "4.02e+03 steps per sample of Ts = 0.01 s"});
    expectContains(
        set({"controller.Ts=1 s", "simulation.output_interval=1 s"}),
        {"--set controller.Ts=1 s:", "the pre-sliding frequency sqrt(sigma0/M) of the bristles is 2.83e+03 rad/s",
         "1.13e+03 steps per sample of Ts = 1 s"});
    // The valve and a sine load at their bounds, sampled at 20 Hz.
    expectContains(
        set({"plant.valve.natural_frequency=1e5", "controller.Ts=50 ms", "simulation.output_interval=50 ms"}),
        {"--set plant.valve.natural_frequency=1e5:", "the valve's natural frequency is 1e+05 rad/s", "2e+03 steps"});
    expectContains(set({"plant.valve.natural_frequency=1e5", "plant.valve.order=1", "controller.Ts=50 ms",
                        "simulation.output_interval=50 ms"}),
                   {"--set plant.valve.natural_frequency=1e5:", "the valve's rate 1/tau = natural_frequency"});
    EXPECT_EQ(set({"plant.valve.natural_frequency=1e5", "plant.valve.order=0", "controller.Ts=50 ms",
                   "simulation.output_interval=50 ms"}),
              "");
    expectContains(
        set({"plant.external_load.type=sine", "plant.external_load.force=10 N", "plant.external_load.frequency=1e5",
             "controller.Ts=50 ms", "simulation.output_interval=50 ms"}),
        {"--set plant.external_load.frequency=1e5:", "the external sine load's frequency is 1e+05 rad/s"});
    // Written in the file, the field is named at its line.
    expectContains(
        errorOf(with(R"(mass="30 kg")", R"(mass="1e-6 g")")),
        {"inline/t.xml:3: <mechanics> attribute 'mass': expected a plant whose fastest time scale", "got '1e-6 g'"});
}

// An implicit integrator steps over decaying time scales: only the oscillations (hydraulic, end
// stops, pre-sliding bristles, an underdamped valve, a sine load) are held against the budget.
TEST(ScenarioLoader, ForCpodesOnlyTheOscillationsCount) {
    const auto cpodes = [](std::initializer_list<const char*> sets) {
        std::vector<Override> o{parseOverride("simulation.integrator=cpodes")};
        for (const char* s : sets) o.push_back(parseOverride(s));
        return errorOf(kScenario, o);
    };
    EXPECT_EQ(cpodes({"plant.friction.sigma0=1e12", "plant.friction.bristle_rate_cap=inf"}), "");
    EXPECT_EQ(cpodes({"plant.leakage.internal=1e-3"}), "");
    EXPECT_EQ(cpodes({"plant.mechanics.mass=1e-4 kg"}), ""); // sigma2/M = 4e7 1/s decays
    expectContains(cpodes({"plant.mechanics.mass=1e-9 kg"}),
                   {"--set plant.mechanics.mass=1e-9 kg:", "a plant whose fastest oscillation cpodes can follow",
                    "the pre-sliding frequency sqrt(sigma0/M)", "about 2.5 rad of the oscillation a step",
                    "<simulation> attribute 'integrator' at --set simulation.integrator=cpodes"});
    expectContains(cpodes({"plant.end_stops.stiffness=1e12", "plant.mechanics.mass=10 g"}),
                   {"--set plant.end_stops.stiffness=1e12:", "the end-stop contact frequency"});
    expectContains(cpodes({"plant.external_load.type=sine", "plant.external_load.frequency=1e5", "controller.Ts=50 ms",
                           "simulation.output_interval=50 ms"}),
                   {"the external sine load's frequency"});
    // A first-order valve only decays; a second-order one at damping ratio 0.7 rings.
    const char* slow[] = {"plant.valve.natural_frequency=1e5", "controller.Ts=50 ms",
                          "simulation.output_interval=50 ms"};
    expectContains(cpodes({slow[0], slow[1], slow[2]}), {"the valve's natural frequency"});
    EXPECT_EQ(cpodes({slow[0], slow[1], slow[2], "plant.valve.order=1"}), "");
}

// Messages are one line, in words, with quoted values cut to a readable length.
TEST(ScenarioLoader, MessagesAreOneReadableLine) {
    expectContains(errorOf(""), {"inline/t.xml", "holds no element"});
    expectContains(errorOf("<!-- only a comment -->\n"), {"holds no element"});
    expectContains(errorOf(with("  </plant>\n", "  </plnt>\n")),
                   {"malformed XML", "closed by another element's end tag"});
    expectContains(errorOf(with("<sensor quantization=\"5 nm\"/>", "<sensor quantization=\"5 nm\"/><!-- open")),
                   {"malformed XML", "comment is not closed"});
    // Stray text with newlines in it, and a 10 MB attribute.
    const std::string stray = errorOf(with("  <sensor", "  text\non three\nlines\n  <sensor"));
    expectContains(stray, {"unexpected text 'text\\non three\\nlines'"});
    EXPECT_EQ(stray.find('\n'), std::string::npos) << stray;
    const std::string huge =
        errorOf(with(R"(quantization="5 nm")", "quantization=\"" + std::string(10u << 20, '7') + "x\""));
    expectContains(huge, {"<sensor> attribute 'quantization'", "(10485761 bytes)"});
    EXPECT_LT(huge.size(), 1000u);
    // A number that underflows reads as 0 with or without a unit (it overflowed an exponent).
    EXPECT_EQ(parseQuantity("1e-99999999999999999999 mm", Dimension::Length), 0.0);
    EXPECT_EQ(parseQuantity("1e-99999999999999999999", Dimension::Length), 0.0);
    EXPECT_THROW(parseQuantity("1e99999999999999999999 mm", Dimension::Length), QuantityError);
}

// ---- inline scenarios: each class of bad input --------------------------------------------------

TEST(ScenarioLoader, MalformedXmlReportsTinyxmlLineAndError) {
    const std::string m = errorOf(with(R"(<fluid bulk_modulus="2e8 Pa"/>)", R"(<fluid bulk_modulus="2e8 Pa>)"));
    expectContains(m, {"inline/t.xml:5:", "malformed XML", "an element is malformed"});
    EXPECT_EQ(m.find("XML_ERROR"), std::string::npos) << "tinyxml2's codes instead of words: " << m;
    EXPECT_EQ(m.rfind("inline/t.xml:5:", 0), 0u) << m;
}

TEST(ScenarioLoader, WrongRootElement) {
    const std::string m = errorOf("<!-- c -->\n<plant/>\n");
    expectContains(m, {"inline/t.xml:2:", "<scenario>", "<plant>"});
    expectContains(errorOf(kScenario + "<sensor/>\n"),
                   {"inline/t.xml:19:", "unexpected element <sensor> after the root"});
}

TEST(ScenarioLoader, UnknownAttributeListsTheExpectedOnes) {
    const std::string m = errorOf(with("rated_flow=", "ratedflow="));
    expectContains(m, {"inline/t.xml:7:", "unknown attribute 'ratedflow' on <valve>",
                       "expected one of: order, rated_flow", "natural_frequency", "laminar_drop"});
}

TEST(ScenarioLoader, UnknownElementListsTheExpectedOnes) {
    const std::string m = errorOf(with("<fluid ", "<fluids "));
    expectContains(m, {"inline/t.xml:5:", "unknown element <fluids> in <plant>", "mechanics, cylinder, fluid, supply"});
}

TEST(ScenarioLoader, MissingRequiredElement) {
    const std::string m = errorOf(
        with(R"(<simulation duration="50 s" integrator="rk_merson" accuracy="1e-5" output_interval="1 ms" seed="1"/>)",
             "<!-- no simulation -->"));
    expectContains(m, {"inline/t.xml:1:", "missing required element <simulation> in <scenario>"});
}

TEST(ScenarioLoader, MissingRequiredAttribute) {
    const std::string m = errorOf(with(R"(<trajectory type="atan_sine" )", "<trajectory "));
    expectContains(m, {"inline/t.xml:12:", "<trajectory> attribute 'type'", "required", "atan_sine, constant"});
}

TEST(ScenarioLoader, DuplicateElement) {
    const std::string m = errorOf(with(R"(<sensor quantization="5 nm"/>)", R"(<trajectory type="constant"/>)"));
    expectContains(m, {"inline/t.xml:16:", "duplicate element <trajectory> in <scenario>", "inline/t.xml:12"});
}

TEST(ScenarioLoader, NotANumber) {
    const std::string m = errorOf(with(R"(mass="30 kg")", R"(mass="heavy")"));
    expectContains(m, {"inline/t.xml:3:", "<mechanics> attribute 'mass'", "expected a mass", "got 'heavy'"});
}

TEST(ScenarioLoader, WrongUnitNamesTheDimension) {
    const std::string m = errorOf(with(R"(mass="30 kg")", R"(mass="30 mm")"));
    EXPECT_EQ(m,
              "inline/t.xml:3: <mechanics> attribute 'mass': expected a mass in one of kg, g (a bare number is in kg), "
              "got '30 mm'");
}

TEST(ScenarioLoader, OutOfRangeSaysTheRange) {
    const std::string m = errorOf(with(R"(mass="30 kg")", R"(mass="-3 kg")"));
    EXPECT_EQ(m, "inline/t.xml:3: <mechanics> attribute 'mass': expected a mass > 0 kg, got '-3 kg'");
    expectContains(errorOf(with(R"(Ts="0.5 ms")", R"(Ts="0 ms")")), {"inline/t.xml:13:", "'Ts'", "> 0 s"});
    expectContains(errorOf(with("ki=\"500 V/(m*s)\"", "ki=\"-1\"")),
                   {"inline/t.xml:14:", "<law>", "'ki'", ">= 0 V/(m*s)"});
}

TEST(ScenarioLoader, ChamberThatWouldEmptyNamesAreaAndStroke) {
    const std::string m = errorOf(with(R"(total_volume="1.2e-4 m3")", R"(total_volume="7e-5 m3")"));
    expectContains(m, {"inline/t.xml:4:", "'total_volume'", "area*stroke", "chamber empties", "'area'", "'stroke'",
                       "got '7e-5 m3'"});
}

TEST(ScenarioLoader, SupplyBelowReturnNamesBoth) {
    const std::string m = errorOf(with(R"(Ps="10 MPa" Pr="0 Pa")", R"(Ps="1 bar" Pr="2 bar")"));
    expectContains(m, {"inline/t.xml:6:", "<supply> attribute 'Ps'", "<supply> attribute 'Pr'", "got '1 bar'"});
}

TEST(ScenarioLoader, FrictionOrderingNamesBothFields) {
    expectContains(errorOf(with(R"(fs="300 N")", R"(fs="50 N")")),
                   {"inline/t.xml:9:", "'fs'", "'fc'", ">= fc = 100 N"});
    expectContains(errorOf(with(R"(b2="80 s/m")", R"(b2="600 s/m")")), {"inline/t.xml:9:", "'b1'", "'b2'"});
}

TEST(ScenarioLoader, IntegersAreStrictAndRanged) {
    expectContains(errorOf(with(R"(order="2")", R"(order="2.5")")),
                   {"inline/t.xml:7:", "'order'", "an integer", "'2.5'"});
    expectContains(errorOf(with(R"(order="2")", R"(order="3")")), {"inline/t.xml:7:", "from 0 to 2"});
    expectContains(errorOf(with(R"(seed="1")", R"(seed="-1")")), {"inline/t.xml:17:", "'seed'", ">= 0"});
}

TEST(ScenarioLoader, InfinityOnlyForTheBristleRateCap) {
    const ScenarioSpec s = parseScenario(with(R"(b2="80 s/m")", R"(b2="80 s/m" bristle_rate_cap="1e4 1/s")"), kFile);
    EXPECT_EQ(s.plant.actuator.bristleRateCap_per_s, 1e4);
    expectContains(errorOf(with(R"(b2="80 s/m")", R"(b2="80 s/m" sigma0="inf")")),
                   {"inline/t.xml:9:", "'sigma0'", "finite"});
    expectContains(errorOf(with(R"(b2="80 s/m")", R"(b2="80 s/m" bristle_rate_cap="0")")),
                   {"'bristle_rate_cap'", "> 0 1/s"});
}

TEST(ScenarioLoader, BooleanIsTrueOrFalse) {
    expectContains(errorOf(with(R"(enabled="true")", R"(enabled="yes")")),
                   {"inline/t.xml:10:", "'enabled'", "true or false"});
}

TEST(ScenarioLoader, AccuracyAndIntegratorAreChecked) {
    expectContains(errorOf(with(R"(accuracy="1e-5")", R"(accuracy="0.5")")),
                   {"inline/t.xml:17:", "'accuracy'", "in [1e-14, 0.1]"});
    // Finer than double precision holds: refused, not left to the integrator to fail on.
    expectContains(errorOf(with(R"(accuracy="1e-5")", R"(accuracy="1e-300")")),
                   {"inline/t.xml:17:", "'accuracy'", "in [1e-14, 0.1]", "'1e-300'"});
    EXPECT_EQ(errorOf(with(R"(accuracy="1e-5")", R"(accuracy="1e-14")")), "");
    expectContains(errorOf(with(R"(integrator="rk_merson")", R"(integrator="euler")")),
                   {"inline/t.xml:17:", "'integrator'", "rk_merson, rk3, rk2, cpodes, verlet", "'euler'"});
}

TEST(ScenarioLoader, OutputIntervalMustBeAMultipleOfTsAndNamesBoth) {
    const std::string m = errorOf(with(R"(output_interval="1 ms")", R"(output_interval="0.7 ms")"));
    expectContains(m, {"inline/t.xml:17:", "'output_interval'", "integer multiple of Ts",
                       "<controller> attribute 'Ts' at inline/t.xml:13"});
    EXPECT_NO_THROW(parseScenario(with(R"(output_interval="1 ms")", R"(output_interval="1.5 ms")"), kFile));
}

TEST(ScenarioLoader, InitialStrokeInsideTheStroke) {
    expectContains(errorOf(with(R"(initial_stroke="0 mm")", R"(initial_stroke="44 mm")")),
                   {"inline/t.xml:3:", "'initial_stroke'", "stroke/2 = 0.044 m",
                    "<cylinder> attribute 'stroke' at inline/t.xml:4"});
}

TEST(ScenarioLoader, AttributeOnAContinuationLineReportsThatLine) {
    const std::string m = errorOf(with(R"(rated_drop="70 bar")", "\n           rated_drop=\"-70 bar\""));
    expectContains(m, {"inline/t.xml:8:", "<valve> attribute 'rated_drop'"});
}

TEST(ScenarioLoader, TextInsideAnElementIsAnError) {
    expectContains(errorOf(with(R"(<sensor quantization="5 nm"/>)", R"(<sensor>5 nm</sensor>)")),
                   {"inline/t.xml:16:", "unexpected text", "<sensor>"});
}

TEST(ScenarioLoader, PlantFileAndInlineChildrenContradict) {
    const std::string m = errorOf(with("<plant>", R"(<plant file="models/bench_default.xml">)"));
    // The referenced file does not exist next to inline/t.xml: the missing file is reported first.
    expectContains(m, {"inline/t.xml:2:", "'file'", "inline/models/bench_default.xml"});

    const std::string scenario = with("<plant>", R"(<plant file="models/bench_default.xml">)");
    try {
        parseScenario(scenario, kSourceDir + "/scenarios/x.xml");
        FAIL() << "accepted both file= and inline children";
    } catch (const InputError& e) {
        expectContains(e.what(), {"x.xml:2:", "<plant> attribute 'file'", "not both", "<mechanics>"});
    }
}

// ---- plant files --------------------------------------------------------------------------------

TEST(PlantFiles, ResolvedRelativeToTheScenarioDirectory) {
    const fs::path d = scratchDir("relative");
    writeFile(d / "plants/heavy.xml", "<plant>\n  <mechanics mass=\"45 kg\"/>\n</plant>\n");
    writeFile(d / "cases/run.xml", withPlantFile("../plants/heavy.xml"));
    const ScenarioSpec s = loadScenario((d / "cases/run.xml").string());
    EXPECT_EQ(s.plant.mass_kg, 45.0);
    EXPECT_EQ(s.name, "run");
    EXPECT_EQ(fs::path(s.plant.sourceFile), d / "plants/heavy.xml");
}

TEST(PlantFiles, AMissingPlantFileNamesIt) {
    const fs::path d = scratchDir("missing");
    writeFile(d / "s.xml", "<scenario>\n  <plant file=\"nowhere/p.xml\"/>\n</scenario>\n");
    expectContains(loadErrorOf(d / "s.xml"), {"s.xml:2:", "<plant> attribute 'file'", "nowhere/p.xml", "No such file"});
    expectContains(loadErrorOf(d / "absent.xml"), {"absent.xml: cannot read", "No such file"});
}

TEST(PlantFiles, ErrorsInsideThePlantFileNameThatFileAndTheStrokeContradictionNamesBoth) {
    const fs::path d = scratchDir("two_files");
    writeFile(d / "p.xml", "<plant>\n  <cylinder stroke=\"10 mm\" total_volume=\"1e-4 m3\"/>\n</plant>\n");
    writeFile(d / "bad.xml", "<plant>\n\n  <fluid bulk_modulus=\"-1\"/>\n</plant>\n");
    writeFile(d / "s.xml", withPlantFile("p.xml"));
    expectContains(loadErrorOf(d / "s.xml"), {"s.xml:3: <trajectory> attribute 'amplitude'", "stroke/2 = 0.005 m",
                                              "<cylinder> attribute 'stroke' at ", "p.xml:2"});
    try {
        loadPlant((d / "bad.xml").string());
        FAIL();
    } catch (const InputError& e) {
        expectContains(e.what(), {"bad.xml:3: <fluid> attribute 'bulk_modulus'", "in (0, 1e+10] Pa"});
    }
}

// ---- overrides ------------------------------------------------------------------------------------

TEST(Overrides, ParseOverride) {
    const Override o = parseOverride("controller.Ts=2e-4");
    EXPECT_EQ(o.path, "controller.Ts");
    EXPECT_EQ(o.value, "2e-4");
    EXPECT_EQ(parseOverride("plant.valve.natural_frequency=100 Hz").value, "100 Hz");
    for (const char* bad : {"controller.Ts", "=1", "controller.Ts=", "controller..Ts=1", ".Ts=1"}) {
        try {
            parseOverride(bad);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("--set ", 0), 0u) << e.what();
        }
    }
    expectContains(errorOf(kScenario, {{"controller.", "1"}}), {"--set controller.=1:", "PATH=VALUE"});
}

TEST(Overrides, ChangeTheValuesOfAnInlineScenario) {
    const ScenarioSpec s = parseScenario(kScenario, kFile,
                                         {{"controller.Ts", "0.25 ms"},
                                          {"controller.law.kp", "2000"},
                                          {"plant.valve.order", "1"},
                                          {"plant.friction.sigma0", "1e8"},
                                          {"sensor.noise_std", "2 nm"},
                                          {"trajectory.amplitude", "5 mm"},
                                          {"simulation.duration", "3 s"},
                                          {"plant.end_stops.enabled", "false"},
                                          {"name", "renamed"}});
    EXPECT_EQ(s.controller.samplePeriod_s, 0.25e-3);
    EXPECT_EQ(std::get<PIGains>(s.controller.composition.law).kp_V_per_m, 2000.0);
    EXPECT_EQ(s.plant.actuator.valve.order, 1);
    EXPECT_EQ(s.plant.actuator.lugre.sigma0_N_per_m, 1e8);
    EXPECT_EQ(s.sensor.noiseStd_m, 2e-9);
    EXPECT_EQ(s.trajectory.amplitude_m, 5e-3);
    EXPECT_EQ(s.simulation.duration_s, 3.0);
    EXPECT_FALSE(s.plant.actuator.endStops.enabled);
    EXPECT_EQ(s.name, "renamed");
}

TEST(Overrides, CreateAnOptionalElement) {
    const std::string noSensor = with(R"(<sensor quantization="5 nm"/>)", "");
    const ScenarioSpec s = parseScenario(noSensor, kFile, {{"sensor.delay_samples", "2"}});
    EXPECT_EQ(s.sensor.delaySamples, 2);
    EXPECT_EQ(s.sensor.quantization_m, 5e-9); // the rest keeps its default
}

TEST(Overrides, ReachIntoTheReferencedPlantFile) {
    const ScenarioSpec s = loadScenario(
        kSourceDir + "/scenarios/normal_pi.xml",
        {{"plant.valve.order", "0"}, {"plant.supply.Ps", "200 bar"}, {"plant.file", "models/bench_default.xml"}});
    EXPECT_EQ(s.plant.actuator.valve.order, 0);
    EXPECT_EQ(s.plant.actuator.supplyPressure_Pa, 2e7);
}

TEST(Overrides, ABadValueNamesTheOverride) {
    EXPECT_EQ(errorOf(kScenario, {{"controller.Ts", "-1"}}), "--set controller.Ts=-1: expected a time > 0 s, got '-1'");
    expectContains(errorOf(kScenario, {{"plant.valve.order", "2.5"}}), {"--set plant.valve.order=2.5:", "an integer"});
    expectContains(loadErrorOf(kSourceDir + "/scenarios/normal_pi.xml", {{"plant.mechanics.mass", "30 mm"}}),
                   {"--set plant.mechanics.mass=30 mm: expected a mass in one of kg, g"});
}

TEST(Overrides, AnOverrideThatBreaksACrossCheckIsBlamed) {
    const std::string m = errorOf(kScenario, {{"controller.Ts", "0.3 ms"}});
    expectContains(m, {"--set controller.Ts=0.3 ms: <simulation> attribute 'output_interval' at inline/t.xml:17",
                       "integer multiple of Ts"});
    expectContains(
        errorOf(kScenario, {{"plant.cylinder.stroke", "10 mm"}}),
        {"--set plant.cylinder.stroke=10 mm: <trajectory> attribute 'amplitude' at inline/t.xml:12", "stroke/2"});
    expectContains(errorOf(kScenario, {{"plant.cylinder.stroke", "200 mm"}}),
                   {"--set plant.cylinder.stroke=200 mm: <cylinder> attribute 'total_volume' at inline/t.xml:4",
                    "chamber empties"});
}

TEST(Overrides, UnknownAttributeOrElementNamesThePathAndWhatExists) {
    expectContains(errorOf(kScenario, {{"controller.Tss", "1"}}),
                   {"--set controller.Tss=1:", "unknown attribute 'Tss' on <controller>", "type, name, Ts"});
    expectContains(errorOf(kScenario, {{"plant.valves.order", "1"}}),
                   {"--set plant.valves.order=1:", "unknown element <valves> in <plant>", "valve"});
}

TEST(Overrides, CannotCreateARequiredElement) {
    const std::string noTrajectory =
        with(R"(<trajectory type="atan_sine" amplitude="10 mm" frequency="3.14 rad/s"/>)", "");
    expectContains(errorOf(noTrajectory, {{"trajectory.type", "constant"}}),
                   {"--set trajectory.type=constant:", "no <trajectory>", "required"});
}

// Controllers as compositions (docs/controllers.md): a meaningless combination cannot be written,
// and each refusal names the file, the line and the block.
TEST(ControllerCompositions, MeaninglessOrContradictoryBlocksAreRefusedNamingTheLine) {
    const std::string ctl =
        "  <controller type=\"PI\" Ts=\"0.5 ms\">\n    <law kp=\"1500 V/m\" ki=\"500 V/(m*s)\"/>\n  </controller>";
    auto controller = [&](const std::string& text) { return with(ctl, text); };
    // Neither type= nor name=, and both.
    expectContains(errorOf(controller("  <controller Ts=\"0.5 ms\">\n    <law kp=\"1\"/>\n  </controller>")),
                   {"inline/t.xml:13:", "needs type= (OFALuGre, OFAC, ESOC, PI", "or name="});
    expectContains(errorOf(controller(
                       "  <controller type=\"PI\" name=\"mine\" Ts=\"0.5 ms\">\n    <law kp=\"1\"/>\n  </controller>")),
                   {"inline/t.xml:13", "'name'", "either type=", "not both"});
    // A named composition's kinds are fixed: another kind is a contradiction naming type=.
    expectContains(
        errorOf(controller(
            "  <controller type=\"PI\" Ts=\"0.5 ms\">\n    <law type=\"arc\" k1=\"100 1/s\"/>\n  </controller>")),
        {"inline/t.xml:14", "<law> attribute 'type'", "'pi', the kind of the paper's 'PI'", "name="});
    expectContains(
        errorOf(controller(
            "  <controller type=\"ESOC\" Ts=\"0.5 ms\">\n    <band_limit bandwidth=\"600 rad/s\"/>\n  </controller>")),
        {"inline/t.xml:14", "<band_limit> contradicts", "the paper's ESOC has none"});
    expectContains(errorOf(controller("  <controller type=\"ESOC\" Ts=\"0.5 ms\">\n    <valve_lead "
                                      "time_constant=\"0.45 ms\"/>\n  </controller>")),
                   {"inline/t.xml:14", "<valve_lead> contradicts", "the paper's ESOC has none"});
    expectContains(
        errorOf(controller(
            "  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\"/>\n    <law type=\"esoc\"/>\n"
            "    <valve_lead/>\n  </controller>")),
        {"inline/t.xml:16", "<valve_lead>: expected time_constant="});
    expectContains(errorOf(controller("  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <law type=\"pi\"/>\n"
                                      "    <valve_lead time_constant=\"0.3 ms\"/>\n  </controller>")),
                   {"inline/t.xml:13", "takes no <valve_lead>"});
    // The ESO's identifier: bounds in order.
    expectContains(
        errorOf(controller("  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\">\n"
                           "      <identify leakage_min=\"3e-11 m3/(s*Pa)\" leakage_max=\"2e-12 m3/(s*Pa)\"/>\n"
                           "    </estimator>\n    <law type=\"esoc\"/>\n  </controller>")),
        {"inline/t.xml:15", "leakage_max", "leakage_max > leakage_min"});
    expectContains(
        errorOf(controller(
            "  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\">\n"
            "      <identify flow_gain_min=\"1.1\"/>\n    </estimator>\n    <law type=\"esoc\"/>\n  </controller>")),
        {"inline/t.xml:15", "flow_gain_min"});
    // Own compositions: the law is required, the blocks must fit it.
    expectContains(errorOf(controller(
                       "  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\"/>\n  </controller>")),
                   {"inline/t.xml:13", "missing required element <law>"});
    expectContains(errorOf(controller("  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"paper\"/>\n   "
                                      " <law type=\"esoc\"/>\n  </controller>")),
                   {"inline/t.xml:13", "'mine'", "<law type=\"esoc\"> needs <estimator type=\"eso\">"});
    expectContains(errorOf(controller("  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\"/>\n    "
                                      "<friction type=\"lugre\"/>\n    <law type=\"arc\"/>\n  </controller>")),
                   {"inline/t.xml:13", "<friction type=\"lugre\"> needs an <adaptation>"});
    // An option that does nothing for the kind is an unknown attribute.
    expectContains(errorOf(controller("  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\" "
                                      "omega1=\"0.01 m/s2\"/>\n    <law type=\"esoc\"/>\n  </controller>")),
                   {"inline/t.xml:14", "unknown attribute 'omega1' on <estimator>"});
    // The frozen adaptation takes theta(0) only.
    expectContains(
        errorOf(controller(
            "  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\"/>\n    <friction "
            "type=\"viscous\"/>\n"
            "    <adaptation type=\"frozen\">\n      <theta3 initial=\"150 1/s\" gamma=\"2e3\"/>\n    </adaptation>\n"
            "    <law type=\"arc\"/>\n  </controller>")),
        {"inline/t.xml:17", "unknown attribute 'gamma' on <theta3>"});
    // And a well-formed own composition loads, its blocks as written.
    const ScenarioSpec s = parseScenario(
        controller(
            "  <controller name=\"mine\" Ts=\"0.5 ms\">\n    <estimator type=\"eso\" omega0=\"700 rad/s\">\n"
            "      <identify leakage_min=\"1e-12 m3/(s*Pa)\" leakage_max=\"4e-11 m3/(s*Pa)\" flow_gain_max=\"1.3\" "
            "time_constant=\"3 s\"/>\n"
            "    </estimator>\n"
            "    <friction type=\"viscous\" velocity=\"reference\"/>\n    <adaptation type=\"frozen\">\n"
            "      <theta3 initial=\"120 1/s\"/>\n    </adaptation>\n    <band_limit bandwidth=\"300 rad/s\"/>\n"
            "    <law type=\"arc\" k1=\"100 1/s\"/>\n    <valve_lead time_constant=\"0.45 ms\"/>\n  </controller>"),
        kFile);
    const ControllerComposition& c = s.controller.composition;
    EXPECT_EQ(c.name, "mine");
    EXPECT_EQ(std::get<ESOEstimatorParameters>(c.estimator).omega0_rad_per_s, 700.0);
    const auto& id = *std::get<ESOEstimatorParameters>(c.estimator).identify;
    EXPECT_EQ(id.leakageMin_m3_per_s_Pa, 1e-12);
    EXPECT_EQ(id.leakageMax_m3_per_s_Pa, 4e-11);
    EXPECT_EQ(id.flowGainMin, 0.8); // the default
    EXPECT_EQ(id.flowGainMax, 1.3);
    EXPECT_EQ(id.timeConstant_s, 3.0);
    EXPECT_EQ(std::get<ViscousCompensationParameters>(c.friction).velocity, FrictionVelocity::Reference);
    EXPECT_EQ(std::get<FrozenAdaptationParameters>(c.adaptation).theta0[2], 120.0);
    EXPECT_EQ(std::get<FrozenAdaptationParameters>(c.adaptation).theta0[0], 8e6); // the paper's, not given
    EXPECT_EQ(c.bandLimit->bandwidth_rad_per_s, 300.0);
    EXPECT_EQ(std::get<ARCLawParameters>(c.law).k1_per_s, 100.0);
    EXPECT_EQ(std::get<ARCLawParameters>(c.law).k2s_per_s, 3000.0);
    EXPECT_DOUBLE_EQ(c.valveLead->timeConstant_s, 0.45e-3);
}

// --set reaches the blocks, and can switch a kind of an own composition's block.
TEST(ControllerCompositions, OverridesReachTheBlocks) {
    const ScenarioSpec s =
        loadScenario(kSourceDir + "/scenarios/normal_ofalugre.xml",
                     {parseOverride("controller.law.k1=150"), parseOverride("controller.estimator.omega0=800"),
                      parseOverride("controller.adaptation.theta3.gamma=2e5")});
    const ControllerComposition& c = s.controller.composition;
    EXPECT_EQ(std::get<ARCLawParameters>(c.law).k1_per_s, 150.0);
    EXPECT_EQ(std::get<ESOEstimatorParameters>(c.estimator).omega0_rad_per_s, 800.0);
    EXPECT_EQ(std::get<ProjectionAdaptationParameters>(c.adaptation).gamma[2], 2e5);
    // The tuned OFAC with the LuGre model instead of the viscous one: the block's velocity= stays.
    const ScenarioSpec lugre =
        loadScenario(kSourceDir + "/scenarios/normal_ofac.xml", {parseOverride("controller.friction.type=lugre")});
    EXPECT_EQ(std::get<LuGreCompensationParameters>(lugre.controller.composition.friction).velocity,
              FrictionVelocity::Reference);
    // An attribute the new kind does not have is refused, as in a file.
    expectContains(
        loadErrorOf(kSourceDir + "/scenarios/normal_ofac.xml", {parseOverride("controller.friction.type=none")}),
        {"normal_ofac.xml:15", "unknown attribute 'velocity' on <friction>"});
    // A named composition's kind cannot be switched: the --set is blamed.
    expectContains(
        loadErrorOf(kSourceDir + "/scenarios/normal_esoc.xml", {parseOverride("controller.friction.type=lugre")}),
        {"--set controller.friction.type=lugre", "'nominal', the kind of the paper's 'ESOC'"});
}

// --set plant.* varies the plant, not the controller's design model, which keeps the file's plant
// (a sweep's uncertainty is one the controller does not know); plant.file= chooses the file both use.
TEST(ScenarioLoader, PlantOverridesLeaveTheDesignPlantAsTheFileGivesIt) {
    const std::string file = HYDROSIM_SOURCE_DIR "/scenarios/normal_ofalugre.xml";
    const ScenarioSpec plain = loadScenario(file);
    EXPECT_EQ(plain.designPlant.mass_kg, plain.plant.mass_kg);
    const ScenarioSpec s =
        loadScenario(file, {{"plant.mechanics.mass", "45 kg"}, {"plant.fluid.bulk_modulus", "1.4e8 Pa"}});
    EXPECT_EQ(s.plant.mass_kg, 45.0);
    EXPECT_EQ(s.plant.actuator.bulkModulus_Pa, 1.4e8);
    EXPECT_EQ(s.designPlant.mass_kg, 30.0);
    EXPECT_EQ(s.designPlant.actuator.bulkModulus_Pa, 2e8);
    EXPECT_EQ(s.designPlant.sourceFile, s.plant.sourceFile);
    const ScenarioSpec other = loadScenario(
        file, {{"plant.file", HYDROSIM_SOURCE_DIR "/scenarios/models/c50_30.xml"}, {"plant.friction.fs", "350 N"}});
    EXPECT_FALSE(other.designPlant.actuator.doubleRod());
    EXPECT_EQ(other.designPlant.actuator.lugre.fs_N, 300.0);
    EXPECT_EQ(other.plant.actuator.lugre.fs_N, 350.0);
}

TEST(ScenarioLoader, ADesignModelBulkModulusChangesTheBenchsDesignPlantOnly) {
    const ScenarioSpec s = loadScenario(HYDROSIM_SOURCE_DIR "/scenarios/normal_ofalugre.xml",
                                        {{"controller.design_model.bulk_modulus", "2.6e8 Pa"}});
    EXPECT_EQ(s.designPlant.actuator.bulkModulus_Pa, 2.6e8);
    EXPECT_EQ(s.plant.actuator.bulkModulus_Pa, 2e8);
    try {
        loadScenario(HYDROSIM_SOURCE_DIR "/scenarios/normal_ofalugre.xml",
                     {{"controller.design_model.bulk_modulus", "0 Pa"}});
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--set controller.design_model.bulk_modulus=0 Pa: expected"),
                  std::string::npos)
            << e.what();
    }
}
