// SPDX-License-Identifier: Apache-2.0
// `hydrosim compare` and the plots: on four short PI scenarios with different gains standing in
// for the four controllers' files (2.1 s each, just over one reference period), never on the
// shipped 50 s scenarios.
#include <hydrosim/report/PaperResults.h>

#include "CliHarness.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;

fs::path scratch(const std::string& name) { return hydrosim::testing::scratch("compare", name); }

const std::string kPlant = HYDROSIM_SOURCE_DIR "/scenarios/models/bench_default.xml";

// A 2.1 s PI scenario, just over the reference period 2*pi/w = 2.001 s, the shortest run the
// loader takes; plant: a <plant .../> element.
std::string scenario(double kp_V_per_m, const std::string& plant = "<plant file=\"" + kPlant + "\"/>") {
    return "<scenario>\n  " + plant +
           "\n  <trajectory type=\"atan_sine\" amplitude=\"10 mm\" frequency=\"3.14 rad/s\" ramp_time_constant=\"1 "
           "s\"/>\n"
           "  <controller type=\"PI\" Ts=\"0.5 ms\"><law kp=\"" +
           std::to_string(kp_V_per_m) +
           " V/m\" ki=\"500 V/(m*s)\"/></controller>\n"
           "  <simulation duration=\"2.1 s\"/>\n</scenario>\n";
}

const char* const kControllers[] = {"OFALuGre", "OFAC", "ESOC", "PI"};
const char* const kStems[] = {"ofalugre", "ofac", "esoc", "pi"};

// normal_<controller>.xml in dir; higher gains stand for the better controllers, so the ranking
// in Me and mu is the paper's. divergent: the ESOC file without end stops under -20 kN, which
// pushes the rod through the cap.
void writeScenarios(const fs::path& dir, bool divergent = false) {
    const double kp[] = {3000, 2500, 2000, 1500};
    for (int i = 0; i < 4; ++i) {
        const std::string plant = divergent && i == 2 ? "<plant><end_stops enabled=\"false\"/>"
                                                        "<external_load type=\"constant\" force=\"-20e3 N\"/></plant>"
                                                      : "<plant file=\"" + kPlant + "\"/>";
        std::ofstream(dir / (std::string("normal_") + kStems[i] + ".xml")) << scenario(kp[i], plant);
    }
}

void expectPng(const fs::path& p) {
    ASSERT_TRUE(fs::exists(p)) << p;
    const std::string bytes = slurp(p);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
    EXPECT_GT(bytes.size(), 10000u) << p; // a drawn figure, not an empty canvas
}

std::vector<std::string> keys(const ordered_json& j) {
    std::vector<std::string> k;
    for (auto it = j.begin(); it != j.end(); ++it) k.push_back(it.key());
    return k;
}

void expectNoTemporaries(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// The lines of the inline data block `name << EOD` ... `EOD` of a plot script.
std::vector<std::string> blockLines(const std::string& script, const std::string& name) {
    std::vector<std::string> out;
    bool in = false;
    for (const std::string& line : lines(script)) {
        if (in && line == "EOD") break;
        if (in) out.push_back(line);
        in = in || line == name + " << EOD";
    }
    return out;
}

// A script's data come from its own blocks: its header says what they are, and outside its
// comments no line names a file (gnuplot reads no CSV file).
void expectSelfContained(const std::string& script, const std::string& what) {
    EXPECT_NE(script.find("M4 envelope (first/min/max/last"), std::string::npos) << what;
    EXPECT_EQ(script.find("column("), std::string::npos) << what;
    for (const std::string& line : lines(script))
        if (line.find(".csv") != std::string::npos) {
            EXPECT_EQ(line[0], '#') << what << ": " << line;
        }
}

// `gnuplot <stem>.gp` in a directory that holds nothing but the script draws the PNG again.
void expectRedrawsAlone(const fs::path& script, const fs::path& emptyDir) {
    fs::create_directories(emptyDir);
    fs::copy_file(script, emptyDir / script.filename());
    const std::string cmd =
        "cd " + emptyDir.string() + " && gnuplot " + script.filename().string() + " >gnuplot.log 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(emptyDir / "gnuplot.log");
    expectPng(emptyDir / script.filename().replace_extension(".png"));
}

// One comparison of the four good files, shared by the tests that read it.
class Compare : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = scratch("ok");
        fs::create_directories(dir_ / "scenarios");
        writeScenarios(dir_ / "scenarios");
        result_ = runHydrosim(
            "compare normal --scenarios " + (dir_ / "scenarios").string() + " --out " + out().string(), dir_);
    }
    static fs::path out() { return dir_ / "out"; }
    static fs::path dir_;
    static Result result_;
};
fs::path Compare::dir_;
Result Compare::result_;

} // namespace

