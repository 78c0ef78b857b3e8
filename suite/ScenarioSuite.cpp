// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/suite/ScenarioSuite.h>

#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/ParallelRuns.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/input/XmlSchema.h> // shownText

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace hydrosim {

namespace fs = std::filesystem;

namespace {

// Whether text is a scenario with an <expect> (malformed text: "maybe", left to the loader).
bool hasExpect(const std::string& text, bool& isScenario) {
    tinyxml2::XMLDocument dom;
    if (dom.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        isScenario = true;
        return true;
    }
    const tinyxml2::XMLElement* root = dom.RootElement();
    isScenario = root && std::string(root->Name()) == "scenario";
    return isScenario && root->FirstChildElement("expect");
}

// A baseline's "indexes" checked before anything runs: not empty (a truncated file would check
// nothing), each key an index of the summary, bare or after one of qualifiers and a dot, each
// value a finite number >= 0 (every index is).
void checkBaselineIndexes(const SuiteCase& c, const std::vector<std::string>& qualifiers) {
    const std::string file = c.expect.baselineFile, from = " (referred to by <expect> at " + c.expect.where + ")";
    const nlohmann::ordered_json& indexes = c.baseline.at("indexes");
    if (!indexes.is_object() || indexes.empty())
        throw InputError(file + ": \"indexes\": expected an object of at least one index" + from);
    const std::vector<std::string>& names = expectableIndexes();
    for (const auto& [key, value] : indexes.items()) {
        const std::size_t dot = key.find('.');
        const std::string owner = dot == std::string::npos ? "" : key.substr(0, dot);
        const std::string index = dot == std::string::npos ? key : key.substr(dot + 1);
        const bool known =
            std::find(names.begin(), names.end(), index) != names.end() &&
            (owner.empty() || std::find(qualifiers.begin(), qualifiers.end(), owner) != qualifiers.end());
        if (!known)
            throw InputError(file + ": \"indexes\": expected the name of an index of the run's summary, got \"" +
                             shownText(key) + "\"" + from);
        if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0)
            throw InputError(file + ": \"indexes\".\"" + shownText(key) + "\": expected a number >= 0, got " +
                             shownText(value.dump()) + from);
    }
}

void addCase(const std::string& file, const std::string& text, bool updateBaselines, std::vector<SuiteCase>& out) {
    SuiteCase c;
    c.file = file;
    c.scenario = std::make_shared<const MechanismSpec>(parseAnyScenario(text, file));
    c.name = c.scenario->name;
    c.expect = c.scenario->expect;
    if (!c.expect.present) throw InputError(file + ": no <expect> in the scenario: nothing for hydrosim test to check");
    if (!c.expect.baselineFile.empty() && !updateBaselines) {
        std::string json, why;
        if (!readInputFile(c.expect.baselineFile, json, why))
            throw InputError(c.expect.where + ": <expect> attribute 'baseline': expected a readable baseline file (" +
                             c.expect.baselineFile + ": " + why + "); write it with hydrosim test --update-baselines");
        c.baseline = nlohmann::ordered_json::parse(json, nullptr, /*allow_exceptions=*/false);
        if (c.baseline.is_discarded() || !c.baseline.is_object() || !c.baseline.contains("indexes"))
            throw InputError(c.expect.baselineFile +
                             ": expected a baseline JSON object with \"indexes\" (from hydrosim test "
                             "--update-baselines), referred to by <expect> at " +
                             c.expect.where);
        std::vector<std::string> qualifiers{"worst"};
        for (const MechanismActuatorSpec& a : c.scenario->actuators) qualifiers.push_back(a.name);
        checkBaselineIndexes(c, qualifiers);
    }
    out.push_back(std::move(c));
}

CaseResult runCase(const SuiteCase& c) {
    CaseResult r;
    try {
        const MechanismRunResult run = runMechanism(*c.scenario);
        r.summary = summaryJson(run);
        r.simulated_s = run.simTime_s;
    } catch (const SimulationFailure& e) {
        r.runError = e.what();
    } catch (const InputError& e) {
        r.runError = e.what(); // what only the system can tell (a pose no actuator set holds)
    }
    const bool diverged = !r.runError.empty();
    if (c.expect.expectDiverged) {
        r.checks.push_back({ExpectationCheck::Kind::Status, "status",
                            diverged
                                ? "diverged, as expected (" + r.runError + ")"
                                : "status: expected the run to diverge, it ran to the end (" + c.expect.where + ")",
                            diverged});
        r.outcome = diverged ? CaseOutcome::Passed : CaseOutcome::Failed;
        if (diverged) return r;
    } else if (diverged) {
        r.outcome = CaseOutcome::RunFailed;
        return r;
    } else {
        r.checks.push_back({ExpectationCheck::Kind::Status, "status", "status ok: ran to the end", true});
    }
    for (ExpectationCheck& k : checkIndexes(c.expect, r.summary)) r.checks.push_back(std::move(k));
    if (!c.baseline.is_null())
        for (ExpectationCheck& k : checkBaseline(c.expect, c.baseline, r.summary)) r.checks.push_back(std::move(k));
    const bool allPass =
        std::all_of(r.checks.begin(), r.checks.end(), [](const ExpectationCheck& k) { return k.passed; });
    if (!allPass) r.outcome = CaseOutcome::Failed;
    return r;
}

} // namespace

