// SPDX-License-Identifier: Apache-2.0
#pragma once
// No friction compensation: F/M = 0, nothing to adapt, no state.
#include <hydrosim/control/friction/FrictionCompensation.h>

namespace hydrosim {

class NoFriction : public FrictionCompensation {
public:
    std::unique_ptr<FrictionCompensation> clone() const override { return std::make_unique<NoFriction>(*this); }
    bool adaptive() const override { return false; }
    Evaluation evaluate(double, double, const Theta&) const override { return {}; }
    DirectionalScalar perMass(const FrictionArguments<DirectionalScalar>&) const override;
};

} // namespace hydrosim
