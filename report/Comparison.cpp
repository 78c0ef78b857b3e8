// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/Comparison.h>

#include <hydrosim/report/DivergedRun.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/report/Plots.h>
#include <hydrosim/report/TimeseriesWriter.h>
#include <hydrosim/run/ParallelRuns.h>

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cstdio>

namespace hydrosim {

namespace fs = std::filesystem;

namespace {

std::string joinOrder(const std::vector<std::string>& names) { return joinNames(names, " < "); }

// Controllers sorted by an index, ties in table order.
std::vector<std::string> orderBy(std::vector<std::pair<double, std::string>> values) {
    std::stable_sort(values.begin(), values.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> names;
    for (const auto& v : values) names.push_back(v.second);
    return names;
}

constexpr const char* kPlotStems[] = {"tracking", "errors", "inputs", "estimates"};

} // namespace

std::string controllerFileStem(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string joinNames(const std::vector<std::string>& names, const char* separator) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : separator) + n;
    return s;
}

Comparison::Comparison(const std::string& trajectory, const fs::path& scenariosDir,
                       const std::vector<Override>& overrides)
    : trajectory_(trajectory) {
    if (trajectory == "normal") paper_ = &kPaperNormal;
    else if (trajectory == "slow") paper_ = &kPaperSlow;
    else throw InputError("compare: expected the trajectory normal or slow, got '" + trajectory + "'");
    for (const PaperIndexes& p : *paper_) {
        const std::string file =
            (scenariosDir / (trajectory + "_" + controllerFileStem(p.controller) + ".xml")).string();
        ComparedRun r;
        r.controller = p.controller;
        r.spec = loadNamingFile(file, [&] { return loadScenario(file, overrides); });
        runs_.push_back(std::move(r));
    }
}

void Comparison::run(unsigned jobs, const fs::path& dir, const std::function<void(const ComparedRun&)>& onFinished,
                     double maxWall_s) {
    const auto start = std::chrono::steady_clock::now();
    // Each run builds its own Simbody system from its own spec and writes only its own slot.
    runInOrder(
        runs_.size(), jobs,
        [&](std::size_t i) {
            ComparedRun& r = runs_[i];
            const fs::path csv = dir / r.controller / "timeseries.csv";
            TimeseriesWriter writer(csv);
            RunEnvelopes envelopes(kPlotWidth_px);
            RunOptions options;
            options.maxWall_s = maxWall_s;
            options.wallStart = start;
            if (runKeepingOnlyFinished(csv, writer, r.failure, r.failureTime_s, [&] {
                    r.result = runScenario(r.spec, options, {&writer, &envelopes});
                }))
                r.plotData = std::move(envelopes);
        },
        [&](std::size_t i) {
            if (onFinished) onFinished(runs_[i]);
        });
}

OutputNames Comparison::outputNames() const {
    OutputNames n;
    n.files.push_back("compare.json");
    for (const char* stem : kPlotStems)
        for (const char* ext : {".png", ".gp"}) n.files.push_back(std::string(stem) + ext);
    for (const auto& r : runs_) n.folders.push_back(r.controller);
    n.folderFiles = {"timeseries.csv", "summary.json"};
    return n;
}

std::vector<std::string> Comparison::divergedControllers() const {
    std::vector<std::string> names;
    for (const auto& r : runs_)
        if (r.diverged()) names.push_back(r.controller);
    return names;
}

nlohmann::ordered_json Comparison::json() const {
    nlohmann::ordered_json j;
    j["trajectory"] = trajectory_;
    nlohmann::ordered_json& controllers = j["controllers"];
    for (const auto& r : runs_) {
        nlohmann::ordered_json c;
        if (r.result) {
            // Taken from the run's own summary.json so the two files agree to the last digit.
            const nlohmann::ordered_json s = summaryJson(*r.result);
            c["status"] = "ok";
            for (const char* k : kIndexKeys) c[k] = s[k];
            // A mechanism's comparison's shape too: per actuator, and the worst.
            for (const char* k : kIndexKeys) c["actuators"][kBenchActuatorName][k] = s["worst"][k];
            for (const char* k : kIndexKeys) c["worst"][k] = s["worst"][k];
        } else if (r.diverged()) {
            c["status"] = "diverged";
            c["failure"] = r.failure;
            c["failure_time_s"] = r.failureTime_s;
        } else {
            c["status"] = "not run";
        }
        controllers[r.controller] = c;
    }
    nlohmann::ordered_json& paper = j["paper"];
    for (const PaperIndexes& p : *paper_)
        paper[p.controller] = {{"Me_mm", p.Me_mm}, {"mu_mm", p.mu_mm}, {"sigma_mm", p.sigma_mm}};
    return j;
}

std::string Comparison::table() const {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s trajectory: tracking indexes over the last reference period\n"
                  "%-10s  %-26s  %s\n"
                  "%-10s  %8s%9s%9s  %8s%9s%9s%10s%11s\n"
                  "%-10s  %8s%9s%9s  %8s%9s%9s%10s%11s\n",
                  trajectory_.c_str(), "", trajectory_ == "normal" ? "paper (Table 2)" : "paper (Table 3)",
                  "this simulation", "controller", "Me", "mu", "sigma", "Me", "mu", "sigma", "peak |u|", "saturated",
                  "", "mm", "mm", "mm", "mm", "mm", "mm", "V", "%");
    out += line;
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        const ComparedRun& r = runs_[i];
        const PaperIndexes& p = (*paper_)[i];
        std::snprintf(line, sizeof line, "%-10s  %8.4f%9.4f%9.4f  ", r.controller.c_str(), p.Me_mm, p.mu_mm,
                      p.sigma_mm);
        out += line;
        if (r.result) {
            const TrackingIndexes& m = r.result->indexes;
            std::snprintf(line, sizeof line, "%8.4f%9.4f%9.4f%10.3f%11.2f\n", m.Me_m * 1e3, m.mu_m * 1e3,
                          m.sigma_m * 1e3, m.uMax_V, 100.0 * m.saturatedFraction);
        } else if (r.diverged()) {
            std::snprintf(line, sizeof line, "diverged at t = %.4f s: %s\n", r.failureTime_s, r.failure.c_str());
        } else {
            std::snprintf(line, sizeof line, "not run\n");
        }
        out += line;
    }

    // The paper's claim is the order of its tables; check it in Me and mu.
    std::vector<std::string> expected;
    for (const PaperIndexes& p : *paper_) expected.push_back(p.controller);
    out += "ranking " + joinOrder(expected) + ", as in the paper:\n";
    const std::vector<std::string> diverged = divergedControllers();
    for (const char* index : {"Me", "mu"}) {
        const bool isMe = index[1] == 'e';
        out += std::string("  by ") + index + ": ";
        if (!diverged.empty()) {
            out += "cannot tell, " + joinNames(diverged, ", ") + " diverged\n";
            continue;
        }
        std::vector<std::pair<double, std::string>> sim, paper;
        for (std::size_t i = 0; i < runs_.size(); ++i) {
            const TrackingIndexes& m = runs_[i].result->indexes;
            sim.emplace_back(isMe ? m.Me_m : m.mu_m, runs_[i].controller);
            paper.emplace_back(isMe ? (*paper_)[i].Me_mm : (*paper_)[i].mu_mm, runs_[i].controller);
        }
        const auto simOrder = orderBy(sim), paperOrder = orderBy(paper);
        out += simOrder == expected ? "yes" : "no, " + joinOrder(simOrder);
        if (paperOrder != expected)
            out += std::string(" (the paper's own ") + index + ": " + joinOrder(paperOrder) + ")";
        out += "\n";
    }
    return out;
}

