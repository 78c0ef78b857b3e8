// SPDX-License-Identifier: Apache-2.0
#pragma once
// The tracking indexes (run/Metrics.h) as every file names them, declared once: summary.json's and
// compare.json's keys, sweep.csv's columns, what <expect>'s <index name=> may name. Each key
// carries its unit (mm, V, or a bare fraction); run/Metrics.h's indexValues gives them in this order.
#include <cstddef>

namespace hydrosim {

inline constexpr const char* kIndexKeys[] = {"Me_mm", "mu_mm", "sigma_mm", "u_max_V", "saturated_fraction"};
inline constexpr std::size_t kIndexCount = sizeof(kIndexKeys) / sizeof(kIndexKeys[0]);

} // namespace hydrosim
