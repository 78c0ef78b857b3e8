// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/Metrics.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrosim {

TrackingIndexes computeIndexes(const std::vector<ErrorSample>& s, double window) {
    if (s.size() < 2) throw std::invalid_argument("computeIndexes: fewer than two samples");
    TrackingIndexes r;
    r.windowEnd_s = s.back().t_s;
    r.windowStart_s = r.windowEnd_s - window;
    // First sample inside the window; the indexes need at least one interval of it.
    const auto first = std::lower_bound(s.begin(), s.end(), r.windowStart_s - 1e-12,
                                        [](const ErrorSample& a, double t) { return a.t_s < t; });
    const std::size_t i0 = std::min<std::size_t>(first - s.begin(), s.size() - 2);
    r.windowStart_s = s[i0].t_s;
    const double T = r.windowEnd_s - r.windowStart_s;

    double integral = 0, count = 0, saturated = 0;
    for (std::size_t i = i0; i < s.size(); ++i) {
        const double a = std::abs(s[i].error_m);
        r.Me_m = std::max(r.Me_m, a);
        r.uMax_V = std::max(r.uMax_V, std::abs(s[i].command_V));
        saturated += s[i].saturated ? 1 : 0;
        count += 1;
        if (i > i0) integral += 0.5 * (a + std::abs(s[i - 1].error_m)) * (s[i].t_s - s[i - 1].t_s);
    }
    r.mu_m = integral / T;
    double var = 0;
    for (std::size_t i = i0 + 1; i < s.size(); ++i) {
        const double d0 = std::abs(s[i - 1].error_m) - r.mu_m, d1 = std::abs(s[i].error_m) - r.mu_m;
        var += 0.5 * (d0 * d0 + d1 * d1) * (s[i].t_s - s[i - 1].t_s);
    }
    r.sigma_m = std::sqrt(var / T);
    r.saturatedFraction = saturated / count;
    return r;
}

} // namespace hydrosim
