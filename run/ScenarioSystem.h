// SPDX-License-Identifier: Apache-2.0
#pragma once
// From a scenario file's spec to its runnable Simbody system: the controller, reference, external
// load and bench the spec describes, assembled by model/BenchSystem.
#include <hydrosim/control/Controller.h>
#include <hydrosim/model/BenchSystem.h>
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

// A scenario's bench (model/BenchSystem) with the controller, reference, sensor and plant its
// file describes.
class ScenarioSystem {
public:
    // sink (may be null) receives every controller sample.
    ScenarioSystem(const ScenarioSpec& spec, std::shared_ptr<SampleSink> sink);

    const ScenarioSpec& spec() const { return spec_; }
    BenchSystem& bench() { return bench_; }
    SimTK::MultibodySystem& system() { return bench_.system(); }
    const HydraulicActuator& actuator() const { return bench_.actuator(); }
    // The docs/design/plant.md initial state at the scenario's initial stroke (BenchSystem::makeInitialState).
    SimTK::State makeInitialState() { return bench_.makeInitialState(); }

private:
    ScenarioSpec spec_;
    BenchSystem bench_;
};

} // namespace hydrosim
