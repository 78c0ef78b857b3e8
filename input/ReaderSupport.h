// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the loader's source files share among themselves (a curve both a plant and a controller
// carry, the --set machinery the scenario parse and applyOverrides both drive): input/'s own
// helpers, declared once here, not an interface for the layers above.
#include <hydrosim/physics/LuGreFriction.h>
#include <hydrosim/input/ScenarioLoader.h> // Override
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <string>
#include <utility>
#include <vector>

namespace hydrosim {

// ---- input/PlantReader.cpp -------------------------------------------------------------------

// The identified curve g_s and bristle stiffness: the plant's <friction> and a controller's
// <nominal_friction> both carry it, with the same checks. Returns fc and sigma0 as read.
std::pair<Field, Field> readStribeckCurve(ElementReader& e, LuGreParameters& f);

// ---- input/Overrides.cpp ---------------------------------------------------------------------

// An override's PATH cut at its dots: "controller.law.kp" -> {"controller", "law", "kp"}.
std::vector<std::string> splitPath(const std::string& path);

// Writes one override into a DOM below start, creating missing elements (validation then rejects
// those that are unknown or required, blaming the override).
void applyOverride(tinyxml2::XMLElement& start, XmlOrigin& origin, const std::vector<std::string>& elements,
                   const std::string& attribute, const std::string& value, const std::string& setText);

// InputError unless o is a PATH=VALUE the DOM can take (no empty part, not too deep); text is the
// override as the message quotes it.
void checkOverride(const Override& o, const std::string& text);

} // namespace hydrosim
