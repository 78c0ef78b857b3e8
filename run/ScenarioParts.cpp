// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/ScenarioParts.h>

#include <hydrosim/control/ControllerFactory.h>
#include <hydrosim/model/AtanSineTrajectory.h>
#include <hydrosim/model/TableTrajectory.h>

#include <cmath>
#include <stdexcept>

using namespace SimTK;

namespace hydrosim {

HydraulicDesignModel designModelOf(const PlantSpec& plant) {
    return HydraulicDesignModel(plant.actuator, plant.mass_kg);
}

std::unique_ptr<Controller> makeController(const ScenarioSpec& s) {
    return makeController(s.controller,
                          s.controller.composition.isPI() ? HydraulicDesignModel() : designModelOf(s.designPlant));
}

std::unique_ptr<Controller> makeController(const ControllerSpec& c, const HydraulicDesignModel& model) {
    return makeController(c.composition, model, c.samplePeriod_s);
}

std::unique_ptr<ReferenceTrajectory> makeReference(const TrajectorySpec& spec) {
    switch (spec.type) {
        case TrajectoryType::AtanSine:
            return std::make_unique<AtanSineTrajectory>(spec.amplitude_m, spec.frequency_rad_per_s,
                                                        spec.rampTimeConstant_s);
        case TrajectoryType::Constant:
            return std::make_unique<FunctionReference>(std::make_shared<Function::Constant>(spec.amplitude_m, 1));
        case TrajectoryType::Sine:
            return std::make_unique<FunctionReference>(
                std::make_shared<Function::Sinusoid>(spec.amplitude_m, spec.frequency_rad_per_s, spec.phase_rad));
        case TrajectoryType::Table: return std::make_unique<TableTrajectory>(spec.tableTimes_s, spec.tableValues_m);
    }
    throw std::logic_error("makeReference: unknown trajectory type");
}

HydraulicActuator::ExternalLoad makeExternalLoad(const ExternalLoadSpec& l) {
    switch (l.type) {
        case ExternalLoadType::None: return {};
        case ExternalLoadType::Constant: return [F = l.force_N](double) { return F; };
        case ExternalLoadType::Sine:
            return [F = l.force_N, w = l.frequency_rad_per_s](double t) { return F * std::sin(w * t); };
    }
    return {};
}

} // namespace hydrosim
