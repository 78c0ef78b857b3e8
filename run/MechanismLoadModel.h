// SPDX-License-Identifier: Apache-2.0
#pragma once
// The model-based controllers' model of a mechanism (docs/design/mechanism-control.md): from the strokes the
// sensors give, the pose q (forward kinematics, a few Newton steps on l(q) - l_mid = s, warm
// started from the last sample's), and at that pose, per actuator,
//   p(q)     = J^-T g(q)            the force that holds the pose at rest [N], extending positive
//   gamma(q) = J^-T g_p(q)          its growth per kg of payload at a known point [N/kg]
// with J = dl/du and g, g_p the generalized gravity forces of the links and of a unit payload
// (J^T F = -f as in StaticForces; least-norm with more actuators than mobilities).
//
// It is a Simbody system of its own, built from the URDF alone: the controllers know the links'
// masses and the geometry, not a payload the plant carries nor its hydraulics. Its coordinates
// are the plant's (the same URDF in the same order), so a plant state's q is a valid start.
// Through the mechanism's constraints where it has any (a <mimic>, a loop closure): the pose solves
// the strokes and the constraints together, and J^T F + P^T lambda = -g.
// Rates: dp/dt and dgamma/dt over the last sample (a backward difference; 0 at the first).
#include <hydrosim/control/Controller.h>
#include <hydrosim/run/ActuatorJacobian.h>
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/run/UrdfMechanism.h>

#include <hydrosim/forces/SimbodyAbi.h>

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace hydrosim {

class MechanismLoadModel {
public:
    // Each actuator's barrel pin and rod eye, and l_mid [m]; payload: the point of a payload the
    // controllers adapt to (none: gamma = 0).
    MechanismLoadModel(const UrdfMechanism& urdf, const SimTK::Vec3& gravity_m_per_s2,
                       const std::vector<std::pair<Station, Station>>& actuators,
                       const std::vector<double>& midLengths_m, const std::optional<Station>& payload);
    MechanismLoadModel(const MechanismLoadModel&) = delete;
    MechanismLoadModel& operator=(const MechanismLoadModel&) = delete;

    // Back to the start: the pose estimate at q (a plant state's Q), no previous sample.
    void reset(const SimTK::Vector& q);
    // One sample: the strokes s [m] per actuator at t [s]; the loads at the pose they give.
    // std::runtime_error when the pose cannot be found (the strokes fit no pose of the model).
    const std::vector<LoadSample>& update(const std::vector<double>& strokes_m, double t_s);
    const std::vector<LoadSample>& loads() const { return loads_; }
    // The pose estimate's Q (Simbody's coordinates of the plant) after the last update.
    const SimTK::Vector& pose() const { return state_.getQ(); }

    // At the plant state's Q without any estimate (for tests and the design masses; both move the
    // pose estimate there, so call reset() before a run): p and gamma.
    std::vector<LoadSample> at(const SimTK::Vector& q);
    // The effective mass (J_i M^-1 J_i^T)^-1 of each actuator at Q [kg] (the model's, no payload).
    std::vector<double> effectiveMasses_kg(const SimTK::Vector& q);
    // At the last update's pose: each actuator's effective mass without the payload over that with
    // m_kg at the payload point (1 without a payload point).
    std::vector<double> payloadInertiaRatios(double m_kg);

private:
    void setPose(const SimTK::Vector& q); // state_ at Q, realized to Stage::Position
    // J at state_ (Stage::Position) and its factorization, for evaluate() and the next Newton steps.
    void factorJacobian();
    void evaluate(std::vector<LoadSample>& out); // at state_ realized to Stage::Position, after factorJacobian()
    std::vector<double> lengths() const; // at state_ (Stage::Position)

    UrdfMechanism urdf_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    SimTK::Force::Gravity gravity_;
    SimTK::Vec3 g_;
    std::vector<ActuatorMount> mounts_;
    std::vector<double> mid_;
    std::optional<BodyStation> payload_;
    SimTK::State state_;
    // J = dl/du at the last pose (stacked on P = d(perr)/du with constraints), factored: its least-norm solves J x = r (Newton) and J^T F = -f
    // (the loads). Between samples the pose moves by a few micrometres, so the last sample's J
    // serves the next one's Newton steps (a chord method), refreshed when they converge slowly.
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> jacobian_;
    bool factored_ = false;
    std::vector<LoadSample> loads_, previous_;
    SimTK::Vector qPrevious_; // the pose of the sample before the last (the start of the guess)
    SimTK::Vector qStep_; // scratch: the pose's change over the last sample
    double tPrevious_s_ = 0;
    bool started_ = false;
};

} // namespace hydrosim
