// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/MechanismComparison.h>

#include <hydrosim/input/InputError.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/report/TimeseriesWriter.h>
#include <hydrosim/report/DivergedRun.h>
#include <hydrosim/report/Gnuplot.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/Plots.h>
#include <hydrosim/run/OutputColumns.h>
#include <hydrosim/run/ParallelRuns.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace hydrosim {

namespace fs = std::filesystem;

namespace {

// The ranking the paper claims, which the table checks on every actuator.
constexpr const char* kControllers[] = {"OFALuGre", "OFAC", "ESOC", "PI"};

std::string fileOf(const fs::path& dir, const std::string& mechanism, const std::string& controller) {
    return (dir / (mechanism + "_" + controllerFileStem(controller) + ".xml")).string();
}

std::string joinOrder(const std::vector<std::string>& names) { return joinNames(names, " < "); }

// Each actuator's peak |e| per bin of the run's time, from the rows as the run goes.
class PeakErrors : public RunObserver {
public:
    PeakErrors(std::size_t bins, double duration_s) : bins_(bins), duration_s_(duration_s) {}
    void begin(const MechanismSystem& m, const std::vector<std::string>& columns, double, double) override {
        for (std::size_t i = 0; i < m.actuatorCount(); ++i)
            column_.push_back(columnOf(columns, actuatorColumn(m.spec(), i, "e")));
        peaks.assign(m.actuatorCount(), std::vector<double>(bins_, -1.0));
    }
    bool row(const MechanismSystem&, const SimTK::State&, const double* values) override {
        const double t = values[0];
        const std::size_t bin = std::min(bins_ - 1, std::size_t(std::max(0.0, t / duration_s_ * double(bins_))));
        for (std::size_t i = 0; i < column_.size(); ++i)
            peaks[i][bin] = std::max(peaks[i][bin], std::abs(values[column_[i]]));
        return true;
    }
    std::vector<std::vector<double>> peaks; // -1 for a bin without a row

private:
    std::size_t bins_;
    double duration_s_;
    std::vector<std::size_t> column_;
};

} // namespace

bool MechanismComparison::available(const std::string& mechanism, const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(fileOf(dir, mechanism, kControllers[0]), ec);
}

fs::path MechanismComparison::folderOf(const std::string& mechanism, const fs::path& scenariosDir) {
    if (available(mechanism, scenariosDir)) return scenariosDir;
    const fs::path dir = scenariosDir / "mechanisms";
    if (!available(mechanism, dir))
        throw InputError("compare: expected normal, slow or a mechanism with its four files " + mechanism +
                         "_{ofalugre,ofac,esoc,pi}.xml in " + scenariosDir.string() + " or " + dir.string() +
                         " (or two or more scenario files, A.xml B.xml), got '" + mechanism + "' (no " +
                         fileOf(dir, mechanism, kControllers[0]) + ")");
    return dir;
}

MechanismComparison::MechanismComparison(const std::string& mechanism, const fs::path& dir,
                                         const std::vector<Override>& overrides)
    : mechanism_(mechanism), expected_(std::begin(kControllers), std::end(kControllers)) {
    for (const char* controller : kControllers) add(controller, fileOf(dir, mechanism, controller), overrides);
}

MechanismComparison::MechanismComparison(const std::vector<std::string>& files,
                                         const std::vector<Override>& overrides) {
    if (files.size() < 2)
        throw InputError("compare: expected two or more scenario files to run side by side, got " +
                         std::to_string(files.size()));
    for (const std::string& file : files) {
        add("", file, overrides);
        const std::string& name = runs_.back().spec.name;
        for (std::size_t i = 0; i + 1 < runs_.size(); ++i)
            if (runs_[i].controller == name)
                throw InputError(file +
                                 ": expected a scenario name of its own (each run's outputs go into a folder of "
                                 "its name), got '" +
                                 name + "', the name of " + runs_[i].spec.sourceFile + " too");
        runs_.back().controller = name;
    }
    mechanism_ = "compare";
}

void MechanismComparison::add(const std::string& label, const std::string& file,
                              const std::vector<Override>& overrides) {
    ComparedMechanismRun r;
    r.controller = label;
    r.spec = loadNamingFile(file, [&] { return loadAnyScenario(file, overrides); });
    std::vector<std::string> names;
    for (const MechanismActuatorSpec& a : r.spec.actuators) names.push_back(a.name);
    if (runs_.empty()) actuators_ = names;
    else if (names != actuators_)
        throw InputError(file + ": expected the actuators of " + runs_.front().spec.sourceFile + " (" +
                         joinNames(actuators_, ", ") + ", in that order), got " + joinNames(names, ", "));
    runs_.push_back(std::move(r));
}

