#pragma once
// Assembles the runnable Simbody system of a scenario: the bench (Ground holds the barrel, the rod
// and load are one body of mass M on a Slider along the cylinder axis, s = q), the hydraulic
// actuator between them, the reference trajectory, and the controller on its sample-and-hold
// event handler.
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/Sensor.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/model/ControllerEventHandler.h>
#include <hydrosim/spec/ScenarioSpec.h>

#include <hydrosim/forces/SimbodyAbi.h>

#include <memory>

namespace hydrosim {

// The controller of a scenario; its design model takes the plant's nominal ("known") parameters.
std::unique_ptr<Controller> makeController(const ScenarioSpec& spec);
HydraulicDesignModel designModelOf(const PlantSpec& plant);
std::unique_ptr<ReferenceTrajectory> makeReference(const TrajectorySpec& spec);

class ScenarioSystem {
public:
    // sink (may be null) receives every controller sample.
    ScenarioSystem(const ScenarioSpec& spec, std::shared_ptr<SampleSink> sink);
    ScenarioSystem(const ScenarioSystem&) = delete;
    ScenarioSystem& operator=(const ScenarioSystem&) = delete;

    const ScenarioSpec& spec() const { return spec_; }
    SimTK::MultibodySystem& system() { return system_; }
    const HydraulicActuator& actuator() const { return actuator_; }
    const ReferenceTrajectory& reference() const { return *reference_; }
    Controller& controller() { return *controller_; }
    // The PLANT.md initial state (at rest, initial stroke), realized to Stage::Model, with error
    // weights set; controller and sensor reset.
    SimTK::State makeInitialState();

    // Station distance at mid-stroke on the bench [m]; any value > stroke/2 gives the same physics.
    static constexpr double kBenchMidLength_m = 0.5;
    // Velocity scale of the slider for the integrator's error weights [m/s]: velocities below it
    // are controlled absolutely, above it relatively, and position to accuracy * this * 1 s.
    static constexpr double kVelocityScale_m_per_s = 1e-3;

private:
    ScenarioSpec spec_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    SimTK::MobilizedBody::Slider rod_;
    HydraulicActuator actuator_;
    std::shared_ptr<ReferenceTrajectory> reference_;
    std::shared_ptr<Controller> controller_;
    std::shared_ptr<Sensor> sensor_;
};

} // namespace hydrosim
