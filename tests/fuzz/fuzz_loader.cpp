// SPDX-License-Identifier: Apache-2.0
// libFuzzer target over everything that reads untrusted text: the scenario and plant loaders
// (XML, schema, units, cross-field checks), the unit parser, and --set overrides applied to a
// real scenario. The first byte of an input picks the entry point ('0' to '3', see kinds below),
// the rest is the text. Bad input must end in InputError or QuantityError (what the program turns
// into exit 2); any other exception, a crash, a leak or undefined behaviour is a finding.
// Built and run by tests/fuzz/run_fuzz.cmake; docs/tests.md "Fuzzing".
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/Units.h>

#include "FuzzText.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#ifndef HYDROSIM_SCENARIO_DIR
#error "HYDROSIM_SCENARIO_DIR: the scenarios/ folder, so that plant file references resolve"
#endif

namespace {

const std::string kScenarioDir = HYDROSIM_SCENARIO_DIR;

// A scenario with a plant file, for overrides that reach into both.
const std::string& baseScenarioText() {
    static const std::string text = hydrosim::fuzz::readFile(kScenarioDir + "/normal_ofalugre.xml");
    return text;
}

constexpr int kDimensions = int(hydrosim::Dimension::Angle) + 1;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    const std::string file = kScenarioDir + "/fuzz-input.xml";
    try {
        switch (data[0] % 4) {
            case 0: // '0': a scenario file
                hydrosim::parseScenario(text, file);
                break;
            case 1: // '1': a plant file
                hydrosim::parsePlant(text, file);
                break;
            case 2: { // '2': one quantity; its second byte picks the dimension
                if (text.empty()) return 0;
                const auto d = hydrosim::Dimension(static_cast<unsigned char>(text[0]) % kDimensions);
                hydrosim::parseQuantity(text.substr(1), d, text[0] & 0x40);
                break;
            }
            case 3: { // '3': --set overrides, one a line, on a real scenario
                std::vector<hydrosim::Override> overrides;
                for (const std::string& l : hydrosim::fuzz::lines(text))
                    overrides.push_back(hydrosim::parseOverride(l));
                hydrosim::parseScenario(baseScenarioText(), kScenarioDir + "/normal_ofalugre.xml", overrides);
                break;
            }
        }
    } catch (const hydrosim::InputError&) {
    } catch (const hydrosim::QuantityError&) {}
    return 0;
}
