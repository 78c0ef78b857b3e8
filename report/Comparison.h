// SPDX-License-Identifier: Apache-2.0
#pragma once
// `hydrosim compare`: the paper's four controllers on one trajectory, each from its own scenario
// file SCENARIOS/<trajectory>_<controller in lower case>.xml, run in parallel (each run is its own
// Simbody system) and reported beside the paper's experimental indexes (report/PaperResults.h).
// A run that diverges is part of the result, not an error: the others are still reported.
//
// Outputs in DIR:
//   compare.json                         trajectory, each controller's indexes or its failure, the paper's
//   <Controller>/timeseries.csv, summary.json   as `hydrosim run` writes them (finished runs only)
//   tracking.png, errors.png, inputs.png, estimates.png   with their .gp scripts (report/Plots.h)
#include <hydrosim/report/OutputSet.h>
#include <hydrosim/report/PaperResults.h>
#include <hydrosim/report/RunEnvelopes.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/run/Simulation.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

// "OFALuGre" -> "ofalugre": the stem of a controller's scenario file, <trajectory>_<stem>.xml.
std::string controllerFileStem(std::string controller);
// names joined by separator (" < " for a ranking).
std::string joinNames(const std::vector<std::string>& names, const char* separator);

struct ComparedRun {
    std::string controller; // display name: OFALuGre, OFAC, ESOC, PI
    ScenarioSpec spec;
    std::optional<RunResult> result; // empty until run, and for a run that diverged (no rows:
        // they are streamed into its timeseries.csv)
    std::optional<RunEnvelopes> plotData; // what the plots draw of a finished run
    std::string failure; // why it diverged, without the time
    double failureTime_s = 0;
    bool diverged() const { return !failure.empty(); }
};

class Comparison {
public:
    // trajectory: "normal" or "slow". Loads and validates all four files (each with all the
    // overrides) before anything runs or is written; throws InputError naming the file.
    Comparison(const std::string& trajectory, const std::filesystem::path& scenariosDir,
               const std::vector<Override>& overrides);

    // Runs the four on up to `jobs` threads (at least 1), each streaming its timeseries.csv into
    // dir/<Controller>/ (a folder that must exist; a diverged run's file is removed). A
    // SimulationFailure is recorded in its run; any other exception (OutputError when a file
    // cannot be written) is rethrown here after all threads have finished (run/ParallelRuns.h).
    // onFinished is called from this thread after each run, in the files' order. maxWall_s bounds the whole comparison's
    // wall time: a run still going then stops as diverged ("stopped after ... of wall time").
    void run(unsigned jobs, const std::filesystem::path& dir,
             const std::function<void(const ComparedRun&)>& onFinished = {}, double maxWall_s = INFINITY);

    const std::string& trajectory() const { return trajectory_; }
    const std::vector<ComparedRun>& runs() const { return runs_; }
    const PaperTable& paper() const { return *paper_; }
    std::vector<std::string> divergedControllers() const;
    // What the comparison writes into its folder (for OutputSet).
    OutputNames outputNames() const;

    nlohmann::ordered_json json() const;
    // The readable table: paper beside simulation, then whether the ranking holds.
    std::string table() const;

    // DIR/<Controller>/summary.json of each finished run (beside the timeseries.csv run() wrote),
    // then DIR/compare.json.
    void writeData(const std::filesystem::path& dir) const;
    // The PNGs of the finished runs; throws PlotError.
    struct PlotsWritten {
        std::vector<std::string> files; // the PNGs drawn, e.g. "tracking.png"
        std::vector<std::string> notes; // what was left out, and why
    };
    PlotsWritten writePlots(const std::filesystem::path& dir) const;

private:
    std::string trajectory_;
    const PaperTable* paper_;
    std::vector<ComparedRun> runs_;
};

} // namespace hydrosim
