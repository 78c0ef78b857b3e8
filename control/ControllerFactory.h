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

// The blocks a composition names, on that design model, as makeController builds them: for a
// program (or Python) that composes its own; null where the composition has none.
std::unique_ptr<FrictionCompensation> makeFrictionCompensation(const ControllerComposition& c,
                                                               const HydraulicDesignModel& model);
std::unique_ptr<StateEstimator> makeStateEstimator(const ControllerComposition& c, const HydraulicDesignModel& model,
                                                   double samplePeriod_s);
std::unique_ptr<Adaptation> makeAdaptation(const ControllerComposition& c, const HydraulicDesignModel& model);

// Blocks made elsewhere (a program's own, or Python's: python/) in place of the ones a composition
// names; a null entry keeps the composition's. Only a model-based composition has blocks, and only
// an adaptive one an adaptation (std::invalid_argument otherwise).
struct BlockOverrides {
    std::unique_ptr<StateEstimator> estimator;
    std::unique_ptr<Adaptation> adaptation;
};
std::unique_ptr<Controller> makeController(const ControllerComposition& c, const HydraulicDesignModel& model,
                                           double samplePeriod_s, BlockOverrides overrides);

} // namespace hydrosim
