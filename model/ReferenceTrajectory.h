// SPDX-License-Identifier: Apache-2.0
#pragma once
// A reference trajectory x1d(t) [m] for a controller: a SimTK::Function of time that also gives
// its first three time derivatives in one call (the adaptive controllers need x1d'''), so the
// event handler asks one interface instead of probing the function's type.
#include <hydrosim/control/Controller.h>
#include <hydrosim/forces/SimbodyAbi.h>

#include <memory>

namespace hydrosim {

class ReferenceTrajectory : public SimTK::Function {
public:
    // x1d and its derivatives 1..3 at t [s].
    virtual ReferenceSample sample(double t_s) const = 0;

    // SimTK::Function in terms of sample(), so a trajectory can be used wherever Simbody takes one.
    double calcValue(const SimTK::Vector& x) const override { return sample(x[0]).x_m; }
    double calcDerivative(const SimTK::Array_<int>& derivComponents, const SimTK::Vector& x) const override;
    int getArgumentSize() const override { return 1; }
    int getMaxDerivativeOrder() const override { return 3; }
};

// Any one-argument SimTK::Function of time (Function::Constant, Function::Sinusoid, a Spline, ...)
// as a reference; derivatives beyond the function's own maximum order are zero.
class FunctionReference : public ReferenceTrajectory {
public:
    explicit FunctionReference(std::shared_ptr<const SimTK::Function> f);
    ReferenceSample sample(double t_s) const override;

private:
    std::shared_ptr<const SimTK::Function> f_;
};

} // namespace hydrosim
