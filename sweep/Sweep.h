// SPDX-License-Identifier: Apache-2.0
#pragma once
// `hydrosim sweep`: every sample of a sweep file (sweep/SweepSpec.h) applied to its scenario(s) as
// --set overrides, all loaded and checked before the first run (InputError naming the
// <parameter> line and the sample), then run in parallel. Output folder DIR (docs/sweeps.md):
//   sweep_plan.json        what the sweep is (its fingerprint, parameters, controllers)
//   samples/<i>.json       one per finished sample: its values and its runs' indexes or failure,
//                          written (whole, by rename) as it finishes; a rerun skips them
//   sweep.csv, sweep.json  from the plan and every sample file present, so a resumed, a sharded
//                          and merged, and an uninterrupted sweep give the same bytes
//   boxplot_Me.png, boxplot_mu.png, scatter_<k>.png with their .gp scripts
// Unlike `run` and `compare`, DIR is not replaced as a whole (report/OutputSet.h): it keeps the
// finished samples, which is what makes a sweep resumable; each file in it is replaced whole.
#include <hydrosim/run/MechanismSpec.h>
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/sweep/SweepSpec.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hydrosim {

struct SweepRunSpec {
    std::size_t sample = 0;
    std::size_t controller = 0; // index into Sweep::controllers()
    std::shared_ptr<const MechanismSpec> scenario; // a mechanism's, or a bench's (MechanismSpec::bench)
    const std::string& sourceFile() const { return scenario->sourceFile; }
};

class Sweep {
public:
    // Loads the sweep file, generates the samples and loads every sample's scenario(s).
    explicit Sweep(const std::string& file);

    const SweepSpec& spec() const { return spec_; }
    const std::vector<SweepSample>& samples() const { return samples_; }
    const std::vector<std::string>& controllers() const { return controllers_; }
    const std::string& fingerprint() const { return fingerprint_; }
    nlohmann::ordered_json plan() const;

    struct Outcome {
        std::size_t ran = 0, skipped = 0, runsDiverged = 0; // samples run now / already in DIR
    };
    // Runs the samples of shard (index % shardCount == shardIndex - 1) not yet in dir/samples on
    // `jobs` threads. InputError if dir holds another sweep. onSample(i, json) is called in
    // sample order after each sample file is written.
    Outcome run(const std::filesystem::path& dir, unsigned jobs, int shardIndex, int shardCount,
                const std::function<void(std::size_t, const nlohmann::ordered_json&)>& onSample = {});

private:
    SweepSpec spec_;
    std::vector<SweepSample> samples_;
    std::vector<std::string> controllers_;
    std::vector<SweepRunSpec> runs_; // sample-major, controllers in order
    std::string fingerprint_;
};

// What writeSweepOutputs found.
struct SweepTotals {
    std::size_t samples = 0, samplesPresent = 0, runsDiverged = 0;
    std::vector<std::string> plots; // PNGs drawn
};
// sweep.csv and sweep.json of dir (from dir/sweep_plan.json and dir/samples), then the plots
// (PlotError after the data files are written).
SweepTotals writeSweepOutputs(const std::filesystem::path& dir);
// Joins sweep folders of one sweep (same fingerprint; InputError otherwise) into out: the plan,
// every sample file, then writeSweepOutputs.
SweepTotals mergeSweeps(const std::vector<std::string>& folders, const std::filesystem::path& out);

// "I/N" -> I and N; InputError unless 1 <= I <= N.
void parseShard(const std::string& text, int& index, int& count);

} // namespace hydrosim
