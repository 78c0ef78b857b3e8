// SPDX-License-Identifier: Apache-2.0
// How a run that fails says so: integrator failures in words on one line (Simbody's own text only
// with --verbose), and compare's wall-time bound.
#include "CliHarness.h"

#include <hydrosim/run/IntegratorFailure.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace fs = std::filesystem;
using hydrosim::testing::Result;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::slurp;

namespace {

// What Simbody 3.7 threw in these runs (hydrosim run scenarios/normal_pi.xml with
// --set simulation.accuracy=1e-300, rk3 and cpodes), verbatim.
const char* kRk3Text =
    "SimTK Exception thrown at AbstractIntegratorRep.cpp:428:\n"
    "  Integrator step failed at time 0.00050000000000000001 apparently because:\n"
    "SimTK Exception thrown at AbstractIntegratorRep.cpp:546:\n"
    "  Error detected by Simbody method AbstractIntegrator::takeOneStep(): Unable to advance time past 0.0005.\n"
    "  (Required condition 't1 > t0' was not met.)\n";
const char* kCPodesText =
    "SimTK Exception thrown at CPodesIntegratorRep.cpp:300:\n"
    "  Integrator step failed at time 0 apparently because: CPodes::step() returned an error\n";

hydrosim::SimulationSpec simulation(hydrosim::IntegratorType type, double accuracy) {
    hydrosim::SimulationSpec s;
    s.integrator = type;
    s.accuracy = accuracy;
    return s;
}

} // namespace

TEST(IntegratorFailure, SimbodysTextsBecomeOneLineInWords) {
    using hydrosim::IntegratorType;
    const std::string rk3 =
        hydrosim::integratorFailureInWords(kRk3Text, simulation(IntegratorType::RungeKutta3, 1e-300));
    EXPECT_EQ(rk3,
              "rk3's step shrank to nothing: accuracy 1e-300 cannot be met (finer than double precision holds, "
              "or a state changes faster than any step follows)");
    const std::string cpodes =
        hydrosim::integratorFailureInWords(kCPodesText, simulation(IntegratorType::CPodes, 1e-16));
    EXPECT_EQ(cpodes,
              "CPodes could not take a step at accuracy 1e-16 (its error test or Newton iteration failed repeatedly)");
    // Unknown: the first line that is not a source location, cut to 160 characters.
    const std::string other = hydrosim::integratorFailureInWords(
        "SimTK Exception thrown at X.cpp:1:\n  Something odd " + std::string(300, 'x') + "\nmore",
        simulation(IntegratorType::Verlet, 1e-3));
    EXPECT_EQ(other.rfind("verlet failed: Something odd xxx", 0), 0u) << other;
    EXPECT_LT(other.size(), 200u);
    for (const std::string* s : {&rk3, &cpodes, &other}) {
        EXPECT_EQ(s->find('\n'), std::string::npos) << *s;
        EXPECT_EQ(s->find(".cpp"), std::string::npos) << *s;
    }
}

// compare --max-wall bounds the whole comparison: runs still going stop as diverged (exit 3),
// and compare.json says why for each.
TEST(CompareMaxWall, StopsRunsStillGoingWithExitCode3) {
    const fs::path d = hydrosim::testing::scratch("failures", "comparewall");
    const Result r = runHydrosim("compare normal --jobs 2 --max-wall 0.05 --out " + (d / "c").string(), d);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    const auto j = nlohmann::json::parse(slurp(d / "c/compare.json"));
    for (const char* c : {"OFALuGre", "OFAC", "ESOC", "PI"}) {
        EXPECT_EQ(j["controllers"][c]["status"], "diverged") << c;
        const std::string why = j["controllers"][c]["failure"];
        EXPECT_NE(why.find("of wall time (--max-wall 0.05 s)"), std::string::npos) << c << ": " << why;
        EXPECT_FALSE(fs::exists(d / "c" / c / "timeseries.csv")) << c;
    }
    EXPECT_EQ(runHydrosim("compare normal --max-wall 0 --out " + (d / "x").string(), d).exitCode, 2);
    EXPECT_FALSE(fs::exists(d / "x"));
}

// Memory running out anywhere is exit 3 with one line, and leaves no staging folder: under an
// address-space limit just above what the executable needs to start, a run fails when a thread
// maps its first block (mimalloc aborted there: exit 134, nothing said, the staging folder left).
// Where exactly that limit lies depends on the machine's libraries (and on whether the handler's
// own 64 MB reserve could be mapped), so the test climbs from 120 to 400 MB: every limit gives 0,
// 1 (gnuplot, another process, could not draw; the data files are written) or 3, never a signal,
// and at least one gives the message.
TEST(OutOfMemory, IsExit3WithOneLineAndNothingLeft) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer does not run under ulimit -v";
#endif
    const fs::path d = hydrosim::testing::scratch("failures", "oom");
    const std::string kSource = HYDROSIM_SOURCE_DIR;
    int outOfMemory = 0;
    for (int mb = 120; mb <= 400; mb += 20) {
        const fs::path o = d / ("o" + std::to_string(mb));
        const Result r =
            runHydrosim("run " + kSource + "/scenarios/normal_pi.xml --set simulation.duration=2.1 --out " + o.string(),
                        d, "ulimit -v " + std::to_string(mb * 1000) + ";");
        ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1 || r.exitCode == 3)
            << mb << " MB: exit " << r.exitCode << ": " << r.err;
        if (r.exitCode == 3) {
            ++outOfMemory;
            EXPECT_NE(r.err.find("hydrosim: out of memory: "), std::string::npos) << r.err;
            EXPECT_FALSE(fs::exists(o)) << mb;
        } else {
            EXPECT_TRUE(fs::exists(o / "summary.json")) << mb << ": " << r.err;
        }
        for (const auto& entry : fs::directory_iterator(d))
            EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }
    EXPECT_GT(outOfMemory, 0) << "no limit from 120 MB up ran out of memory";
}
