// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/sweep/SlurmArray.h>

#include "SweepInternal.h"

#include <hydrosim/input/InputError.h>
#include <hydrosim/report/ChildProcess.h>
#include <hydrosim/report/OutputFiles.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hydrosim {

namespace fs = std::filesystem;
using namespace sweep_internal;

namespace {

long integerOf(const std::string& text, const std::string& what) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE)
        throw InputError(what + ": expected an integer, got '" + text + "'");
    return v;
}

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string logsDir(const SlurmPlan& p) { return (p.dir / "logs").string(); }

std::string sbatchLines(const SlurmPlan& p) {
    std::string out;
    for (const std::string& o : p.sbatchOptions) out += "#SBATCH " + o + "\n";
    return out;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// What a task's log says about how it ended, as Slurm and hydrosim write it.
std::string logVerdict(const std::string& log) {
    if (log.find("CANCELLED") != std::string::npos) return "was cancelled";
    if (log.find("DUE TO TIME LIMIT") != std::string::npos) return "reached its time limit";
    if (log.find("DUE TO NODE FAILURE") != std::string::npos) return "lost its node";
    const std::size_t e = log.rfind("hydrosim: error: ");
    if (e != std::string::npos) return "failed: " + log.substr(e + 17, log.find('\n', e) - e - 17);
    return "";
}

// The task's state as squeue sees it ("RUNNING", "PENDING"), empty when squeue knows it no more
// (or there is no squeue here).
std::string queueState(const std::string& jobTask) {
    std::string out;
    try {
        if (runProgram({"squeue", "-h", "-j", jobTask, "-o", "%T"}, fs::current_path(), out) != 0) return "";
    } catch (const std::runtime_error&) {
        return "";
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ_") == std::string::npos ? out : "";
}

} // namespace

int shareOfArrayTask(long id, long min, long step, long count, int shares, const std::vector<int>& list) {
    if (step < 1 || count < 1 || id < min || (id - min) % step != 0 || (id - min) / step >= count)
        throw InputError("array task " + std::to_string(id) + ": expected an index of the array " +
                         std::to_string(min) + ".." + std::to_string(min + step * (count - 1)) + " in steps of " +
                         std::to_string(step));
    const long p = (id - min) / step;
    if (list.empty()) {
        if (count != shares)
            throw InputError("array of " + std::to_string(count) + " tasks: expected one task per share, " +
                             std::to_string(shares) + " (or HYDROSIM_SHARES naming the shares it runs)");
        return int(p) + 1;
    }
    if (std::size_t(count) != list.size())
        throw InputError("HYDROSIM_SHARES names " + std::to_string(list.size()) + " shares for an array of " +
                         std::to_string(count) + " tasks: expected one per task");
    const int s = list[std::size_t(p)];
    if (s < 1 || s > shares)
        throw InputError("HYDROSIM_SHARES: expected shares from 1 to " + std::to_string(shares) + ", got " +
                         std::to_string(s));
    return s;
}

int shareFromEnvironment(int shares) {
    long v[4];
    const char* names[] = {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_STEP",
                           "SLURM_ARRAY_TASK_COUNT"};
    for (int k = 0; k < 4; ++k) {
        const char* text = std::getenv(names[k]);
        if (!text)
            throw InputError(std::string("--shard slurm:N: expected ") + names[k] +
                             " in the environment (set by Slurm in a job array's task)");
        v[k] = integerOf(text, std::string("--shard slurm:N: ") + names[k]);
    }
    std::vector<int> list;
    if (const char* text = std::getenv("HYDROSIM_SHARES")) {
        std::istringstream words(text);
        for (std::string w; words >> w;) list.push_back(int(integerOf(w, "HYDROSIM_SHARES")));
    }
    return shareOfArrayTask(v[0], v[1], v[2], v[3], shares, list);
}

std::string shareFolderName(int share, int shares) {
    return "share-" + std::to_string(share) + "-of-" + std::to_string(shares);
}

int slurmShardCount(const std::string& text) {
    if (text.rfind("slurm:", 0) != 0) return 0;
    const long n = integerOf(text.substr(6), "--shard " + text);
    if (n < 1) throw InputError("--shard " + text + ": expected slurm:N with N >= 1");
    return int(n);
}

void writeSlurmScripts(const SlurmPlan& p) {
    for (const std::string& path : {p.dir.string(), p.sweepFile, p.hydrosim})
        if (path.find_first_of(" \t\n'\"") != std::string::npos)
            throw InputError(path +
                             ": expected a path without spaces or quotes (sbatch's #SBATCH lines and the "
                             "tasks' command line take it as it is)");
    std::error_code ec;
    fs::create_directories(p.dir / "logs", ec);
    fs::create_directories(p.dir / "shares", ec);
    if (ec) throw OutputError(p.dir.string() + ": cannot create the Slurm folder: " + ec.message());
    Json old;
    if (fs::exists(p.dir / "slurm.json") &&
        (!readJson(p.dir / "slurm.json", old) || old.value("fingerprint", "") != p.fingerprint ||
         old.value("shares", 0) != p.shares))
        throw InputError(p.dir.string() +
                         ": holds another sweep's or another number of shares' Slurm scripts: use "
                         "another --slurm folder, or remove it");
    Json j;
    j["sweep_file"] = p.sweepFile;
    j["name"] = p.name;
    j["fingerprint"] = p.fingerprint;
    j["samples"] = p.samples;
    j["shares"] = p.shares;
    j["hydrosim"] = p.hydrosim;
    j["sbatch_options"] = p.sbatchOptions;
    j["submissions"] = old.is_object() && old.contains("submissions") ? old["submissions"] : Json::array();
    replaceFile(p.dir / "slurm.json", jsonFileText(j));
    const std::string n = std::to_string(p.shares), dir = p.dir.string();
    replaceFile(p.dir / "array.sbatch",
                "#!/bin/sh\n"
                "# " +
                    p.name + " (" + p.sweepFile + ") as a Slurm job array: " + n + " tasks, each one share of its " +
                    std::to_string(p.samples) +
                    " samples (written by hydrosim sweep --slurm). A resubmission names its shares in\n"
                    "# HYDROSIM_SHARES and numbers its tasks from 0.\n"
                    "#SBATCH --job-name=hydrosim-" +
                    p.name + "\n#SBATCH --array=1-" + n + "\n#SBATCH --output=" + logsDir(p) +
                    "/%A_%a.out\n#SBATCH --cpus-per-task=1\n" + sbatchLines(p) + "exec " + quoted(p.hydrosim) +
                    " sweep " + quoted(p.sweepFile) + " --shard slurm:" + n +
                    " --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --out " + quoted(dir + "/shares") + "\n");
    replaceFile(p.dir / "merge.sbatch", "#!/bin/sh\n# The merge of " + p.name +
                                            "'s shares, after every array task has succeeded (written by hydrosim "
                                            "sweep --slurm).\n#SBATCH --job-name=hydrosim-" +
                                            p.name + "-merge\n#SBATCH --output=" + logsDir(p) + "/merge_%j.out\n" +
                                            sbatchLines(p) + "exec " + quoted(p.hydrosim) + " sweep merge " +
                                            quoted(dir) + " --out " + quoted(dir + "/merged") + "\n");
    replaceFile(p.dir / "README.txt",
                "hydrosim sweep " + p.sweepFile + " on Slurm: " + std::to_string(p.samples) + " samples in " + n +
                    " shares (share I runs the samples whose index % " + n +
                    " == I - 1).\n\n"
                    "  array.sbatch   the job array, one task per share; each writes shares/share-I-of-" +
                    n +
                    "/\n  merge.sbatch   hydrosim sweep merge of every share into merged/ (refused while one "
                    "is incomplete)\n  slurm.json     what this folder is, and the submissions\n  logs/          "
                    "each task's output, <job>_<task>.out\n\n"
                    "Submit both (the merge after the array has succeeded):\n"
                    "  hydrosim sweep " +
                    p.sweepFile + " --slurm " + dir +
                    " --submit\n"
                    "or by hand:\n  sbatch --parsable " +
                    dir +
                    "/array.sbatch          # prints the array's job id\n"
                    "  sbatch --dependency=afterok:<id> " +
                    dir +
                    "/merge.sbatch\n"
                    "Which shares are done:  hydrosim sweep status " +
                    dir +
                    "\n"
                    "Rerun the missing ones: hydrosim sweep " +
                    p.sweepFile + " --slurm " + dir + " --resubmit (each resumes from its finished samples)\n");
}

SlurmPlan readSlurmPlan(const fs::path& dir) {
    Json j;
    if (!readJson(dir / "slurm.json", j) || !j.is_object() || !j.contains("fingerprint"))
        throw InputError(dir.string() + ": expected a folder that hydrosim sweep --slurm wrote (with its slurm.json)");
    SlurmPlan p;
    p.dir = fs::absolute(dir);
    p.sweepFile = j.at("sweep_file").get<std::string>();
    p.name = j.at("name").get<std::string>();
    p.fingerprint = j.at("fingerprint").get<std::string>();
    p.samples = j.at("samples").get<std::size_t>();
    p.shares = j.at("shares").get<int>();
    p.hydrosim = j.at("hydrosim").get<std::string>();
    p.sbatchOptions = j.at("sbatch_options").get<std::vector<std::string>>();
    return p;
}

std::vector<ShareStatus> slurmStatus(const SlurmPlan& p) {
    std::vector<ShareStatus> out;
    for (int s = 1; s <= p.shares; ++s) {
        ShareStatus st;
        st.share = s;
        for (std::size_t i = std::size_t(s - 1); i < p.samples; i += std::size_t(p.shares)) ++st.expected;
        const fs::path folder = p.dir / "shares" / shareFolderName(s, p.shares);
        for (std::size_t i = std::size_t(s - 1); i < p.samples; i += std::size_t(p.shares)) {
            Json j;
            if (readJson(sampleFile(folder, i), j) && j.is_object() && j.value("fingerprint", "") == p.fingerprint)
                ++st.present;
        }
        if (!st.complete()) {
            Json task;
            if (!readJson(folder / "task.json", task) || !task.is_object()) st.why = "never started";
            else {
                const std::string id = task.value("job", "?") + "_" + task.value("task", "?");
                const std::string verdict = logVerdict(slurp(p.dir / "logs" / (id + ".out")));
                const std::string queued = verdict.empty() ? queueState(id) : "";
                st.why = "its task, job " + id + ", " +
                         (!verdict.empty()      ? verdict
                          : queued == "RUNNING" ? std::string("is running")
                          : queued == "PENDING" ? std::string("is pending")
                          : !queued.empty()     ? "is " + queued
                                                : "stopped before the end (see logs/" + id + ".out)");
            }
        }
        out.push_back(st);
    }
    return out;
}

std::string missingShares(const std::vector<ShareStatus>& status) {
    std::string out;
    std::size_t n = 0;
    for (const ShareStatus& s : status)
        if (!s.complete()) ++n;
    std::size_t k = 0;
    for (const ShareStatus& s : status) {
        if (s.complete()) continue;
        out += (k == 0       ? ""
                : k + 1 == n ? " and "
                             : ", ") +
               std::to_string(s.share) + " (" + std::to_string(s.present) + " of " + std::to_string(s.expected) +
               " samples: " + s.why + ")";
        ++k;
    }
    return n == 0 ? "" : (n == 1 ? "share " : "shares ") + out + (n == 1 ? " is" : " are");
}

std::string submitBatch(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"sbatch", "--parsable"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::string output;
    int status = 0;
    try {
        status = runProgram(argv, fs::current_path(), output);
    } catch (const std::runtime_error& e) {
        throw InputError(std::string("sbatch: ") + e.what());
    }
    while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
    if (status == 127) throw InputError("sbatch: not found: is Slurm installed, and SLURM_CONF set?");
    if (status != 0) throw InputError("sbatch failed (exit " + std::to_string(status) + "): " + output);
    const std::string id = output.substr(0, output.find(';')); // "id;cluster" on a federation
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw InputError("sbatch: expected a job id, got '" + output + "'");
    return id;
}

std::pair<std::string, std::string> submitSlurm(const SlurmPlan& p, const std::vector<int>& shares) {
    std::vector<std::string> array;
    if (!shares.empty()) {
        std::string list;
        for (int s : shares) list += (list.empty() ? "" : " ") + std::to_string(s);
        array = {"--array=0-" + std::to_string(shares.size() - 1), "--export=ALL,HYDROSIM_SHARES=" + list};
    }
    array.push_back((p.dir / "array.sbatch").string());
    const std::string arrayId = submitBatch(array);
    const std::string mergeId = submitBatch({"--dependency=afterok:" + arrayId, (p.dir / "merge.sbatch").string()});
    Json j;
    readJson(p.dir / "slurm.json", j);
    // An earlier submission's merge waits on an array that did not succeed, for ever: it goes.
    for (const Json& sub : j["submissions"]) {
        std::string ignored;
        try {
            runProgram({"scancel", sub.value("merge_job", "")}, fs::current_path(), ignored);
        } catch (const std::runtime_error&) {}
    }
    j["submissions"].push_back({{"array_job", arrayId}, {"merge_job", mergeId}, {"shares", shares}});
    replaceFile(p.dir / "slurm.json", jsonFileText(j));
    return {arrayId, mergeId};
}

} // namespace hydrosim
