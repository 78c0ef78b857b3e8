// SPDX-License-Identifier: Apache-2.0
#pragma once
// Discontinuous projection (paper Eq. 11-14): the rate of an estimate on a bound is set to zero
// when it points outward, so the estimate stays in [lo, hi] (property P1) and, for any rate, the
// projected rate loses no learning (property P2: err (Proj(tau) - tau) <= 0 for err = est - true
// with true in [lo, hi]). For the discrete-time update the step is clipped to the bounds.
#include <algorithm>

namespace hydrosim {

inline double projectRate(double estimate, double rate, double lo, double hi) {
    if (estimate >= hi && rate > 0) return 0.0;
    if (estimate <= lo && rate < 0) return 0.0;
    return rate;
}

inline double projectedStep(double estimate, double rate, double dt, double lo, double hi) {
    return std::clamp(estimate + projectRate(estimate, rate, lo, hi) * dt, lo, hi);
}

} // namespace hydrosim
