// SPDX-License-Identifier: Apache-2.0
// hydrosim: runs scenario files.
//   hydrosim run SCENARIO.xml [--out DIR] [--set PATH=VALUE ...]
//   hydrosim compare normal|slow|boom|excavator|hexapod [--out DIR] [--set PATH=VALUE ...] [--scenarios DIR] [--jobs N]
//   hydrosim compare A.xml B.xml ... [--out DIR] [--set PATH=VALUE ...] [--jobs N]
//   hydrosim test PATH... [--jobs N] [--junit FILE] [--update-baselines]
//   hydrosim sweep SPEC.xml [--out DIR] [--jobs N] [--shard I/N|slurm:N]
//   hydrosim sweep SPEC.xml --slurm DIR [--tasks N] [--sbatch "OPTIONS"] [--submit | --resubmit]
//   hydrosim sweep status DIR
//   hydrosim sweep merge DIR... --out DIR
// Exit codes: 0 success, 1 other failure (e.g. gnuplot; the data files are written; test: an
// expectation does not hold), 2 bad input (nothing written), 3 simulation failure (compare:
// after writing everything else; test: a run failed that was not expected to; sweep: never, its
// diverged runs are counted in its results and on stdout).
// --verbose (before the command): on an integrator failure, also Simbody's own message.
#include <hydrosim/mechanism/MechanismComparison.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/report/Comparison.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/OutputSet.h>
#include <hydrosim/report/Plots.h>
#include <hydrosim/report/RunPictures.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/report/TimeseriesWriter.h>
#include <hydrosim/input/PlantParameter.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/suite/JUnitReport.h>
#include <hydrosim/suite/ScenarioSuite.h>
#include <hydrosim/sweep/SlurmArray.h>
#include <hydrosim/sweep/Sweep.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/Simulation.h>

#include "OutOfMemoryHandler.h"
#include "WallClockWatchdog.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitSimulationFailure = 3;
// What --max-wall counts from: main's first line.
std::chrono::steady_clock::time_point gProcessStart;

std::vector<hydrosim::Override> parseOverrides(const std::vector<std::string>& sets) {
    std::vector<hydrosim::Override> overrides;
    for (const auto& s : sets) overrides.push_back(hydrosim::parseOverride(s));
    return overrides;
}

// A PlotError leaves the data complete: they are put in place without the picture, then exit 1.
void drawOrCommitData(hydrosim::OutputSet& out, const std::function<void()>& draw) {
    try {
        draw();
    } catch (const hydrosim::PlotError&) {
        out.commit();
        throw;
    }
    out.commit();
}

// Any scenario, the bench's or a mechanism's: its data, summary and pictures (report/RunPictures.h).
int runCommand(const std::string& scenarioFile, std::string outDir, const std::vector<std::string>& sets,
               double maxWall_s) {
    using namespace hydrosim;
    const MechanismSpec spec = loadAnyScenario(scenarioFile, parseOverrides(sets));
    if (outDir.empty()) outDir = "out/" + spec.name;
    // Before the simulation, which a bad --out would waste. Until commit() everything goes into a
    // staging folder, which a failure removes: the folder keeps its previous complete set.
    RunPictures pictures(spec);
    std::vector<std::string> files{"timeseries.csv", "summary.json"};
    for (const std::string& f : pictures.files()) files.push_back(f);
    OutputSet out(outDir, {files, {}, {}});
    TimeseriesWriter csv(out.staging() / "timeseries.csv");

    RunOptions options;
    options.showProgress = ::isatty(STDERR_FILENO);
    options.maxWall_s = maxWall_s;
    options.wallStart = gProcessStart;
    const std::size_t n = spec.actuators.size();
    std::printf("hydrosim: running %s (%s, %zu actuator%s, %.1f s)\n", spec.name.c_str(), scenarioFile.c_str(), n,
                n == 1 ? "" : "s", spec.simulation.duration_s);
    std::fflush(stdout);
    MechanismRunResult result;
    try {
        result = runMechanism(spec, options, {&csv, &pictures.observer()});
    } catch (const SimulationFailure&) {
        if (!csv.error().empty()) throw OutputError(csv.error());
        throw;
    }
    csv.close();
    writeSummary(out.staging(), result);
    std::printf("%s  outputs       %s/{timeseries.csv,summary.json}\n", summaryTable(result).c_str(), outDir.c_str());
    std::fflush(stdout);
    drawOrCommitData(out, [&] { pictures.draw(out.staging()); });
    std::printf("  pictures      %s/%s\n", outDir.c_str(), pictures.listed().c_str());
    return 0;
}

