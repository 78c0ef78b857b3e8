// SPDX-License-Identifier: Apache-2.0
#pragma once
// The parts of a scenario's Simbody system made from its spec (run/MechanismSystem assembles them,
// the bench's as its one-slider mechanism, run/BenchMechanism): the controller on its design
// model, the reference trajectory, the external load.
#include <hydrosim/control/Controller.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/model/ReferenceTrajectory.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <hydrosim/forces/SimbodyAbi.h>

#include <memory>

namespace hydrosim {

// The controller of a scenario; its design model takes the plant's nominal ("known") parameters.
std::unique_ptr<Controller> makeController(const ScenarioSpec& spec);
// A controller of this spec on this design model (which PI does not use).
std::unique_ptr<Controller> makeController(const ControllerSpec& c, const HydraulicDesignModel& model);
HydraulicDesignModel designModelOf(const PlantSpec& plant);
std::unique_ptr<ReferenceTrajectory> makeReference(const TrajectorySpec& spec);
// The force Fe(t) [N] along the rod of a plant's <external_load>; empty for none.
HydraulicActuator::ExternalLoad makeExternalLoad(const ExternalLoadSpec& load);

} // namespace hydrosim
