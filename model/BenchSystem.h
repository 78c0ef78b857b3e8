// SPDX-License-Identifier: Apache-2.0
#pragma once
// The test bench of docs/design/plant.md as a runnable Simbody system: Ground holds the barrel, the rod and
// load are one body of mass M on a Slider along the cylinder axis (stroke s = q), the hydraulic
// actuator acts between them, and a controller samples it on its sample-and-hold event handler.
// Built from plain parameters and controller objects, so a test or a user program can put any
// controller on the bench. A scenario file's bench is built otherwise, as the mechanism with one
// slider (run/BenchMechanism), whose numbers are this class's to the bit (tests/test_bench_mechanism.cpp).
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/Sensor.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/model/ControllerEventHandler.h>
#include <hydrosim/model/ReferenceTrajectory.h>

#include <hydrosim/forces/SimbodyAbi.h>

#include <memory>

namespace hydrosim {

struct BenchParameters {
    double mass_kg = 30.0; // load mass M with the rod
    double initialStroke_m = 0.0; // s at t = 0 (at rest)
    ActuatorParameters actuator;
    HydraulicActuator::ExternalLoad externalLoad; // Fe(t) [N] along the rod; empty = none
};

class BenchSystem {
public:
    // sink (may be null) receives every controller sample.
    BenchSystem(const BenchParameters& p, std::shared_ptr<const ReferenceTrajectory> reference,
                std::shared_ptr<Controller> controller, std::shared_ptr<Sensor> sensor, double samplePeriod_s,
                std::shared_ptr<SampleSink> sink = nullptr);
    BenchSystem(const BenchSystem&) = delete;
    BenchSystem& operator=(const BenchSystem&) = delete;

    SimTK::MultibodySystem& system() { return system_; }
    const HydraulicActuator& actuator() const { return actuator_; }
    const SimTK::MobilizedBody::Slider& rod() const { return rod_; }
    const ReferenceTrajectory& reference() const { return *reference_; }
    Controller& controller() { return *controller_; }
    // The docs/design/plant.md initial state (at rest at the initial stroke, P1 = P2 = (Ps + Pr)/2), realized to
    // Stage::Model, with the rod's error weight set; controller and sensor reset.
    SimTK::State makeInitialState();

    // Station distance at mid-stroke on the bench [m]; any value > stroke/2 gives the same physics.
    static constexpr double kMidLength_m = 0.5;
    // Velocity scale of the slider for the integrator's error weights [m/s]: velocities below it
    // are controlled absolutely, above it relatively, and position to accuracy * this * 1 s.
    static constexpr double kVelocityScale_m_per_s = 1e-3;

private:
    BenchParameters p_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    SimTK::MobilizedBody::Slider rod_;
    HydraulicActuator actuator_;
    std::shared_ptr<const ReferenceTrajectory> reference_;
    std::shared_ptr<Controller> controller_;
    std::shared_ptr<Sensor> sensor_;
};

} // namespace hydrosim
