// SPDX-License-Identifier: Apache-2.0
// hydrosim sweep (docs/sweeps.md): the sweep file's validation, the sample values a seed gives
// (computed here from the documented transforms of std::mt19937_64), the Latin hypercube's
// strata, and the runner: job counts, resume, shards and merge giving byte-identical files.
#include "CliHarness.h"

#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/sweep/Sweep.h>
#include <hydrosim/sweep/SweepSpec.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <set>

namespace fs = std::filesystem;
using namespace hydrosim;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::scratch;
using hydrosim::testing::slurp;

namespace {

std::string errorOf(const std::string& xml) {
    try {
        parseSweep(xml, "s.xml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

const char* kHead = "<sweep name=\"t\" samples=\"4\">\n  <compare trajectory=\"normal\" scenarios=\".\"/>\n";

// The four tuned normal-trajectory files, made short: 2 s at 1 Hz, without their <expect>.
void writeShortScenarios(const fs::path& d) {
    for (const char* c : {"pi", "ofac", "esoc", "ofalugre"}) {
        std::string s = slurp(fs::path(HYDROSIM_SOURCE_DIR) / "scenarios" / (std::string("normal_") + c + ".xml"));
        s = std::regex_replace(s, std::regex("<expect[\\s\\S]*?</expect>"), "");
        s = std::regex_replace(s, std::regex("file=\"models/"), "file=\"" HYDROSIM_SOURCE_DIR "/scenarios/models/");
        s = std::regex_replace(s, std::regex("duration=\"[^\"]*\""), "duration=\"2 s\"");
        s = std::regex_replace(s, std::regex("frequency=\"3.14 rad/s\""), "frequency=\"6.2832 rad/s\"");
        std::ofstream(d / (std::string("normal_") + c + ".xml")) << s;
    }
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kCompareSweep =
    "<sweep name=\"short\" samples=\"3\" seed=\"5\" design=\"latin_hypercube\">\n"
    "  <compare trajectory=\"normal\" scenarios=\".\"/>\n"
    "  <parameter path=\"plant.friction.fs\" distribution=\"uniform\" low=\"210 N\" high=\"390 N\"/>\n"
    "  <parameter path=\"plant.mechanics.mass\" distribution=\"log_uniform\" low=\"30 kg\" high=\"45 kg\"/>\n"
    "  <parameter path=\"sensor.noise_std\" distribution=\"normal\" mean=\"0.25 um\" std=\"0.1 um\" low=\"0 um\" "
    "high=\"0.5 um\"/>\n"
    "  <parameter path=\"controller.Ts\" values=\"0.5 ms, 0.25 ms\"/>\n"
    "</sweep>\n";

const char* kPiSweep =
    "<sweep name=\"pi\" samples=\"5\" seed=\"3\" design=\"random\">\n"
    "  <scenario file=\"normal_pi.xml\"/>\n"
    "  <parameter path=\"plant.friction.fs\" distribution=\"uniform\" low=\"210 N\" high=\"390 N\"/>\n"
    "  <parameter path=\"controller.law.kp\" values=\"1500 V/m, 1000 V/m\"/>\n"
    "</sweep>\n";

const std::vector<std::string> kOutputs = {"sweep.csv", "sweep.json", "sweep_plan.json", "boxplot_Me.gp",
                                           "boxplot_mu.gp"};

void expectSameOutputs(const fs::path& a, const fs::path& b) {
    for (const std::string& f : kOutputs) {
        ASSERT_TRUE(fs::exists(a / f)) << a / f;
        EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    }
    for (const auto& e : fs::directory_iterator(a))
        if (e.path().extension() == ".gp") {
            EXPECT_EQ(slurp(e.path()), slurp(b / e.path().filename())) << e.path();
        }
}

} // namespace

TEST(Sweep, ValidationErrorsNameFileLineAndField) {
    EXPECT_EQ(errorOf(std::string(kHead) + "  <parameter path=\"plant.friction.fs\" distribution=\"uniform\" low=\"390 "
                                           "N\" high=\"210 N\"/>\n</sweep>"),
              "s.xml:3: <parameter> attribute 'high': expected more than low= (<parameter> attribute 'low' at s.xml:3 "
              "is '390 N'), got '210 N'");
    EXPECT_EQ(errorOf("<sweep name=\"t\" samples=\"0\">\n  <compare trajectory=\"normal\"/>\n"
                      "  <parameter path=\"a.b\" values=\"1, 2\"/>\n</sweep>"),
              "s.xml:1: <sweep> attribute 'samples': expected an integer from 1 to 1000000, got '0'");
    EXPECT_EQ(
        errorOf(std::string(kHead) +
                "  <parameter path=\"plant.friction.fs\" distribution=\"gamma\" low=\"1\" high=\"2\"/>\n</sweep>"),
        "s.xml:3: <parameter> attribute 'distribution': expected one of uniform, log_uniform, normal, got 'gamma'");
    EXPECT_EQ(
        errorOf(
            std::string(kHead) +
            "  <parameter path=\"p.q\" distribution=\"uniform\" low=\"1 N\" high=\"2 N\" colour=\"red\"/>\n</sweep>"),
        "s.xml:3: unknown attribute 'colour' on <parameter>; expected one of: path, distribution, values, grid, low, "
        "high, mean, std");
    EXPECT_EQ(errorOf(std::string(kHead) +
                      "  <parameter path=\"p.q\" distribution=\"uniform\" low=\"1 N\" high=\"2 kg\"/>\n</sweep>"),
              "s.xml:3: <parameter> attribute 'high': expected a force, as <parameter> attribute 'low' is (<parameter> "
              "attribute 'low' at s.xml:3 is '1 N'), got '2 kg'");
    EXPECT_EQ(errorOf(std::string(kHead) +
                      "  <parameter path=\"p.q\" distribution=\"log_uniform\" low=\"0 N\" high=\"2 N\"/>\n</sweep>"),
              "s.xml:3: <parameter> attribute 'low': expected a lower bound > 0 (log_uniform), got '0 N'");
    EXPECT_EQ(errorOf(std::string(kHead) +
                      "  <parameter path=\"p.q\" distribution=\"normal\" mean=\"1 N\" std=\"0 N\"/>\n</sweep>"),
              "s.xml:3: <parameter> attribute 'std': expected a standard deviation > 0, got '0 N'");
    EXPECT_EQ(
        errorOf(
            "<sweep name=\"t\" samples=\"5\" design=\"grid\">\n  <compare trajectory=\"normal\"/>\n"
            "  <parameter path=\"a.b\" values=\"1, 2\"/>\n  <parameter path=\"c.d\" grid=\"1 N 2 N 3\"/>\n</sweep>"),
        "s.xml:1: <sweep> attribute 'samples': expected absent or the grid's number of samples, 6, got '5'");
    EXPECT_EQ(errorOf(std::string(kHead) + "  <parameter path=\"a.b\" grid=\"1 N 2 N 3\"/>\n</sweep>"),
              "s.xml:3: <parameter> path 'a.b': grid= needs design=\"grid\"");
    // A name that would put out/sweep_<name> outside out/ (the folder is kept, not replaced).
    EXPECT_EQ(errorOf("<sweep name=\"x/../../../escaped\" samples=\"4\">\n  <compare trajectory=\"normal\"/>\n"
                      "  <parameter path=\"a.b\" values=\"1, 2\"/>\n</sweep>"),
              "s.xml:1: <sweep> attribute 'name': expected a plain name (letters, digits, '_', '-', '.', '+', at most "
              "100, not starting with '.'), since it names the folder out/sweep_<name>, got 'x/../../../escaped'");
    // A grid's COUNT above the cap says so (it said "at least 2").
    EXPECT_EQ(errorOf("<sweep name=\"t\" design=\"grid\">\n  <compare trajectory=\"normal\"/>\n"
                      "  <parameter path=\"c.d\" grid=\"1 N 2 N 200000\"/>\n</sweep>"),
              "s.xml:3: <parameter> attribute 'grid': expected a COUNT of at most 100000 grid points (a sweep has at "
              "most 1000000 samples), got '1 N 2 N 200000'");
}

TEST(Sweep, ARefusedOverrideIsExit2NamingTheParameterLineAndTheSample) {
    const fs::path d = scratch("Sweep", "Refused");
    writeShortScenarios(d);
    // An untruncated normal gives a negative noise in one of 64 stratified samples: refused by the
    // scenario loader before anything runs.
    writeFile(
        d / "s.xml",
        "<sweep name=\"n\" samples=\"64\" seed=\"1\" design=\"latin_hypercube\">\n"
        "  <scenario file=\"normal_pi.xml\"/>\n"
        "  <parameter path=\"sensor.noise_std\" distribution=\"normal\" mean=\"0.25 um\" std=\"0.1 um\"/>\n</sweep>\n");
    const auto r = runHydrosim("sweep " + (d / "s.xml").string() + " --out " + (d / "o").string(), d);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find((d / "s.xml").string() + ":3: <parameter> path 'sensor.noise_std', sample "), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("expected a length >= 0 m"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "o"));
    const auto bad = runHydrosim("sweep " + (d / "s.xml").string() + " --shard 3/2", d);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--shard: expected I/N with 1 <= I <= N, got '3/2'"), std::string::npos) << bad.err;
}

TEST(Sweep, SampleValuesForASeedAreTheDocumentedTransforms) {
    const SweepSpec s = parseSweep(
        "<sweep name=\"t\" samples=\"3\" seed=\"7\" design=\"random\">\n  <compare trajectory=\"normal\"/>\n"
        "  <parameter path=\"a.u\" distribution=\"uniform\" low=\"210 N\" high=\"390 N\"/>\n"
        "  <parameter path=\"a.l\" distribution=\"log_uniform\" low=\"3.5e-12 m3/(s*Pa)\" high=\"2.1e-11 "
        "m3/(s*Pa)\"/>\n"
        "  <parameter path=\"a.n\" distribution=\"normal\" mean=\"0.25 um\" std=\"0.1 um\"/>\n"
        "  <parameter path=\"a.v\" values=\"0.5 ms, 0.25 ms\"/>\n</sweep>",
        "s.xml");
    const std::vector<SweepSample> v = generateSamples(s);
    std::mt19937_64 g(7);
    auto u = [&] { return (double(g() >> 11) + 0.5) / 9007199254740992.0; };
    for (int i = 0; i < 3; ++i) {
        const double u0 = u(), u1 = u(), u2 = u(), u3 = u();
        EXPECT_DOUBLE_EQ(v[i].si[0], 210 + u0 * 180) << i;
        EXPECT_NEAR(std::log(v[i].si[1]), std::log(3.5e-12) + u1 * std::log(6.0), 1e-12) << i;
        // The normal value z satisfies Phi(z) = u (checked with erfc, not with the code's inverse).
        const double z = (v[i].si[2] - 0.25e-6) / 0.1e-6;
        EXPECT_NEAR(0.5 * std::erfc(-z / std::sqrt(2.0)), u2, 1e-13) << i;
        EXPECT_EQ(v[i].texts[3], u3 < 0.5 ? "0.5 ms" : "0.25 ms") << i;
    }
    // The override text is the SI value to 17 digits with the SI unit.
    EXPECT_EQ(v[0].texts[0], overrideText(v[0].si[0], Dimension::Force));
    EXPECT_NE(v[0].texts[0].find(" N"), std::string::npos);
}

TEST(Sweep, LatinHypercubePutsExactlyOneSampleInEachOfTheNBinsOfEveryParameter) {
    const int n = 50;
    const SweepSpec s = parseSweep(
        "<sweep name=\"t\" samples=\"50\" seed=\"11\" design=\"latin_hypercube\">\n  <compare trajectory=\"normal\"/>\n"
        "  <parameter path=\"a.u\" distribution=\"uniform\" low=\"30 kg\" high=\"45 kg\"/>\n"
        "  <parameter path=\"a.n\" distribution=\"normal\" mean=\"1 N\" std=\"2 N\"/>\n"
        "  <parameter path=\"a.l\" distribution=\"log_uniform\" low=\"1 s\" high=\"100 s\"/>\n</sweep>",
        "s.xml");
    const std::vector<SweepSample> v = generateSamples(s);
    std::set<int> bins[3];
    for (const SweepSample& x : v) {
        bins[0].insert(int(std::floor((x.si[0] - 30) / 15 * n)));
        bins[1].insert(int(std::floor(0.5 * std::erfc(-(x.si[1] - 1) / 2 / std::sqrt(2.0)) * n)));
        bins[2].insert(int(std::floor(std::log(x.si[2]) / std::log(100.0) * n)));
    }
    for (const auto& b : bins) {
        EXPECT_EQ(b.size(), std::size_t(n));
        EXPECT_EQ(*b.begin(), 0);
        EXPECT_EQ(*b.rbegin(), n - 1);
    }
}

TEST(Sweep, GridIsTheCartesianProductFirstParameterSlowest) {
    const SweepSpec s = parseSweep(
        "<sweep name=\"t\" design=\"grid\">\n  <compare trajectory=\"normal\"/>\n"
        "  <parameter path=\"a.v\" values=\"0.5 ms, 0.25 ms\"/>\n"
        "  <parameter path=\"a.g\" grid=\"210 N 390 N 3\"/>\n</sweep>",
        "s.xml");
    ASSERT_EQ(s.samples, 6);
    const std::vector<SweepSample> v = generateSamples(s);
    const double fs_[] = {210, 300, 390};
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(v[i].texts[0], i < 3 ? "0.5 ms" : "0.25 ms");
        EXPECT_DOUBLE_EQ(v[i].si[1], fs_[i % 3]);
    }
}

TEST(Sweep, JobCountsGiveByteIdenticalResultsAndRankings) {
    const fs::path d = scratch("Sweep", "Jobs");
    writeShortScenarios(d);
    writeFile(d / "s.xml", kCompareSweep);
    const auto a = runHydrosim("sweep " + (d / "s.xml").string() + " --jobs 1 --out " + (d / "a").string(), d);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const auto b = runHydrosim("sweep " + (d / "s.xml").string() + " --jobs 3 --out " + (d / "b").string(), d);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    expectSameOutputs(d / "a", d / "b");
    // 3 samples x 4 controllers, every row ok; the rankings count the 3 samples.
    const std::string csv = slurp(d / "a" / "sweep.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "sample,controller,plant.friction.fs,plant.mechanics.mass,sensor.noise_std,controller.Ts,"
              "Me_mm,mu_mm,sigma_mm,u_max_V,saturated_fraction,theta1_hat_per_s2_end,theta2_hat_per_s_end,"
              "theta3_hat_per_s_end,theta1_true_per_s2,theta2_true_per_s,theta3_true_per_s,status");
    // theta_hat at the end: for the two adaptive controllers only, inside their projection bounds
    // (theta3 in [100, 200] 1/s in the tuned files); the true theta is [sigma0, sigma1, sigma2]/M,
    // the plant's sigmas (bench_default's) over the controller's design mass: the file's 30 kg, not
    // the sampled mass, which the controller does not know.
    std::istringstream rows(csv.substr(csv.find('\n') + 1));
    for (std::string row; std::getline(rows, row);) {
        std::vector<std::string> f;
        std::stringstream cells(row);
        for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
        ASSERT_EQ(f.size(), 18u) << row;
        const bool adaptive = f[1] == "OFALuGre" || f[1] == "OFAC";
        EXPECT_EQ(f[13].empty(), !adaptive) << row;
        EXPECT_EQ(f[16].empty(), !adaptive) << row;
        if (adaptive) {
            EXPECT_GE(std::stod(f[13]), 100.0) << row;
            EXPECT_LE(std::stod(f[13]), 200.0) << row;
            EXPECT_NE(std::stod(f[3]), 30.0) << row; // the sampled mass
            const double M = 30.0;
            EXPECT_NEAR(std::stod(f[14]), 2.4e8 / M, 1e-9 * 2.4e8 / M) << row;
            EXPECT_NEAR(std::stod(f[15]), 3.6e4 / M, 1e-9 * 3.6e4 / M) << row;
            EXPECT_NEAR(std::stod(f[16]), 4000 / M, 1e-9 * 4000 / M) << row;
        }
    }
    const auto j = nlohmann::json::parse(slurp(d / "a" / "sweep.json"));
    std::size_t ranked = 0, best = 0;
    for (const auto& [k, n] : j["rankings_by_Me"].items()) ranked += n.get<std::size_t>();
    for (const auto& [k, n] : j["best_by_Me"].items()) best += n.get<std::size_t>();
    EXPECT_EQ(ranked, 3u);
    EXPECT_EQ(best, 3u);
    EXPECT_EQ(j["controllers"]["PI"]["runs"], 3);
    EXPECT_LE(j["controllers"]["PI"]["quantiles"]["Me_mm"]["min"].get<double>(),
              j["controllers"]["PI"]["quantiles"]["Me_mm"]["median"].get<double>());
    EXPECT_TRUE(fs::exists(d / "a" / "boxplot_Me.png"));
    EXPECT_TRUE(fs::exists(d / "a" / "theta_against_true.png"));
    EXPECT_TRUE(j["controllers"]["OFALuGre"].contains("theta_end_against_true"));
    EXPECT_FALSE(j["controllers"]["PI"].contains("theta_end_against_true"));
    // sigma2 is not swept and the design mass is the file's, so the true theta3 is the same in every
    // sample and its correlation undefined (null), however the mass varies.
    EXPECT_TRUE(j["controllers"]["OFALuGre"]["theta_end_against_true"]["theta3"]["correlation"].is_null());
}

TEST(Sweep, AnInterruptedSweepResumesRunningOnlyTheRestToTheSameFiles) {
    const fs::path d = scratch("Sweep", "Resume");
    writeShortScenarios(d);
    writeFile(d / "s.xml", kPiSweep);
    const std::string sweep = "sweep " + (d / "s.xml").string() + " --jobs 2 --out ";
    ASSERT_EQ(runHydrosim(sweep + (d / "whole").string(), d).exitCode, 0);
    const auto first = runHydrosim(sweep + (d / "r").string() + " --shard 1/2", d);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("3 samples run now, 0 already in"), std::string::npos) << first.out;
    const auto kept = fs::last_write_time(d / "r" / "samples" / "0.json");
    const auto rest = runHydrosim(sweep + (d / "r").string(), d);
    ASSERT_EQ(rest.exitCode, 0) << rest.err;
    EXPECT_NE(rest.out.find("2 samples run now, 3 already in"), std::string::npos) << rest.out;
    EXPECT_EQ(fs::last_write_time(d / "r" / "samples" / "0.json"), kept);
    expectSameOutputs(d / "whole", d / "r");
    // A changed sweep into the same folder is refused before anything runs.
    std::string changed = kPiSweep;
    changed.replace(changed.find("seed=\"3\""), 8, "seed=\"4\"");
    writeFile(d / "s.xml", changed);
    const auto refused = runHydrosim(sweep + (d / "r").string(), d);
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("holds another sweep"), std::string::npos) << refused.err;
}

