// SPDX-License-Identifier: Apache-2.0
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
std::string scenarioWith(const std::string& plantLines, const std::string& simulation = "duration=\"2.1 s\"") {
    return "<scenario name=\"t\">\n" // line 1
           "  <plant>\n" // line 2
           + plantLines + // line 3..
           "  </plant>\n"
           "  <trajectory type=\"atan_sine\" amplitude=\"10 mm\" frequency=\"3.14 rad/s\"/>\n"
           "  <controller type=\"PI\" Ts=\"0.5 ms\"><law kp=\"1500\" ki=\"500\"/></controller>\n"
           "  <simulation " +
           simulation +
           "/>\n"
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
    const Result r =
        runHydrosim("run " + kNormal + " --out " + (d / "o").string() + " --set simulation.duration=2.1", d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string csv = slurp(d / "o/timeseries.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("t,x1d,y,y_meas,e,u,xv,P1,P2,z,Ff", 0), 0u);
    // One row per 1 ms output interval over 2.1 s (just over the reference's period): t = 0 .. 2.099.
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2100);
    const auto j = nlohmann::json::parse(slurp(d / "o/summary.json"));
    for (const char* k : {"controller", "trajectory", "Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction",
                          "sim_time_s", "wall_time_s", "steps"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["controller"], "PI");
    EXPECT_NEAR(j["sim_time_s"].get<double>(), 2.1, 1e-9);
    // A mechanism's shape as well: the bench's one actuator "cylinder" and the worst, the same numbers.
    ASSERT_EQ(j["actuators"].size(), 1u);
    const auto& a = j["actuators"]["cylinder"];
    EXPECT_EQ(a["controller"], "PI");
    EXPECT_EQ(a["design_mass_kg"], 30.0);
    for (const char* k : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"}) {
        EXPECT_EQ(a[k], j[k]) << k;
        EXPECT_EQ(j["worst"][k], j[k]) << k;
    }
    EXPECT_EQ(a["u_max_run_V"], j["u_max_run_V"]);
    EXPECT_NE(r.out.find("Me"), std::string::npos);
    // No temporary files are left behind.
    for (const auto& e : fs::directory_iterator(d / "o")) EXPECT_NE(e.path().filename().string()[0], '.');
}

TEST(Cli, IdenticalRunsGiveIdenticalFiles) {
    const fs::path d = scratch("determinism");
    const std::string args = " --set simulation.duration=2.1 --set sensor.noise_std=1e-6 --set simulation.seed=7";
    ASSERT_EQ(runHydrosim("run " + kNormal + " --out " + (d / "a").string() + args, d).exitCode, 0);
    ASSERT_EQ(runHydrosim("run " + kNormal + " --out " + (d / "b").string() + args, d).exitCode, 0);
    ASSERT_EQ(
        runHydrosim("run " + kNormal + " --out " + (d / "c").string() + args + " --set simulation.seed=8", d).exitCode,
        0);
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
    expectBadInput(runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"s.xml"});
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
    expectBadInput(runHydrosim("run " + (d / "nope.xml").string() + " --out " + (d / "o").string(), d), d / "o",
                   {"nope.xml"});
    EXPECT_EQ(runHydrosim("run " + kNormal + " --frobnicate", d).exitCode, 2);
}

TEST(Cli, TheBenchRefusesBadOptionsWithExitCode2) {
    const fs::path d = scratch("bench");
    Result r = runHydrosim("--runs 0 --mechanisms", d, "", HYDROSIM_BENCH_EXE);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--runs: Value 0 not in range 1 to 1000"), std::string::npos) << r.err;
    r = runHydrosim("--mechanisms --scenario " + kNormal, d, "", HYDROSIM_BENCH_EXE);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
    r = runHydrosim("--scenario " + (d / "nope.xml").string(), d, "", HYDROSIM_BENCH_EXE);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("nope.xml"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, ""); // nothing run
}

TEST(Cli, DivergenceStopsWithExitCode3AndNoOutputs) {
    // A load above Ps*A (9 kN) overwhelms the cylinder: the chamber it pulls on drops below the
    // return pressure until the oil would cavitate, where the model stops (before, without end
    // stops, the rod went on through the cap with P1 at -8.9 MPa).
    const fs::path d = scratch("diverge");
    const Result r = runHydrosim("run " + kNormal + " --out " + (d / "o").string() +
                                     " --set plant.end_stops.enabled=false --set plant.external_load.type=constant"
                                     " --set plant.external_load.force=-20e3 --set simulation.duration=2.1",
                                 d);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("simulation failed at t ="), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("would cavitate"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "o/timeseries.csv"));
    EXPECT_FALSE(fs::exists(d / "o/summary.json"));
}

// A plant whose fastest time scale no explicit step budget can follow is bad input, found at load
// time (before, a 1e-9 kg load ran until it hit the run-time budget): exit 2, naming the field.
TEST(Cli, APlantTooFastForTheStepBudgetIsBadInput) {
    const fs::path d = scratch("fast");
    for (const char* mass : {"1e-9", "1e-4"})
        expectBadInput(
            runHydrosim("run " + kNormal + " --out " + (d / "o").string() + " --set plant.mechanics.mass=" + mass, d),
            d / "o",
            {std::string("--set plant.mechanics.mass=") + mass, "at most 1000 steps per sample", "sigma2/M", "rk3"});
}