// The part of `compare` the bench's and a mechanism's share: the runs (progress on a terminal), the
// data, the table, the plots and the exit code. Compared: report/Comparison or
// mechanism/MechanismComparison.
// runs: what each run's folder is named by, as the outputs line says it.
template <class Compared> int runComparison(Compared& comparison, hydrosim::OutputSet& out, const std::string& outDir,
                                            unsigned jobs, double maxWall_s, const char* runs = "<controller>") {
    using namespace hydrosim;
    const bool progress = ::isatty(STDERR_FILENO);
    comparison.run(
        jobs, out.staging(),
        [progress](const auto& r) {
            if (!progress) return;
            if (r.result)
                std::fprintf(stderr, "  %s done (%.2f s wall)\n", r.controller.c_str(), r.result->stats.wallTime_s);
            else std::fprintf(stderr, "  %s diverged\n", r.controller.c_str());
        },
        maxWall_s);
    comparison.writeData(out.staging());
    std::printf("%s", comparison.table().c_str());
    std::printf("outputs: %s/compare.json, %s/%s/{timeseries.csv,summary.json}\n", outDir.c_str(), outDir.c_str(),
                runs);
    std::fflush(stdout);

    const std::size_t diverged = comparison.divergedControllers().size();
    if (diverged)
        std::fprintf(stderr, "hydrosim: %zu of %zu runs diverged (see the table)\n", diverged,
                     comparison.runs().size());
    hydrosim::Comparison::PlotsWritten plots;
    try {
        drawOrCommitData(out, [&] { plots = comparison.writePlots(out.staging()); });
    } catch (const PlotError& e) {
        // A diverged run outranks a missing picture: 3 says the simulation failed.
        if (!diverged) throw;
        std::fprintf(stderr, "hydrosim: error: %s (the data files are written, without it)\n", e.what());
        return kExitSimulationFailure;
    }
    for (const auto& f : plots.files) std::printf("plot: %s/%s\n", outDir.c_str(), f.c_str());
    for (const auto& note : plots.notes) std::printf("note: %s\n", note.c_str());
    return diverged ? kExitSimulationFailure : 0;
}

unsigned defaultJobs(unsigned jobs) {
    return jobs ? jobs : std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
}

// `compare boom`: the four files <dir>/<mechanism>_*.xml, dir the scenarios folder's mechanisms/
// (or the folder itself when it holds them).
int compareMechanismCommand(const std::string& mechanism, std::string outDir, const std::vector<std::string>& sets,
                            const std::string& scenariosDir, unsigned jobs, double maxWall_s) {
    using namespace hydrosim;
    const std::filesystem::path dir = MechanismComparison::folderOf(mechanism, scenariosDir);
    MechanismComparison comparison(mechanism, dir, parseOverrides(sets));
    if (outDir.empty()) outDir = "out/compare_" + mechanism;
    OutputSet out(outDir, comparison.outputNames());
    jobs = defaultJobs(jobs);
    std::printf("hydrosim: comparing %s (%s/%s_*.xml, %zu actuator%s, %.1f s) with %u parallel run%s\n",
                mechanism.c_str(), dir.string().c_str(), mechanism.c_str(), comparison.actuators().size(),
                comparison.actuators().size() == 1 ? "" : "s", comparison.runs().front().spec.simulation.duration_s,
                jobs, jobs == 1 ? "" : "s");
    std::fflush(stdout);
    return runComparison(comparison, out, outDir, jobs, maxWall_s);
}

// `compare A.xml B.xml ...`: any scenario files side by side (mechanism/MechanismComparison).
int compareFilesCommand(const std::vector<std::string>& files, std::string outDir, const std::vector<std::string>& sets,
                        unsigned jobs, double maxWall_s) {
    using namespace hydrosim;
    MechanismComparison comparison(files, parseOverrides(sets));
    if (outDir.empty()) outDir = "out/compare";
    OutputSet out(outDir, comparison.outputNames());
    jobs = defaultJobs(jobs);
    const std::size_t n = comparison.actuators().size();
    std::printf("hydrosim: comparing %zu scenario files (%zu actuator%s, %.1f s) with %u parallel run%s\n",
                files.size(), n, n == 1 ? "" : "s", comparison.runs().front().spec.simulation.duration_s, jobs,
                jobs == 1 ? "" : "s");
    std::fflush(stdout);
    return runComparison(comparison, out, outDir, jobs, maxWall_s, "<scenario>");
}

