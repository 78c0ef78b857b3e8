// SPDX-License-Identifier: Apache-2.0
#pragma once
// What `hydrosim run` draws of a run, taken as it goes: for a bench, run.png (the tracking error
// and the command, report/Plots.h, from the run's envelopes); for a mechanism, animation.gif and
// pose.png (report/MechanismPictures.h, from its frames). One observer beside the timeseries
// writer, whatever the scenario.
#include <hydrosim/report/MechanismFrameRecorder.h>
#include <hydrosim/report/RunEnvelopes.h>
#include <hydrosim/run/MechanismSpec.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

class RunPictures {
public:
    explicit RunPictures(const MechanismSpec& spec);

    // The files draw() writes (for OutputSet), and how `hydrosim run` lists them ("run.png").
    std::vector<std::string> files() const;
    std::string listed() const;
    RunObserver& observer();
    // Into dir, titled by the scenario's name; throws PlotError.
    void draw(const std::filesystem::path& dir) const;

private:
    std::string name_;
    bool bench_;
    RunEnvelopes envelopes_;
    MechanismFrameRecorder frames_;
};

} // namespace hydrosim
