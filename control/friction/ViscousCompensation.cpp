// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/friction/ViscousCompensation.h>

namespace hydrosim {

FrictionCompensation::Evaluation ViscousCompensation::evaluate(double x2, double vd, const Theta& theta) const {
    const double v = p_.velocity == FrictionVelocity::Reference ? vd : x2;
    Evaluation e;
    e.phi = {0.0, 0.0, v};
    e.perMass = theta[0] * e.phi[0] + theta[1] * e.phi[1] + theta[2] * e.phi[2];
    return e;
}

DirectionalScalar ViscousCompensation::perMass(const FrictionArguments<DirectionalScalar>& a) const {
    return a.theta3 * (p_.velocity == FrictionVelocity::Reference ? a.vd : a.x2);
}

} // namespace hydrosim