bool isScenarioFileName(const std::string& arg) {
    return arg.size() > 4 && arg.compare(arg.size() - 4, 4, ".xml") == 0;
}

int compareCommand(const std::vector<std::string>& args, std::string outDir, const std::vector<std::string>& sets,
                   const std::string& scenariosDir, unsigned jobs, double maxWall_s) {
    using namespace hydrosim;
    if (args.size() > 1 || isScenarioFileName(args.front()))
        return compareFilesCommand(args, outDir, sets, jobs, maxWall_s);
    const std::string& trajectory = args.front();
    if (trajectory != "normal" && trajectory != "slow")
        return compareMechanismCommand(trajectory, outDir, sets, scenariosDir, jobs, maxWall_s);
    // Every file is loaded and checked before anything runs, so bad input writes nothing.
    Comparison comparison(trajectory, scenariosDir, parseOverrides(sets));
    if (outDir.empty()) outDir = "out/compare_" + trajectory;
    OutputSet out(outDir, comparison.outputNames());
    jobs = defaultJobs(jobs);
    std::printf("hydrosim: comparing %s (%s/%s_*.xml, %.1f s) with %u parallel run%s\n", trajectory.c_str(),
                scenariosDir.c_str(), trajectory.c_str(), comparison.runs().front().spec.simulation.duration_s, jobs,
                jobs == 1 ? "" : "s");
    std::fflush(stdout);
    return runComparison(comparison, out, outDir, jobs, maxWall_s);
}

int testCommand(const std::vector<std::string>& paths, unsigned jobs, const std::string& junit, bool updateBaselines) {
    using namespace hydrosim;
    int skipped = 0;
    // Every file and baseline is loaded and checked before anything runs.
    const std::vector<SuiteCase> cases = collectSuite(paths, updateBaselines, &skipped);
    if (!junit.empty()) checkJUnitWritable(junit);
    jobs = defaultJobs(jobs);
    jobs = std::min<unsigned>(jobs, unsigned(cases.size()));
    std::printf("hydrosim test: %zu scenario%s with expectations on %u parallel run%s%s\n", cases.size(),
                cases.size() == 1 ? "" : "s", jobs, jobs == 1 ? "" : "s",
                skipped ? (" (" + std::to_string(skipped) + " files without <expect> skipped)").c_str() : "");
    std::fflush(stdout);
    const std::vector<CaseResult> results = runSuite(cases, jobs, [&](std::size_t i, const CaseResult& r) {
        std::printf("%s\n", resultLine(cases[i], r).c_str());
        std::fflush(stdout);
    });
    std::size_t failed = 0, errors = 0;
    for (const CaseResult& r : results) {
        failed += r.outcome == CaseOutcome::Failed;
        errors += r.outcome == CaseOutcome::RunFailed;
    }
    if (!junit.empty()) writeJUnit(junit, cases, results);
    if (updateBaselines)
        for (std::size_t i = 0; i < cases.size(); ++i) {
            if (cases[i].expect.baselineFile.empty() || results[i].summary.is_null()) continue;
            std::error_code ec;
            std::filesystem::create_directories(std::filesystem::path(cases[i].expect.baselineFile).parent_path(), ec);
            writeTextFile(cases[i].expect.baselineFile, baselineText(cases[i].name, results[i].summary));
            std::printf("baseline written: %s\n", cases[i].expect.baselineFile.c_str());
        }
    std::printf("hydrosim test: %zu passed, %zu failed, %zu run%s failed unexpectedly%s\n",
                cases.size() - failed - errors, failed, errors, errors == 1 ? "" : "s",
                junit.empty() ? "" : ("; JUnit report " + junit).c_str());
    return errors ? kExitSimulationFailure : failed ? 1 : 0;
}

// `sweep SPEC --slurm DIR`'s options.
struct SlurmOptions {
    std::string dir, sbatch;
    int tasks = 0; // 0: the samples, at most 4
    bool submit = false, resubmit = false;
};

