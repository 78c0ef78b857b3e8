// SPDX-License-Identifier: Apache-2.0
#pragma once
// `hydrosim test`: every scenario file with an <expect> under the given files and folders (bench
// and mechanism scenarios alike), each loaded and checked before anything runs (bad input, a
// missing or malformed baseline: InputError), then run in parallel, each run's summary checked
// against its expectations (suite/Expectations). Results come in the order of the files (sorted
// within a folder), whatever the number of jobs, so the report is the same for any --jobs.
#include <hydrosim/run/MechanismSpec.h>
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/suite/Expectations.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hydrosim {

struct SuiteCase {
    std::string file, name;
    std::shared_ptr<const MechanismSpec> scenario; // a mechanism's, or a bench's (MechanismSpec::bench)
    ExpectSpec expect;
    nlohmann::ordered_json baseline; // null without one (or when updating)
};

// paths: scenario files (each must have an <expect>) and folders (searched recursively for *.xml
// scenario files; plant files and scenarios without <expect> are skipped, counted in skipped).
// updateBaselines: a missing baseline file is not an error (it is about to be written).
std::vector<SuiteCase> collectSuite(const std::vector<std::string>& paths, bool updateBaselines,
                                    int* skipped = nullptr);

enum class CaseOutcome {
    Passed, // every expectation holds (a run expected to diverge did)
    Failed, // an expectation does not hold (exit 1)
    RunFailed, // the run failed and was not expected to (exit 3)
};

struct CaseResult {
    CaseOutcome outcome = CaseOutcome::Passed;
    std::vector<ExpectationCheck> checks;
    std::string runError; // the SimulationFailure's text, if the run failed
    nlohmann::ordered_json summary; // null if the run failed
    double simulated_s = 0;
};

// Runs the cases on `jobs` threads; onResult(i, result) is called in case order as results
// become available (from the calling thread).
std::vector<CaseResult> runSuite(const std::vector<SuiteCase>& cases, unsigned jobs,
                                 const std::function<void(std::size_t, const CaseResult&)>& onResult = {});

// "PASS name", "FAIL name: Me_mm = ... > max ... (FILE:LINE)", "ERROR name: simulation failed ...".
std::string resultLine(const SuiteCase& c, const CaseResult& r);

} // namespace hydrosim
