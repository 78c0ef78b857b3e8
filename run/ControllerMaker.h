// SPDX-License-Identifier: Apache-2.0
#pragma once
// A controller made outside the scenario file, in place of the one its <controller> composes: a
// program's own, or one written in Python (python/). It is given the actuator's index and name,
// its <controller> (whose sample period it runs at) and the design model the scenario's
// model-based controller would take; it returns null to keep the scenario's.
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/HydraulicDesignModel.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace hydrosim {

using ControllerMaker =
    std::function<std::unique_ptr<Controller>(std::size_t actuator, const std::string& actuatorName,
                                              const ControllerSpec& spec, const HydraulicDesignModel& model)>;

} // namespace hydrosim
