// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the sweep layer's files share and nothing outside it includes (not installed): the sweep
// folder's files read and written whole, a folder loaded, and its plots.
#include <hydrosim/input/IndexTable.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hydrosim::sweep_internal {

using Json = nlohmann::ordered_json;

// Written whole or not at all: into a temporary file, then renamed.
void replaceFile(const std::filesystem::path& path, const std::string& content);
bool readJson(const std::filesystem::path& path, Json& j);
std::filesystem::path sampleFile(const std::filesystem::path& dir, std::size_t i);
std::string number(double v);

struct Loaded {
    Json plan;
    std::vector<std::string> controllers, paths;
    std::size_t samples = 0;
    std::map<std::size_t, Json> results;
};

// Per controller, its finished runs' values of index k.
std::vector<std::vector<double>> indexValues(const Loaded& l, const char* k);
// theta_hat at the end against the plant's theta, per component: pairs (true, end) of the
// controller's finished runs.
std::array<std::vector<std::pair<double, double>>, 3> thetaPairs(const Loaded& l, std::size_t c);

// The plots of a loaded folder drawn into dir (PlotError if gnuplot fails): the PNGs' names.
std::vector<std::string> drawSweepPlots(const std::filesystem::path& dir, const Loaded& l);

} // namespace hydrosim::sweep_internal
