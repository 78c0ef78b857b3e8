// SPDX-License-Identifier: Apache-2.0
#pragma once
// A mechanism scenario's runnable Simbody system (docs/design/mechanisms.md): the URDF's bodies
// (run/UrdfMechanism) under gravity, one HydraulicActuator per <actuator> between its
// barrel pin and rod eye, and one controller per actuator (model/ControllerEventHandler)
// tracking its stroke reference: the kinematic map of the reference motion
// (run/StrokeReference), or the actuator's own <stroke> reference. The controllers share one sample clock (the loader requires one
// Ts): one periodic event handler samples them all, in the file's order, each as its own
// ControllerEventHandler would, then calls the onSample callback; a circuit's energy ledger sees
// the state just before the commands and just after. Separate handlers would fire
// at times that differ by rounding (k Ts against k' Ts'), so nothing could rely on their order. The model-based controllers' design model takes the actuator's
// effective mass at the initial pose, (J M^-1 J^T)^-1, unless the file gives one.
//
// Sensor noise: actuator i's sensor is seeded with the simulation's seed + i, so that their
// noises are independent and the run reproducible.
#include <hydrosim/control/Controller.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/forces/HydraulicSupply.h>
#include <hydrosim/run/ActuatorJacobian.h>
#include <hydrosim/run/CoordinateMotion.h>
#include <hydrosim/run/EnergyLedger.h>
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/run/MechanismLoadModel.h>
#include <hydrosim/run/MechanismSpec.h>
#include <hydrosim/control/estimators/PayloadWeigher.h>
#include <hydrosim/model/ControllerEventHandler.h>

#include <hydrosim/forces/SimbodyAbi.h>

#include <functional>
#include <hydrosim/run/ControllerMaker.h>

#include <memory>
#include <string>
#include <vector>

namespace hydrosim {

class MechanismSystem {
public:
    // sinks: one per actuator (entries may be null), receiving its controller's samples; maker, if
    // set, may make an actuator's controller in place of the scenario's (run/ControllerMaker.h).
    MechanismSystem(const MechanismSpec& spec, const std::vector<std::shared_ptr<SampleSink>>& sinks,
                    const ControllerMaker& maker = {});
    MechanismSystem(const MechanismSystem&) = delete;
    MechanismSystem& operator=(const MechanismSystem&) = delete;

    const MechanismSpec& spec() const { return spec_; }
    SimTK::MultibodySystem& system() { return system_; }
    const SimTK::MultibodySystem& system() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
    const UrdfMechanism& urdf() const { return urdf_; }
    const KinematicMap& kinematics() const { return *map_; }
    const CoordinateMotion& motion() const { return *motion_; }
    std::size_t actuatorCount() const { return actuators_.size(); }
    const HydraulicActuator& actuator(std::size_t i) const { return actuators_.at(i); }
    // The supply circuit the scenario's <circuit> builds; an empty handle without one.
    const HydraulicSupply& supply() const { return supply_; }
    bool hasCircuit() const { return spec_.circuit.has_value(); }
    // The circuit's energy over the run, which the sampler and the simulation keep; null without one.
    EnergyLedger* energyLedger() const { return ledger_.get(); }
    // The circuit's columns (circuitColumns) at s (Stage::Velocity): Ps [Pa], Q_pump, Q_relief,
    // Q_valves (what the valves draw) [m^3/s], V_acc [m^3, the accumulator's oil]; nothing without
    // a circuit.
    void circuitValues(const SimTK::State& s, double* out) const;
    const std::vector<std::string>& circuitColumns() const { return circuitColumns_; }
    const ActuatorMount& mount(std::size_t i) const { return mounts_.at(i); }
    const Controller& controller(std::size_t i) const { return *controllers_.at(i); }
    // The model-based controllers' model of the mechanism; null when every controller is PI.
    MechanismLoadModel* loadModel() const { return loadModel_.get(); }

