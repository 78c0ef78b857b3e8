// SPDX-License-Identifier: Apache-2.0
#pragma once
// How a mechanism's actuators move with it: each actuator's length rate per mobility (J = dl/du,
// from Simbody's station Jacobians), and the mass each one alone sees, (J_i M^-1 J_i^T)^-1: the
// inertia a cylinder pushes against along its line at a pose, which the model-based controllers'
// design models take as their load mass (docs/design/mechanisms.md "Mounting", issue "Controllers per actuator").
#include <hydrosim/forces/SimbodyAbi.h>

#include <Eigen/Core>

#include <vector>

namespace hydrosim {

// A point fixed on a body, in the body's frame [m].
struct BodyStation {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 point;
};

struct ActuatorMount {
    BodyStation barrel, rod; // the force extends the distance rod - barrel
};

// J (mounts x nu) at s (realized to Stage::Position): row i is d l_i / d u [m per unit of each
// mobility: m/rad or m/m]. std::invalid_argument for an actuator of zero length.
Eigen::MatrixXd actuatorLengthJacobian(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                                       const std::vector<ActuatorMount>& mounts);

// G (constraint equations x nu) at s (Stage::Position): the constraints' velocity Jacobian, G u = 0
// for every motion they allow (Simbody's calcG); no rows without constraints.
Eigen::MatrixXd constraintJacobian(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s);

// (J_i M^-1 J_i^T)^-1 [kg] per mount at s (Stage::Position): the mass the actuator's force
// accelerates along its line, the others held by nothing. Infinite for an actuator whose line
// the mechanism cannot move along. Through the system's constraints where it has any (a <mimic>,
// a loop closure): J_i P J_i^T with P the constrained mobility.
// With a point mass added at a station (a payload the model does not carry): M + m Jp^T Jp.
struct PointMass {
    BodyStation at;
    double mass_kg = 0;
};
std::vector<double> effectiveActuatorMasses(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                                            const std::vector<ActuatorMount>& mounts, const PointMass* added = nullptr);

} // namespace hydrosim
