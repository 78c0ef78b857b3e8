// SPDX-License-Identifier: Apache-2.0
// A sweep as a Slurm job array (sweep/SlurmArray.h, `hydrosim sweep --slurm`, docs/sweeps.md
// "On a cluster"): which share an array task runs for arrays numbered 0-3, 1-4 and 0-6:2 and for a
// resubmission; the scripts; `sweep status` and a merge refused while a share is missing, with the
// tasks run here by their environment alone; and, on a one-node Slurm of this machine
// (tools/slurm-cluster), the submitted array and merge giving the same sweep.csv and sweep.json as
// the sweep run here with --jobs 1, a task cancelled part-way reported and resubmitted to the same
// result. That last test is skipped, saying why, where Slurm is not installed or not as root.
#include <hydrosim/input/InputError.h>
#include <hydrosim/sweep/SlurmArray.h>

#include "CliHarness.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <unistd.h>

using namespace hydrosim;
using hydrosim::testing::runHydrosim;
using hydrosim::testing::scratch;
using hydrosim::testing::slurp;
namespace fs = std::filesystem;

namespace {

// Eight samples of the shipped normal_pi made duration_s long (about 20 ms of wall time per
// simulated second), beside the sweep file.
void writeSweep(const fs::path& dir, int duration_s) {
    std::string s = slurp(fs::path(HYDROSIM_SOURCE_DIR) / "scenarios" / "normal_pi.xml");
    s = std::regex_replace(s, std::regex("<expect[\\s\\S]*?</expect>"), "");
    s = std::regex_replace(s, std::regex("file=\"models/"), "file=\"" HYDROSIM_SOURCE_DIR "/scenarios/models/");
    s = std::regex_replace(s, std::regex("duration=\"[^\"]*\""), "duration=\"" + std::to_string(duration_s) + " s\"");
    std::ofstream(dir / "normal_pi.xml") << s;
    std::ofstream(dir / "s.xml") << "<sweep name=\"slurm8\" samples=\"8\" seed=\"3\" design=\"random\">\n"
                                    "  <scenario file=\"normal_pi.xml\"/>\n"
                                    "  <parameter path=\"plant.friction.fs\" distribution=\"uniform\" low=\"210 N\" "
                                    "high=\"390 N\"/>\n"
                                    "</sweep>\n";
}

std::string arrayEnv(int id, int min, int step, int count, const std::string& shares = "") {
    std::string env = "SLURM_ARRAY_JOB_ID=77 SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
                      " SLURM_ARRAY_TASK_MIN=" + std::to_string(min) +
                      " SLURM_ARRAY_TASK_STEP=" + std::to_string(step) +
                      " SLURM_ARRAY_TASK_COUNT=" + std::to_string(count);
    return shares.empty() ? env : env + " HYDROSIM_SHARES='" + shares + "'";
}

void expectSameSweep(const fs::path& a, const fs::path& b) {
    for (const char* f : {"sweep.csv", "sweep.json"}) {
        ASSERT_TRUE(fs::exists(a / f)) << a / f;
        ASSERT_TRUE(fs::exists(b / f)) << b / f;
        EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    }
}

std::string message(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

} // namespace

// Arrays 0-3, 1-4 and 0-6:2 each give shares 1, 2, 3, 4 in task order; a resubmission's array
// 0-1 with HYDROSIM_SHARES "2 4" gives 2 and 4; an index off the array, a count other than the
// shares' and a share out of range are refused.
TEST(SlurmArray, ArraysNumberedFrom0From1OrWithAStepMapToTheirShares) {
    for (int id = 0; id <= 3; ++id) EXPECT_EQ(shareOfArrayTask(id, 0, 1, 4, 4), id + 1);
    for (int id = 1; id <= 4; ++id) EXPECT_EQ(shareOfArrayTask(id, 1, 1, 4, 4), id);
    for (int id = 0; id <= 6; id += 2) EXPECT_EQ(shareOfArrayTask(id, 0, 2, 4, 4), id / 2 + 1);
    EXPECT_EQ(shareOfArrayTask(0, 0, 1, 2, 4, {2, 4}), 2);
    EXPECT_EQ(shareOfArrayTask(1, 0, 1, 2, 4, {2, 4}), 4);
    EXPECT_EQ(message([] { shareOfArrayTask(3, 0, 2, 4, 4); }),
              "array task 3: expected an index of the array 0..6 in steps of 2");
    EXPECT_EQ(message([] { shareOfArrayTask(8, 0, 2, 4, 4); }),
              "array task 8: expected an index of the array 0..6 in steps of 2");
    EXPECT_EQ(message([] { shareOfArrayTask(1, 1, 1, 3, 4); }),
              "array of 3 tasks: expected one task per share, 4 (or HYDROSIM_SHARES naming the shares it runs)");
    EXPECT_EQ(message([] { shareOfArrayTask(0, 0, 1, 1, 4, {5}); }),
              "HYDROSIM_SHARES: expected shares from 1 to 4, got 5");
    EXPECT_EQ(slurmShardCount("slurm:4"), 4);
    EXPECT_EQ(slurmShardCount("2/4"), 0);
    EXPECT_EQ(shareFolderName(3, 4), "share-3-of-4");
}

// Without Slurm: the scripts --slurm writes; the tasks run here by their environment alone (as
// array 1-4 would run them), all but share 3; `sweep status` says share 3 never started (exit 1)
// and the merge is refused naming it (exit 2); share 3 run as a resubmission would (array 0-0,
// HYDROSIM_SHARES=3) completes the set, and the merge gives the sweep run here with --jobs 1 byte
// for byte. A task outside an array is refused naming the variable it lacks.
TEST(SlurmArray, StatusAndMergeSeeAMissingShareUntilItIsRun) {
    const fs::path d = scratch("SlurmArray", "local");
    writeSweep(d, 6);
    const std::string spec = (d / "s.xml").string(), dir = (d / "sl").string();
    // The sweep file as a user types it, relative to the working folder: the tasks load it by its
    // absolute path, and the fingerprints must agree.
    const auto wrote = runHydrosim("sweep s.xml --slurm " + dir + " --tasks 4 --sbatch \"--time=10 --nice=5\"", d,
                                   "cd " + d.string() + " &&");
    ASSERT_EQ(wrote.exitCode, 0) << wrote.err;
    const std::string array = slurp(d / "sl" / "array.sbatch");
    EXPECT_NE(array.find("#SBATCH --array=1-4\n"), std::string::npos) << array;
    EXPECT_NE(array.find("#SBATCH --output=" + dir + "/logs/%A_%a.out\n"), std::string::npos) << array;
    EXPECT_NE(array.find("#SBATCH --time=10\n#SBATCH --nice=5\n"), std::string::npos) << array;
    EXPECT_NE(array.find(" sweep '" + spec + "' --shard slurm:4 --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --out '" + dir +
                         "/shares'\n"),
              std::string::npos)
        << array;
    EXPECT_NE(slurp(d / "sl" / "merge.sbatch").find(" sweep merge '" + dir + "' --out '" + dir + "/merged'\n"),
              std::string::npos);
    EXPECT_TRUE(fs::exists(d / "sl" / "README.txt"));

    const std::string task = "sweep " + spec + " --shard slurm:4 --jobs 1 --out " + dir + "/shares";
    for (int id : {1, 2, 4}) ASSERT_EQ(runHydrosim(task, d, arrayEnv(id, 1, 1, 4)).exitCode, 0) << id;
    const auto status = runHydrosim("sweep status " + dir, d);
    EXPECT_EQ(status.exitCode, 1);
    EXPECT_NE(status.out.find("  share 2 of 4: complete (2 of 2 samples)\n"), std::string::npos) << status.out;
    EXPECT_NE(status.out.find("  share 3 of 4: missing (0 of 2 samples): never started\n"), std::string::npos)
        << status.out;
    EXPECT_NE(status.out.find("3 of 4 shares complete"), std::string::npos) << status.out;
    const auto refused = runHydrosim("sweep merge " + dir + " --out " + dir + "/merged", d);
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("share 3 (0 of 2 samples: never started) is incomplete"), std::string::npos)
        << refused.err;
    EXPECT_FALSE(fs::exists(d / "sl" / "merged" / "sweep.csv"));

