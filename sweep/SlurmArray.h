// SPDX-License-Identifier: Apache-2.0
#pragma once
// A sweep as a Slurm job array (docs/sweeps.md "On a cluster"): the sweep's samples cut into N
// shares (--shard I/N's), one array task per share, then a merge. `hydrosim sweep SPEC --slurm DIR`
// writes into DIR
//   slurm.json       what DIR is: the sweep (file, name, fingerprint, samples), the shares N, the
//                    hydrosim that runs them and the submissions
//   array.sbatch     the array, one task per share: `hydrosim sweep SPEC --shard slurm:N --out DIR/shares`
//   merge.sbatch     `hydrosim sweep merge DIR --out DIR/merged`, which refuses an incomplete set
//   README.txt       what it wrote and how to submit it
// and each task writes its share into DIR/shares/share-I-of-N (a --shard I/N folder, resumable),
// with task.json (which job and task ran it) and its log in DIR/logs/<job>_<task>.out.
#include <hydrosim/sweep/Sweep.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

// The share, 1..shares, of the array task SLURM_ARRAY_TASK_ID = id in an array whose
// SLURM_ARRAY_TASK_MIN, _STEP and _COUNT are min, step, count: its position p = (id - min)/step
// (0-based, below count), share p + 1 when the array has one task per share (count == shares), or
// the p-th of `list` (a resubmission's shares, count == list.size()). InputError otherwise.
int shareOfArrayTask(long id, long min, long step, long count, int shares, const std::vector<int>& list = {});
// The same from this process's environment: the four SLURM_ARRAY_TASK_* variables and, for a
// resubmission, HYDROSIM_SHARES ("2 5": the shares its tasks run, in order). InputError naming the
// variable that is missing or wrong.
int shareFromEnvironment(int shares);
// "share-3-of-4".
std::string shareFolderName(int share, int shares);
// "slurm:4" -> 4 (the --shard form of an array task); 0 if text is not of that form.
int slurmShardCount(const std::string& text);

struct SlurmPlan {
    std::filesystem::path dir; // absolute
    std::string sweepFile; // absolute
    std::string name, fingerprint;
    std::size_t samples = 0;
    int shares = 0;
    std::string hydrosim; // the executable the tasks run (absolute)
    std::vector<std::string> sbatchOptions; // each a #SBATCH line of array.sbatch and merge.sbatch
};

// Writes slurm.json, array.sbatch, merge.sbatch and README.txt into plan.dir (creating it);
// InputError if it holds another sweep's plan.
void writeSlurmScripts(const SlurmPlan& plan);
// slurm.json of dir; InputError if there is none or it is not hydrosim's.
SlurmPlan readSlurmPlan(const std::filesystem::path& dir);

struct ShareStatus {
    int share = 0;
    std::size_t present = 0, expected = 0; // its samples with the sweep's fingerprint, and all of them
    bool complete() const { return present == expected; }
    std::string why; // for an incomplete share: what its own files say
};
// Each share's state, from its folder, its task.json and its task's log.
std::vector<ShareStatus> slurmStatus(const SlurmPlan& plan);
// "shares 2 (1 of 2 samples: its task, job 7_2, was cancelled) and 4 (never started)"; empty if complete.
std::string missingShares(const std::vector<ShareStatus>& status);

// Runs `sbatch --parsable ARGS` and returns its job id; InputError with sbatch's message if it fails.
std::string submitBatch(const std::vector<std::string>& args);
// Submits the array (every share, or only `shares` with HYDROSIM_SHARES) and the merge after it
// (--dependency=afterok); records both in slurm.json; returns {array id, merge id}.
std::pair<std::string, std::string> submitSlurm(const SlurmPlan& plan, const std::vector<int>& shares = {});

} // namespace hydrosim
