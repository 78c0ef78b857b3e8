// SPDX-License-Identifier: Apache-2.0
#pragma once
// The tracking indexes (run/Metrics.h) declared once: each one's key as every file names it
// (summary.json's and compare.json's keys, sweep.csv's columns, what <expect>'s <index name=> may
// name), its label and unit as plots and tables show it, and how it is computed. Each key carries
// its unit (mm, V, or a bare fraction); run/Metrics.h's indexValues gives the values in this order.
#include <array>
#include <cstddef>
#include <iterator>
#include <string>

namespace hydrosim {

struct IndexEntry {
    const char* key;
    const char* label;
    const char* unit; // "" for a fraction
    const char* definition; // over the window of the last reference period
};

inline constexpr IndexEntry kIndexTable[] = {
    {"Me_mm", "Me", "mm", "max |e|"},
    {"mu_mm", "mu", "mm", "mean |e|, (1/T) int |e| dt"},
    {"sigma_mm", "sigma", "mm", "standard deviation of |e|, sqrt((1/T) int (|e| - mu)^2 dt)"},
    {"u_max_V", "u_max", "V", "peak |u| applied"},
    {"saturated_fraction", "saturated fraction", "", "fraction of the samples with the command saturated"},
};
inline constexpr std::size_t kIndexCount = std::size(kIndexTable);

constexpr std::array<const char*, kIndexCount> indexKeys() {
    std::array<const char*, kIndexCount> keys{};
    for (std::size_t i = 0; i < kIndexCount; ++i) keys[i] = kIndexTable[i].key;
    return keys;
}
inline constexpr std::array<const char*, kIndexCount> kIndexKeys = indexKeys();

// "Me (mm)", or the label alone for a fraction: an axis's or a column's title.
inline std::string indexAxisLabel(const IndexEntry& e) {
    return *e.unit ? std::string(e.label) + " (" + e.unit + ")" : std::string(e.label);
}

} // namespace hydrosim
