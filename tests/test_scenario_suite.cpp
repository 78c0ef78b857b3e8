// SPDX-License-Identifier: Apache-2.0
// `hydrosim test` and <expect> in scenario files (input/ExpectSpec.h, suite/): limits on the
// indexes, baselines with a tolerance, expected divergence, bad expectations as bad input before
// anything runs, the JUnit report, the same report for any --jobs, folder discovery, mechanism
// indexes, and the checks themselves on hand-written summaries. The scenarios are 1 s bench runs
// of a 1 Hz sine (and a 1 s boom), written into a scratch folder, so the file runs in seconds.
#include "CliHarness.h"

#include <hydrosim/suite/Expectations.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;
using nlohmann::ordered_json;

const std::string kSource = HYDROSIM_SOURCE_DIR;
const std::string kPlant = kSource + "/scenarios/models/bench_default.xml";
const std::string kDivergingPlant =
    // A load above Ps*A without end stops: the chamber it pulls on cavitates within milliseconds
    // (tests/test_cli.cpp, DivergenceStopsWithExitCode3AndNoOutputs).
    "<plant><end_stops enabled=\"false\"/><external_load type=\"constant\" force=\"-20e3 N\"/></plant>";

fs::path scratch(const std::string& name) { return hydrosim::testing::scratch("suite", name); }

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

// A 1 s bench scenario: a 5 mm, 1 Hz sine under the PI of scenarios/normal_pi.xml. `expect` starts
// at line 8, so the first element inside a multi-line <expect> is at line 9.
std::string bench(const std::string& name, const std::string& expect, const std::string& plant = "") {
    return "<scenario name=\"" + name +
           "\">\n" // 1
           "  " +
           (plant.empty() ? "<plant file=\"" + kPlant + "\"/>" : plant) +
           "\n" // 2
           "  <trajectory type=\"sine\" amplitude=\"5 mm\" frequency=\"6.2832 rad/s\"/>\n" // 3
           "  <controller type=\"PI\" Ts=\"0.5 ms\">\n" // 4
           "    <law kp=\"1500 V/m\" ki=\"500 V/(m*s)\"/>\n" // 5
           "  </controller>\n" // 6
           "  <simulation duration=\"1 s\"/>\n" // 7
           "  " +
           expect +
           "\n" // 8..
           "</scenario>\n";
}

// The boom of scenarios/mechanisms/boom_pi.xml following a 2.5 deg, 1 Hz cycle for 1 s (the same
// 0.1 m/s of stroke at most as its 10 deg, 4 s cycle), in dir/mechanisms with its URDF and plant
// copied beside it as in scenarios/. `expect` starts at line 19.
std::string boom(const std::string& name, const std::string& expect) {
    return "<scenario name=\"" + name +
           "\">\n" // 1
           "  <mechanism urdf=\"boom.urdf\">\n" // 2
           "    <gravity x=\"0 m/s2\" y=\"-9.81 m/s2\" z=\"0 m/s2\"/>\n" // 3
           "    <initial_pose><coordinate name=\"boom_joint\" value=\"30 deg\"/></initial_pose>\n" // 4
           "  </mechanism>\n" // 5
           "  <actuator name=\"boom\" mid_length=\"initial_pose\">\n" // 6
           "    <plant file=\"../models/c50_30.xml\"/>\n" // 7
           "    <barrel link=\"world\" x=\"0.15 m\" y=\"-0.30 m\" z=\"0 m\"/>\n" // 8
           "    <rod link=\"boom\" x=\"0.50 m\" y=\"-0.08 m\" z=\"0 m\"/>\n" // 9
           "    <controller type=\"PI\" Ts=\"0.5 ms\">\n" // 10
           "      <law kp=\"1200 V/m\" ki=\"20000 V/(m*s)\"/>\n" // 11
           "    </controller>\n" // 12
           "  </actuator>\n" // 13
           "  <reference>\n" // 14
           "    <coordinate name=\"boom_joint\" type=\"atan_sine\" amplitude=\"2.5 deg\" frequency=\"6.2832 rad/s\""
           " ramp_time_constant=\"0.1 s\"/>\n" // 15
           "  </reference>\n" // 16
           "  <simulation duration=\"1 s\" integrator=\"rk3\" accuracy=\"1e-3\" output_interval=\"1 ms\"/>\n" // 17
           "  <!-- line 18 -->\n" // 18
           "  " +
           expect +
           "\n" // 19..
           "</scenario>\n";
}