std::vector<SuiteCase> collectSuite(const std::vector<std::string>& paths, bool updateBaselines, int* skipped) {
    std::vector<SuiteCase> cases;
    int skip = 0;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            std::vector<std::string> files;
            for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator();
                 it.increment(ec))
                if (it->path().extension() == ".xml" && it->is_regular_file(ec)) files.push_back(it->path().string());
            if (ec) throw InputError(p + ": cannot read the folder: " + ec.message());
            std::sort(files.begin(), files.end());
            for (const std::string& f : files) {
                std::string text, why;
                if (!readInputFile(f, text, why)) throw InputError(f + ": cannot read the scenario file: " + why);
                bool isScenario = false;
                if (!hasExpect(text, isScenario)) {
                    ++skip;
                    continue;
                }
                addCase(f, text, updateBaselines, cases);
            }
            continue;
        }
        std::string text, why;
        if (!readInputFile(p, text, why)) throw InputError(p + ": cannot read the scenario file: " + why);
        addCase(p, text, updateBaselines, cases);
    }
    if (cases.empty())
        throw InputError("no scenario with an <expect> in " +
                         std::string(paths.empty() ? "(no paths)" : paths.front()) +
                         (paths.size() > 1 ? " and the other paths" : ""));
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
            if (cases[k].name == cases[i].name && cases[k].file == cases[i].file)
                throw InputError(cases[i].file + ": given twice");
    if (skipped) *skipped = skip;
    return cases;
}

std::vector<CaseResult> runSuite(const std::vector<SuiteCase>& cases, unsigned jobs,
                                 const std::function<void(std::size_t, const CaseResult&)>& onResult) {
    std::vector<CaseResult> results(cases.size());
    runInOrder(
        cases.size(), jobs, [&](std::size_t i) { results[i] = runCase(cases[i]); },
        [&](std::size_t i) {
            if (onResult) onResult(i, results[i]);
        });
    return results;
}

std::string resultLine(const SuiteCase& c, const CaseResult& r) {
    switch (r.outcome) {
        case CaseOutcome::Passed: {
            std::size_t n = r.checks.size();
            return "PASS  " + c.name + " (" + c.file + ", " + std::to_string(n) + " check" + (n == 1 ? "" : "s") + ")";
        }
        case CaseOutcome::Failed: {
            std::string line = "FAIL  " + c.name + ":";
            bool first = true;
            for (const ExpectationCheck& k : r.checks)
                if (!k.passed) {
                    line += (first ? " " : "; ") + k.message;
                    first = false;
                }
            return line;
        }
        case CaseOutcome::RunFailed: return "ERROR " + c.name + ": " + r.runError + " (" + c.file + ")";
    }
    return "";
}

} // namespace hydrosim
