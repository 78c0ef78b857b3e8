// SPDX-License-Identifier: Apache-2.0
// The output folder as a whole (report/OutputSet.h): written into a staging sibling and swapped
// into place in one step, so a reader sees the previous complete set or the new one; a failed run
// leaves the previous set as it was and no temporary behind; a killed run's staging folder is
// removed by the next run; the folder may hold only hydrosim's outputs; timeseries.csv is streamed,
// so a run's memory does not grow with its duration.
#include "CliHarness.h"

#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/OutputSet.h>
#include <hydrosim/report/Plots.h>
#include <hydrosim/report/RunEnvelopes.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/report/TimeseriesWriter.h>
#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/OutputColumns.h>

#include <gtest/gtest.h>

#include <csignal>
#include <sys/resource.h>

namespace fs = std::filesystem;
using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;

namespace {

const std::string kSource = HYDROSIM_SOURCE_DIR;
const std::string kNormal = kSource + "/scenarios/normal_pi.xml";

// A bench's system and state, what an observer is handed beside its row (a writer reads only the row).
struct ABench {
    ABench()
        : spec(hydrosim::benchAsMechanism(hydrosim::loadScenario(kNormal))),
          system(spec, std::vector<std::shared_ptr<hydrosim::SampleSink>>(1)), state(system.makeInitialState()) {}
    hydrosim::MechanismSpec spec;
    hydrosim::MechanismSystem system;
    SimTK::State state;
};

fs::path scratch(const std::string& name) { return hydrosim::testing::scratch("outputset", name); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Every entry of dir (recursively) and its content, to compare two states of a folder.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> m;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        m[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
    return m;
}

// Nothing whose name starts with '.' (a staging folder, a temporary) in dir or beside it.
void expectNoTemporaries(const fs::path& parent) {
    for (const auto& e : fs::recursive_directory_iterator(parent))
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

std::string run(const fs::path& out, const std::string& extra = "") {
    return "run " + kNormal + " --out " + out.string() + " --set simulation.duration=2.1" + extra;
}

} // namespace

TEST(OutputSet, AFailedRunLeavesThePreviousCompleteSetAsItWas) {
    const fs::path d = scratch("keep");
    ASSERT_EQ(runHydrosim(run(d / "o"), d).exitCode, 0);
    const auto before = snapshot(d / "o");
    ASSERT_EQ(before.count("run.png"), 1u);
    // An external load beyond what the cylinder can hold: the run stops (exit 3).
    const Result r = runHydrosim(run(d / "o",
                                     " --set plant.end_stops.enabled=false --set plant.external_load.type=constant"
                                     " --set plant.external_load.force=-20e3"),
                                 d);
    ASSERT_EQ(r.exitCode, 3) << r.err;
    EXPECT_EQ(snapshot(d / "o"), before);
    expectNoTemporaries(d / "o");
    for (const auto& e : fs::directory_iterator(d)) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST(OutputSet, ANewSetReplacesTheWholeFolder) {
    const fs::path d = scratch("replace");
    ASSERT_EQ(runHydrosim(run(d / "o"), d).exitCode, 0);
    ASSERT_TRUE(fs::exists(d / "o/run.png"));
    // Without gnuplot the new data come without a picture, and the old picture is gone with the
    // old set: it never sits beside data it does not show.
    const Result r = runHydrosim(run(d / "o", " --set sensor.noise_std=1e-6"), d, "PATH=/nonexistent");
    ASSERT_EQ(r.exitCode, 1) << r.err;
    EXPECT_FALSE(fs::exists(d / "o/run.png"));
    EXPECT_TRUE(fs::exists(d / "o/run.gp"));
    EXPECT_NE(slurp(d / "o/summary.json").find("\"scenario\""), std::string::npos);
    expectNoTemporaries(d);
}

TEST(OutputSet, ARunRemovesTheStagingFolderOfAKilledRun) {
    const fs::path d = scratch("stale");
    fs::create_directories(d / ".o.tmp2147483646");
    write(d / ".o.tmp2147483646/timeseries.csv", "half");
    fs::create_directories(d / ".o.old2147483646");
    fs::create_directories(d / ".other.tmp2147483646"); // another folder's: not this run's to remove
    const Result r = runHydrosim(run(d / "o"), d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(d / ".o.tmp2147483646"));
    EXPECT_FALSE(fs::exists(d / ".o.old2147483646"));
    EXPECT_TRUE(fs::exists(d / ".other.tmp2147483646"));
    EXPECT_TRUE(fs::exists(d / "o/timeseries.csv"));
}

// The folder is replaced as a whole, so a file of the user's in it is refused before anything
// runs, and stays.
TEST(OutputSet, AFolderWithSomethingElseInItIsBadInput) {
    const fs::path d = scratch("foreign");
    fs::create_directories(d / "o");
    write(d / "o/notes.txt", "mine");
    const Result r = runHydrosim(run(d / "o"), d);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("notes.txt is not one of hydrosim's outputs"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out.find("running"), std::string::npos);
    EXPECT_EQ(slurp(d / "o/notes.txt"), "mine");
    EXPECT_EQ(snapshot(d / "o").size(), 1u);

    // compare: its controllers' folders may hold only their two files.
    fs::create_directories(d / "c/PI");
    write(d / "c/PI/mine.csv", "x");
    const Result c = runHydrosim("compare normal --out " + (d / "c").string(), d);
    EXPECT_EQ(c.exitCode, 2) << c.err;
    EXPECT_NE(c.err.find("PI/mine.csv is not one of hydrosim's outputs"), std::string::npos) << c.err;
}

// A link to a folder stays a link; the folder it points to gets the outputs.
TEST(OutputSet, ALinkToAFolderIsFollowed) {
    const fs::path d = scratch("link");
    fs::create_directories(d / "real");
    fs::create_directory_symlink(d / "real", d / "o");
    ASSERT_EQ(runHydrosim(run(d / "o"), d).exitCode, 0);
    EXPECT_TRUE(fs::is_symlink(d / "o"));
    EXPECT_TRUE(fs::exists(d / "real/timeseries.csv"));
}

TEST(OutputSet, CommitOrNothingInTheLibrary) {
    const fs::path d = scratch("library");
    {
        hydrosim::OutputSet set(d / "o", {{"a.txt"}, {}, {}});
        hydrosim::writeTextFile(set.staging() / "a.txt", "one");
        EXPECT_FALSE(fs::exists(d / "o"));
    } // not committed: nothing
    EXPECT_FALSE(fs::exists(d / "o"));
    expectNoTemporaries(d);
    for (const char* text : {"one", "two"}) {
        hydrosim::OutputSet set(d / "o", {{"a.txt"}, {}, {}});
        hydrosim::writeTextFile(set.staging() / "a.txt", text);
        set.commit();
        EXPECT_EQ(slurp(d / "o/a.txt"), text);
    }
    expectNoTemporaries(d);
    EXPECT_THROW(hydrosim::OutputSet(d / "o" / "a.txt", {{"a.txt"}, {}, {}}), hydrosim::OutputError);
}

// What a process ending at once (the wall-time watchdog, memory run out) leaves: the set it has
// put in place stays whole, the one still staged is removed, and its last line says so. In a
// child process (a death test), since the abandoning keeps the output sets' lock to the end.
TEST(OutputSet, AbandoningRemovesTheStagedSetsAndSaysWhichAreInPlace) {
    GTEST_FLAG_SET(death_test_style, "fast"); // the child forked here, with this scratch folder
    const fs::path d = scratch("abandon");
    EXPECT_EXIT(
        {
            hydrosim::OutputSet done(d / "done", {{"a.txt"}, {}, {}});
            hydrosim::writeTextFile(done.staging() / "a.txt", "complete");
            done.commit();
            hydrosim::OutputSet staged(d / "staged", {{"a.txt"}, {}, {}});
            hydrosim::writeTextFile(staged.staging() / "a.txt", "half");
            const hydrosim::AbandonedOutputs left = hydrosim::abandonOutputSets();
            std::fprintf(stderr, "removed %d, committed at least one: %d; %s\n", left.removed, left.committed >= 1,
                         hydrosim::abandonedOutputsInWords(left).c_str());
            std::_Exit(0);
        },
        ::testing::ExitedWithCode(0),
        // earlier tests in this process may have put sets in place too: "outputs" or "output sets"
        "removed 1, committed at least one: 1; the output(s| sets) already in place are complete and stay; those "
        "not yet in place are not written");
    EXPECT_EQ(slurp(d / "done/a.txt"), "complete");
    EXPECT_FALSE(fs::exists(d / "staged"));
    expectNoTemporaries(d);
    EXPECT_EQ(hydrosim::abandonedOutputsInWords({1, 0}), "no outputs written");
    EXPECT_EQ(hydrosim::abandonedOutputsInWords({0, 1}), "the outputs already in place are complete and stay");
    EXPECT_EQ(hydrosim::abandonedOutputsInWords({0, 3}), "the output sets already in place are complete and stay");
}

// timeseries.csv is written as the run goes: ten times the duration, ten times the rows, about
// the same peak memory (before, every row stayed in memory: some 25 MB more for the longer run).
TEST(OutputSet, PeakMemoryDoesNotGrowWithTheDuration) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "under AddressSanitizer freed memory stays in its quarantine (up to 256 MB), so resident "
                    "memory grows with the number of allocations, whatever the program keeps";
#endif
    const fs::path d = scratch("memory");
    auto peakAfter = [&](const std::string& duration) {
        // Without gnuplot, whose own memory would count too (exit 1: the data are written).
        const Result r = runHydrosim(
            "run " + kNormal + " --out " + (d / duration).string() + " --set simulation.duration=" + duration, d,
            "PATH=/nonexistent");
        EXPECT_EQ(r.exitCode, 1) << r.err;
        rusage u{};
        getrusage(RUSAGE_CHILDREN, &u);
        return double(u.ru_maxrss) / 1024.0; // MiB
    };
    const double shortRun = peakAfter("5"), longRun = peakAfter("50");
    const std::string csv = slurp(d / "50/timeseries.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 50001);
    EXPECT_LT(longRun - shortRun, 4.0) << "peak " << shortRun << " MiB for 5 s, " << longRun << " MiB for 50 s";
}

// A disk that fills up during the run (/dev/full takes no byte): the writer says so, the run is
// told to stop (row() returns false), and close() throws with the reason, instead of a truncated
// timeseries.csv that looks complete.
TEST(OutputSet, AFullDiskStopsTheTimeseriesWithItsReason) {
    const ABench bench;
    hydrosim::TimeseriesWriter w("/dev/full");
    w.begin(bench.system, {"t", "sig"}, 0, 1);
    const double row[] = {0, 1};
    bool refused = false;
    for (int i = 0; i < 100000 && !refused; ++i) refused = !w.row(bench.system, bench.state, row);
    EXPECT_TRUE(refused) << "100000 rows accepted by a full disk";
    try {
        w.close();
        ADD_FAILURE() << "close() did not throw";
    } catch (const hydrosim::OutputError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write /dev/full: No space left on device"), std::string::npos)
            << e.what();
    }
}

// The same when the limit is met after many rows, in the writer thread (a file size limit of
// 200 kB, about 1000 rows): the rows before it were written, and no more.
TEST(OutputSet, AFileSizeLimitMidRunStopsTheTimeseriesWithItsReason) {
    const fs::path d = scratch("fsize");
    std::signal(SIGXFSZ, SIG_IGN); // the write then fails with EFBIG instead of killing the process
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = 200000;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string what;
    bool refused = false;
    {
        const ABench bench;
        hydrosim::TimeseriesWriter w(d / "timeseries.csv");
        w.begin(bench.system, hydrosim::benchColumns({"sig"}), 0, 1);
        double row[hydrosim::kBenchPlantColumns + 1] = {};
        row[7] = 1.234567891e6; // P1 [Pa]
        row[hydrosim::kBenchPlantColumns] = 0.1234567891;
        for (int i = 0; i < 200000 && !refused; ++i) {
            row[0] = i * 1e-3;
            refused = !w.row(bench.system, bench.state, row);
        }
        try {
            w.close();
        } catch (const hydrosim::OutputError& e) {
            what = e.what();
        }
    }
    setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_TRUE(refused);
    EXPECT_NE(what.find("File too large"), std::string::npos) << what;
    EXPECT_LE(fs::file_size(d / "timeseries.csv"), 200000u);
    EXPECT_GT(fs::file_size(d / "timeseries.csv"), 100000u);
}

// The two ways to get a run's data agree byte for byte: rows kept in memory and formatted by
// timeseriesCsv, and rows streamed through TimeseriesWriter; so do the plots' envelopes built
// from the kept rows and as the run went.
TEST(OutputSet, StreamedAndInMemoryRunsGiveTheSameFileAndEnvelopes) {
    const fs::path d = scratch("same");
    hydrosim::ScenarioSpec spec = hydrosim::loadScenario(kNormal, {hydrosim::parseOverride("simulation.duration=2.1")});
    const hydrosim::RunResult kept = hydrosim::runScenario(spec);
    ASSERT_EQ(kept.rows.size(), 2100u);

    hydrosim::TimeseriesWriter csv(d / "timeseries.csv");
    hydrosim::RunEnvelopes streamed(hydrosim::kPlotWidth_px);
    const hydrosim::RunResult r = hydrosim::runScenario(spec, {}, {&csv, &streamed});
    csv.close();
    EXPECT_TRUE(r.rows.empty());
    EXPECT_EQ(slurp(d / "timeseries.csv"), hydrosim::timeseriesCsv(kept));

    const hydrosim::RunEnvelopes fromRows = hydrosim::RunEnvelopes::of(kept, hydrosim::kPlotWidth_px);
    EXPECT_EQ(streamed.rows(), fromRows.rows());
    for (const char* column : {"x1d", "y", "e", "u", "pi_integral_m_s"}) {
        ASSERT_NE(streamed.column(column), nullptr) << column;
        const auto a = streamed.column(column)->points(), b = fromRows.column(column)->points();
        ASSERT_EQ(a.size(), b.size()) << column;
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].t, b[i].t) << column << " " << i;
            EXPECT_EQ(a[i].v, b[i].v) << column << " " << i;
        }
    }
}
