// SPDX-License-Identifier: Apache-2.0
// `hydrosim compare boom`: the four shipped boom files (8 s each, about 0.2 s of wall time), their
// per-actuator table, compare.json against each run's own summary.json, the log-axis error plot,
// and the refusals (an unknown name, four files whose actuators differ); and `compare A.xml B.xml`,
// any scenario files side by side.
#include "CliHarness.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;

fs::path scratch(const std::string& name) { return hydrosim::testing::scratch("compare_mech", name); }

const fs::path kMechanisms = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms";
const char* const kControllers[] = {"OFALuGre", "OFAC", "ESOC", "PI"};
const char* const kStems[] = {"ofalugre", "ofac", "esoc", "pi"};

class CompareBoom : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(scratch("boom"));
        result_ = new Result(runHydrosim("compare boom --out " + (*dir_ / "out").string(), *dir_));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
        delete result_;
    }
    static fs::path* dir_;
    static Result* result_;
};
fs::path* CompareBoom::dir_ = nullptr;
Result* CompareBoom::result_ = nullptr;

TEST_F(CompareBoom, CompareJsonHoldsEachRunsOwnSummaryIndexes) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    const fs::path out = *dir_ / "out";
    const ordered_json j = ordered_json::parse(slurp(out / "compare.json"));
    EXPECT_EQ(j["mechanism"], "boom");
    EXPECT_EQ(j["actuators"], ordered_json::array({"boom"}));
    for (const char* c : kControllers) {
        const ordered_json s = ordered_json::parse(slurp(out / c / "summary.json"));
        const ordered_json& x = j["controllers"][c];
        ASSERT_EQ(x["status"], "ok") << c;
        for (const char* k : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"}) {
            EXPECT_EQ(x["actuators"]["boom"][k], s["actuators"]["boom"][k]) << c << " " << k;
            EXPECT_EQ(x["worst"][k], s["worst"][k]) << c << " " << k;
        }
        EXPECT_EQ(s["actuators"]["boom"]["controller"], c);
        EXPECT_TRUE(fs::exists(out / c / "timeseries.csv")) << c;
    }
}

TEST_F(CompareBoom, TheRankingIsTheOrderOfTheIndexes) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    const ordered_json j = ordered_json::parse(slurp(*dir_ / "out" / "compare.json"));
    for (const char* row : {"boom", "worst"})
        for (const char* k : {"Me_mm", "mu_mm"}) {
            const auto order = j["ranking"][row][k].get<std::vector<std::string>>();
            ASSERT_EQ(order.size(), 4u);
            std::vector<double> v;
            for (const std::string& c : order)
                v.push_back((std::string(row) == "worst" ? j["controllers"][c]["worst"]
                                                         : j["controllers"][c]["actuators"][row])[k]);
            EXPECT_TRUE(std::is_sorted(v.begin(), v.end())) << row << " " << k;
        }
    // The shipped boom files rank as the paper's bench: the table says so in both indexes.
    EXPECT_NE(result_->out.find("ranking OFALuGre < OFAC < ESOC < PI:\n  boom      by Me: yes; by mu: yes"),
              std::string::npos)
        << result_->out;
}