// What loading cannot foresee stops at run time with exit 3 and says why, instead of running for
// hours: a 2 g load passes the load-time check (its fastest steady time scale, sigma2/M = 2e6 1/s,
// needs 400 steps a sample) but at rest its bristles damp it at (sigma1 + sigma2)/M = 2e7 1/s,
// more than 1000 steps each sample; a bristle damping sigma1 of 1e11 N*s/m (at rest only, so not
// checked at load) never lets it reach its second sample (more than 10^5 steps between two).
TEST(Cli, APlantTooStiffForTheIntegratorStopsWithExitCode3) {
    const fs::path d = scratch("stiff");
    const Result damped = runHydrosim("run " + kNormal + " --out " + (d / "a").string() +
                                          " --set plant.friction.sigma1=1e11 --set simulation.duration=2.1",
                                      d);
    EXPECT_EQ(damped.exitCode, 3) << damped.err;
    EXPECT_NE(damped.err.find("more than 100000 steps between two samples"), std::string::npos) << damped.err;
    EXPECT_NE(damped.err.find("too stiff for rk3"), std::string::npos) << damped.err;
    const Result light = runHydrosim("run " + kNormal + " --out " + (d / "b").string() +
                                         " --set plant.mechanics.mass=2e-3 --set simulation.duration=2.1",
                                     d);
    EXPECT_EQ(light.exitCode, 3) << light.err;
    EXPECT_NE(light.err.find("beyond its budget of 1000 a sample over 200 samples"), std::string::npos) << light.err;
    EXPECT_FALSE(fs::exists(d / "b/timeseries.csv"));
    // One line each, without SimTK's source locations.
    EXPECT_EQ(std::count(light.err.begin(), light.err.end(), '\n'), 1) << light.err;
    EXPECT_EQ(std::count(damped.err.begin(), damped.err.end(), '\n'), 1) << damped.err;
}

// A path that is not UTF-8 cannot go into JSON as it is: it is written with U+FFFD in its place,
// after a complete run, instead of failing after the simulation with no outputs.
TEST(Cli, ANonUtf8PathIsWrittenWithReplacementCharacters) {
    const fs::path d = scratch("utf8");
    const fs::path dir = d / "case\xff";
    fs::create_directories(dir);
    fs::copy_file(kNormal, dir / "s.xml");
    fs::copy(kSource + "/scenarios/models", dir / "models", fs::copy_options::recursive);
    const Result r = runHydrosim(
        "run '" + (dir / "s.xml").string() + "' --out " + (d / "o").string() + " --set simulation.duration=2.1", d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string summary = slurp(d / "o/summary.json");
    EXPECT_NE(summary.find("case\xef\xbf\xbd/s.xml"), std::string::npos) << summary;
}

// An output folder that cannot take the outputs is bad input found before the simulation runs
// (nothing is printed about running it), with one line naming the path and why.
TEST(Cli, AnUnusableOutputFolderIsBadInputBeforeTheSimulation) {
    const fs::path d = scratch("outdir");
    write(d / "file", "x");
    fs::create_symlink(d / "nowhere" / "x", d / "dangling");
    fs::create_directories(d / "taken" / "summary.json");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {(d / "file").string(), "Not a directory"},
        {(d / "file" / "sub").string(), "Not a directory"},
        {"/dev/null", "Not a directory"},
        {(d / "dangling").string(), "symbolic link to"},
        {(d / std::string(300, 'n')).string(), "File name too long"},
        {(d / "taken").string(), "summary.json is not a regular file"}};
    for (const auto& [out, why] : cases) {
        const Result r = runHydrosim("run " + kNormal + " --out '" + out + "'", d);
        EXPECT_EQ(r.exitCode, 2) << out << ": " << r.err;
        EXPECT_NE(r.err.find(why), std::string::npos) << out << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.out.find("running"), std::string::npos) << "the simulation ran for " << out;
    }
    EXPECT_TRUE(fs::is_directory(d / "taken" / "summary.json"));
    EXPECT_FALSE(fs::exists(d / "taken" / "timeseries.csv"));
}

// --max-wall stops a run that takes longer (a 50 s run cannot finish in 0.2 s: that would be
// 250 times real time), with exit 3 and no outputs; a bad value is bad input.
TEST(Cli, MaxWallStopsALongRunWithExitCode3) {
    const fs::path d = scratch("maxwall");
    const Result r = runHydrosim("run " + kNormal + " --out " + (d / "o").string() + " --max-wall 0.2", d);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("of wall time (--max-wall 0.2 s)"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "o/timeseries.csv"));
    EXPECT_EQ(runHydrosim("run " + kNormal + " --max-wall -1", d).exitCode, 2);
    // NaN compares false with every bound: it must not pass as "no limit", here nor in compare.
    for (const char* command : {"run ", "compare normal --scenarios "}) {
        const std::string target = std::string(command) == "run " ? kNormal : HYDROSIM_SOURCE_DIR "/scenarios";
        const Result nan = runHydrosim(command + target + " --out " + (d / "n").string() + " --max-wall nan", d);
        EXPECT_EQ(nan.exitCode, 2) << command << nan.err;
        EXPECT_NE(nan.err.find("--max-wall"), std::string::npos) << nan.err;
        EXPECT_FALSE(fs::exists(d / "n"));
    }
}
