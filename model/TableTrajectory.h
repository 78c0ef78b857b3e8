// SPDX-License-Identifier: Apache-2.0
#pragma once
// A reference x1d(t) [m] from a table of points (t_i, x_i): the quintic spline through them
// (Simbody's SplineFitter with no smoothing, so it interpolates every point), whose value and
// first three derivatives are continuous, as the adaptive controllers need x1d'''. Before the
// first and after the last point the reference holds that point's value with zero derivatives
// (a spline's extrapolation would run away).
#include <hydrosim/model/ReferenceTrajectory.h>

#include <vector>

namespace hydrosim {

class TableTrajectory : public ReferenceTrajectory {
public:
    // times_s strictly increasing, at least 6 points; throws std::invalid_argument otherwise.
    TableTrajectory(const std::vector<double>& times_s, const std::vector<double>& values_m);
    ReferenceSample sample(double t_s) const override;

private:
    SimTK::Spline spline_;
    double t0_, t1_, x0_, x1_;
};

} // namespace hydrosim