TEST(Sweep, ShardsMergeIntoByteIdenticalFilesOfTheUnshardedSweep) {
    const fs::path d = scratch("Sweep", "Shards");
    writeShortScenarios(d);
    writeFile(d / "s.xml", kPiSweep);
    const std::string sweep = "sweep " + (d / "s.xml").string() + " --jobs 2 --out ";
    ASSERT_EQ(runHydrosim(sweep + (d / "whole").string(), d).exitCode, 0);
    ASSERT_EQ(runHydrosim(sweep + (d / "s1").string() + " --shard 1/2", d).exitCode, 0);
    ASSERT_EQ(runHydrosim(sweep + (d / "s2").string() + " --shard 2/2", d).exitCode, 0);
    const auto m = runHydrosim(
        "sweep merge " + (d / "s1").string() + " " + (d / "s2").string() + " --out " + (d / "m").string(), d);
    ASSERT_EQ(m.exitCode, 0) << m.err;
    EXPECT_NE(m.out.find("5 of 5 samples present"), std::string::npos) << m.out;
    expectSameOutputs(d / "whole", d / "m");
    // A shard of another sweep is refused.
    writeFile(d / "o.xml", std::regex_replace(std::string(kPiSweep), std::regex("samples=\"5\""), "samples=\"2\""));
    ASSERT_EQ(runHydrosim("sweep " + (d / "o.xml").string() + " --out " + (d / "other").string(), d).exitCode, 0);
    const auto bad = runHydrosim(
        "sweep merge " + (d / "s1").string() + " " + (d / "other").string() + " --out " + (d / "m2").string(), d);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("a folder of another sweep"), std::string::npos) << bad.err;
}