TEST_F(CompareBoom, TheErrorPlotHasEveryControllersPeaksOnALogAxis) {
    ASSERT_EQ(result_->exitCode, 0) << result_->err;
    const fs::path out = *dir_ / "out";
    const std::string script = slurp(out / "errors.gp");
    EXPECT_NE(script.find("set logscale y"), std::string::npos);
    for (int c = 0; c < 4; ++c) {
        const std::string block = "$e_" + std::to_string(c + 1) + "_1";
        EXPECT_NE(script.find(block + " << EOD"), std::string::npos) << block;
        EXPECT_NE(script.find("title '" + std::string(kControllers[c]) + "'"), std::string::npos) << kControllers[c];
    }
    // The largest peak of a block is its run's largest |e| over the whole run, from timeseries.csv.
    const std::string pi = script.substr(script.find("$e_4_1 << EOD\n") + 14);
    double peak = 0;
    std::istringstream in(pi.substr(0, pi.find("EOD")));
    for (std::string line; std::getline(in, line);) peak = std::max(peak, std::stod(line.substr(line.find(',') + 1)));
    std::istringstream csv(slurp(out / "PI" / "timeseries.csv"));
    std::string header, line;
    std::getline(csv, header);
    double csvPeak = 0;
    while (std::getline(csv, line)) {
        std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1), d = line.find(',', c + 1);
        csvPeak = std::max(csvPeak, std::abs(std::stod(line.substr(c + 1, d - c - 1)))); // boom.e, the 4th column
    }
    EXPECT_EQ(header.substr(0, 26), "t,boom.s,boom.s_ref,boom.e");
    EXPECT_DOUBLE_EQ(peak, csvPeak);
    if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
        ASSERT_TRUE(fs::exists(out / "errors.png"));
        EXPECT_EQ(slurp(out / "errors.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    }
}

TEST(CompareMechanisms, AnUnknownNameIsBadInputNamingWhatWasExpected) {
    const fs::path dir = scratch("unknown");
    const Result r = runHydrosim("compare crane --out " + (dir / "out").string(), dir);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("expected normal, slow or a mechanism with its four files crane_{ofalugre,ofac,esoc,pi}.xml"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(or two or more scenario files, A.xml B.xml), got 'crane'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    fs::remove_all(dir);
}

TEST(CompareMechanisms, FilesWithOtherActuatorsAreBadInputNamingTheFile) {
    const fs::path dir = scratch("actuators");
    for (const char* stem : kStems) {
        std::string text = slurp(kMechanisms / (std::string("boom_") + stem + ".xml"));
        text = std::regex_replace(text, std::regex("urdf=\"boom.urdf\""),
                                  "urdf=\"" + (kMechanisms / "boom.urdf").string() + "\"");
        text = std::regex_replace(text, std::regex("file=\"\\.\\./models/"),
                                  "file=\"" + (kMechanisms.parent_path() / "models").string() + "/");
        text = std::regex_replace(text, std::regex("<expect[\\s\\S]*</expect>"), "");
        if (std::string(stem) == "esoc")
            text = std::regex_replace(text, std::regex("<actuator name=\"boom\""), "<actuator name=\"lift\"");
        std::ofstream(dir / (std::string("boom_") + stem + ".xml")) << text;
    }
    const Result r = runHydrosim("compare boom --scenarios " + dir.string() + " --out " + (dir / "out").string(), dir);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find((dir / "boom_esoc.xml").string() + ": expected the actuators of " +
                         (dir / "boom_ofalugre.xml").string() + " (boom, in that order), got lift"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    fs::remove_all(dir);
}

// `compare A.xml B.xml ...`: any scenario files side by side, a mechanism's or the bench's. Two
// boom files and two bench files (the bench's normal ESOC, as shipped and retuned, 2.1 s: one
// period and a bit): each run in a folder of its scenario's name, its indexes in compare.json as
// its own summary.json has them, the ranking the order of the worst Me with no expected order,
// and errors.png's peaks those of each run's error column (the bench's is "e").
TEST(CompareFiles, AnyScenarioFilesRunSideBySideEachUnderItsName) {
    const fs::path dir = scratch("files");
    const fs::path scenarios = kMechanisms.parent_path();
    struct Case {
        std::vector<fs::path> files;
        std::vector<std::string> names;
        std::string actuator, errorColumn, sets;
    };
    const Case cases[] = {
        {{kMechanisms / "boom_pi.xml", kMechanisms / "boom_ofalugre.xml"},
         {"boom_pi", "boom_ofalugre"},
         "boom",
         "boom.e",
         ""},
        {{scenarios / "normal_esoc.xml", scenarios / "retuned" / "normal_esoc.xml"},
         {"normal_esoc", "normal_esoc_retuned"},
         "cylinder",
         "e",
         " --set simulation.duration=2.1"},
    };
    for (const Case& c : cases) {
        const fs::path out = dir / c.names.front();
        const Result r = runHydrosim(
            "compare " + c.files[0].string() + " " + c.files[1].string() + " --out " + out.string() + c.sets, dir);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const ordered_json j = ordered_json::parse(slurp(out / "compare.json"));
        EXPECT_FALSE(j.contains("mechanism"));
        EXPECT_EQ(j["files"], ordered_json::array({c.files[0].string(), c.files[1].string()}));
        EXPECT_EQ(j["actuators"], ordered_json::array({c.actuator}));
        EXPECT_TRUE(j["ranking"]["expected"].is_null());
        std::vector<std::pair<double, std::string>> byMe;
        for (const std::string& name : c.names) {
            const ordered_json s = ordered_json::parse(slurp(out / name / "summary.json"));
            EXPECT_EQ(s["scenario"], name);
            const ordered_json& x = j["controllers"][name];
            ASSERT_EQ(x["status"], "ok") << name;
            for (const char* k : {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"}) {
                EXPECT_EQ(x["actuators"][c.actuator][k], s["actuators"][c.actuator][k]) << name << " " << k;
                EXPECT_EQ(x["worst"][k], s["worst"][k]) << name << " " << k;
            }
            byMe.emplace_back(s["worst"]["Me_mm"].get<double>(), name);
        }
        std::sort(byMe.begin(), byMe.end());
        EXPECT_EQ(j["ranking"]["worst"]["Me_mm"], ordered_json::array({byMe[0].second, byMe[1].second}));
        EXPECT_NE(r.out.find("ranking (lowest first):"), std::string::npos) << r.out;

        // The second run's block of errors.gp: its largest peak is the largest |error column|.
        const std::string script = slurp(out / "errors.gp");
        const std::string block = script.substr(script.find("$e_2_1 << EOD\n") + 14);
        double peak = 0;
        std::istringstream in(block.substr(0, block.find("EOD")));
        for (std::string line; std::getline(in, line);)
            peak = std::max(peak, std::stod(line.substr(line.find(',') + 1)));
        std::istringstream csv(slurp(out / c.names[1] / "timeseries.csv"));
        std::string header, line;
        std::getline(csv, header);
        std::size_t column = 0;
        for (std::size_t at = 0, next; (next = header.find(',', at)) != std::string::npos || at < header.size();
             at = next + 1, ++column) {
            if (header.substr(at, next - at) == c.errorColumn) break;
            ASSERT_NE(next, std::string::npos) << "no column " << c.errorColumn << " in " << header;
        }
        double csvPeak = 0;
        while (std::getline(csv, line)) {
            std::size_t at = 0;
            for (std::size_t k = 0; k < column; ++k) at = line.find(',', at) + 1;
            csvPeak = std::max(csvPeak, std::abs(std::stod(line.substr(at, line.find(',', at) - at))));
        }
        EXPECT_GT(csvPeak, 1e-7) << c.names[1];
        EXPECT_DOUBLE_EQ(peak, std::max(csvPeak, 1e-9)) << c.names[1];
    }
    fs::remove_all(dir);
}

// Refused before anything runs: one file alone, two of one scenario name (their folders would
// collide), and files whose actuators differ (a boom beside a bench).
TEST(CompareFiles, OneFileTwoOfOneNameAndOtherActuatorsAreBadInput) {
    const fs::path dir = scratch("files_bad");
    const std::string boom = (kMechanisms / "boom_pi.xml").string();
    const std::string bench = (kMechanisms.parent_path() / "normal_pi.xml").string();
    const struct {
        std::string args, message;
    } cases[] = {
        {boom, "compare: expected two or more scenario files to run side by side, got 1"},
        {boom + " " + boom,
         boom +
             ": expected a scenario name of its own (each run's outputs go into a folder of its name), got "
             "'boom_pi', the name of " +
             boom + " too"},
        {boom + " " + bench, bench + ": expected the actuators of " + boom + " (boom, in that order), got cylinder"},
    };
    for (const auto& c : cases) {
        const Result r = runHydrosim("compare " + c.args + " --out " + (dir / "out").string(), dir);
        EXPECT_EQ(r.exitCode, 2) << c.args;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "out"));
    }
    fs::remove_all(dir);
}

} // namespace
