// SPDX-License-Identifier: Apache-2.0
#pragma once
// A joint's Coulomb friction, as URDF's <dynamics friction> gives its magnitude f_c (N*m on a
// revolute joint, N on a prismatic one), as a force on the joint's one mobility u:
//   tau = -f_c tanh(u / u_s),   u_s = kJointFrictionSpeed (rad/s or m/s)
// Regularized so that it is a smooth force, with no stick-slip events for the integrator; the price
// is a creep u = u_s atanh(|load| / f_c) under a load below f_c (0.55 mm/s at half of it), and
// zero friction at rest, as the static start assumes. No state.
#include <hydrosim/forces/SimbodyAbi.h>

namespace hydrosim {

constexpr double kJointFrictionSpeed = 1e-3; // u_s [rad/s or m/s]

class JointFriction : public SimTK::Force::Custom::Implementation {
public:
    JointFriction(const SimTK::MobilizedBody& body, double friction) : body_(body), friction_(friction) {}

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override;
    // Dissipative: it stores no energy.
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    const SimTK::MobilizedBody& body_;
    double friction_; // f_c [N*m or N]
};

} // namespace hydrosim
