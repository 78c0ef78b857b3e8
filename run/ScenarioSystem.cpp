#include <hydrosim/run/ScenarioSystem.h>

#include <hydrosim/control/ESOController.h>
#include <hydrosim/control/PIController.h>
#include <hydrosim/model/AtanSineTrajectory.h>

#include <cmath>
#include <stdexcept>

using namespace SimTK;

namespace hydrosim {

HydraulicDesignModel designModelOf(const PlantSpec& plant) { return HydraulicDesignModel(plant.actuator, plant.mass_kg); }

std::unique_ptr<Controller> makeController(const ScenarioSpec& s) {
    const ControllerSpec& c = s.controller;
    switch (c.type) {
    case ControllerType::PI: return std::make_unique<PIController>(c.pi, c.samplePeriod_s);
    case ControllerType::OFALuGre:
    case ControllerType::OFAC: {
        OFALuGreParameters p = c.arc;
        p.frictionCompensation = c.type == ControllerType::OFALuGre;
        return std::make_unique<OFALuGreController>(p, designModelOf(s.plant), c.samplePeriod_s);
    }
    case ControllerType::ESOC: return std::make_unique<ESOController>(c.eso, designModelOf(s.plant), c.samplePeriod_s);
    }
    throw std::logic_error("makeController: unknown controller type");
}

std::unique_ptr<ReferenceTrajectory> makeReference(const TrajectorySpec& spec) {
    switch (spec.type) {
    case TrajectoryType::AtanSine:
        return std::make_unique<AtanSineTrajectory>(spec.amplitude_m, spec.frequency_rad_per_s, spec.rampTimeConstant_s);
    case TrajectoryType::Constant:
        return std::make_unique<FunctionReference>(std::make_shared<Function::Constant>(spec.amplitude_m, 1));
    }
    throw std::logic_error("makeReference: unknown trajectory type");
}

namespace {

HydraulicActuator::ExternalLoad makeLoad(const ExternalLoadSpec& l) {
    switch (l.type) {
    case ExternalLoadType::None: return {};
    case ExternalLoadType::Constant: return [F = l.force_N](double) { return F; };
    case ExternalLoadType::Sine:
        return [F = l.force_N, w = l.frequency_rad_per_s](double t) { return F * std::sin(w * t); };
    }
    return {};
}

Body::Rigid rodBody(double mass) {
    // Only translation along the axis is free, so the inertia only has to be valid.
    return Body::Rigid(MassProperties(mass, Vec3(0), UnitInertia(1.0)));
}

} // namespace

ScenarioSystem::ScenarioSystem(const ScenarioSpec& spec, std::shared_ptr<SampleSink> sink)
    : spec_(spec), system_(), matter_(system_), forces_(system_),
      rod_(matter_.Ground(), Transform(Vec3(kBenchMidLength_m, 0, 0)), rodBody(spec.plant.mass_kg), Transform()),
      actuator_(forces_, matter_.Ground(), Vec3(0), rod_, Vec3(0), kBenchMidLength_m, spec.plant.actuator,
                makeLoad(spec.plant.externalLoad)),
      reference_(makeReference(spec.trajectory)), controller_(makeController(spec)),
      sensor_(std::make_unique<Sensor>(spec.sensor, spec.simulation.seed)) {
    system_.addEventHandler(new ControllerEventHandler(system_, actuator_, reference_, controller_, sensor_,
                                                       spec.controller.samplePeriod_s, std::move(sink)));
    system_.realizeTopology();
}

State ScenarioSystem::makeInitialState() {
    State s = system_.getDefaultState();
    system_.realizeModel(s);
    s.updUWeights(matter_.getMySubsystemIndex())[rod_.getFirstUIndex(s)] = 1.0 / kVelocityScale_m_per_s;
    rod_.setQ(s, spec_.plant.initialStroke_m);
    rod_.setU(s, 0.0);
    actuator_.setRestState(s);
    controller_->reset();
    sensor_->reset();
    return s;
}

} // namespace hydrosim