void copyBoomFiles(const fs::path& dir) {
    fs::create_directories(dir / "mechanisms");
    fs::create_directories(dir / "models");
    fs::copy_file(kSource + "/scenarios/mechanisms/boom.urdf", dir / "mechanisms/boom.urdf");
    fs::copy_file(kSource + "/scenarios/models/c50_30.xml", dir / "models/c50_30.xml");
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// What the result lines print a value as (suite/Expectations.cpp).
std::string g6(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// The summary.json of a normal `hydrosim run` of file.
ordered_json runSummary(const fs::path& file, const fs::path& dir) {
    const Result r = runHydrosim("run " + file.string() + " --out " + (dir / "run_out").string(), dir);
    EXPECT_NE(r.exitCode, 2) << r.err;
    EXPECT_NE(r.exitCode, 3) << r.err;
    const std::string text = slurp(dir / "run_out/summary.json");
    EXPECT_FALSE(text.empty()) << "no summary from hydrosim run " << file << ": " << r.err;
    return text.empty() ? ordered_json() : ordered_json::parse(text);
}

std::string test(const std::string& args) { return "test " + args; }

// Bad input: exit 2, nothing run (nothing on stdout: the header line comes after every file and
// baseline is checked), one line on stderr, exactly this.
void expectBadInput(const Result& r, const std::string& message) {
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_EQ(r.out, "") << "something ran";
    EXPECT_EQ(r.err, "hydrosim: error: " + message + "\n");
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace

// ---- 1. limits on the indexes ----------------------------------------------------------------

TEST(ScenarioSuite, IndexLimitsPassOrFailNamingTheValueTheLimitAndTheIndexsFileAndLine) {
    const fs::path d = scratch("limits");
    const fs::path within = d / "within.xml", over = d / "over.xml", under = d / "under.xml", both = d / "both.xml";
    write(within, bench("within", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    write(over, bench("over", "<expect>\n    <index name=\"Me_mm\" max=\"0.01\"/>\n  </expect>"));
    // The failing <index> on line 10, after one that holds: the line is that of the failing one.
    write(
        under,
        bench("under",
              "<expect>\n    <index name=\"mu_mm\" max=\"10\"/>\n    <index name=\"Me_mm\" min=\"5\"/>\n  </expect>"));
    write(both, bench("both",
                      "<expect>\n    <index name=\"Me_mm\" max=\"0.01\"/>\n    <index name=\"mu_mm\" min=\"5\" "
                      "max=\"6\"/>\n  </expect>"));
    ordered_json s = runSummary(over, d);
    ASSERT_TRUE(s.contains("Me_mm") && s.contains("mu_mm")) << s.dump();
    const double Me = s["Me_mm"].get<double>(), mu = s["mu_mm"].get<double>();
    ASSERT_GT(Me, 0.01);
    ASSERT_LT(Me, 5); // the limits above are on either side of the run's value
    ASSERT_LT(mu, 5);

    const Result pass = runHydrosim(test(within.string() + " --jobs 1"), d);
    EXPECT_EQ(pass.exitCode, 0) << pass.out << pass.err;
    EXPECT_EQ(pass.out,
              "hydrosim test: 1 scenario with expectations on 1 parallel run\n"
              "PASS  within (" +
                  within.string() +
                  ", 2 checks)\n"
                  "hydrosim test: 1 passed, 0 failed, 0 runs failed unexpectedly\n");
    EXPECT_EQ(pass.err, "");

    const Result fail = runHydrosim(test(over.string() + " --jobs 1"), d);
    EXPECT_EQ(fail.exitCode, 1) << fail.out << fail.err;
    EXPECT_EQ(fail.out,
              "hydrosim test: 1 scenario with expectations on 1 parallel run\n"
              "FAIL  over: Me_mm = " +
                  g6(Me) + " > max 0.01 (" + over.string() +
                  ":9)\n"
                  "hydrosim test: 0 passed, 1 failed, 0 runs failed unexpectedly\n");
    EXPECT_EQ(fail.err, "");

    const Result low = runHydrosim(test(under.string()), d);
    EXPECT_EQ(low.exitCode, 1) << low.out << low.err;
    const auto lowLines = lines(low.out);
    ASSERT_EQ(lowLines.size(), 3u) << low.out;
    EXPECT_EQ(lowLines[1], "FAIL  under: Me_mm = " + g6(Me) + " < min 5 (" + under.string() + ":10)");

    // Every failing expectation of a scenario, in file order, on its one line.
    const Result two = runHydrosim(test(both.string()), d);
    EXPECT_EQ(two.exitCode, 1) << two.out << two.err;
    const auto twoLines = lines(two.out);
    ASSERT_EQ(twoLines.size(), 3u) << two.out;
    EXPECT_EQ(twoLines[1], "FAIL  both: Me_mm = " + g6(Me) + " > max 0.01 (" + both.string() +
                               ":9); mu_mm = " + g6(mu) + " < min 5 (" + both.string() + ":10)");
}

// ---- 2. baselines ----------------------------------------------------------------------------

TEST(ScenarioSuite, UpdateBaselinesWritesTheRunsIndexesAndLaterRunsAreHeldToThemWithinTheTolerance) {
    const fs::path d = scratch("baseline");
    const fs::path file = d / "s.xml", baseline = d / "baselines/s.json"; // baselines/ does not exist yet
    auto scenario = [&](const std::string& tolerance) {
        write(file, bench("base", "<expect baseline=\"baselines/s.json\" tolerance=\"" + tolerance +
                                      "\">\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    };
    scenario("5 %");
    ordered_json s = runSummary(file, d);
    ASSERT_TRUE(s.contains("Me_mm")) << s.dump();

    const Result update = runHydrosim(test(file.string() + " --update-baselines --jobs 1"), d);
    ASSERT_EQ(update.exitCode, 0) << update.out << update.err;
    EXPECT_EQ(update.out,
              "hydrosim test: 1 scenario with expectations on 1 parallel run\n"
              "PASS  base (" +
                  file.string() +
                  ", 2 checks)\n"
                  "baseline written: " +
                  baseline.string() +
                  "\n"
                  "hydrosim test: 1 passed, 0 failed, 0 runs failed unexpectedly\n");
    ASSERT_TRUE(fs::is_regular_file(baseline));
    ordered_json b = ordered_json::parse(slurp(baseline));
    EXPECT_EQ(b["scenario"], "base");
    ASSERT_TRUE(b["indexes"].is_object()) << b.dump();
    std::vector<std::string> keys;
    for (const auto& item : b["indexes"].items()) keys.push_back(item.key());
    // The bench's summary has a mechanism's shape: its one actuator "cylinder", and the worst.
    EXPECT_EQ(keys, (std::vector<std::string>{"worst.Me_mm", "worst.mu_mm", "worst.sigma_mm", "worst.u_max_V",
                                              "worst.saturated_fraction", "worst.u_max_run_V", "cylinder.Me_mm",
                                              "cylinder.mu_mm", "cylinder.sigma_mm", "cylinder.u_max_V",
                                              "cylinder.saturated_fraction", "cylinder.u_max_run_V"}));
    for (const std::string& k : keys) {
        const std::string bare = k.substr(k.find('.') + 1);
        const double stored = b["indexes"][k].get<double>(), ran = s[bare].get<double>();
        EXPECT_NEAR(stored, ran, 1e-12 * std::abs(ran)) << k << ": the baseline is not the run's summary";
    }
    const double Me = b["indexes"]["worst.Me_mm"].get<double>();
    ASSERT_GT(Me, 0);

    // Against it: the <index>, the status and the twelve baseline indexes.
    const Result again = runHydrosim(test(file.string()), d);
    EXPECT_EQ(again.exitCode, 0) << again.out << again.err;
    EXPECT_NE(again.out.find("\nPASS  base (" + file.string() + ", 14 checks)\n"), std::string::npos) << again.out;

    // A baseline 10 % lower: this run is 11 % worse than it, beyond 5 %.
    ordered_json edited = b;
    edited["indexes"]["worst.Me_mm"] = 0.9 * Me;
    write(baseline, edited.dump(2));
    const Result regressed = runHydrosim(test(file.string()), d);
    EXPECT_EQ(regressed.exitCode, 1) << regressed.out << regressed.err;
    const auto rl = lines(regressed.out);
    ASSERT_EQ(rl.size(), 3u) << regressed.out;
    EXPECT_EQ(rl[1], "FAIL  base: worst.Me_mm = " + g6(Me) + ", beyond 5 % above the baseline " + g6(0.9 * Me) + " (" +
                         baseline.string() + ")");

    // A wider tolerance admits it.
    scenario("20 %");
    const Result tolerant = runHydrosim(test(file.string()), d);
    EXPECT_EQ(tolerant.exitCode, 0) << tolerant.out << tolerant.err;
    EXPECT_NE(tolerant.out.find("\nPASS  base (" + file.string() + ", 14 checks)\n"), std::string::npos)
        << tolerant.out;

    // --update-baselines does not read the baseline it rewrites: a broken one is replaced.
    write(baseline, "{ not json");
    const Result rewrite = runHydrosim(test(file.string() + " --update-baselines"), d);
    EXPECT_EQ(rewrite.exitCode, 0) << rewrite.out << rewrite.err;
    EXPECT_EQ(slurp(baseline), b.dump(2) + "\n");
}

// A scenario's expectations with a baseline, checked after --update-baselines succeeded, must be
// checkable: `hydrosim test --update-baselines F` exiting 0 and then `hydrosim test F` being bad
// input (a missing baseline) leaves a suite that cannot be made to run.
// BUG (suite/ScenarioSuite.cpp collectSuite, apps/hydrosim_main.cpp testCommand): a scenario with
// baseline= and <status is="diverged"/> passes under --update-baselines but no baseline is written
// (the run has no summary), so every later `hydrosim test` stops with exit 2. The loader could
// refuse baseline= with <status is="diverged"/> (nothing to compare), or the suite could not need
// the file for such a scenario; either makes this pass.
TEST(ScenarioSuite, AScenarioThatPassesUnderUpdateBaselinesCanBeTestedAfterwards) {
    const fs::path d = scratch("divergedbaseline");
    const fs::path file = d / "dv.xml";
    write(file,
          bench("dv", "<expect baseline=\"dv.json\">\n    <status is=\"diverged\"/>\n  </expect>", kDivergingPlant));
    const Result update = runHydrosim(test(file.string() + " --update-baselines"), d);
    if (update.exitCode == 2) {
        // Refused as contradictory before anything runs: fine, as long as it says so.
        EXPECT_EQ(update.out, "");
        EXPECT_NE(update.err.find(file.string() + ":8"), std::string::npos) << update.err;
        return;
    }
    ASSERT_EQ(update.exitCode, 0) << update.out << update.err;
    const Result after = runHydrosim(test(file.string()), d);
    EXPECT_EQ(after.exitCode, 0) << "hydrosim test --update-baselines passed, then hydrosim test says:\n"
                                 << after.out << after.err;
}

// ---- 3. divergence ---------------------------------------------------------------------------

TEST(ScenarioSuite, AScenarioMayBeExpectedToDivergeAndAnUnexpectedDivergenceIsExit3) {
    const fs::path d = scratch("diverge");
    const fs::path diverges = d / "dv.xml", unexpected = d / "dvok.xml", calm = d / "calm.xml";
    write(diverges, bench("dv", "<expect>\n    <status is=\"diverged\"/>\n  </expect>", kDivergingPlant));
    write(unexpected, bench("dvok", "<expect>\n    <status is=\"ok\"/>\n  </expect>", kDivergingPlant));
    write(calm, bench("calm", "<expect>\n    <status is=\"diverged\"/>\n  </expect>"));

    // It does diverge: hydrosim run says so with exit 3.
    const Result run = runHydrosim("run " + diverges.string() + " --out " + (d / "o").string(), d);
    ASSERT_EQ(run.exitCode, 3) << run.err;
    ASSERT_TRUE(startsWith(run.err, "hydrosim: simulation failed at t = ")) << run.err;
    ASSERT_TRUE(endsWith(run.err, "\n"));
    const std::string failure = run.err.substr(std::string("hydrosim: ").size(), run.err.size() - 11);

    const Result expected = runHydrosim(test(diverges.string()), d);
    EXPECT_EQ(expected.exitCode, 0) << expected.out << expected.err;
    EXPECT_NE(expected.out.find("\nPASS  dv (" + diverges.string() + ", 1 check)\n"), std::string::npos)
        << expected.out;

    const Result error = runHydrosim(test(unexpected.string()), d);
    EXPECT_EQ(error.exitCode, 3) << error.out << error.err;
    const auto el = lines(error.out);
    ASSERT_EQ(el.size(), 3u) << error.out;
    EXPECT_EQ(el[1], "ERROR dvok: " + failure + " (" + unexpected.string() + ")");
    EXPECT_EQ(el[2], "hydrosim test: 0 passed, 0 failed, 1 run failed unexpectedly");

    const Result ranToTheEnd = runHydrosim(test(calm.string()), d);
    EXPECT_EQ(ranToTheEnd.exitCode, 1) << ranToTheEnd.out << ranToTheEnd.err;
    const auto cl = lines(ranToTheEnd.out);
    ASSERT_EQ(cl.size(), 3u) << ranToTheEnd.out;
    // The location is the <expect>'s (ExpectSpec::where), line 8.
    EXPECT_EQ(cl[1], "FAIL  calm: status: expected the run to diverge, it ran to the end (" + calm.string() + ":8)");

    // An unexpected divergence outranks a failed expectation: exit 3.
    EXPECT_EQ(runHydrosim(test(calm.string() + " " + unexpected.string()), d).exitCode, 3);
}

// ---- 4. bad expectations ---------------------------------------------------------------------

TEST(ScenarioSuite, BadExpectationsAreBadInputNamingFileLineAndAttributeBeforeAnythingRuns) {
    const fs::path d = scratch("bad");
    // A good scenario first, each bad one after it: that nothing is printed shows nothing ran.
    const fs::path good = d / "good.xml";
    write(good, bench("good", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    int n = 0;
    auto check = [&](const std::string& expect, const std::string& message /* with @ for the file */) {
        const fs::path file = d / ("bad" + std::to_string(++n) + ".xml");
        write(file, bench("bad", expect));
        std::string m = message;
        for (std::size_t at; (at = m.find('@')) != std::string::npos;) m.replace(at, 1, file.string());
        SCOPED_TRACE(expect);
        expectBadInput(runHydrosim(test(good.string() + " " + file.string()), d), m);
    };
    const std::string names = "Me_mm, mu_mm, sigma_mm, u_max_V, saturated_fraction, u_max_run_V";
    const std::string qualified = ", alone (the worst) or after one of cylinder, worst and a dot";
    check(
        "<expect>\n    <index name=\"Me_m\" max=\"1\"/>\n  </expect>",
        "@:9: <index> attribute 'name': expected an index of the run's summary: " + names + qualified + ", got 'Me_m'");
    // A bench's one actuator is "cylinder": no other name.
    check("<expect>\n    <index name=\"boom.Me_mm\" max=\"1\"/>\n  </expect>",
          "@:9: <index> attribute 'name': expected an index of the run's summary: " + names + qualified +
              ", got 'boom.Me_mm'");
    check("<expect>\n    <index name=\"Me_mm\" min=\"2\" max=\"1\"/>\n  </expect>",
          "@:9: <index> attribute 'max': expected max >= min (<index> attribute 'min' at @:9 is '2'), got '1'");
    check("<expect>\n    <index name=\"Me_mm\"/>\n  </expect>",
          "@:9: <index name='Me_mm'>: expected min=, max= or both");
    check("<expect>\n    <index max=\"1\"/>\n  </expect>", "@:9: <index> attribute 'name' is required");
    check("<expect>\n    <index name=\"Me_mm\" max=\"1 mm\"/>\n  </expect>",
          "@:9: <index> attribute 'max': expected a dimensionless number (no unit), got '1 mm'");
    check("<expect tolerance=\"5 %\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>",
          "@:8: <expect> attribute 'tolerance': expected no tolerance without a baseline=, got '5 %'");
    check("<expect baseline=\"b.json\" tolerance=\"-5 %\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>",
          "@:8: <expect> attribute 'tolerance': expected a relative tolerance from 0 to 1000 %, got '-5 %'");
    check("<expect>\n    <status is=\"maybe\"/>\n  </expect>",
          "@:9: <status> attribute 'is': expected one of ok, diverged, got 'maybe'");
    check("<expect>\n    <status is=\"ok\"/>\n    <status is=\"ok\"/>\n  </expect>",
          "@:10: duplicate element <status> in <expect> (the first is at @:9)");
    check("<expect baseline=\"\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>",
          "@:8: <expect> attribute 'baseline': expected the name of a baseline JSON file, got ''");

    // tolerance="abc": the message goes on with what the quantity parser says about it.
    {
        const fs::path file = d / "abc.xml";
        write(
            file,
            bench(
                "bad",
                "<expect baseline=\"b.json\" tolerance=\"abc\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>"));
        const Result r = runHydrosim(test(good.string() + " " + file.string()), d);
        EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
        EXPECT_EQ(r.out, "");
        EXPECT_TRUE(startsWith(
            r.err, "hydrosim: error: " + file.string() +
                       ":8: <expect> attribute 'tolerance': expected a relative tolerance such as '5 %' or 0.05 ("))
            << r.err;
        EXPECT_TRUE(endsWith(r.err, "), got 'abc'\n")) << r.err;
    }

    // A missing baseline: say how to make one. It is resolved beside the scenario file.
    {
        const fs::path file = d / "nobaseline.xml";
        write(file,
              bench("bad",
                    "<expect baseline=\"baselines/none.json\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>"));
        expectBadInput(runHydrosim(test(good.string() + " " + file.string()), d),
                       file.string() + ":8: <expect> attribute 'baseline': expected a readable baseline file (" +
                           (d / "baselines/none.json").string() +
                           ": No such file or directory); write it with hydrosim test --update-baselines");
    }

    // A malformed baseline: not JSON, not an object, no "indexes".
    for (const std::string& text :
         {std::string("{\"indexes\": "), std::string("[1, 2]"), std::string("{\"Me_mm\": 1}")}) {
        SCOPED_TRACE(text);
        const fs::path file = d / "malformed.xml", json = d / "malformed.json";
        write(json, text);
        write(file,
              bench("bad", "<expect baseline=\"malformed.json\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>"));
        expectBadInput(runHydrosim(test(good.string() + " " + file.string()), d),
                       json.string() +
                           ": expected a baseline JSON object with \"indexes\" (from hydrosim test "
                           "--update-baselines), referred to by <expect> at " +
                           file.string() + ":8");
    }

    // A baseline whose "indexes" would check nothing, or that a run could not be held to: refused
    // before anything runs, naming the file and the key.
    const std::vector<std::pair<std::string, std::string>> badIndexes = {
        {"{}", "\"indexes\": expected an object of at least one index"},
        {"{\"Me_mm\": \"0.1\"}", "\"indexes\".\"Me_mm\": expected a number >= 0, got \"0.1\""},
        {"{\"Me_mm\": [1]}", "\"indexes\".\"Me_mm\": expected a number >= 0, got [1]"},
        {"{\"Me_mx\": 1}", "\"indexes\": expected the name of an index of the run's summary, got \"Me_mx\""},
        {"{\"boom.Me_mm\": 1}", "\"indexes\": expected the name of an index of the run's summary, got \"boom.Me_mm\""}};
    for (const auto& [indexes, message] : badIndexes) {
        SCOPED_TRACE(indexes);
        const fs::path file = d / "badindexes.xml", json = d / "badindexes.json";
        write(json, "{\"scenario\": \"bad\", \"indexes\": " + indexes + "}");
        write(file, bench("bad",
                          "<expect baseline=\"badindexes.json\">\n    <index name=\"Me_mm\" max=\"1\"/>\n  </expect>"));
        expectBadInput(runHydrosim(test(good.string() + " " + file.string()), d),
                       json.string() + ": " + message + " (referred to by <expect> at " + file.string() + ":8)");
    }

    // A mechanism's index with a prefix that is neither worst nor one of its actuators.
    {
        copyBoomFiles(d / "m");
        const fs::path file = d / "m/mechanisms/nosuch.xml";
        write(file, boom("boom_bad",
                         "<expect>\n    <index name=\"boom.mu_mm\" max=\"1\"/>\n    <index name=\"nosuch.Me_mm\" "
                         "max=\"1\"/>\n  </expect>"));
        expectBadInput(runHydrosim(test(good.string() + " " + file.string()), d),
                       file.string() + ":21: <index> attribute 'name': expected an index of the run's summary: " +
                           names + ", alone (the worst) or after one of worst, boom and a dot, got 'nosuch.Me_mm'");
    }

    // A file given by name must have an <expect> (in a folder it would be skipped).
    {
        const fs::path file = d / "noexpect.xml";
        write(file, bench("plain", "<!-- no expect -->"));
        expectBadInput(runHydrosim(test(good.string() + " " + file.string()), d),
                       file.string() + ": no <expect> in the scenario: nothing for hydrosim test to check");
    }

    // The same file twice.
    expectBadInput(runHydrosim(test(good.string() + " " + good.string()), d), good.string() + ": given twice");
}

// Exit 2 is "bad input before anything runs" (hydrosim run checks its output folder before the
// simulation: test_cli.cpp, AnUnusableOutputFolderIsBadInputBeforeTheSimulation).
// BUG (apps/hydrosim_main.cpp testCommand, suite/JUnitReport.cpp writeJUnit): a --junit FILE that
// cannot be written is found only after every scenario has run (their PASS/FAIL lines printed, the
// results then lost with no summary line), and the message names the temporary file
// "FILE.tmpPID" instead of FILE.
TEST(ScenarioSuite, AnUnwritableJUnitFileIsBadInputBeforeAnythingRuns) {
    const fs::path d = scratch("junitdir");
    const fs::path file = d / "s.xml", junit = d / "nosuchdir/report.xml";
    write(file, bench("s", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    const Result r = runHydrosim(test(file.string() + " --junit " + junit.string()), d);
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << "the scenarios ran before the report's path was checked:\n"
                                                     << r.out;
    EXPECT_NE(r.err.find(junit.string() + ":"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << "names the temporary file: " << r.err;
}

// ---- 5. JUnit --------------------------------------------------------------------------------

TEST(ScenarioSuite, JUnitReportHasTheCountsTheCasesAndTheAttributesTheSchemasRequire) {
    const fs::path d = scratch("junit");
    const fs::path pass = d / "s/1pass.xml", fail = d / "s/2fail.xml", error = d / "s/3error.xml";
    write(pass, bench("passing", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    // A min failure: its message has a '<', which the XML must carry through.
    write(fail, bench("failing", "<expect>\n    <index name=\"Me_mm\" min=\"5\"/>\n  </expect>"));
    write(error, bench("erroring", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>", kDivergingPlant));
    const fs::path junit = d / "report.xml";
    const Result r = runHydrosim(test((d / "s").string() + " --jobs 2 --junit " + junit.string()), d);
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 5u) << r.out;
    EXPECT_EQ(out[4], "hydrosim test: 1 passed, 1 failed, 1 run failed unexpectedly; JUnit report " + junit.string());
    const std::string failPrefix = "FAIL  failing: ", errorPrefix = "ERROR erroring: ",
                      errorSuffix = " (" + error.string() + ")";
    ASSERT_TRUE(startsWith(out[2], failPrefix)) << out[2];
    ASSERT_TRUE(startsWith(out[3], errorPrefix) && endsWith(out[3], errorSuffix)) << out[3];
    const std::string failMessage = out[2].substr(failPrefix.size());
    const std::string errorMessage =
        out[3].substr(errorPrefix.size(), out[3].size() - errorPrefix.size() - errorSuffix.size());
    EXPECT_NE(failMessage.find(" < min 5 (" + fail.string() + ":9)"), std::string::npos) << failMessage;
    // No temporary file is left beside the report.
    for (const auto& e : fs::directory_iterator(d))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();

    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(junit.string().c_str()), tinyxml2::XML_SUCCESS) << slurp(junit);
    auto attr = [](const tinyxml2::XMLElement* e, const char* name) {
        const char* v = e ? e->Attribute(name) : nullptr;
        return v ? std::string(v) : std::string("(absent)");
    };
    const tinyxml2::XMLElement* suites = doc.RootElement();
    ASSERT_NE(suites, nullptr);
    EXPECT_STREQ(suites->Name(), "testsuites");
    EXPECT_EQ(attr(suites, "tests"), "3");
    EXPECT_EQ(attr(suites, "failures"), "1");
    EXPECT_EQ(attr(suites, "errors"), "1");
    const tinyxml2::XMLElement* suite = suites->FirstChildElement("testsuite");
    ASSERT_NE(suite, nullptr);
    EXPECT_EQ(suite->NextSiblingElement("testsuite"), nullptr);
    EXPECT_EQ(attr(suite, "tests"), "3");
    EXPECT_EQ(attr(suite, "failures"), "1");
    EXPECT_EQ(attr(suite, "errors"), "1");
    // <testsuite>'s required attributes: name and tests (Jenkins junit-4.xsd); name, tests, errors,
    // skipped and failures (Surefire's surefire-test-report-3.0.xsd).
    for (const char* a : {"name", "tests", "errors", "skipped", "failures"})
        EXPECT_NE(suite->Attribute(a), nullptr) << "<testsuite> without its required attribute " << a;

    std::vector<const tinyxml2::XMLElement*> cases;
    for (auto* c = suite->FirstChildElement(); c; c = c->NextSiblingElement()) {
        EXPECT_STREQ(c->Name(), "testcase");
        cases.push_back(c);
    }
    ASSERT_EQ(cases.size(), 3u);
    const std::vector<std::string> names = {"passing", "failing", "erroring"};
    const std::vector<fs::path> files = {pass, fail, error};
    for (std::size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE(names[i]);
        // <testcase>'s required attributes: name (both schemas), time (Surefire); classname is
        // what CI systems group by.
        for (const char* a : {"name", "classname", "time"})
            EXPECT_NE(cases[i]->Attribute(a), nullptr) << "<testcase> without " << a;
        EXPECT_EQ(attr(cases[i], "name"), names[i]);
        std::string classname = files[i].string();
        for (char& ch : classname)
            if (ch == '/') ch = '.';
        EXPECT_EQ(attr(cases[i], "classname"), classname);
        // <failure> and <error> require type (Surefire).
        for (const char* child : {"failure", "error"})
            for (auto* f = cases[i]->FirstChildElement(child); f; f = f->NextSiblingElement(child))
                EXPECT_NE(f->Attribute("type"), nullptr) << "<" << child << "> without type";
    }
    EXPECT_EQ(cases[0]->FirstChildElement("failure"), nullptr);
    EXPECT_EQ(cases[0]->FirstChildElement("error"), nullptr);
    ASSERT_NE(cases[0]->FirstChildElement("system-out"), nullptr);
    EXPECT_NE(
        std::string(cases[0]->FirstChildElement("system-out")->GetText()).find("ok    status ok: ran to the end\n"),
        std::string::npos);

    const tinyxml2::XMLElement* failure = cases[1]->FirstChildElement("failure");
    ASSERT_NE(failure, nullptr);
    EXPECT_EQ(failure->NextSiblingElement("failure"), nullptr);
    EXPECT_EQ(cases[1]->FirstChildElement("error"), nullptr);
    EXPECT_EQ(attr(failure, "type"), "expectation");
    EXPECT_EQ(attr(failure, "message"), failMessage);

    const tinyxml2::XMLElement* err = cases[2]->FirstChildElement("error");
    ASSERT_NE(err, nullptr);
    EXPECT_EQ(err->NextSiblingElement("error"), nullptr);
    EXPECT_EQ(cases[2]->FirstChildElement("failure"), nullptr);
    EXPECT_EQ(attr(err, "message"), errorMessage);
    EXPECT_TRUE(startsWith(errorMessage, "simulation failed at t = ")) << errorMessage;
}

// ---- 6. the same report for any number of jobs -----------------------------------------------

TEST(ScenarioSuite, OneJobAndThreeJobsGiveTheSameLinesInFileOrderAndTheSameJUnitFile) {
    const fs::path d = scratch("jobs");
    const fs::path s = d / "s";
    // b and d diverge within milliseconds: with three jobs they end before a and c, whose lines
    // still come first.
    write(s / "a.xml", bench("a_passes", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    write(s / "b.xml", bench("b_errors", "<expect>\n    <status is=\"ok\"/>\n  </expect>", kDivergingPlant));
    write(s / "c.xml", bench("c_fails", "<expect>\n    <index name=\"Me_mm\" max=\"0.01\"/>\n  </expect>"));
    write(s / "d.xml", bench("d_diverges", "<expect>\n    <status is=\"diverged\"/>\n  </expect>", kDivergingPlant));
    write(s / "e.xml", bench("e_fails_min", "<expect>\n    <index name=\"sigma_mm\" min=\"3\"/>\n  </expect>"));
    const fs::path junit = d / "report.xml";
    const Result one = runHydrosim(test(s.string() + " --jobs 1 --junit " + junit.string()), d);
    EXPECT_EQ(one.exitCode, 3) << one.out << one.err;
    const std::string junitOne = slurp(junit);
    fs::remove(junit);
    const Result three = runHydrosim(test(s.string() + " --jobs 3 --junit " + junit.string()), d);
    EXPECT_EQ(three.exitCode, 3) << three.out << three.err;
    EXPECT_EQ(slurp(junit), junitOne);
    EXPECT_FALSE(junitOne.empty());

    auto l1 = lines(one.out), l3 = lines(three.out);
    ASSERT_EQ(l1.size(), 7u) << one.out;
    ASSERT_EQ(l3.size(), 7u) << three.out;
    // The header says how many jobs; everything after it is the same.
    EXPECT_EQ(l1[0], "hydrosim test: 5 scenarios with expectations on 1 parallel run");
    EXPECT_EQ(l3[0], "hydrosim test: 5 scenarios with expectations on 3 parallel runs");
    EXPECT_EQ(std::vector<std::string>(l1.begin() + 1, l1.end()), std::vector<std::string>(l3.begin() + 1, l3.end()));
    const std::vector<std::string> starts = {
        "PASS  a_passes (", "ERROR b_errors: ", "FAIL  c_fails: ", "PASS  d_diverges (", "FAIL  e_fails_min: "};
    for (std::size_t i = 0; i < starts.size(); ++i) EXPECT_TRUE(startsWith(l1[1 + i], starts[i])) << l1[1 + i];
    EXPECT_EQ(l1[6], "hydrosim test: 2 passed, 2 failed, 1 run failed unexpectedly; JUnit report " + junit.string());
    EXPECT_EQ(one.err, three.err);
}

// ---- 7. folders ------------------------------------------------------------------------------

TEST(ScenarioSuite, AFolderIsSearchedRecursivelySkippingFilesWithoutExpectInSortedPathOrder) {
    const fs::path d = scratch("folder");
    const fs::path s = d / "s";
    // Written out of order, named against the order of their paths.
    write(s / "z.xml", bench("first_name", "<expect>\n    <index name=\"Me_mm\" max=\"10\"/>\n  </expect>"));
    write(s / "m/c.xml", bench("second_name", "<expect>\n    <index name=\"mu_mm\" max=\"10\"/>\n  </expect>"));
    write(s / "a.xml", bench("third_name", "<expect>\n    <status is=\"ok\"/>\n  </expect>"));
    // Skipped: a scenario without <expect>, a plant file, and files that are not .xml.
    write(s / "b_plain.xml", bench("plain", "<!-- no expect -->"));
    fs::copy_file(kPlant, s / "m/plant.xml");
    write(s / "notes.txt", "<scenario><expect/></scenario>");
    write(s / "baseline.json", "{}");
    const Result r = runHydrosim(test(s.string() + " --jobs 2"), d);
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(r.out,
              "hydrosim test: 3 scenarios with expectations on 2 parallel runs (2 files without <expect> skipped)\n"
              "PASS  third_name (" +
                  (s / "a.xml").string() +
                  ", 1 check)\n"
                  "PASS  second_name (" +
                  (s / "m/c.xml").string() +
                  ", 2 checks)\n"
                  "PASS  first_name (" +
                  (s / "z.xml").string() +
                  ", 2 checks)\n"
                  "hydrosim test: 3 passed, 0 failed, 0 runs failed unexpectedly\n");
    EXPECT_EQ(r.err, "");

    // A folder with nothing to test is bad input.
    const fs::path empty = d / "empty";
    write(empty / "plain.xml", bench("plain", "<!-- no expect -->"));
    expectBadInput(runHydrosim(test(empty.string()), d), "no scenario with an <expect> in " + empty.string());
}

// ---- 8. mechanisms ---------------------------------------------------------------------------

TEST(ScenarioSuite, AMechanismsPerActuatorAndWorstIndexesAreChecked) {
    const fs::path d = scratch("mechanism");
    copyBoomFiles(d);
    const fs::path pass = d / "mechanisms/pass.xml", fail = d / "mechanisms/fail.xml";
    write(pass, boom("boom_pass",
                     "<expect baseline=\"../baselines/pass.json\">\n"
                     "    <index name=\"boom.mu_mm\" max=\"5\"/>\n"
                     "    <index name=\"worst.sigma_mm\" max=\"5\"/>\n"
                     "    <index name=\"u_max_run_V\" max=\"10\"/>\n"
                     "  </expect>"));
    write(fail, boom("boom_fail",
                     "<expect>\n"
                     "    <index name=\"boom.sigma_mm\" max=\"5\"/>\n"
                     "    <index name=\"boom.mu_mm\" max=\"0.1\"/>\n"
                     "    <index name=\"Me_mm\" max=\"0.2\"/>\n"
                     "  </expect>"));
    ordered_json s = runSummary(fail, d);
    ASSERT_TRUE(s.contains("actuators") && s["actuators"].contains("boom") && s.contains("worst")) << s.dump();
    const double mu = s["actuators"]["boom"]["mu_mm"].get<double>(), Me = s["worst"]["Me_mm"].get<double>();
    ASSERT_GT(mu, 0.1);
    ASSERT_LT(mu, 5);
    ASSERT_GT(Me, 0.2);
    ASSERT_LT(s["actuators"]["boom"]["u_max_run_V"].get<double>(), 10);

    const Result r = runHydrosim(test(pass.string() + " " + fail.string() + " --update-baselines --jobs 2"), d);
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    const auto l = lines(r.out);
    ASSERT_EQ(l.size(), 5u) << r.out;
    EXPECT_EQ(l[1], "PASS  boom_pass (" + pass.string() + ", 4 checks)");
    EXPECT_EQ(l[2], "FAIL  boom_fail: boom.mu_mm = " + g6(mu) + " > max 0.1 (" + fail.string() +
                        ":21); Me_mm = " + g6(Me) + " > max 0.2 (" + fail.string() + ":22)");
    EXPECT_EQ(l[3], "baseline written: " + (d / "baselines/pass.json").string());

    // A mechanism's baseline: the worst's indexes, then each actuator's.
    ordered_json b = ordered_json::parse(slurp(d / "baselines/pass.json"));
    std::vector<std::string> keys;
    for (const auto& item : b["indexes"].items()) keys.push_back(item.key());
    std::vector<std::string> expected;
    for (const char* owner : {"worst.", "boom."})
        for (const char* n : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction", "u_max_run_V"})
            expected.push_back(std::string(owner) + n);
    EXPECT_EQ(keys, expected);
    EXPECT_NEAR(b["indexes"]["boom.mu_mm"].get<double>(), mu, 1e-12 * mu);
    EXPECT_NEAR(b["indexes"]["worst.Me_mm"].get<double>(), Me, 1e-12 * Me);
    EXPECT_EQ(b["indexes"]["worst.u_max_run_V"], s["actuators"]["boom"]["u_max_run_V"]);

    // Against the baseline: 4 checks and 12 baseline indexes.
    const Result again = runHydrosim(test(pass.string()), d);
    EXPECT_EQ(again.exitCode, 0) << again.out << again.err;
    EXPECT_NE(again.out.find("\nPASS  boom_pass (" + pass.string() + ", 16 checks)\n"), std::string::npos) << again.out;
}

// ---- 9. the checks on hand-written summaries -------------------------------------------------

TEST(ScenarioSuite, SummaryIndexReadsABenchsFieldsAndAMechanismsActuatorsAndWorst) {
    using hydrosim::summaryIndex;
    const ordered_json bench = ordered_json::parse(R"({
        "scenario": "b", "Me_mm": 0.5, "mu_mm": 0.3, "sigma_mm": 0.1, "u_max_V": 2.0,
        "saturated_fraction": 0.0, "u_max_run_V": 3.0, "controller": "PI"})");
    EXPECT_EQ(summaryIndex(bench, "Me_mm"), 0.5);
    EXPECT_EQ(summaryIndex(bench, "saturated_fraction"), 0.0);
    EXPECT_EQ(summaryIndex(bench, "u_max_run_V"), 3.0);
    EXPECT_EQ(summaryIndex(bench, "worst.Me_mm"), 0.5); // a bench is its own worst
    EXPECT_EQ(summaryIndex(bench, "boom.Me_mm"), std::nullopt);
    EXPECT_EQ(summaryIndex(bench, "nosuch"), std::nullopt);
    EXPECT_EQ(summaryIndex(bench, "controller"), std::nullopt); // not a number
    EXPECT_EQ(summaryIndex(ordered_json(), "Me_mm"), std::nullopt);
    EXPECT_EQ(summaryIndex(ordered_json::array(), "Me_mm"), std::nullopt);

    // The worst's values differ from the largest over the actuators, to tell which is read.
    const ordered_json mechanism = ordered_json::parse(R"({
        "scenario": "m",
        "actuators": {
          "boom": {"controller": "PI", "Me_mm": 0.4, "mu_mm": 0.2, "sigma_mm": 0.05, "u_max_V": 4.0,
                   "saturated_fraction": 0.0, "u_max_run_V": 5.0},
          "arm":  {"controller": "PI", "Me_mm": 0.7, "mu_mm": 0.1, "sigma_mm": 0.02, "u_max_V": 6.0,
                   "saturated_fraction": 0.25, "u_max_run_V": 6.5},
          "bucket": {"controller": "PI", "Me_mm": 0.1, "u_max_run_V": "n/a"}
        },
        "worst": {"Me_mm": 0.75, "mu_mm": 0.21, "sigma_mm": 0.06, "u_max_V": 6.1, "saturated_fraction": 0.3}})");
    EXPECT_EQ(summaryIndex(mechanism, "Me_mm"), 0.75); // bare: the worst's
    EXPECT_EQ(summaryIndex(mechanism, "worst.Me_mm"), 0.75);
    EXPECT_EQ(summaryIndex(mechanism, "saturated_fraction"), 0.3);
    EXPECT_EQ(summaryIndex(mechanism, "boom.Me_mm"), 0.4);
    EXPECT_EQ(summaryIndex(mechanism, "arm.saturated_fraction"), 0.25);
    EXPECT_EQ(summaryIndex(mechanism, "boom.u_max_run_V"), 5.0);
    // u_max_run_V has no worst: the largest over the actuators (those that have a number).
    EXPECT_EQ(summaryIndex(mechanism, "u_max_run_V"), 6.5);
    EXPECT_EQ(summaryIndex(mechanism, "worst.u_max_run_V"), 6.5);
    EXPECT_EQ(summaryIndex(mechanism, "bucket.u_max_run_V"), std::nullopt);
    EXPECT_EQ(summaryIndex(mechanism, "bucket.sigma_mm"), std::nullopt);
    EXPECT_EQ(summaryIndex(mechanism, "nosuch.Me_mm"), std::nullopt);
    EXPECT_EQ(summaryIndex(mechanism, "boom.nosuch"), std::nullopt);
    EXPECT_EQ(summaryIndex(mechanism, "nosuch"), std::nullopt);

    // What a baseline stores: the worst's six, then each actuator's that it has, in their order.
    const ordered_json stored = hydrosim::summaryIndexes(mechanism), benchStored = hydrosim::summaryIndexes(bench);
    std::vector<std::string> keys;
    for (const auto& item : stored.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{
                        "worst.Me_mm", "worst.mu_mm", "worst.sigma_mm", "worst.u_max_V", "worst.saturated_fraction",
                        "worst.u_max_run_V", "boom.Me_mm", "boom.mu_mm", "boom.sigma_mm", "boom.u_max_V",
                        "boom.saturated_fraction", "boom.u_max_run_V", "arm.Me_mm", "arm.mu_mm", "arm.sigma_mm",
                        "arm.u_max_V", "arm.saturated_fraction", "arm.u_max_run_V", "bucket.Me_mm"}));
    EXPECT_EQ(stored.value("worst.u_max_run_V", 0.0), 6.5);
    keys.clear();
    for (const auto& item : benchStored.items()) keys.push_back(item.key());
    EXPECT_EQ(keys,
              (std::vector<std::string>{"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction", "u_max_run_V"}));
}

TEST(ScenarioSuite, CheckBaselineAllowsTheRelativeToleranceAndOneNanoAbsoluteAboveAZeroBaseline) {
    hydrosim::ExpectSpec e;
    e.present = true;
    e.baselineFile = "b.json";
    e.tolerance = 0.05;
    auto run = [&](const ordered_json& baseline, double value, const char* index = "saturated_fraction") {
        ordered_json summary;
        summary[index] = value;
        return hydrosim::checkBaseline(e, baseline, summary);
    };
    const ordered_json zero = {{"indexes", {{"saturated_fraction", 0.0}}}};
    for (double v : {0.0, 5e-10, 1e-9}) {
        const auto c = run(zero, v);
        ASSERT_EQ(c.size(), 1u);
        EXPECT_TRUE(c[0].passed) << v << ": " << c[0].message;
        EXPECT_EQ(c[0].kind, hydrosim::ExpectationCheck::Kind::Baseline);
        EXPECT_EQ(c[0].index, "saturated_fraction");
    }
    EXPECT_EQ(run(zero, 0.0)[0].message, "saturated_fraction = 0 within 5 % above the baseline 0 (b.json)");
    for (double v : {2e-9, 1e-6}) {
        const auto c = run(zero, v);
        ASSERT_EQ(c.size(), 1u);
        EXPECT_FALSE(c[0].passed) << v << ": " << c[0].message;
    }
    EXPECT_EQ(run(zero, 1e-6)[0].message, "saturated_fraction = 1e-06, beyond 5 % above the baseline 0 (b.json)");

    // Relative: at most 5 % above; below is always fine (lower is better).
    const ordered_json one = {{"indexes", {{"Me_mm", 1.0}}}};
    EXPECT_TRUE(run(one, 1.05, "Me_mm")[0].passed);
    EXPECT_TRUE(run(one, 0.2, "Me_mm")[0].passed);
    EXPECT_FALSE(run(one, 1.0501, "Me_mm")[0].passed);

    // A baseline index the run does not have, and a baseline without indexes.
    const auto missing = run(one, 1.0, "mu_mm");
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_FALSE(missing[0].passed);
    EXPECT_EQ(missing[0].message, "Me_mm: in the baseline b.json but not in the run's summary");
    const auto none = hydrosim::checkBaseline(e, ordered_json::object(), ordered_json{{"Me_mm", 1.0}});
    ASSERT_EQ(none.size(), 1u);
    EXPECT_FALSE(none[0].passed);
    EXPECT_EQ(none[0].message, "the baseline b.json has no \"indexes\"");
}

TEST(ScenarioSuite, CheckIndexesHoldsAtTheLimitsAndFailsANaNOrAMissingIndex) {
    hydrosim::ExpectSpec e;
    e.present = true;
    hydrosim::IndexExpectation x;
    x.index = "Me_mm";
    x.min = 0.1;
    x.max = 0.5;
    x.where = "f.xml:9";
    e.indexes = {x};
    auto check = [&](const ordered_json& summary) { return hydrosim::checkIndexes(e, summary).at(0); };
    EXPECT_TRUE(check({{"Me_mm", 0.5}}).passed);
    EXPECT_TRUE(check({{"Me_mm", 0.1}}).passed);
    EXPECT_EQ(check({{"Me_mm", 0.3}}).message, "Me_mm = 0.3 within [0.1, 0.5]");
    EXPECT_EQ(check({{"Me_mm", 0.7123}}).message, "Me_mm = 0.7123 > max 0.5 (f.xml:9)");
    EXPECT_EQ(check({{"Me_mm", 0.05}}).message, "Me_mm = 0.05 < min 0.1 (f.xml:9)");
    EXPECT_FALSE(check({{"Me_mm", std::nan("")}}).passed);
    const auto missing = check({{"mu_mm", 0.3}});
    EXPECT_FALSE(missing.passed);
    EXPECT_EQ(missing.message, "Me_mm: not in the run's summary (f.xml:9)");
    e.indexes[0].min.reset();
    EXPECT_EQ(check({{"Me_mm", 0.3}}).message, "Me_mm = 0.3 within (-inf, 0.5]");
}
