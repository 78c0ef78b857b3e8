// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a mechanism scenario file says, in SI units, after validation (mechanism/MechanismLoader;
// the format is in docs/mechanisms.md): a URDF mechanism under gravity at an initial pose,
// hydraulic actuators mounted between its links, each with its own controller and sensor, and a
// reference motion in the mechanism's coordinates (KinematicMap's: joint angles, or a floating
// joint's x, y, z, roll, pitch, yaw) or in an actuator's stroke, given as offsets from the
// initial pose.
#include <hydrosim/control/estimators/PayloadWeigher.h>
#include <hydrosim/physics/SupplyParameters.h>
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/run/UrdfMechanism.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

struct MechanismActuatorSpec {
    std::string name; // a plain name: the prefix of its timeseries.csv columns
    std::string where; // "FILE:LINE" of its <actuator>, for messages
    // The cylinder, valve, fluid, supply, leakage, friction and end stops. A plant's <mechanics>
    // (the bench's load) is not used: the mechanism is the load.
    PlantSpec plant;
    // The plant as the file gives it, without --set actuator[<name>].plant.* values: what the
    // model-based controller's design model takes (ScenarioSpec::designPlant).
    PlantSpec designPlant;
    Station barrel, rod; // the force extends the distance rod - barrel (<actuator joint=>: on its line)
    bool midLengthAtInitialPose = true; // l_mid = the length at the initial pose (mid-stroke there)
    double midLength_m = 0; // l_mid [m] (computed by the loader for the initial pose)
    std::string midLengthWhere; // "FILE:LINE: <actuator> attribute 'mid_length'", for messages
    ControllerSpec controller;
    SensorParameters sensor;
    // The design model's mass for model-based controllers [kg]; 0: the actuator's effective mass
    // at the initial pose, (J M^-1 J^T)^-1 for its row J of the length Jacobian.
    double designMass_kg = 0;
    // design_mass_exponent= beta, where the scenario weighs a payload: the payload weighed at rest
    // before the run (the static start's pressures) moves the computed design mass to m r^-beta,
    // r the effective mass without the payload over that with it (0: the mass without it).
    double designMassExponent = 0;
    // <reference><stroke actuator=NAME>: the stroke this actuator tracks, s_ref(t) = s(0) +
    // offset(t) [m] with s(0) its stroke at the initial pose, in place of the one the coordinates'
    // reference gives it through the linkage. Empty: that one.
    std::optional<TrajectorySpec> strokeOffset;
    std::string strokeWhere; // "FILE:LINE" of its <stroke>, for messages
    // <stroke into_end_stop="true">: the reference may leave the stroke, driving the rod into its
    // end stop (as an operator holding the lever does); else such a reference is refused.
    bool strokeIntoEndStop = false;
    // The bench's convention (benchAsMechanism): strokeOffset is s_ref itself, from mid-stroke,
    // not an offset from the initial stroke.
    bool strokeFromMidStroke = false;
};

struct CoordinateReferenceSpec {
    std::string coordinate; // a KinematicMap coordinate name
    std::size_t index = 0; // its index in KinematicMap::coordinateNames()
    TrajectorySpec offset; // q(t) = q(0) + offset(t), SI (rad or m)
};

// A payload the plant carries and the controllers do not know (docs/design/mechanism-control.md "Payload"):
// a point mass on a link. The controllers know where it is, not its mass, which an adaptation
// may estimate.
struct PayloadSpec {
    Station point; // the link and the point in its frame [m]
    double mass_kg = 0;
    std::string where; // "FILE:LINE" of <payload>, for messages
};

// <payload_weighing>: the model-based controllers weigh a payload at a point they know from the
// chambers' pressure transducers, pooled over the actuators (control/estimators/PayloadWeigher),
// and take its estimate into their load and their scheduled gains.
struct PayloadWeighingSpec {
    Station point; // where the controllers expect a payload: the link and the point in its frame [m]
    PayloadWeigherParameters parameters;
    std::string where; // "FILE:LINE" of <payload_weighing>, for messages
};

// A supply circuit several actuators share (<circuit>; docs/plant.md "A shared supply").
struct CircuitSpec {
    SupplyParameters supply;
    std::vector<std::size_t> feeds; // the actuators it feeds, by index in MechanismSpec::actuators
    std::string where; // "FILE:LINE" of <circuit>, for messages
};

struct MechanismSpec {
    std::string name; // from the file name unless the file gives one
    std::string sourceFile;
    std::shared_ptr<const UrdfMechanism> urdf; // as read (never added to a system: copy it for that)
    // <mechanism balance_inertia="true">: the links whose inertia was replaced, for the run to report.
    std::vector<UrdfInertiaBalance> inertiaBalanced;
    SimTK::Vec3 gravity{0, 0, 0}; // [m/s^2] in Ground
    std::vector<double> initialPose; // per KinematicMap coordinate, SI; unlisted ones 0
    std::vector<MechanismActuatorSpec> actuators;
    std::optional<PayloadSpec> payload; // none: the mechanism carries nothing but its links
    std::optional<CircuitSpec> circuit; // none: every actuator has its own ideal supply
    std::optional<PayloadWeighingSpec> payloadWeighing; // none: no controller weighs a payload
    // <lock joint=>: joints held at their initial values (urdf has them locked: Welds in Simbody).
    std::vector<std::string> lockedJoints;
    std::vector<CoordinateReferenceSpec> references; // coordinates without one stay at q(0)
    std::string referenceWhere; // "FILE:LINE" of <reference> (or <scenario>), for messages
    SimulationSpec simulation;
    ExpectSpec expect; // what `hydrosim test` checks; absent = nothing
    // Made by benchAsMechanism: the bench scenario it was made from, whose conventions hold. Its
    // trajectory may run into the end stops, which the bench models, so it is not checked against
    // the stroke; it starts at rest pressures (P1 A1 = P2 A2), not at the static ones, whatever its
    // external load; its run's recorder sees that scenario, and its rows have the bench's columns
    // (run/OutputColumns.h). Null for a mechanism.
    std::shared_ptr<const ScenarioSpec> bench;

    // The tracking indexes' window [s]: the longest period of the references, the coordinates'
    // and the actuators' strokes' (a constant's is the last second, TrajectorySpec::period_s).
    double period_s() const;
};

} // namespace hydrosim