// `sweep status DIR`: each share of a --slurm folder; 0 when all are complete, else 1.
int sweepStatusCommand(const std::vector<std::string>& args) {
    using namespace hydrosim;
    if (args.size() != 2) throw InputError("sweep status: expected one folder that hydrosim sweep --slurm wrote");
    const SlurmPlan plan = readSlurmPlan(args[1]);
    const std::vector<ShareStatus> status = slurmStatus(plan);
    std::size_t complete = 0;
    for (const ShareStatus& st : status) {
        complete += st.complete();
        std::printf("  share %d of %d: %s (%zu of %zu samples)%s%s\n", st.share, plan.shares,
                    st.complete() ? "complete"
                    : st.present  ? "incomplete"
                                  : "missing",
                    st.present, st.expected, st.why.empty() ? "" : ": ", st.why.c_str());
    }
    std::printf("hydrosim sweep status: %s, %zu of %d shares complete%s\n", plan.name.c_str(), complete, plan.shares,
                complete == status.size() ? "" : "; rerun the others with --resubmit");
    return complete == status.size() ? 0 : 1;
}

// `sweep SPEC --slurm DIR`: the job array's scripts, submitted with --submit, the missing shares
// resubmitted with --resubmit.
int sweepSlurmCommand(const hydrosim::Sweep& sweep, const std::string& specFile, const SlurmOptions& o) {
    using namespace hydrosim;
    SlurmPlan plan;
    plan.dir = std::filesystem::absolute(o.dir);
    plan.sweepFile = std::filesystem::absolute(specFile).string();
    plan.name = sweep.spec().name;
    plan.fingerprint = sweep.fingerprint();
    plan.samples = sweep.samples().size();
    const int tasks = o.tasks ? o.tasks : int(std::min<std::size_t>(plan.samples, 4));
    if (tasks > int(plan.samples))
        throw InputError("--tasks " + std::to_string(tasks) + ": expected at most the sweep's " +
                         std::to_string(plan.samples) + " samples (a task per share of them)");
    plan.shares = tasks;
    plan.hydrosim = std::filesystem::read_symlink("/proc/self/exe").string();
    std::istringstream words(o.sbatch);
    for (std::string w; words >> w;) plan.sbatchOptions.push_back(w);
    if (o.resubmit) {
        const SlurmPlan written = readSlurmPlan(plan.dir);
        if (written.fingerprint != plan.fingerprint)
            throw InputError(o.dir + ": --resubmit: the folder holds another sweep's shares than " + specFile);
        std::vector<int> missing;
        for (const ShareStatus& st : slurmStatus(written))
            if (!st.complete()) missing.push_back(st.share);
        if (missing.empty()) {
            std::printf("hydrosim sweep: every share of %s is complete: nothing to resubmit\n", o.dir.c_str());
            return 0;
        }
        const auto [array, merge] = submitSlurm(written, missing);
        std::printf("hydrosim sweep: resubmitted %zu share%s as array job %s, merge job %s after it\n", missing.size(),
                    missing.size() == 1 ? "" : "s", array.c_str(), merge.c_str());
        return 0;
    }
    writeSlurmScripts(plan);
    std::printf("hydrosim sweep: %s (%zu samples) as %d array tasks: %s/{array.sbatch,merge.sbatch,README.txt}\n",
                plan.name.c_str(), plan.samples, plan.shares, plan.dir.string().c_str());
    if (o.submit) {
        const auto [array, merge] = submitSlurm(plan);
        std::printf("hydrosim sweep: submitted array job %s and merge job %s (after it)\n", array.c_str(),
                    merge.c_str());
    }
    return 0;
}

// A --shard slurm:N task's share folder under outDir, and which job ran it (task.json, for `sweep
// status`).
std::string slurmTaskFolder(const std::string& outDir, int share, int shares) {
    using namespace hydrosim;
    const std::filesystem::path folder = std::filesystem::path(outDir) / shareFolderName(share, shares);
    std::filesystem::create_directories(folder);
    const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    nlohmann::ordered_json j{
        {"job", job ? job : "?"}, {"task", task ? task : "?"}, {"share", share}, {"shares", shares}};
    std::ofstream(folder / "task.json") << j.dump(2) << "\n";
    return folder.string();
}