TEST(Sweep, DivergedRunsAreCountedAndReportedNotDroppedAndTheExitIs0) {
    const fs::path d = scratch("Sweep", "Diverged");
    writeShortScenarios(d);
    // Without end stops, -20 kN pushes the rod through the cap; without a load the run is fine.
    writeFile(d / "s.xml",
              "<sweep name=\"dv\" design=\"grid\">\n  <scenario file=\"normal_pi.xml\"/>\n"
              "  <parameter path=\"plant.end_stops.enabled\" values=\"false\"/>\n"
              "  <parameter path=\"plant.external_load.type\" values=\"constant\"/>\n"
              "  <parameter path=\"plant.external_load.force\" values=\"0 N, -20e3 N\"/>\n</sweep>\n");
    const auto r = runHydrosim("sweep " + (d / "s.xml").string() + " --jobs 2 --out " + (d / "o").string(), d);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("2 of 2 samples present, 1 run diverged"), std::string::npos) << r.out;
    const std::string csv = slurp(d / "o" / "sweep.csv");
    EXPECT_NE(csv.find("\n0,PI,false,constant,0,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",ok\n1,PI,false,constant,-20000,,,,,,diverged at "), std::string::npos) << csv;
    const auto j = nlohmann::json::parse(slurp(d / "o" / "sweep.json"));
    EXPECT_EQ(j["controllers"]["PI"]["runs"], 2);
    EXPECT_EQ(j["controllers"]["PI"]["diverged"], 1);
    EXPECT_EQ(j["runs_diverged"], 1);
    const auto sample = nlohmann::json::parse(slurp(d / "o" / "samples" / "1.json"));
    EXPECT_EQ(sample["runs"][0]["status"], "diverged");
    EXPECT_GT(sample["runs"][0]["time_s"].get<double>(), 0);
}

// A sweep of a mechanism: the four boom files under two friction levels of the boom's plant file
// (actuator[boom].plant.*); each run's worst and per-actuator indexes are those `hydrosim run`
// gives the same file with the same --set.
TEST(Sweep, AMechanismsFourFilesRunWithTheirIndexesPerActuator) {
    const fs::path d = scratch("sweep", "mechanism");
    writeFile(d / "boom.xml",
              "<sweep name=\"boom_friction\" samples=\"2\" design=\"grid\">\n"
              "  <compare mechanism=\"boom\" scenarios=\"" HYDROSIM_SOURCE_DIR
              "/scenarios/mechanisms\"/>\n"
              "  <parameter path=\"actuator[boom].plant.friction.fs\" values=\"250 N, 350 N\"/>\n</sweep>\n");
    const auto r = runHydrosim("sweep " + (d / "boom.xml").string() + " --out " + (d / "out").string(), d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string csv = slurp(d / "out" / "sweep.csv");
    std::istringstream in(csv);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header,
              "sample,controller,actuator[boom].plant.friction.fs,Me_mm,mu_mm,sigma_mm,u_max_V,saturated_fraction,"
              "boom.Me_mm,boom.mu_mm,status");
    std::getline(in, line); // sample 0, OFALuGre, 250 N
    const auto run = runHydrosim("run " HYDROSIM_SOURCE_DIR "/scenarios/mechanisms/boom_ofalugre.xml --out " +
                                     (d / "run").string() + " --set 'actuator[boom].plant.friction.fs=250 N'",
                                 d);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::ordered_json s = nlohmann::ordered_json::parse(slurp(d / "run" / "summary.json"));
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 11u) << line;
    EXPECT_EQ(cells[1], "OFALuGre");
    EXPECT_NEAR(std::stod(cells[3]), s["worst"]["Me_mm"].get<double>(), 1e-9 * s["worst"]["Me_mm"].get<double>());
    EXPECT_NEAR(std::stod(cells[8]), s["actuators"]["boom"]["Me_mm"].get<double>(),
                1e-9 * s["worst"]["Me_mm"].get<double>());
    EXPECT_EQ(cells[10], "ok");
    // Every sample ranks the four (the ranking is the worst actuator's, as in compare).
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(slurp(d / "out" / "sweep.json"));
    EXPECT_EQ(j["samples_ranked"], 2);
    fs::remove_all(d);
}