void Comparison::writeData(const fs::path& dir) const {
    for (const auto& r : runs_)
        if (r.result) writeSummary(dir / r.controller, *r.result);
    writeTextFile(dir / "compare.json", jsonFileText(json()));
}

Comparison::PlotsWritten Comparison::writePlots(const fs::path& dir) const {
    PlotsWritten out;
    std::vector<std::string>& notes = out.notes;
    std::vector<PlotSource> sources;
    for (const auto& r : runs_)
        if (r.result) sources.push_back({r.controller, r.controller + "/timeseries.csv", *r.plotData});
    const std::vector<std::string> diverged = divergedControllers();
    if (sources.empty()) {
        notes.push_back("no plots: every run diverged");
        return out;
    }
    if (!diverged.empty()) notes.push_back("the plots leave out " + joinNames(diverged, ", ") + " (diverged)");

    // The paper's figures for the same quantities, for the titles.
    const bool normal = trajectory_ == "normal";
    const std::string what = trajectory_ + " trajectory: ";
    auto draw = [&](const std::string& stem, const std::string& script) {
        renderPlot(dir, stem, script);
        out.files.push_back(stem + ".png");
    };
    draw("tracking", trackingPlotScript(
                         what + "reference x1d and position y (cf. paper Fig. " + (normal ? "5" : "9") + ")", sources));
    draw("errors", errorsPlotScript(what + "tracking error (cf. paper Fig. " + (normal ? "6" : "10") + ")", sources));
    draw("inputs", inputsPlotScript(what + "control input (cf. paper Fig. " + (normal ? "7" : "11") + ")", sources));

    const ComparedRun& ofalugre = runs_.front();
    std::string missing;
    if (ofalugre.result) {
        for (const auto& c : kEstimateColumns)
            if (std::find(ofalugre.result->signalNames.begin(), ofalugre.result->signalNames.end(), c) ==
                ofalugre.result->signalNames.end())
                missing += (missing.empty() ? "" : ", ") + c;
    }
    if (!ofalugre.result) {
        notes.push_back("estimates.png skipped: " + ofalugre.controller + " diverged");
    } else if (!missing.empty()) {
        notes.push_back("estimates.png skipped: " + ofalugre.controller + "/timeseries.csv has no column " + missing);
    } else {
        draw("estimates",
             estimatesPlotScript(
                 what + ofalugre.controller + " parameter estimates" + (normal ? " (cf. paper Fig. 8)" : ""),
                 {ofalugre.controller, ofalugre.controller + "/timeseries.csv", *ofalugre.plotData}));
    }
    return out;
}

} // namespace hydrosim