    // At the initial pose [kg]: (J M^-1 J^T)^-1 per actuator.
    double effectiveMass_kg(std::size_t i) const { return effectiveMasses_.at(i); }
    // The design model's mass: the file's design_mass, else the effective mass at the initial pose
    // of the controllers' model of the mechanism (without a payload) [kg].
    double designMass_kg(std::size_t i) const;
    // The design model actuator i's model-based controller takes (its design plant at that mass);
    // the default model for a PI, which takes none.
    HydraulicDesignModel designModel(std::size_t i) const;
    // The pressure force that holds the initial pose at rest [N], extending positive.
    double staticForce_N(std::size_t i) const { return staticForces_.at(i); }

    // Called at every sample instant after every controller has sampled and commanded, with the
    // state and the sample's index from 0; false stops the run. Set it before makeInitialState.
    using SampleCallback = std::function<bool(const SimTK::State&, long sample)>;
    void onSample(SampleCallback f) { onSample_ = std::move(f); }

    // Velocity scale of a prismatic joint for the integrator's error weights [m/s], the bench's
    // (BenchSystem::kVelocityScale_m_per_s).
    static constexpr double kSliderVelocityScale_m_per_s = 1e-3;

    // The initial state (docs/design/mechanisms.md "Static initial pressures"): at rest at the initial pose,
    // each cylinder at its static pressures (HydraulicActuator::setStaticState), valves centred,
    // controllers and sensors reset; realized to Stage::Model.
    SimTK::State makeInitialState();

    // The joints' columns of timeseries.csv: "<joint>.q" per one-coordinate joint (rad or m),
    // "<joint>.x" ... "<joint>.yaw" per floating joint (m, rad; URDF's rpy), in tree order.
    const std::vector<std::string>& jointColumns() const { return jointColumns_; }
    // Their values at s (Stage::Position) into out[0 .. jointColumns().size()).
    void jointValues(const SimTK::State& s, double* out) const;

    // A body's frame origin in Ground [m] (Stage::Position); Ground's for "world".
    SimTK::Vec3 linkOrigin(const SimTK::State& s, const std::string& link) const;
    // A point fixed on a link, in Ground [m] (Stage::Position).
    SimTK::Vec3 stationInGround(const SimTK::State& s, const Station& station) const;

private:
    // The constructor's steps, in its order (the order of the bodies, forces and event handlers
    // added to the system is the order of these calls).
    void addPayloadMass(); // the payload's point mass into its link's mass properties
    void addActuators(); // one HydraulicActuator and its mount per <actuator>
    void addCircuit(); // the <circuit>'s HydraulicSupply, feeding its actuators
    void setInitialPose(); // initialPose_, the effective masses and the static forces there
    void checkStaticForces() const; // InputError for a static force beyond its cylinder's
    void makeLoadModel(); // the controllers' load model (if any is model-based) and design masses
    void weighDesignMasses(); // with a <payload_weighing> and an <actuator design_mass_exponent>
    void addControllers(const std::vector<std::shared_ptr<SampleSink>>& sinks,
                        const ControllerMaker& maker); // and the sampler
    void makeJointColumns();

    MechanismSpec spec_;
    UrdfMechanism urdf_;
    std::shared_ptr<const KinematicMap> map_;
    std::shared_ptr<const CoordinateMotion> motion_;
    // Per actuator: its own <stroke> reference, null where it follows the coordinates' (StrokeReference).
    std::vector<std::shared_ptr<const ReferenceTrajectory>> strokeReferences_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    std::vector<HydraulicActuator> actuators_;
    HydraulicSupply supply_;
    std::vector<std::string> circuitColumns_;
    std::vector<ActuatorMount> mounts_;
    std::vector<std::shared_ptr<Controller>> controllers_;
    std::vector<std::shared_ptr<Sensor>> sensors_;
    std::vector<std::unique_ptr<ControllerEventHandler>> handlers_; // run by the one sampler
    SampleCallback onSample_;
    std::vector<double> effectiveMasses_, designMasses_, staticForces_;
    std::unique_ptr<MechanismLoadModel> loadModel_; // null when every controller is PI
    std::unique_ptr<PayloadWeigher> weigher_; // null unless the controllers weigh a payload
    std::unique_ptr<EnergyLedger> ledger_; // null without a circuit
    std::vector<std::string> jointColumns_;
    SimTK::State initialPose_; // at the initial pose, before any controller was added
};

} // namespace hydrosim
