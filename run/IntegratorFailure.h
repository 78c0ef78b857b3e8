// SPDX-License-Identifier: Apache-2.0
#pragma once
// An integrator's exception in words. Simbody's text names C++ methods, source lines and
// conditions over several lines; what it means for the run fits on one line, which is what a
// SimulationFailure says (the text itself is kept as its details; hydrosim --verbose prints them).
#include <hydrosim/input/ScenarioSpec.h>

#include <string>

namespace hydrosim {

// E.g. "rk3's step shrank to nothing: accuracy 1e-300 cannot be met (...)"; for a text it does
// not know, the integrator's name and the text's first line that is not a source location.
std::string integratorFailureInWords(const std::string& simbodyMessage, const SimulationSpec& simulation);

} // namespace hydrosim
