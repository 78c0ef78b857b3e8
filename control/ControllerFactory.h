// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one factory of controllers: a composition (control/ControllerComposition) and the design
// model the model-based blocks take (ignored by PI) give a Controller. A composition whose blocks
// do not make sense together is refused (std::invalid_argument with compositionError's text).
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/ControllerComposition.h>
#include <hydrosim/control/HydraulicDesignModel.h>

#include <memory>

namespace hydrosim {

std::unique_ptr<Controller> makeController(const ControllerComposition& c, const HydraulicDesignModel& model,
                                           double samplePeriod_s);

} // namespace hydrosim
