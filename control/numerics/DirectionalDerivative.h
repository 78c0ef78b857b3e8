// SPDX-License-Identifier: Apache-2.0
#pragma once
// Forward-mode automatic differentiation along one direction (Eigen's AutoDiff module): a scalar
// carries its value and its rate along the direction, so evaluating a control law once on such
// scalars gives the law's value and its time derivative along the state's motion, with no partial
// derivative written by hand. The controllers use it for the computable part of alpha2'.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace hydrosim {

using DirectionalScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

// An argument at value, moving at rate along the direction.
inline DirectionalScalar seeded(double value, double rate) {
    return DirectionalScalar(value, Eigen::Matrix<double, 1, 1>::Constant(rate));
}

inline double rateOf(const DirectionalScalar& x) { return x.derivatives()(0); }

} // namespace hydrosim
