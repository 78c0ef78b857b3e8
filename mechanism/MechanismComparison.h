// SPDX-License-Identifier: Apache-2.0
#pragma once
// `hydrosim compare boom|excavator|hexapod`: the four controllers on one mechanism, as `compare
// normal` is for the bench; and `hydrosim compare A.xml B.xml ...`, any scenario files side by side. Each from its own scenario file <dir>/<mechanism>_<controller in lower
// case>.xml (OFALuGre, OFAC, ESOC, PI), the four with the same actuators in the same order, run in
// parallel (each its own Simbody system). A run that diverges is part of the result.
//
// Outputs in DIR:
//   compare.json        per controller its status and, per actuator and for the worst, the indexes
//                       of its summary.json; the ranking OFALuGre < OFAC < ESOC < PI per actuator
//   <Controller>/timeseries.csv, summary.json   as `hydrosim run` writes them (finished runs only)
//   errors.png (.gp)    per actuator, each controller's peak |e| per pixel column on a log axis in
//                       um, so that a 10 um error reads beside a 0.4 mm one
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/report/Comparison.h>
#include <hydrosim/report/OutputSet.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

struct ComparedMechanismRun {
    std::string controller; // OFALuGre, OFAC, ESOC, PI
    MechanismSpec spec;
    std::optional<MechanismRunResult> result; // empty until run, and for a run that diverged
    // Per actuator, the peak |e| [m] of each of kPlotWidth_px equal bins over the run's time.
    std::vector<std::vector<double>> peakError_m;
    std::string failure; // why it diverged, without the time
    double failureTime_s = 0;
    bool diverged() const { return !failure.empty(); }
};

class MechanismComparison {
public:
    // Whether dir holds <mechanism>_ofalugre.xml (the file compare looks for first).
    static bool available(const std::string& mechanism, const std::filesystem::path& dir);
    // Where compare looks for them under a scenarios folder: the folder itself if it holds them,
    // else its mechanisms/; InputError naming both (and the other names compare takes) if neither.
    static std::filesystem::path folderOf(const std::string& mechanism, const std::filesystem::path& scenariosDir);

    // Loads and checks the four files (each with all the overrides) before anything runs; throws
    // InputError naming the file, or the one whose actuators differ from the first's.
    MechanismComparison(const std::string& mechanism, const std::filesystem::path& dir,
                        const std::vector<Override>& overrides);
    // `compare A.xml B.xml ...`: any two or more scenario files (the bench's or a mechanism's, with
    // the same actuators in the same order), each labelled and foldered by its scenario's name
    // (which must differ), ranked with no expected order. The same checks and InputErrors.
    MechanismComparison(const std::vector<std::string>& files, const std::vector<Override>& overrides);

    // As Comparison::run: each run streams dir/<Controller>/timeseries.csv (a folder that must
    // exist; removed for a diverged run); maxWall_s bounds the whole comparison's wall time.
    // onFinished is called in the files' order (run/ParallelRuns.h), whatever the job count.
    void run(unsigned jobs, const std::filesystem::path& dir,
             const std::function<void(const ComparedMechanismRun&)>& onFinished = {}, double maxWall_s = INFINITY);

    const std::string& mechanism() const { return mechanism_; }
    const std::vector<ComparedMechanismRun>& runs() const { return runs_; }
    const std::vector<std::string>& actuators() const { return actuators_; }
    std::vector<std::string> divergedControllers() const;
    OutputNames outputNames() const;

    nlohmann::ordered_json json() const;
    // Per actuator and the worst: each controller's indexes, then whether the ranking holds.
    std::string table() const;
    // DIR/<Controller>/summary.json of each finished run, then DIR/compare.json.
    void writeData(const std::filesystem::path& dir) const;
    // errors.png; throws PlotError.
    Comparison::PlotsWritten writePlots(const std::filesystem::path& dir) const;

private:
    void add(const std::string& label, const std::string& file, const std::vector<Override>& overrides);

    std::string mechanism_; // the mechanism's name; "compare" for files
    std::vector<std::string> expected_; // the paper's ranking for the four shipped controllers; none for files
    std::vector<std::string> actuators_;
    std::vector<ComparedMechanismRun> runs_;
};

} // namespace hydrosim
