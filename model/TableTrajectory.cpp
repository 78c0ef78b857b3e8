// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/model/TableTrajectory.h>

#include <stdexcept>
#include <string>

namespace hydrosim {

namespace {

SimTK::Spline fit(const std::vector<double>& t, const std::vector<double>& x) {
    if (t.size() != x.size() || t.size() < 6)
        throw std::invalid_argument("TableTrajectory: needs at least 6 points with one value each, got " +
                                    std::to_string(t.size()) + " times and " + std::to_string(x.size()) + " values");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1])) throw std::invalid_argument("TableTrajectory: times must increase strictly");
    SimTK::Vector tv(int(t.size())), xv(int(x.size()));
    for (std::size_t i = 0; i < t.size(); ++i) {
        tv[int(i)] = t[i];
        xv[int(i)] = x[i];
    }
    return SimTK::SplineFitter<SimTK::Real>::fitForSmoothingParameter(5, tv, xv, 0.0).getSpline();
}

} // namespace

TableTrajectory::TableTrajectory(const std::vector<double>& times_s, const std::vector<double>& values_m)
    : spline_(fit(times_s, values_m)), t0_(times_s.front()), t1_(times_s.back()), x0_(values_m.front()),
      x1_(values_m.back()) {}

ReferenceSample TableTrajectory::sample(double t) const {
    ReferenceSample r;
    if (t <= t0_ || t >= t1_) {
        r.x_m = t <= t0_ ? x0_ : x1_;
        return r;
    }
    r.x_m = spline_.calcValue(t);
    r.v_m_per_s = spline_.calcDerivative(1, t);
    r.a_m_per_s2 = spline_.calcDerivative(2, t);
    r.j_m_per_s3 = spline_.calcDerivative(3, t);
    return r;
}

} // namespace hydrosim
