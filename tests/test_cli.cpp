// The hydrosim executable: outputs, determinism, exit codes and error messages.
#include "CliHarness.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;

fs::path scratch(const std::string& name) { return hydrosim::testing::scratch("cli", name); }

const std::string kSource = HYDROSIM_SOURCE_DIR;
const std::string kNormal = kSource + "/scenarios/normal_pi.xml";

// A scenario with an inline plant whose line numbers the tests know.
std::string scenarioWith(const std::string& plantLines, const std::string& simulation = "duration=\"0.1 s\"") {
    return "<scenario name=\"t\">\n"                                                   // line 1
           "  <plant>\n"                                                                // line 2
           + plantLines +                                                               // line 3..
           "  </plant>\n"
           "  <trajectory type=\"atan_sine\" amplitude=\"10 mm\" frequency=\"3.14 rad/s\"/>\n"
           "  <controller type=\"PI\" Ts=\"0.5 ms\"><PI kp=\"1500\" ki=\"500\"/></controller>\n"
           "  <simulation " + simulation + "/>\n"
           "</scenario>\n";
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

void expectBadInput(const Result& r, const fs::path& outDir, const std::vector<std::string>& mentions) {
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_FALSE(fs::exists(outDir / "timeseries.csv"));
    EXPECT_FALSE(fs::exists(outDir / "summary.json"));
    // One line on stderr.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& m : mentions) EXPECT_NE(r.err.find(m), std::string::npos) << "missing '" << m << "' in: " << r.err;
}

} // namespace

TEST(Cli, RunWritesTheTimeseriesAndSummary) {
    const fs::path d = scratch("run");
    const Result r = runHydrosim("run " + kNormal + " --out " + (d / "o").string() + " --set simulation.duration=1", d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string csv = slurp(d / "o/timeseries.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("t,x1d,y,y_meas,e,u,xv,P1,P2,z,Ff", 0), 0u);
    // One row per 1 ms output interval over 1 s: t = 0 .. 0.999.
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1000);
    const auto j = nlohmann::json::parse(slurp(d / "o/summary.json"));
    for (const char* k : {"controller", "trajectory", "Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction",
                          "sim_time_s", "wall_time_s", "steps"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["controller"], "PI");
    EXPECT_NEAR(j["sim_time_s"].get<double>(), 1.0, 1e-9);
    EXPECT_NE(r.out.find("Me"), std::string::npos);
    // No temporary files are left behind.
    for (const auto& e : fs::directory_iterator(d / "o")) EXPECT_NE(e.path().filename().string()[0], '.');
}

TEST(Cli, IdenticalRunsGiveIdenticalFiles) {
    const fs::path d = scratch("determinism");
    const std::string args = " --set simulation.duration=0.5 --set sensor.noise_std=1e-6 --set simulation.seed=7";
    ASSERT_EQ(runHydrosim("run " + kNormal + " --out " + (d / "a").string() + args, d).exitCode, 0);
    ASSERT_EQ(runHydrosim("run " + kNormal + " --out " + (d / "b").string() + args, d).exitCode, 0);
    ASSERT_EQ(runHydrosim("run " + kNormal + " --out " + (d / "c").string() + args + " --set simulation.seed=8", d).exitCode, 0);
    EXPECT_EQ(slurp(d / "a/timeseries.csv"), slurp(d / "b/timeseries.csv"));
    EXPECT_NE(slurp(d / "a/timeseries.csv"), slurp(d / "c/timeseries.csv")) << "the seed must matter";
    auto a = nlohmann::json::parse(slurp(d / "a/summary.json")), b = nlohmann::json::parse(slurp(d / "b/summary.json"));
    a.erase("wall_time_s");
    b.erase("wall_time_s");
    EXPECT_EQ(a.dump(), b.dump());
}

TEST(Cli, MalformedXmlIsBadInput) {
    const fs::path d = scratch("malformed");
    write(d / "s.xml", "<scenario>\n  <plant>\n</scenario>\n");
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o", {"s.xml"});
}

TEST(Cli, UnknownAttributeNamesFileLineAndField) {
    const fs::path d = scratch("unknown");
    write(d / "s.xml", scenarioWith("    <mechanics mass=\"30 kg\" colour=\"red\"/>\n"));
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"s.xml:3", "mechanics", "colour"});
}

TEST(Cli, NegativeMassIsBadInput) {
    const fs::path d = scratch("mass");
    write(d / "s.xml", scenarioWith("    <mechanics mass=\"-3 kg\"/>\n"));
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"s.xml:3", "mass", "-3 kg"});
}

TEST(Cli, WrongUnitIsBadInput) {
    const fs::path d = scratch("unit");
    write(d / "s.xml", scenarioWith("    <supply Ps=\"10 mm\"/>\n"));
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"s.xml:3", "Ps", "mm"});
}

TEST(Cli, SupplyNotAboveReturnIsBadInput) {
    const fs::path d = scratch("ps");
    write(d / "s.xml", scenarioWith("    <supply Ps=\"1 MPa\" Pr=\"2 MPa\"/>\n"));
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"s.xml:3", "Ps", "Pr"});
}

TEST(Cli, NotANumberIsBadInput) {
    const fs::path d = scratch("nan");
    write(d / "s.xml", scenarioWith("    <cylinder stroke=\"NaN\"/>\n"));
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"s.xml:3", "stroke"});
}

TEST(Cli, BadOverrideNamesTheOverride) {
    const fs::path d = scratch("set");
    expectBadInput(runHydrosim("run " + kNormal + " --out " + (d / "o").string() + " --set controller.Ts=fast", d),
                   d / "o", {"--set controller.Ts=fast"});
    expectBadInput(runHydrosim("run " + kNormal + " --out " + (d / "o").string() + " --set controller.Tz=1e-3", d),
                   d / "o", {"controller.Tz"});
}

TEST(Cli, MissingFileAndUnknownOptionAreBadInput) {
    const fs::path d = scratch("missing");
    expectBadInput(runHydrosim("run " + (d / "nope.xml").string() + " --out " + (d / "o").string(), d), d / "o", {"nope.xml"});
    EXPECT_EQ(runHydrosim("run " + kNormal + " --frobnicate", d).exitCode, 2);
}

TEST(Cli, DivergenceStopsWithExitCode3AndNoOutputs) {
    // Without end stops a load above Ps*A (9 kN) pushes the rod through the cap.
    const fs::path d = scratch("diverge");
    const Result r = runHydrosim("run " + kNormal + " --out " + (d / "o").string() +
                                  " --set plant.end_stops.enabled=false --set plant.external_load.type=constant"
                                  " --set plant.external_load.force=-20e3 --set simulation.duration=2",
                              d);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("simulation failed at t ="), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("chamber"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "o/timeseries.csv"));
    EXPECT_FALSE(fs::exists(d / "o/summary.json"));
}