int sweepCommand(const std::vector<std::string>& args, std::string outDir, unsigned jobs, const std::string& shard,
                 const SlurmOptions& slurm) {
    using namespace hydrosim;
    jobs = defaultJobs(jobs);
    if (!args.empty() && args.front() == "status") return sweepStatusCommand(args);
    auto report = [&](const SweepTotals& t) {
        std::printf("outputs: %s/{sweep.csv,sweep.json}", outDir.c_str());
        for (const std::string& p : t.plots) std::printf(", %s", p.c_str());
        std::printf("\nhydrosim sweep: %zu of %zu samples present, %zu run%s diverged\n", t.samplesPresent, t.samples,
                    t.runsDiverged, t.runsDiverged == 1 ? "" : "s");
    };
    if (!args.empty() && args.front() == "merge") {
        if (args.size() < 2) throw InputError("sweep merge: expected the sweep folders to merge");
        if (outDir.empty()) throw InputError("sweep merge: expected --out DIR");
        std::vector<std::string> folders(args.begin() + 1, args.end());
        if (folders.size() == 1 && std::filesystem::exists(std::filesystem::path(folders[0]) / "slurm.json")) {
            // A --slurm folder: its shares, every one complete.
            const SlurmPlan plan = readSlurmPlan(folders[0]);
            const std::string missing = missingShares(slurmStatus(plan));
            if (!missing.empty())
                throw InputError("sweep merge: " + folders[0] + ": " + missing +
                                 " incomplete: resubmit (hydrosim sweep " + plan.sweepFile + " --slurm " + folders[0] +
                                 " --resubmit) before the merge");
            folders.clear();
            for (int k = 1; k <= plan.shares; ++k)
                folders.push_back((plan.dir / "shares" / shareFolderName(k, plan.shares)).string());
        }
        std::printf("hydrosim sweep: merging %zu folders into %s\n", folders.size(), outDir.c_str());
        report(mergeSweeps(folders, outDir));
        return 0;
    }
    if (args.size() != 1) throw InputError("sweep: expected one sweep file (or: sweep merge DIR... --out DIR)");
    if (slurm.dir.empty() && (slurm.tasks || slurm.submit || slurm.resubmit || !slurm.sbatch.empty()))
        throw InputError("sweep: --tasks, --sbatch, --submit and --resubmit go with --slurm DIR");
    if (!slurm.dir.empty() && !shard.empty())
        throw InputError("sweep: --slurm DIR cuts the samples into shares itself: expected no --shard with it");
    if (slurm.submit && slurm.resubmit)
        throw InputError("sweep: expected --submit (every share) or --resubmit (the incomplete ones), not both");
    int shardIndex = 1, shardCount = 1;
    const int slurmShares = slurmShardCount(shard);
    if (slurmShares) {
        shardCount = slurmShares;
        shardIndex = shareFromEnvironment(slurmShares);
    } else if (!shard.empty()) parseShard(shard, shardIndex, shardCount);
    // Every sample's scenario(s) are loaded and checked before anything runs or is written. The
    // Slurm tasks load the file by its absolute path, which the fingerprint holds: so does --slurm.
    Sweep sweep(slurm.dir.empty() ? args.front() : std::filesystem::absolute(args.front()).string());
    if (!slurm.dir.empty()) return sweepSlurmCommand(sweep, args.front(), slurm);
    if (outDir.empty()) outDir = "out/sweep_" + sweep.spec().name;
    if (slurmShares) outDir = slurmTaskFolder(outDir, shardIndex, shardCount);
    std::printf(
        "hydrosim sweep: %s (%s, %d samples, design %s, seed %llu, %zu run%s per sample) on %u parallel run%s%s\n",
        sweep.spec().name.c_str(), args.front().c_str(), sweep.spec().samples, toString(sweep.spec().design),
        static_cast<unsigned long long>(sweep.spec().seed), sweep.controllers().size(),
        sweep.controllers().size() == 1 ? "" : "s", jobs, jobs == 1 ? "" : "s",
        shard.empty() ? "" : (", shard " + shard).c_str());
    std::fflush(stdout);
    const bool progress = ::isatty(STDERR_FILENO);
    const Sweep::Outcome o =
        sweep.run(outDir, jobs, shardIndex, shardCount, [&](std::size_t i, const nlohmann::ordered_json&) {
            if (progress) std::fprintf(stderr, "  sample %zu done\n", i);
        });
    std::printf("hydrosim sweep: %zu samples run now, %zu already in %s; %zu of this call's runs diverged\n", o.ran,
                o.skipped, outDir.c_str(), o.runsDiverged);
    std::fflush(stdout);
    report(writeSweepOutputs(outDir));
    return 0;
}

