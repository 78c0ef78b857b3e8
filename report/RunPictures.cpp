// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/RunPictures.h>

#include <hydrosim/report/MechanismPictures.h>
#include <hydrosim/report/Plots.h>

namespace hydrosim {

RunPictures::RunPictures(const MechanismSpec& spec)
    : name_(spec.name), bench_(spec.bench != nullptr), envelopes_(kPlotWidth_px) {}

std::vector<std::string> RunPictures::files() const {
    if (bench_) return {"run.png", "run.gp"};
    return {"animation.gif", "animation.gp", "pose.png", "pose.gp"};
}

std::string RunPictures::listed() const { return bench_ ? "run.png" : "{animation.gif,pose.png}"; }

RunObserver& RunPictures::observer() {
    if (bench_) return envelopes_;
    return frames_;
}

void RunPictures::draw(const std::filesystem::path& dir) const {
    if (bench_)
        renderPlot(dir, "run",
                   runPlotScript(name_ + ": tracking error and command", {name_, "timeseries.csv", envelopes_}));
    else writeMechanismPictures(dir, frames_.pictureSpec(name_), frames_.frames());
}

} // namespace hydrosim