void MechanismComparison::run(unsigned jobs, const fs::path& dir,
                              const std::function<void(const ComparedMechanismRun&)>& onFinished, double maxWall_s) {
    const auto start = std::chrono::steady_clock::now();
    // Each run builds its own Simbody system from its own spec and writes only its own slot.
    runInOrder(
        runs_.size(), jobs,
        [&](std::size_t i) {
            ComparedMechanismRun& r = runs_[i];
            const fs::path csv = dir / r.controller / "timeseries.csv";
            TimeseriesWriter writer(csv);
            PeakErrors peaks(kPlotWidth_px, r.spec.simulation.duration_s);
            RunOptions options;
            options.maxWall_s = maxWall_s;
            options.wallStart = start;
            if (runKeepingOnlyFinished(csv, writer, r.failure, r.failureTime_s, [&] {
                    r.result = runMechanism(r.spec, options, {&writer, &peaks});
                }))
                r.peakError_m = std::move(peaks.peaks);
        },
        [&](std::size_t i) {
            if (onFinished) onFinished(runs_[i]);
        });
}

std::vector<std::string> MechanismComparison::divergedControllers() const {
    std::vector<std::string> names;
    for (const auto& r : runs_)
        if (r.diverged()) names.push_back(r.controller);
    return names;
}

OutputNames MechanismComparison::outputNames() const {
    OutputNames n;
    n.files = {"compare.json", "errors.png", "errors.gp"};
    for (const auto& r : runs_) n.folders.push_back(r.controller);
    n.folderFiles = {"timeseries.csv", "summary.json"};
    return n;
}

