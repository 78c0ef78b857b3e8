// SPDX-License-Identifier: Apache-2.0
#pragma once
// Loading a scenario text in a test: the InputError message, or "" when it loads.
#include <hydrosim/input/ScenarioLoader.h>

#include <string>
#include <vector>

namespace hydrosim::testing {

inline std::string loadErrorOf(const std::string& xml, const std::string& fileNameForMessages,
                               const std::vector<Override>& overrides = {}) {
    try {
        parseScenario(xml, fileNameForMessages, overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace hydrosim::testing
