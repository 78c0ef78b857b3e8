// SPDX-License-Identifier: Apache-2.0
#pragma once
// Sweep files (root <sweep>, docs/sweeps.md): a base scenario or the four-controller comparison
// of one trajectory, and parameters addressed by --set paths, each varied by a list, a grid or a
// distribution. Read with the strict ElementReader like every input file (InputError
// "FILE:LINE: <element> attribute 'x': expected ..., got ..."). The samples are generated here,
// up front, from the seed with hydrosim's own transforms of std::mt19937_64 output (no
// std::*_distribution, whose algorithms differ between standard libraries).
#include <hydrosim/input/Units.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace hydrosim {

enum class SweepDesign { Random, LatinHypercube, Grid };
enum class Variation { List, Grid, Uniform, LogUniform, Normal };

struct SweepParameter {
    std::string path; // as --set PATH=VALUE
    std::string where; // "FILE:LINE" of its <parameter>
    Variation variation = Variation::List;
    Dimension dimension = Dimension::Dimensionless; // inferred from the unit written
    double low = 0, high = 0; // uniform, log_uniform, grid; normal's optional truncation
    bool truncated = false; // normal with low= and high=
    double mean = 0, std = 0; // normal
    int gridCount = 0;
    std::vector<std::string> listTexts; // values= as written
    std::vector<double> listSi; // their SI values (NaN: not a quantity)
    bool isDistribution() const {
        return variation == Variation::Uniform || variation == Variation::LogUniform || variation == Variation::Normal;
    }
};

struct SweepSpec {
    std::string file, name, where; // where: "FILE:LINE" of <sweep>
    SweepDesign design = SweepDesign::Random;
    std::uint64_t seed = 1;
    int samples = 0;
    bool compare = false;
    std::string trajectory, scenariosDir; // <compare>, scenariosDir resolved against the file's folder
    std::string mechanism; // <compare mechanism=>: a mechanism's four files instead
    std::string scenarioFile; // <scenario>, resolved likewise
    std::string sourceWhere; // "FILE:LINE" of <compare> or <scenario>
    std::vector<SweepParameter> parameters;
};

// One sample: per parameter, the override text applied with --set and its SI value (NaN for a
// list value that is not a quantity).
struct SweepSample {
    std::vector<std::string> texts;
    std::vector<double> si;
};

SweepSpec loadSweep(const std::string& file);
SweepSpec parseSweep(const std::string& xmlText, const std::string& fileNameForMessages);

// The documented transforms (docs/sweeps.md):
//   unitUniform: ((g() >> 11) + 0.5) / 2^53, in (0, 1), from one 64-bit draw;
//   uniformIndex(g, n): g() % n (one draw);
//   inverseNormalCdf: Acklam's rational approximation refined by one Halley step with erfc.
double unitUniform(std::mt19937_64& g);
std::uint64_t uniformIndex(std::mt19937_64& g, std::uint64_t n);
double inverseNormalCdf(double u);
// The value of a distribution or list parameter at probability u in (0, 1).
double valueAt(const SweepParameter& p, double u, std::size_t* listIndex = nullptr);
// The override text of an SI value of dimension d: "%.17g UNIT" (SI unit; bare if dimensionless).
std::string overrideText(double si, Dimension d);

std::vector<SweepSample> generateSamples(const SweepSpec& spec);
const char* toString(SweepDesign d);

} // namespace hydrosim