    ASSERT_EQ(runHydrosim(task, d, arrayEnv(0, 0, 1, 1, "3")).exitCode, 0);
    EXPECT_EQ(runHydrosim("sweep status " + dir, d).exitCode, 0);
    ASSERT_EQ(runHydrosim("sweep merge " + dir + " --out " + dir + "/merged", d).exitCode, 0);
    // Here too by its relative path: sweep.json's fingerprint is the same as the tasks'.
    ASSERT_EQ(
        runHydrosim("sweep s.xml --jobs 1 --out " + (d / "local").string(), d, "cd " + d.string() + " &&").exitCode, 0);
    expectSameSweep(d / "local", d / "sl" / "merged");

    const auto alone = runHydrosim("sweep " + spec + " --submit", d);
    EXPECT_EQ(alone.exitCode, 2);
    EXPECT_NE(alone.err.find("sweep: --tasks, --sbatch, --submit and --resubmit go with --slurm DIR"), std::string::npos)
        << alone.err;
    const auto outside = runHydrosim(task, d);
    EXPECT_EQ(outside.exitCode, 2);
    EXPECT_NE(outside.err.find("--shard slurm:N: expected SLURM_ARRAY_TASK_ID in the environment"), std::string::npos)
        << outside.err;
}

namespace {

// Why this machine cannot run the one-node cluster, or empty.
std::string noCluster() {
    if (::geteuid() != 0) return "the one-node Slurm needs root (slurmd starts the jobs as their users)";
    for (const char* p : {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch"})
        if (!fs::exists(p)) return std::string(p) + " is not installed (tools/bootstrap installs slurm-wlm and munge)";
    return "";
}

bool waitFor(const std::function<bool()>& done, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return done();
}

std::string arrayJob(const fs::path& slurmDir, std::size_t submission) {
    const auto j = nlohmann::json::parse(slurp(slurmDir / "slurm.json"));
    return j.at("submissions").at(submission).at("array_job").get<std::string>();
}

} // namespace

// On a one-node Slurm started here: the 8 samples as 4 array tasks and the merge after them give
// sweep.csv and sweep.json identical to --jobs 1 here, and so does the array submitted by hand as
// --array=0-3 or 0-6:2. Then as 2 tasks of 4 samples: task 2
// cancelled with scancel once its first sample is written is reported by `sweep status` as
// cancelled with 1 of its 4 samples; --resubmit runs only share 2, which resumes from that sample,
// and its merge gives the same files again.
TEST(SlurmArray, OnAOneNodeSlurmTheArrayAndItsMergeGiveTheLocalSweep) {
    const std::string why = noCluster();
    if (!why.empty()) GTEST_SKIP() << why;
    const fs::path d = scratch("SlurmArray", "cluster");
    const std::string clusterEnv = "HYDROSIM_SLURM_DIR=" + (d / "slurm").string();
    const std::string tool = std::string(HYDROSIM_SOURCE_DIR) + "/tools/slurm-cluster";
    ASSERT_EQ(std::system((clusterEnv + " " + tool + " start >" + (d / "start.log").string() + " 2>&1").c_str()), 0)
        << slurp(d / "start.log");
    struct Stop {
        std::string command;
        ~Stop() { (void)std::system(command.c_str()); }
    } stop{clusterEnv + " " + tool + " stop >/dev/null 2>&1"};
    const std::string slurmEnv = "SLURM_CONF=" + (d / "slurm" / "slurm.conf").string();

    writeSweep(d, 25); // half a second a sample: time to cancel a task between two of them
    const std::string spec = (d / "s.xml").string();
    ASSERT_EQ(runHydrosim("sweep " + spec + " --jobs 1 --out " + (d / "local").string(), d).exitCode, 0);

    const fs::path four = d / "four";
    const auto submitted =
        runHydrosim("sweep " + spec + " --slurm " + four.string() + " --tasks 4 --submit", d, slurmEnv);
    ASSERT_EQ(submitted.exitCode, 0) << submitted.err;
    EXPECT_NE(submitted.out.find("submitted array job "), std::string::npos) << submitted.out;
    ASSERT_TRUE(waitFor([&] { return fs::exists(four / "merged" / "sweep.json"); }, 120))
        << runHydrosim("sweep status " + four.string(), d, slurmEnv).out;
    expectSameSweep(d / "local", four / "merged");

    // The same array script submitted by hand with other numberings: each task still finds its share.
    for (const char* numbering : {"0-3", "0-6:2"}) {
        SCOPED_TRACE(numbering);
        const fs::path by = d / (std::string("by") + (numbering[2] == '6' ? "step" : "zero"));
        ASSERT_EQ(runHydrosim("sweep " + spec + " --slurm " + by.string() + " --tasks 4", d).exitCode, 0);
        ASSERT_EQ(
            std::system(
                (slurmEnv + " sbatch --quiet --array=" + numbering + " " + (by / "array.sbatch").string()).c_str()),
            0);
        ASSERT_TRUE(waitFor([&] { return runHydrosim("sweep status " + by.string(), d, slurmEnv).exitCode == 0; }, 120))
            << runHydrosim("sweep status " + by.string(), d, slurmEnv).out;
        ASSERT_EQ(runHydrosim("sweep merge " + by.string() + " --out " + (by / "merged").string(), d).exitCode, 0);
        expectSameSweep(d / "local", by / "merged");
    }

    const fs::path two = d / "two";
    ASSERT_EQ(runHydrosim("sweep " + spec + " --slurm " + two.string() + " --tasks 2 --submit", d, slurmEnv).exitCode,
              0);
    const fs::path share2 = two / "shares" / "share-2-of-2" / "samples";
    ASSERT_TRUE(waitFor([&] { return fs::exists(share2) && !fs::is_empty(share2); }, 60));
    const std::string job = arrayJob(two, 0);
    ASSERT_EQ(std::system((slurmEnv + " scancel " + job + "_2").c_str()), 0);
    ASSERT_TRUE(
        waitFor([&] { return slurp(two / "logs" / (job + "_2.out")).find("CANCELLED") != std::string::npos; }, 30));
    ASSERT_TRUE(waitFor(
        [&] {
            const auto s = runHydrosim("sweep status " + two.string(), d, slurmEnv);
            return s.out.find("share 1 of 2: complete") != std::string::npos;
        },
        60));
    const auto status = runHydrosim("sweep status " + two.string(), d, slurmEnv);
    EXPECT_EQ(status.exitCode, 1);
    EXPECT_TRUE(std::regex_search(status.out, std::regex("  share 2 of 2: incomplete \\([123] of 4 samples\\): its "
                                                         "task, job " +
                                                         job + "_2, was cancelled\n")))
        << status.out;
    const auto again = runHydrosim("sweep " + spec + " --slurm " + two.string() + " --resubmit", d, slurmEnv);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("resubmitted 1 share as array job "), std::string::npos) << again.out;
    ASSERT_TRUE(waitFor([&] { return fs::exists(two / "merged" / "sweep.json"); }, 120))
        << runHydrosim("sweep status " + two.string(), d, slurmEnv).out;
    expectSameSweep(d / "local", two / "merged");
    const std::string resumed = slurp(two / "logs" / (arrayJob(two, 1) + "_0.out"));
    EXPECT_TRUE(std::regex_search(resumed, std::regex("[123] samples run now, [123] already in"))) << resumed;
}