TEST_F(Compare, WritesCompareJsonShapedAsDocumented) {
    ASSERT_EQ(result_.exitCode, 0) << result_.err;
    const auto j = ordered_json::parse(slurp(out() / "compare.json"));
    EXPECT_EQ(keys(j), (std::vector<std::string>{"trajectory", "controllers", "paper"}));
    EXPECT_EQ(j["trajectory"], "normal");
    const std::vector<std::string> names(std::begin(kControllers), std::end(kControllers));
    EXPECT_EQ(keys(j["controllers"]), names);
    EXPECT_EQ(keys(j["paper"]), names);
    for (const char* name : kControllers) {
        const ordered_json& c = j["controllers"][name];
        EXPECT_EQ(keys(c), (std::vector<std::string>{"status", "Me_mm", "mu_mm", "sigma_mm", "u_max_V",
                                                     "saturated_fraction", "actuators", "worst"}));
        EXPECT_EQ(c["status"], "ok");
        // A mechanism's comparison's shape: the one actuator, and the worst, each the same indexes.
        EXPECT_EQ(keys(c["actuators"]), (std::vector<std::string>{"cylinder"}));
        for (const char* k : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"}) {
            EXPECT_EQ(c["actuators"]["cylinder"][k], c[k]) << k;
            EXPECT_EQ(c["worst"][k], c[k]) << k;
        }
        EXPECT_EQ(keys(j["paper"][name]), (std::vector<std::string>{"Me_mm", "mu_mm", "sigma_mm"}));
    }
    for (const auto& p : hydrosim::kPaperNormal) {
        EXPECT_EQ(j["paper"][p.controller]["Me_mm"].get<double>(), p.Me_mm);
        EXPECT_EQ(j["paper"][p.controller]["mu_mm"].get<double>(), p.mu_mm);
        EXPECT_EQ(j["paper"][p.controller]["sigma_mm"].get<double>(), p.sigma_mm);
    }
    EXPECT_EQ(j["paper"]["PI"]["Me_mm"].get<double>(), 0.2628);
}

