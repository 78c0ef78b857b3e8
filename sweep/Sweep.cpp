// SPDX-License-Identifier: Apache-2.0
// The Sweep: its samples' scenarios loaded and fingerprinted, its plan, and its runs, in parallel,
// each sample's written to its file as it finishes; and --shard's parsing.
#include <hydrosim/sweep/Sweep.h>
#include <hydrosim/sweep/SweepInternal.h>

#include <hydrosim/mechanism/MechanismComparison.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/report/Comparison.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/ParallelRuns.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/XmlFile.h>

#include <cmath>
#include <cstdio>
#include <set>

namespace hydrosim {

namespace fs = std::filesystem;
using namespace sweep_internal;

namespace {

// FNV-1a, 64 bits, of each part followed by a NUL.
struct Fnv {
    std::uint64_t h = 1469598103934665603ull;
    void add(const std::string& s) {
        for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        h = (h ^ 0u) * 1099511628211ull;
    }
    std::string hex() const {
        char buf[20];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

// dir/samples created, and dir/sweep_plan.json written, or checked to be this sweep's.
void openSweepFolder(const fs::path& dir, const Sweep& sweep) {
    std::error_code ec;
    fs::create_directories(dir / "samples", ec);
    if (ec) throw OutputError(dir.string() + ": cannot create the sweep folder: " + ec.message());
    Json old;
    if (fs::exists(dir / "sweep_plan.json")) {
        if (!readJson(dir / "sweep_plan.json", old) || old.value("fingerprint", "") != sweep.fingerprint())
            throw InputError(dir.string() + ": holds another sweep (sweep_plan.json fingerprint " +
                             (old.is_object() ? old.value("fingerprint", "none") : std::string("unreadable")) + ", " +
                             sweep.spec().file + " gives " + sweep.fingerprint() +
                             "): use another --out, or remove the folder");
    } else {
        replaceFile(dir / "sweep_plan.json", jsonFileText(sweep.plan()));
    }
}

// The runs (sample-major indexes) of the shard's samples not yet in dir/samples; `skipped` counts
// the shard's samples already there.
std::vector<std::size_t> runsToDo(const fs::path& dir, const Sweep& sweep, int shardIndex, int shardCount,
                                  std::size_t& skipped) {
    std::vector<std::size_t> todoRuns;
    const std::size_t perSample = sweep.controllers().size();
    for (std::size_t i = 0; i < sweep.samples().size(); ++i) {
        if (int(i % std::size_t(shardCount)) != shardIndex - 1) continue;
        Json j;
        if (fs::exists(sampleFile(dir, i))) {
            if (readJson(sampleFile(dir, i), j) && j.value("fingerprint", "") != sweep.fingerprint())
                throw InputError(sampleFile(dir, i).string() + ": a sample of another sweep; use another --out");
            if (!j.is_discarded() && j.is_object() && j.value("fingerprint", "") == sweep.fingerprint()) {
                ++skipped;
                continue;
            }
        }
        for (std::size_t c = 0; c < perSample; ++c) todoRuns.push_back(i * perSample + c);
    }
    return todoRuns;
}

void addResults(Json& j, const MechanismSpec& scenario, const RunOptions& options) {
    // The worst actuator's indexes stand for the run (as in `compare excavator`; a bench's are
    // its one actuator's), a mechanism's actuators' beside them, and the payload against the
    // controllers' estimates.
    const Json summary = summaryJson(runMechanism(scenario, options));
    j["status"] = "ok";
    for (const char* k : kIndexKeys) j[k] = summary.at("worst").at(k);
    if (!scenario.bench)
        for (const auto& [name, a] : summary.at("actuators").items()) {
            for (const char* k : kIndexKeys) j["actuators"][name][k] = a.at(k);
            if (a.contains("payload_estimate_kg"))
                j["actuators"][name]["payload_estimate_kg"] = a.at("payload_estimate_kg");
        }
    if (summary.contains("payload")) j["payload_kg"] = summary.at("payload").at("mass_kg");
    // A bench's adaptive controller's theta_hat at the end, to set against the sample's plant.
    if (summary.contains("estimates_end"))
        for (const auto& [name, value] : summary.at("estimates_end").items())
            if (name.rfind("theta", 0) == 0) j["estimates_end"][name] = value;
    if (j.contains("estimates_end")) {
        // The plant's true theta in the grouping of docs/design/controllers.md: [sigma0, sigma1, sigma2]/M,
        // M the controller's design mass (theta is friction per unit of it).
        const LuGreParameters& f = scenario.bench->plant.actuator.lugre;
        const double M = scenario.bench->designPlant.mass_kg;
        j["theta_true"] = {f.sigma0_N_per_m / M, f.sigma1_Ns_per_m / M, f.sigma2_Ns_per_m / M};
    }
}

// One run of a sample: its controller and indexes, or how it diverged.
Json runJson(const SweepRunSpec& r, const std::string& controller) {
    Json j;
    j["controller"] = controller;
    try {
        addResults(j, *r.scenario, {});
    } catch (const SimulationFailure& e) {
        j["status"] = "diverged";
        j["time_s"] = e.time_s();
        j["reason"] = e.reason();
    } catch (const InputError& e) {
        // What only a mechanism's system can tell, as `hydrosim test` counts it: its cylinders
        // cannot hold the initial pose with this sample's plant.
        if (r.scenario->bench) throw;
        j["status"] = "diverged";
        j["time_s"] = 0.0;
        j["reason"] = e.what();
    }
    return j;
}

// Sample i's file: its values and its runs, results[first] on in controller order; `diverged`
// counts the runs that diverged.
Json sampleJson(const Sweep& sweep, std::size_t i, const std::vector<Json>& results, std::size_t first,
                std::size_t& diverged) {
    const std::vector<SweepParameter>& parameters = sweep.spec().parameters;
    const SweepSample& sample = sweep.samples()[i];
    Json j;
    j["fingerprint"] = sweep.fingerprint();
    j["sample"] = i;
    Json values = Json::array();
    for (std::size_t k = 0; k < parameters.size(); ++k)
        values.push_back({{"path", parameters[k].path},
                          {"text", sample.texts[k]},
                          {"si", std::isnan(sample.si[k]) ? Json(nullptr) : Json(sample.si[k])}});
    j["values"] = values;
    Json runs = Json::array();
    for (std::size_t c = 0; c < sweep.controllers().size(); ++c) {
        runs.push_back(results[first + c]);
        diverged += runs.back().at("status") != "ok";
    }
    j["runs"] = runs;
    return j;
}

} // namespace

void parseShard(const std::string& text, int& index, int& count) {
    const std::size_t slash = text.find('/');
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        index = int(parseInteger(text.substr(0, slash)));
        count = int(parseInteger(text.substr(slash + 1)));
    } catch (const std::exception&) {
        throw InputError("--shard: expected I/N with 1 <= I <= N, got '" + text + "'");
    }
    if (count < 1 || index < 1 || index > count)
        throw InputError("--shard: expected I/N with 1 <= I <= N, got '" + text + "'");
}

Sweep::Sweep(const std::string& file) : spec_(loadSweep(file)), samples_(generateSamples(spec_)) {
    Fnv fp;
    fp.add(spec_.name);
    fp.add(toString(spec_.design));
    fp.add(std::to_string(spec_.seed));
    fp.add(std::to_string(spec_.samples));
    for (const SweepParameter& p : spec_.parameters) fp.add(p.path);
    std::set<std::string> hashedFiles;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        std::vector<Override> overrides;
        for (std::size_t k = 0; k < spec_.parameters.size(); ++k) {
            overrides.push_back({spec_.parameters[k].path, samples_[i].texts[k]});
            fp.add(samples_[i].texts[k]);
        }
        std::vector<std::pair<std::string, SweepRunSpec>> loaded;
        auto scenario = [](MechanismSpec m) {
            SweepRunSpec r;
            r.scenario = std::make_shared<const MechanismSpec>(std::move(m));
            return r;
        };
        try {
            if (spec_.compare && !spec_.mechanism.empty()) {
                const MechanismComparison c(spec_.mechanism, spec_.scenariosDir, overrides);
                for (const ComparedMechanismRun& r : c.runs()) loaded.push_back({r.controller, scenario(r.spec)});
            } else if (spec_.compare) {
                const Comparison c(spec_.trajectory, spec_.scenariosDir, overrides);
                for (const ComparedRun& r : c.runs())
                    loaded.push_back({r.controller, scenario(benchAsMechanism(r.spec))});
            } else {
                MechanismSpec m = loadAnyScenario(spec_.scenarioFile, overrides);
                // Its controllers by their names, one name when all are alike.
                std::string name;
                for (const MechanismActuatorSpec& a : m.actuators)
                    if (name.find(a.controller.name()) == std::string::npos)
                        name += (name.empty() ? "" : "+") + a.controller.name();
                loaded.push_back({name, scenario(std::move(m))});
            }
        } catch (const InputError& e) {
            const std::string what = e.what();
            for (std::size_t k = 0; k < spec_.parameters.size(); ++k)
                if (what.find("--set " + spec_.parameters[k].path + "=") != std::string::npos)
                    throw InputError(spec_.parameters[k].where + ": <parameter> path '" + spec_.parameters[k].path +
                                     "', sample " + std::to_string(i) + " (value '" + samples_[i].texts[k] +
                                     "'): the scenario refuses it: " + what);
            throw InputError(spec_.sourceWhere + ": sample " + std::to_string(i) + ": " + what);
        }
        if (i == 0)
            for (const auto& [name, s] : loaded) controllers_.push_back(name);
        for (std::size_t c = 0; c < loaded.size(); ++c) {
            SweepRunSpec& r = loaded[c].second;
            if (hashedFiles.insert(r.sourceFile()).second) {
                std::string text, why;
                readInputFile(r.sourceFile(), text, why);
                // Its name and text, not its path as spelled: the same sweep given by a relative or
                // an absolute path (a Slurm task's), or from a moved folder, is the same sweep.
                fp.add(fs::path(r.sourceFile()).filename().string());
                fp.add(text);
            }
            r.sample = i;
            r.controller = c;
            runs_.push_back(std::move(r));
        }
    }
    for (const std::string& c : controllers_) fp.add(c);
    fingerprint_ = fp.hex();
}

Json Sweep::plan() const {
    Json j;
    j["name"] = spec_.name;
    j["fingerprint"] = fingerprint_;
    j["sweep_file"] = spec_.file;
    j["design"] = toString(spec_.design);
    j["seed"] = spec_.seed;
    j["samples"] = spec_.samples;
    Json params = Json::array();
    for (const SweepParameter& p : spec_.parameters) params.push_back({{"path", p.path}, {"where", p.where}});
    j["parameters"] = params;
    j["controllers"] = controllers_;
    return j;
}

Sweep::Outcome Sweep::run(const fs::path& dir, unsigned jobs, int shardIndex, int shardCount,
                          const std::function<void(std::size_t, const Json&)>& onSample) {
    openSweepFolder(dir, *this);
    Outcome o;
    const std::vector<std::size_t> todoRuns = runsToDo(dir, *this, shardIndex, shardCount, o.skipped);
    const std::size_t perSample = controllers_.size();
    std::vector<Json> results(todoRuns.size());
    runInOrder(
        todoRuns.size(), jobs,
        [&](std::size_t t) {
            const SweepRunSpec& r = runs_[todoRuns[t]];
            results[t] = runJson(r, controllers_[r.controller]);
        },
        [&](std::size_t t) {
            const SweepRunSpec& r = runs_[todoRuns[t]];
            if (r.controller + 1 != perSample) return;
            const std::size_t i = r.sample;
            const Json j = sampleJson(*this, i, results, t + 1 - perSample, o.runsDiverged);
            replaceFile(sampleFile(dir, i), jsonFileText(j));
            ++o.ran;
            if (onSample) onSample(i, j);
        });
    return o;
}

} // namespace hydrosim
