// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/friction/NominalFriction.h>

#include <cmath>
#include <stdexcept>

namespace hydrosim {

NominalFriction::NominalFriction(const NominalFrictionParameters& p, double mass_kg) : p_(p), mass_kg_(mass_kg) {
    if (!(mass_kg > 0)) throw std::invalid_argument("NominalFriction: design mass must be > 0 kg");
}

namespace {

template <class T> T perMassOf(const NominalFrictionParameters& p, double mass_kg, const T& x2, const T& vd) {
    using std::atan2;
    return (p.viscous_Ns_per_m * x2 + p.coulomb_N * atan2(p.coulombShape_s_per_m * vd, T(1.0))) / mass_kg;
}

} // namespace

FrictionCompensation::Evaluation NominalFriction::evaluate(double x2, double vd, const Theta&) const {
    return {{}, perMassOf(p_, mass_kg_, x2, vd)};
}

DirectionalScalar NominalFriction::perMass(const FrictionArguments<DirectionalScalar>& a) const {
    return perMassOf(p_, mass_kg_, a.x2, a.vd);
}

// The viscous part is in the observer's linear model: the rest, at x^2 = 0.
double NominalFriction::observerInput(double vd, double) const { return perMassOf(p_, mass_kg_, 0.0, vd); }

} // namespace hydrosim