TEST_F(Compare, NumbersAreThoseOfEachControllersSummary) {
    ASSERT_EQ(result_.exitCode, 0) << result_.err;
    const auto j = ordered_json::parse(slurp(out() / "compare.json"));
    for (const char* name : kControllers) {
        ASSERT_TRUE(fs::exists(out() / name / "timeseries.csv")) << name;
        const auto s = ordered_json::parse(slurp(out() / name / "summary.json"));
        for (const char* k : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"})
            EXPECT_EQ(j["controllers"][name][k].get<double>(), s[k].get<double>()) << name << " " << k;
        EXPECT_NEAR(s["sim_time_s"].get<double>(), 2.1, 1e-9);
    }
    expectNoTemporaries(out());
}

TEST_F(Compare, ParallelRunsGiveWhatALoneRunGives) {
    ASSERT_EQ(result_.exitCode, 0) << result_.err;
    const fs::path d = scratch("lone");
    ASSERT_EQ(
        runHydrosim("run " + (dir_ / "scenarios/normal_ofac.xml").string() + " --out " + (d / "o").string(), d).exitCode,
        0);
    EXPECT_EQ(slurp(d / "o/timeseries.csv"), slurp(out() / "OFAC/timeseries.csv"));
}

TEST_F(Compare, PrintsThePaperBesideTheSimulationAndTheRanking) {
    ASSERT_EQ(result_.exitCode, 0) << result_.err;
    const std::string& t = result_.out;
    for (const char* s : {"OFALuGre", "OFAC", "ESOC", "PI", "0.0664", "0.2628", "peak |u|", "saturated",
                          "ranking OFALuGre < OFAC < ESOC < PI", "by Me: yes", "by mu: yes"})
        EXPECT_NE(t.find(s), std::string::npos) << "missing '" << s << "' in:\n" << t;
}

TEST_F(Compare, DrawsThePlotsBesideTheirScripts) {
    ASSERT_EQ(result_.exitCode, 0) << result_.err;
    const std::vector<std::pair<std::string, std::vector<std::string>>> plots = {
        {"tracking", {"x1d", "y"}}, {"errors", {"e"}}, {"inputs", {"u"}}};
    for (const auto& [stem, columns] : plots) {
        expectPng(out() / (stem + ".png"));
        const std::string script = slurp(out() / (stem + ".gp"));
        expectSelfContained(script, stem);
        // One data block per run and column, named after its column and file in a comment.
        for (int i = 0; i < 4; ++i)
            for (const auto& c : columns) {
                const std::string block = "$run" + std::to_string(i + 1) + "_" + c;
                EXPECT_FALSE(blockLines(script, block).empty()) << stem << " " << block;
                EXPECT_NE(script.find("# " + block + ": column " + c + " of " + kControllers[i] + "/timeseries.csv"),
                          std::string::npos)
                    << stem << " " << block;
            }
        expectRedrawsAlone(out() / (stem + ".gp"), dir_ / ("alone_" + stem));
    }
    // PI stand-ins log no parameter estimates.
    EXPECT_FALSE(fs::exists(out() / "estimates.png"));
    EXPECT_NE(result_.out.find("estimates.png skipped"), std::string::npos) << result_.out;
}

TEST(CompareDivergence, ADivergedRunIsReportedAndTheOthersAreWritten) {
    const fs::path d = scratch("diverge");
    fs::create_directories(d / "scenarios");
    writeScenarios(d / "scenarios", /*divergent=*/true);
    const Result r = runHydrosim(
        "compare normal --jobs 2 --scenarios " + (d / "scenarios").string() + " --out " + (d / "o").string(), d);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    const auto j = ordered_json::parse(slurp(d / "o/compare.json"));
    const ordered_json& esoc = j["controllers"]["ESOC"];
    EXPECT_EQ(keys(esoc), (std::vector<std::string>{"status", "failure", "failure_time_s"}));
    EXPECT_EQ(esoc["status"], "diverged");
    EXPECT_NE(esoc["failure"].get<std::string>().find("would cavitate"), std::string::npos) << esoc.dump();
    EXPECT_GT(esoc["failure_time_s"].get<double>(), 0.0);
    EXPECT_LT(esoc["failure_time_s"].get<double>(), 2.1);
    EXPECT_FALSE(fs::exists(d / "o/ESOC/summary.json"));
    for (const char* name : {"OFALuGre", "OFAC", "PI"}) {
        EXPECT_EQ(j["controllers"][name]["status"], "ok") << name;
        EXPECT_TRUE(fs::exists(d / "o" / name / "timeseries.csv")) << name;
        EXPECT_TRUE(fs::exists(d / "o" / name / "summary.json")) << name;
    }
    EXPECT_NE(r.out.find("diverged at t = "), std::string::npos) << r.out;
    expectPng(d / "o/errors.png");
    EXPECT_FALSE(fs::exists(d / "o/ESOC/timeseries.csv"));

    // Without gnuplot as well: the divergence, 3, outranks the missing pictures, 1.
    const Result n =
        runHydrosim("compare normal --scenarios " + (d / "scenarios").string() + " --out " + (d / "n").string(), d,
                    "PATH=/nonexistent");
    EXPECT_EQ(n.exitCode, 3) << n.err;
    EXPECT_TRUE(fs::exists(d / "n/compare.json"));
    EXPECT_FALSE(fs::exists(d / "n/errors.png"));
}

TEST(CompareBadInput, ABadOverrideWritesNothing) {
    const fs::path d = scratch("badset");
    fs::create_directories(d / "scenarios");
    writeScenarios(d / "scenarios");
    const std::string base =
        "compare normal --scenarios " + (d / "scenarios").string() + " --out " + (d / "o").string();
    for (const std::string set : {"controller.law.kp=fast", "controller.Tz=1e-3"}) {
        const Result r = runHydrosim(base + " --set " + set, d);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("--set " + set), std::string::npos) << r.err;
        // The message says which file the override failed on.
        EXPECT_NE(r.err.find("normal_ofalugre.xml"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(d / "o"));
    }
}

// An unusable output folder is found before any of the four runs (the default scenarios take
// 50 s each: these cases return at once), exit 2 with one line naming the path.
TEST(CompareBadInput, AnUnusableOutputFolderIsBadInputBeforeAnyRun) {
    const fs::path d = scratch("badout");
    std::ofstream(d / "file") << "x";
    fs::create_directories(d / "taken/PI/summary.json");
    for (const auto& [out, why] : std::vector<std::pair<std::string, std::string>>{
             {(d / "file").string(), "Not a directory"},
             {(d / "file/sub").string(), "Not a directory"},
             {(d / "taken").string(), "PI/summary.json is not one of hydrosim's outputs"}}) {
        const Result r = runHydrosim("compare normal --out '" + out + "'", d);
        EXPECT_EQ(r.exitCode, 2) << out << ": " << r.err;
        EXPECT_NE(r.err.find(why), std::string::npos) << out << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.out.find("comparing"), std::string::npos) << "runs started for " << out;
    }
    EXPECT_TRUE(fs::is_directory(d / "taken/PI/summary.json"));
}

