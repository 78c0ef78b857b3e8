// SPDX-License-Identifier: Apache-2.0
// The bench's runs (run/Simulation's runScenario: the bench as a one-slider mechanism,
// run/BenchMechanism, on run/MechanismSystem) against the bench as model/BenchSystem builds it
// from the same parts, integrated here as the bench's runs were before they moved onto the one
// system builder: every shipped bench scenario, over its first seconds, and the bench's other
// conventions (an external load, an initial stroke, a trajectory into the end stops) give the same
// timeseries.csv byte for byte and the same indexes.
#include "CliHarness.h"

#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/model/BenchSystem.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/report/TimeseriesWriter.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/RunRecorder.h>
#include <hydrosim/run/ScenarioParts.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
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

// The scenario on model/BenchSystem, its rows kept and then written into file; the indexes.
TrackingIndexes onBenchSystem(const ScenarioSpec& spec, const fs::path& file) {
    const auto recorder = std::make_shared<RunRecorder>(spec, false, true);
    BenchParameters p;
    p.mass_kg = spec.plant.mass_kg;
    p.initialStroke_m = spec.plant.initialStroke_m;
    p.actuator = spec.plant.actuator;
    p.externalLoad = makeExternalLoad(spec.plant.externalLoad);
    BenchSystem bench(p, makeReference(spec.trajectory), makeController(spec),
                      std::make_shared<Sensor>(spec.sensor, spec.simulation.seed), spec.controller.samplePeriod_s,
                      recorder);
    integrate(bench.system(), bench.makeInitialState(), spec.simulation, {recorder.get()}, {""}, {},
              std::chrono::steady_clock::now());
    RunResult kept;
    kept.rows = recorder->rows();
    kept.signalNames = recorder->signalNames();
    kept.signalValues = recorder->signalValues();
    writeTextFile(file, timeseriesCsv(kept));
    return computeIndexes(recorder->errors(), spec.trajectory.period_s());
}

// The scenario as hydrosim runs it, its rows streamed into file.
RunResult asRun(const ScenarioSpec& spec, const fs::path& file) {
    TimeseriesWriter csv(file);
    std::vector<RunObserver*> observers;
    observers.push_back(&csv); // not = {&csv}: g++ 12 warns (-Wnonnull) on that
    RunResult r = runScenario(spec, {}, observers);
    csv.close();
    return r;
}

void expectTheSame(const ScenarioSpec& spec, const fs::path& dir, const std::string& label) {
    const fs::path a = dir / (label + "_bench_system.csv"), b = dir / (label + "_run.csv");
    const TrackingIndexes bench = onBenchSystem(spec, a);
    const RunResult run = asRun(spec, b);
    const std::string bytes = hydrosim::testing::slurp(a.string());
    EXPECT_GT(std::count(bytes.begin(), bytes.end(), '\n'), 1000) << label; // a row per ms, from 2 s on
    EXPECT_EQ(bytes, hydrosim::testing::slurp(b.string())) << label;
    EXPECT_EQ(bench.Me_m, run.indexes.Me_m) << label;
    EXPECT_EQ(bench.mu_m, run.indexes.mu_m) << label;
}

} // namespace

TEST(BenchMechanism, EveryBenchScenarioGivesTheBenchSystemsTimeseriesByteForByte) {
    const std::vector<std::string> files = benchScenarios();
    ASSERT_EQ(files.size(), 18u);
    const fs::path d = hydrosim::testing::scratch("bench_mechanism", "all");
    for (std::size_t i = 0; i < files.size(); ++i) {
        // Over one period of the trajectory at most: what the two could differ in (the system's
        // build, its initial state, the reference, the error weights, the sampler) acts from the
        // first step on.
        ScenarioSpec spec = loadScenario(kScenarios + files[i]);
        spec.simulation.duration_s = std::min(spec.simulation.duration_s, spec.trajectory.period_s());
        expectTheSame(spec, d, fs::path(files[i]).stem().string() + "_" + std::to_string(i));
    }
}

// What no shipped scenario has: a constant and a sine external load (the bench starts at rest
// pressures under them), an initial stroke off mid-stroke (its trajectory still from mid-stroke),
// and a trajectory into the end stops (+-44 mm), which the loader refuses but a program may give
// runScenario, and the bench models.
TEST(BenchMechanism, TheBenchsOtherConventionsGiveTheBenchSystemsTimeseriesByteForByte) {
    const fs::path d = hydrosim::testing::scratch("bench_mechanism", "conventions");
    const std::vector<std::vector<std::string>> cases = {
        {"plant.external_load.type=constant", "plant.external_load.force=2 kN"},
        {"plant.external_load.type=sine", "plant.external_load.force=1 kN", "plant.external_load.frequency=6 rad/s"},
        {"plant.mechanics.initial_stroke=5 mm"},
        {},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        std::vector<Override> sets = {parseOverride("simulation.duration=3 s")}; // the 50 mm reach 46 mm at 2.5 s
        for (const std::string& s : cases[i]) sets.push_back(parseOverride(s));
        ScenarioSpec spec = loadScenario(kScenarios + "normal_pi.xml", sets);
        if (cases[i].empty()) spec.trajectory.amplitude_m = 0.050;
        expectTheSame(spec, d, "case" + std::to_string(i));
    }
}

// A bench file as every command now loads and runs it (loadAnyScenario, runMechanism with the
// one timeseries writer, the one summary) against the bench's own run with its rows kept in
// memory (runScenario, timeseriesCsv, the bench's summary): the same bytes, and the same
// summary.json but for the wall time, with the bench's fields (estimates_end: the adaptation's
// end) and the mechanisms' shape (actuators.cylinder, worst).
TEST(BenchMechanism, ABenchFileRunAsAnyScenarioIsTheBenchsRunAndSummary) {
    const fs::path d = hydrosim::testing::scratch("bench_mechanism", "any");
    const std::string file = kScenarios + "normal_ofalugre.xml";
    const std::vector<Override> sets = {parseOverride("simulation.duration=2.1 s")}; // one period and a bit
    const RunResult kept = runScenario(loadScenario(file, sets));

    const MechanismSpec any = loadAnyScenario(file, sets);
    ASSERT_TRUE(any.bench);
    TimeseriesWriter csv(d / "timeseries.csv");
    std::vector<RunObserver*> observers;
    observers.push_back(&csv);
    const MechanismRunResult run = runMechanism(any, {}, observers);
    csv.close();
    EXPECT_EQ(hydrosim::testing::slurp((d / "timeseries.csv").string()), timeseriesCsv(kept));

    nlohmann::ordered_json a = summaryJson(kept), b = summaryJson(run);
    ASSERT_TRUE(a.contains("wall_time_s") && b.contains("wall_time_s"));
    a.erase("wall_time_s");
    b.erase("wall_time_s");
    EXPECT_EQ(a.dump(2), b.dump(2));
    EXPECT_EQ(b["controller"], "OFALuGre");
    EXPECT_TRUE(b["estimates_end"].contains("theta1_hat_per_s2")) << b["estimates_end"].dump();
    EXPECT_EQ(b["actuators"]["cylinder"]["Me_mm"], b["Me_mm"]);
    EXPECT_EQ(b["worst"]["Me_mm"], b["Me_mm"]);
    // The table too, but for its last line (the wall time).
    const std::string ta = summaryTable(kept), tb = summaryTable(run);
    EXPECT_EQ(ta.substr(0, ta.find("  time ")), tb.substr(0, tb.find("  time "))) << tb;
}
