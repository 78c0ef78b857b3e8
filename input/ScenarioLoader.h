// SPDX-License-Identifier: Apache-2.0
#pragma once
// Scenario and plant XML files -> validated ScenarioSpec / PlantSpec in SI units. Every value may
// carry a unit (input/Units.h); every element and attribute is checked, so a misspelt name is an
// error rather than a silently kept default. The format is in docs/scenario-files.md.
#include <hydrosim/input/InputError.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <string>
#include <vector>

namespace hydrosim {

// One --set PATH=VALUE: PATH is dot-separated element names then the attribute, starting below
// <scenario> ("controller.law.kp", "plant.valve.order"; "plant.*" reaches into the plant file).
struct Override {
    std::string path;
    std::string value;
};

// "controller.Ts=2e-4" -> {"controller.Ts", "2e-4"}; InputError without '=' or with empty parts.
Override parseOverride(const std::string& text);

ScenarioSpec loadScenario(const std::string& file, const std::vector<Override>& overrides = {});
// As loadScenario on text already read; <plant file="..."> is resolved relative to the directory
// of fileNameForMessages.
ScenarioSpec parseScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                           const std::vector<Override>& overrides = {});
// A plant model file (root <plant>). Its time scales are checked only in a scenario, against the
// scenario's sample period and integrator.
PlantSpec loadPlant(const std::string& file);
// As loadPlant on text already read.
PlantSpec parsePlant(const std::string& xmlText, const std::string& fileNameForMessages);

} // namespace hydrosim