TEST(Sweep, ACompareWithATrajectoryAndAMechanismIsRefused) {
    EXPECT_EQ(errorOf("<sweep name=\"t\" samples=\"4\">\n  <compare trajectory=\"normal\" mechanism=\"boom\"/>\n"
                      "  <parameter path=\"plant.friction.fs\" values=\"300 N\"/>\n</sweep>\n"),
              "s.xml:2: <compare> with both trajectory= and mechanism=: expected one of them");
}

// A scatter per parameter that varies; one held at a single value (a payload's link or point, set
// for every sample) has nothing to show against and gets none.
TEST(Sweep, AParameterHeldAtOneValueGetsNoScatterPlot) {
    const fs::path d = scratch("Sweep", "Held");
    writeShortScenarios(d);
    writeFile(d / "s.xml",
              "<sweep name=\"held\" samples=\"2\" seed=\"3\" design=\"random\">\n"
              "  <scenario file=\"normal_pi.xml\"/>\n"
              "  <parameter path=\"plant.friction.fs\" distribution=\"uniform\" low=\"210 N\" high=\"390 N\"/>\n"
              "  <parameter path=\"controller.law.kp\" values=\"1500 V/m\"/>\n"
              "</sweep>\n");
    const auto r = runHydrosim("sweep " + (d / "s.xml").string() + " --out " + (d / "o").string(), d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(d / "o" / "scatter_plant.friction.fs.png"));
    EXPECT_FALSE(fs::exists(d / "o" / "scatter_controller.law.kp.png"));
    EXPECT_FALSE(fs::exists(d / "o" / "scatter_controller.law.kp.gp"));
    EXPECT_EQ(r.out.find("scatter_controller.law.kp"), std::string::npos) << r.out;
}
