// SPDX-License-Identifier: Apache-2.0
#pragma once
// Mechanism scenario files -> validated MechanismSpec, with the checks of the bench's scenario
// files (input/ScenarioLoader.h: every element and attribute known, every value with its unit,
// every error an InputError "FILE:LINE: <element> attribute 'name': expected ..., got ...") and
// those against the URDF it names: links, coordinates, and the strokes the reference asks for.
// The format is in docs/mechanisms.md.
#include <hydrosim/run/MechanismSpec.h>
#include <hydrosim/input/ScenarioLoader.h>

#include <string>
#include <vector>

namespace hydrosim {

// Whether scenario text is a mechanism's: a <scenario> root with a <mechanism> child. Malformed
// text is not one (the bench's loader then says what is wrong with it).
bool isMechanismScenario(const std::string& xmlText);

// overrides: --set PATH=VALUE as for the bench (input/ScenarioLoader.h), on the scenario file's
// elements below <scenario>; a path into an <actuator> names it by its name,
// "actuator[boom].controller.law.kp", and "plant.*" is not available (the plants are per actuator).
MechanismSpec loadMechanismScenario(const std::string& file, const std::vector<Override>& overrides = {});
MechanismSpec parseMechanismScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                                     const std::vector<Override>& overrides = {});

} // namespace hydrosim
