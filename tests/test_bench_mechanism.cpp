// SPDX-License-Identifier: Apache-2.0
// The bench as a one-slider mechanism (mechanism/BenchMechanism) against the bench itself
// (model/BenchSystem through run/Simulation's runScenario): every shipped bench scenario, over
// its first seconds, gives the same timeseries.csv byte for byte through either builder, and the
// same indexes, so that one system builder can run both.
#include "CliHarness.h"

#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/mechanism/BenchMechanism.h>
#include <hydrosim/mechanism/MechanismSimulation.h>
#include <hydrosim/report/TimeseriesWriter.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hydrosim;

namespace {

const std::string kScenarios = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/";

// The 18 shipped bench scenarios.
std::vector<std::string> benchScenarios() {
    std::vector<std::string> out;
    for (const char* dir : {"", "paper_gains/", "retuned/"})
        for (const auto& e : fs::directory_iterator(kScenarios + dir))
            if (e.path().extension() == ".xml") out.push_back(std::string(dir) + e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(BenchMechanism, EveryBenchScenarioGivesTheBenchsTimeseriesByteForByte) {
    const std::vector<std::string> files = benchScenarios();
    ASSERT_EQ(files.size(), 18u);
    const fs::path d = hydrosim::testing::scratch("bench_mechanism", "all");
    for (const std::string& f : files) {
        // Over one period of the slow trajectory at most: what the two could differ in (the
        // system's build, its initial state, the reference, the error weights, the sampler) acts
        // from the first step on.
        ScenarioSpec spec = loadScenario(kScenarios + f);
        spec.simulation.duration_s = std::min(spec.simulation.duration_s, spec.trajectory.period_s());
        const fs::path a = d / (fs::path(f).stem().string() + "_" + std::to_string(&f - files.data()) + "_bench.csv");
        const fs::path b = fs::path(a).replace_extension("").string() + "_mechanism.csv";
        RunResult bench;
        {
            TimeseriesWriter csv(a);
            RunOptions o;
            o.rowSinks.push_back(&csv); // not = {&csv}: g++ 12 warns (-Wnonnull) on that
            bench = runScenario(spec, o);
            csv.close();
        }
        MechanismRunResult mechanism;
        {
            TimeseriesWriter csv(b);
            RunOptions o;
            o.rowSinks.push_back(&csv); // not = {&csv}: g++ 12 warns (-Wnonnull) on that
            mechanism = runMechanism(benchAsMechanism(spec), o);
            csv.close();
        }
        const std::string bytes = hydrosim::testing::slurp(a.string());
        EXPECT_GT(std::count(bytes.begin(), bytes.end(), '\n'), 1000) << f; // a row per ms, from 2 s on
        EXPECT_EQ(bytes, hydrosim::testing::slurp(b.string())) << f;
        EXPECT_EQ(bench.indexes.Me_m, mechanism.actuators.at(0).indexes.Me_m) << f;
        EXPECT_EQ(bench.uMaxRun_V, mechanism.actuators.at(0).uMaxRun_V) << f;
    }
}