// --max-wall's range: CLI::Range lets NaN through (no comparison with it is true), which would
// turn the limit off; this one refuses it.
const CLI::Validator kWallRange(
    [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (!(v >= 1e-3 && v <= 1e6)) return "Value " + text + " not in range [0.001 - 1e+06] (seconds)";
        return "";
    },
    "SECONDS in [0.001 - 1e+06]");

// Every command's options, as the command line sets them.
struct Options {
    bool verbose = false;
    std::string scenarioFile, outDir, scenariosDir = HYDROSIM_SOURCE_DIR "/scenarios", junit, shard;
    std::vector<std::string> sets, testPaths, sweepArgs, compareArgs;
    SlurmOptions slurm;
    double maxWall_s = INFINITY;
    unsigned jobs = 0;
    bool updateBaselines = false;
};

CLI::App* addRun(CLI::App& app, Options& o) {
    CLI::App* run =
        app.add_subcommand("run", "run one scenario file; writes DIR/timeseries.csv, DIR/summary.json, DIR/run.png");
    run->add_option("scenario", o.scenarioFile, "scenario XML file")->required();
    run->add_option("--out", o.outDir, "output directory (default out/<scenario name>)");
    run->add_option("--set", o.sets, "override a scenario field by its XML path, e.g. controller.Ts=2e-4")
        ->type_name("PATH=VALUE");
    run->add_option("--max-wall", o.maxWall_s, "stop the run (exit 3) after this many seconds of wall time")
        ->check(kWallRange)
        ->type_name("SECONDS");
    return run;
}

CLI::App* addCompare(CLI::App& app, Options& o) {
    CLI::App* compare = app.add_subcommand(
        "compare",
        "run the four controllers' scenario files of one trajectory (and compare them with the paper) or of "
        "one mechanism, or any scenario files side by side");
    compare
        ->add_option("what", o.compareArgs,
                     "normal or slow (the bench), boom, excavator, hexapod; or two or more scenario files (.xml)")
        ->required();
    compare->add_option("--out", o.outDir,
                        "output directory (default out/compare_<trajectory or mechanism>; files: out/compare)");
    compare->add_option("--set", o.sets, "override a field in every compared scenario file, e.g. controller.Ts=2e-4")
        ->type_name("PATH=VALUE");
    compare
        ->add_option("--scenarios", o.scenariosDir,
                     "folder of <trajectory>_<controller>.xml (a mechanism's: the folder or its mechanisms/)")
        ->capture_default_str();
    compare->add_option("--jobs", o.jobs, "parallel runs (default: the number of cores, at most 4)")
        ->check(CLI::Range(1u, 1000u));
    compare
        ->add_option("--max-wall", o.maxWall_s, "stop runs still going after this many seconds of wall time (exit 3)")
        ->check(kWallRange)
        ->type_name("SECONDS");
    return compare;
}

CLI::App* addTest(CLI::App& app, Options& o) {
    CLI::App* test = app.add_subcommand(
        "test", "run every scenario with an <expect> under the given files or folders and check its expectations");
    test->add_option("paths", o.testPaths, "scenario files and folders (searched recursively)")->required();
    test->add_option("--jobs", o.jobs, "parallel runs (default: the number of cores, at most 4)")
        ->check(CLI::Range(1u, 1000u));
    test->add_option("--junit", o.junit, "also write a JUnit XML report to FILE")->type_name("FILE");
    test->add_flag("--update-baselines", o.updateBaselines, "rewrite the baseline files from these runs' results");
    return test;
}

