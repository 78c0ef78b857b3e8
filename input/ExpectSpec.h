// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a scenario file's <expect> says its run must show (docs/testing-scenarios.md),
// checked by `hydrosim test` against the run's summary.json (suite/Expectations):
//   <expect baseline="baselines/normal_pi.json" tolerance="5 %">
//     <index name="Me_mm" max="0.05"/>          min and/or max, in the index's own unit
//     <index name="boom.mu_mm" max="0.2"/>      a mechanism: <actuator>.<index>, worst.<index>,
//                                               or <index> alone for the worst
//     <status is="ok"/>                         or "diverged", for a scenario that must fail
//   </expect>
// A baseline is a stored summary of the indexes; each index may then be worse than it by at
// most the tolerance (relative), so a regression is caught without hand-written limits.
#include <hydrosim/input/IndexTable.h>

#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

struct IndexExpectation {
    std::string index; // as written: "Me_mm", "boom.mu_mm", "worst.sigma_mm"
    std::optional<double> min, max;
    std::string where; // "FILE:LINE" of its <index>
};

struct ExpectSpec {
    bool present = false; // the file has an <expect>
    std::string where; // "FILE:LINE" of <expect>
    std::vector<IndexExpectation> indexes;
    bool expectDiverged = false; // <status is="diverged">: the run must fail
    std::string baselineFile; // resolved beside the scenario file; "" = none
    double tolerance = 0.05; // relative, for the baseline
};

// The indexes a summary has, lower is better for each: what <index name=...> may name.
inline const std::vector<std::string>& expectableIndexes() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n(std::begin(kIndexKeys), std::end(kIndexKeys));
        n.push_back("u_max_run_V");
        return n;
    }();
    return names;
}

} // namespace hydrosim
