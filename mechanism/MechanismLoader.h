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

// Any scenario file, a mechanism's or the bench's, as the MechanismSpec every command runs: a
// bench scenario (input/ScenarioLoader.h) as its one-slider mechanism (run/BenchMechanism.h,
// spec.bench then its ScenarioSpec). Throws InputError as the two loaders do, "FILE: cannot read
// the scenario file: ..." for a file that cannot be read.
MechanismSpec loadAnyScenario(const std::string& file, const std::vector<Override>& overrides = {});
MechanismSpec parseAnyScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                               const std::vector<Override>& overrides = {});

} // namespace hydrosim