TEST(CompareBadInput, MissingFilesAndBadArgumentsWriteNothing) {
    const fs::path d = scratch("badargs");
    fs::create_directories(d / "scenarios");
    writeScenarios(d / "scenarios");
    const std::string where = " --scenarios " + (d / "scenarios").string() + " --out " + (d / "o").string();
    const Result slow = runHydrosim("compare slow" + where, d); // no slow_*.xml there
    EXPECT_EQ(slow.exitCode, 2) << slow.err;
    EXPECT_NE(slow.err.find("slow_ofalugre.xml"), std::string::npos) << slow.err;
    EXPECT_EQ(runHydrosim("compare fast" + where, d).exitCode, 2);
    EXPECT_EQ(runHydrosim("compare normal --jobs 0" + where, d).exitCode, 2);
    EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(RunPlot, RunDrawsErrorAndCommand) {
    const fs::path d = scratch("runplot");
    std::ofstream(d / "s.xml") << scenario(1500);
    // 3 s: 3000 rows, more than the 1200 pixel columns, so the plot's data are reduced.
    const Result r = runHydrosim(
        "run " + (d / "s.xml").string() + " --out " + (d / "o").string() + " --set simulation.duration=3", d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectPng(d / "o/run.png");
    const std::string script = slurp(d / "o/run.gp");
    expectSelfContained(script, "run.gp");
    EXPECT_NE(script.find("plot $run1_e using 1:(1e3*$2)"), std::string::npos); // mm
    EXPECT_NE(script.find("plot $run1_u using 1:($2)"), std::string::npos); // V

    // Each block's lines are rows' t and column cells of timeseries.csv, verbatim and in time
    // order, among them the first and last rows and the column's extremes.
    const std::vector<std::string> csv = lines(slurp(d / "o/timeseries.csv"));
    ASSERT_EQ(csv.size(), 1u + 3000u);
    std::vector<std::vector<std::string>> rows;
    for (const std::string& line : csv) {
        std::vector<std::string> cells;
        std::istringstream in(line);
        for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
        rows.push_back(cells);
    }
    const std::vector<std::string>& names = rows.front();
    const auto index = [&](const std::string& c) {
        return std::size_t(std::find(names.begin(), names.end(), c) - names.begin());
    };
    for (const std::string column : {"e", "u"}) {
        const std::size_t t = index("t"), c = index(column);
        ASSERT_LT(c, names.size()) << column;
        std::set<std::string> cells;
        double lo = 1e300, hi = -1e300;
        for (std::size_t i = 1; i < rows.size(); ++i) {
            cells.insert(rows[i][t] + "," + rows[i][c]);
            lo = std::min(lo, std::stod(rows[i][c]));
            hi = std::max(hi, std::stod(rows[i][c]));
        }
        const std::vector<std::string> block = blockLines(script, "$run1_" + column);
        ASSERT_GT(block.size(), 10u) << column;
        EXPECT_LT(block.size(), rows.size() - 1) << column;
        EXPECT_LE(block.size(), 4u * 1200u) << column;
        EXPECT_EQ(block.front(), rows[1][t] + "," + rows[1][c]);
        EXPECT_EQ(block.back(), rows.back()[t] + "," + rows.back()[c]);
        double previous = -1, blockLo = 1e300, blockHi = -1e300;
        for (const std::string& line : block) {
            EXPECT_EQ(cells.count(line), 1u) << column << ": " << line;
            const std::size_t comma = line.find(',');
            const double tt = std::stod(line.substr(0, comma)), v = std::stod(line.substr(comma + 1));
            EXPECT_GT(tt, previous) << column << ": " << line;
            previous = tt;
            blockLo = std::min(blockLo, v);
            blockHi = std::max(blockHi, v);
        }
        EXPECT_EQ(blockLo, lo) << column;
        EXPECT_EQ(blockHi, hi) << column;
    }
    expectNoTemporaries(d / "o");
    expectRedrawsAlone(d / "o/run.gp", d / "alone");
}

TEST(RunPlot, WithoutGnuplotTheDataAreWrittenAndTheExitCodeIs1) {
    const fs::path d = scratch("nognuplot");
    std::ofstream(d / "s.xml") << scenario(1500);
    const Result r =
        runHydrosim("run " + (d / "s.xml").string() + " --out " + (d / "o").string(), d, "PATH=/nonexistent");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("run.png"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(d / "o/timeseries.csv"));
    EXPECT_TRUE(fs::exists(d / "o/summary.json"));
    EXPECT_FALSE(fs::exists(d / "o/run.png"));
    expectNoTemporaries(d / "o");

    fs::create_directories(d / "scenarios");
    writeScenarios(d / "scenarios");
    const Result c =
        runHydrosim("compare normal --scenarios " + (d / "scenarios").string() + " --out " + (d / "c").string(), d,
                    "PATH=/nonexistent");
    EXPECT_EQ(c.exitCode, 1) << c.err;
    EXPECT_NE(c.err.find("gnuplot"), std::string::npos) << c.err;
    EXPECT_TRUE(fs::exists(d / "c/compare.json"));
    EXPECT_TRUE(fs::exists(d / "c/PI/summary.json"));
    EXPECT_FALSE(fs::exists(d / "c/tracking.png"));
}