CLI::App* addSweep(CLI::App& app, Options& o) {
    CLI::App* sweep = app.add_subcommand(
        "sweep", "run a sweep file's samples (SPEC.xml), or join shard folders: sweep merge DIR... --out DIR");
    sweep->add_option("args", o.sweepArgs, "SPEC.xml, or merge DIR...")->required();
    sweep->add_option("--out", o.outDir, "output directory (default out/sweep_<name>; kept: a rerun resumes)");
    sweep->add_option("--jobs", o.jobs, "parallel runs (default: the number of cores, at most 4)")
        ->check(CLI::Range(1u, 1000u));
    sweep
        ->add_option("--shard", o.shard,
                     "run only the samples with index % N == I - 1; slurm:N: I from the job array's task "
                     "(into DIR/share-I-of-N)")
        ->type_name("I/N|slurm:N");
    sweep->add_option("--slurm", o.slurm.dir, "write the sweep as a Slurm job array and its merge into this folder")
        ->type_name("DIR");
    sweep
        ->add_option("--tasks", o.slurm.tasks,
                     "with --slurm: the array's tasks, each a share of the samples (default: "
                     "the samples, at most 4)")
        ->check(CLI::Range(1, 100000));
    sweep->add_option("--sbatch", o.slurm.sbatch,
                      "with --slurm: sbatch options for both scripts, e.g. \"--time=10 "
                      "--partition=short\"");
    sweep->add_flag("--submit", o.slurm.submit, "with --slurm: submit the array and the merge after it");
    sweep->add_flag("--resubmit", o.slurm.resubmit, "with --slurm: submit only the shares not complete, and a merge");
    return sweep;
}

CLI::App* addParameters(CLI::App& app) {
    return app.add_subcommand("parameters",
                              "print every plant parameter: its --set path, default, accepted values and meaning "
                              "(the table of docs/scenario-files.md)");
}

// The chosen command, its failures turned into the exit codes of this file's header.
int runChosen(const Options& o, CLI::App& run, CLI::App& compare, CLI::App& test, CLI::App& sweep,
              CLI::App& parameters) {
    try {
        if (parameters) {
            std::fputs(hydrosim::plantParameterTable().c_str(), stdout);
            return 0;
        }
        if (run) return runCommand(o.scenarioFile, o.outDir, o.sets, o.maxWall_s);
        if (compare) return compareCommand(o.compareArgs, o.outDir, o.sets, o.scenariosDir, o.jobs, o.maxWall_s);
        if (test) return testCommand(o.testPaths, o.jobs, o.junit, o.updateBaselines);
        if (sweep) return sweepCommand(o.sweepArgs, o.outDir, o.jobs, o.shard, o.slurm);
    } catch (const hydrosim::InputError& e) {
        std::fprintf(stderr, "hydrosim: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const hydrosim::OutputError& e) {
        std::fprintf(stderr, "hydrosim: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const hydrosim::SimulationFailure& e) {
        if (e.details().empty()) std::fprintf(stderr, "hydrosim: %s\n", e.what());
        else if (!o.verbose) std::fprintf(stderr, "hydrosim: %s (--verbose: what the integrator said)\n", e.what());
        else std::fprintf(stderr, "hydrosim: %s; the integrator said:\n%s\n", e.what(), e.details().c_str());
        return kExitSimulationFailure;
    } catch (const hydrosim::PlotError& e) {
        std::fprintf(stderr, "hydrosim: error: %s (the data files are written, without it)\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "hydrosim: out of memory: an allocation failed (std::bad_alloc); no outputs written\n");
        return kExitSimulationFailure;
    } catch (const std::system_error& e) {
        // A thread's stack that cannot be mapped (pthread_create's EAGAIN) is memory run out too.
        const bool memory =
            e.code() == std::errc::resource_unavailable_try_again || e.code() == std::errc::not_enough_memory;
        std::fprintf(stderr, memory ? "hydrosim: out of memory: %s; no outputs written\n" : "hydrosim: error: %s\n",
                     e.what());
        return memory ? kExitSimulationFailure : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hydrosim: error: %s\n", e.what());
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    gProcessStart = std::chrono::steady_clock::now();
    hydrosim::installOutOfMemoryHandler();
    CLI::App app{"hydrosim: electro-hydraulic servo actuator simulations on Simbody"};
    app.require_subcommand(1);
    Options o;
    app.add_flag("-v,--verbose", o.verbose, "on a failure, also print what the integrator said (several lines)");
    CLI::App *run = addRun(app, o), *compare = addCompare(app, o), *test = addTest(app, o), *sweep = addSweep(app, o),
             *parameters = addParameters(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitBadInput;
    }
    const hydrosim::WallClockWatchdog watchdog(o.maxWall_s, gProcessStart);
    return runChosen(o, *run, *compare, *test, *sweep, *parameters);
}
