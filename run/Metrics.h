// SPDX-License-Identifier: Apache-2.0
#pragma once
// The paper's tracking indexes (its ref. [2]) over a window [t_end - T, t_end]:
//   Me = max |e|,  mu = (1/T) \int |e| dt,  sigma = sqrt((1/T) \int (|e| - mu)^2 dt)
// from the error at the controller's sample instants (trapezoid rule), plus the command's peak
// and the fraction of samples at saturation in the same window.
#include <hydrosim/input/IndexTable.h>

#include <array>
#include <vector>

namespace hydrosim {

struct ErrorSample {
    double t_s, error_m, command_V;
    bool saturated;
};

struct TrackingIndexes {
    double windowStart_s = 0, windowEnd_s = 0;
    double Me_m = 0, mu_m = 0, sigma_m = 0;
    double uMax_V = 0; // peak |u| applied in the window
    double saturatedFraction = 0; // of the window's samples
};

// The indexes in kIndexTable's order and units: Me, mu, sigma [mm], u_max [V], the saturated fraction.
// An entry added to kIndexTable needs its value here too: an array left short would fill it with 0.
static_assert(kIndexCount == 5, "indexValues gives five values, one per entry of input/IndexTable.h");
inline std::array<double, kIndexCount> indexValues(const TrackingIndexes& m) {
    return {m.Me_m * 1e3, m.mu_m * 1e3, m.sigma_m * 1e3, m.uMax_V, m.saturatedFraction};
}

// window_s: the reference period; samples must be in time order.
TrackingIndexes computeIndexes(const std::vector<ErrorSample>& samples, double window_s);

} // namespace hydrosim