nlohmann::ordered_json MechanismComparison::json() const {
    nlohmann::ordered_json j;
    if (expected_.empty()) {
        for (const auto& r : runs_) j["files"].push_back(r.spec.sourceFile);
    } else {
        j["mechanism"] = mechanism_;
    }
    j["actuators"] = actuators_;
    nlohmann::ordered_json& controllers = j["controllers"];
    for (const auto& r : runs_) {
        nlohmann::ordered_json c;
        if (r.result) {
            // From the run's own summary.json, so that the two files agree to the last digit.
            const nlohmann::ordered_json s = summaryJson(*r.result);
            c["status"] = "ok";
            c["scenario_file"] = r.spec.sourceFile;
            for (const std::string& a : actuators_) {
                nlohmann::ordered_json x;
                for (const char* k : kIndexKeys) x[k] = s["actuators"][a][k];
                c["actuators"][a] = x;
            }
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
    // The order by each index, per actuator and for the worst (null when a run diverged).
    nlohmann::ordered_json& ranking = j["ranking"];
    // Only the four shipped controllers have an expected order (the paper's); files have none.
    ranking["expected"] = expected_.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(expected_);
    const bool all = divergedControllers().empty();
    std::vector<std::string> rows = actuators_;
    rows.push_back("worst");
    for (const std::string& a : rows)
        for (const char* k : {"Me_mm", "mu_mm"}) {
            if (!all) {
                ranking[a][k] = nullptr;
                continue;
            }
            std::vector<std::pair<double, std::string>> v;
            for (const auto& r : runs_) {
                const nlohmann::ordered_json& c = controllers[r.controller];
                v.emplace_back((a == "worst" ? c["worst"] : c["actuators"][a])[k].get<double>(), r.controller);
            }
            std::stable_sort(v.begin(), v.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
            std::vector<std::string> order;
            for (const auto& p : v) order.push_back(p.second);
            ranking[a][k] = order;
        }
    return j;
}

std::string MechanismComparison::table() const {
    const nlohmann::ordered_json j = json();
    std::string out;
    char line[512];
    // The runs' labels in a column as wide as the longest (a scenario's name may be long).
    int width = 10;
    for (const auto& r : runs_) width = std::max(width, int(r.controller.size()));
    std::snprintf(line, sizeof line,
                  "%s: tracking indexes over the last reference period, per actuator\n"
                  "%-10s  %-*s%9s%9s%9s%10s%11s\n%-10s  %-*s%9s%9s%9s%10s%11s\n",
                  mechanism_.c_str(), "actuator", width, expected_.empty() ? "scenario" : "controller", "Me", "mu",
                  "sigma", "peak |u|", "saturated", "", width, "", "mm", "mm", "mm", "V", "%");
    out += line;
    std::vector<std::string> rows = actuators_;
    if (actuators_.size() > 1) rows.push_back("worst");
    for (const std::string& a : rows) {
        bool first = true;
        for (const auto& r : runs_) {
            std::snprintf(line, sizeof line, "%-10s  %-*s", first ? a.c_str() : "", width, r.controller.c_str());
            out += line;
            first = false;
            if (r.result) {
                const nlohmann::ordered_json& x = j["controllers"][r.controller];
                const nlohmann::ordered_json& m = a == "worst" ? x["worst"] : x["actuators"][a];
                std::snprintf(line, sizeof line, "%9.4f%9.4f%9.4f%10.3f%11.2f\n", m["Me_mm"].get<double>(),
                              m["mu_mm"].get<double>(), m["sigma_mm"].get<double>(), m["u_max_V"].get<double>(),
                              100.0 * m["saturated_fraction"].get<double>());
            } else if (r.diverged()) {
                std::snprintf(line, sizeof line, "diverged at t = %.4f s: %s\n", r.failureTime_s, r.failure.c_str());
            } else {
                std::snprintf(line, sizeof line, "not run\n");
            }
            out += line;
        }
    }
    const std::vector<std::string>& expected = expected_;
    out += expected.empty() ? "ranking (lowest first):\n" : "ranking " + joinOrder(expected) + ":\n";
    const std::vector<std::string> diverged = divergedControllers();
    for (const std::string& a : rows) {
        std::snprintf(line, sizeof line, "  %-10s", a.c_str());
        out += line;
        if (!diverged.empty()) {
            out += "cannot tell, " + joinNames(diverged, ", ") + " diverged\n";
            continue;
        }
        for (const char* k : {"Me_mm", "mu_mm"}) {
            const auto order = j["ranking"][a][k].get<std::vector<std::string>>();
            out +=
                std::string(k[1] == 'e' ? "by Me: " : "; by mu: ") + (expected.empty()    ? joinOrder(order)
                                                                      : order == expected ? "yes"
                                                                                          : "no, " + joinOrder(order));
        }
        out += "\n";
    }
    return out;
}

void MechanismComparison::writeData(const fs::path& dir) const {
    for (const auto& r : runs_)
        if (r.result) writeSummary(dir / r.controller, *r.result);
    writeTextFile(dir / "compare.json", jsonFileText(json()));
}

Comparison::PlotsWritten MechanismComparison::writePlots(const fs::path& dir) const {
    Comparison::PlotsWritten out;
    const std::vector<std::string> diverged = divergedControllers();
    if (diverged.size() == runs_.size()) {
        out.notes.push_back("no plots: every run diverged");
        return out;
    }
    if (!diverged.empty()) out.notes.push_back("errors.png leaves out " + joinNames(diverged, ", ") + " (diverged)");

    // Below a nanometre nothing is measured (the sensors quantize at 5 nm): drawn at 1 nm.
    constexpr double kFloor_m = 1e-9;
    const std::size_t n = actuators_.size();
    const std::size_t height = std::max<std::size_t>(kPlotHeight_px, 260 * n);
    std::string blocks,
        s = "# hydrosim: errors.png. Its data are the inline blocks below: per actuator and controller, the peak |e|\n"
            "# of the timeseries.csv column <actuator>.e [m] in each of " +
            std::to_string(kPlotWidth_px) +
            " equal bins of the run's time (t at the bin's\n# centre), plotted in um on a log axis (below 1 nm at 1 "
            "nm).\n"
            "# Draw it again with `gnuplot errors.gp` in this directory; it reads no other file.\n"
            "if (!exists(\"outfile\")) outfile = 'errors.png'\n" +
            pngTerminal(kPlotWidth_px, height) +
            "set output outfile\nset datafile separator \",\"\nset grid\nset key outside right top\nset logscale y\n"
            "set format y \"%g\"\nset multiplot layout " +
            std::to_string(n) + ",1 title " +
            gnuplotQuoted(mechanism_ + ": tracking error of each " + (expected_.empty() ? "scenario" : "controller") +
                          ", peak |e| per pixel column (log axis)") +
            "\nset lmargin 12\n";
    for (std::size_t a = 0; a < n; ++a) {
        std::string plot;
        for (std::size_t c = 0; c < runs_.size(); ++c) {
            const ComparedMechanismRun& r = runs_[c];
            if (!r.result) continue;
            const std::string block = "$e_" + std::to_string(c + 1) + "_" + std::to_string(a + 1);
            const std::vector<double>& peaks = r.peakError_m.at(a);
            const double dt = r.spec.simulation.duration_s / double(peaks.size());
            blocks += "# " + block + ": " + gnuplotComment(r.controller + "/timeseries.csv, " + actuators_[a] + ".e") +
                      "\n" + block + " << EOD\n";
            for (std::size_t b = 0; b < peaks.size(); ++b) {
                if (peaks[b] < 0) continue;
                appendCsvNumber(blocks, (double(b) + 0.5) * dt);
                blocks += ',';
                appendCsvNumber(blocks, std::max(peaks[b], kFloor_m));
                blocks += '\n';
            }
            blocks += "EOD\n";
            plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + block + " using 1:(1e6*$2) with lines lc " +
                    std::to_string(c + 1) + " title " + gnuplotQuoted(r.controller);
        }
        s += "set ylabel " + gnuplotQuoted(actuators_[a] + ": |e| (um)") + "\n" +
             (a + 1 == n ? "set xlabel \"t (s)\"\n" : "unset xlabel\n") + plot + "\n";
    }
    renderGnuplot(dir, "errors", "errors.png", blocks + s + "unset multiplot\n");
    out.files.push_back("errors.png");
    return out;
}

} // namespace hydrosim
