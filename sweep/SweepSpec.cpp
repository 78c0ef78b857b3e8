// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/sweep/SweepSpec.h>

#include <hydrosim/input/ScenarioElements.h> // isPlainName
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <set>

namespace hydrosim {

namespace fs = std::filesystem;

namespace {

constexpr Dimension kLastDimension = Dimension::Angle;

// The first dimension whose units text is written in (a bare number: dimensionless, i.e. SI).
bool inferQuantity(const std::string& text, Dimension& d, double& si) {
    for (int k = 0; k <= int(kLastDimension); ++k) {
        try {
            si = parseQuantity(text, Dimension(k));
            d = Dimension(k);
            return true;
        } catch (const QuantityError&) {}
    }
    return false;
}

double quantityOf(const Field& f, const std::string& text, Dimension& d) {
    double si = 0;
    if (!inferQuantity(text, d, si))
        fail(f, "a finite number, with or without one of hydrosim's units (docs/scenario-files.md \"Units\")");
    return si;
}

void sameDimension(const Field& f, Dimension d, const Field& other, Dimension want) {
    if (d != want) failContradiction(f, {other}, dimensionNoun(want) + ", as " + other.name() + " is");
}

// low= and high=, low < high, of the dimension of `like` (already read into p.dimension) or, without
// it, of low's own.
void readBounds(SweepParameter& p, const Field& fLow, const std::string& low, const Field& fHigh,
                const std::string& high, const Field* like) {
    Dimension d;
    p.low = quantityOf(fLow, low, d);
    if (like) sameDimension(fLow, d, *like, p.dimension);
    else p.dimension = d;
    p.high = quantityOf(fHigh, high, d);
    sameDimension(fHigh, d, like ? *like : fLow, p.dimension);
    if (!(p.low < p.high)) failContradiction(fHigh, {fLow}, "more than low=");
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        items.push_back(trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return items;
}

bool isNumberToken(const std::string& t) {
    char* end = nullptr;
    std::strtod(t.c_str(), &end);
    return !t.empty() && end == t.c_str() + t.size();
}

// "LOW HIGH COUNT": quantities start at number tokens, the count is the last token.
bool splitGrid(const std::string& text, std::string& low, std::string& high, std::string& count) {
    std::vector<std::string> tokens;
    for (std::size_t i = 0; i < text.size();) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        std::size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        if (j > i) tokens.push_back(text.substr(i, j - i));
        i = j;
    }
    if (tokens.size() < 3 || !isNumberToken(tokens.back())) return false;
    count = tokens.back();
    tokens.pop_back();
    std::vector<std::string> groups;
    for (const std::string& t : tokens) {
        if (isNumberToken(t)) groups.push_back(t);
        else if (groups.empty()) return false;
        else groups.back() += " " + t;
    }
    if (groups.size() != 2) return false;
    low = groups[0];
    high = groups[1];
    return true;
}

// Exactly one of distribution=, values= and grid= says how the parameter varies.
void requireOneWay(const Field& dist, const Field& fValues, const Field& fGrid) {
    const int ways = int(dist.present) + int(fValues.present) + int(fGrid.present);
    if (ways != 1) {
        std::vector<Field> others;
        for (const Field* f : {&dist, &fValues, &fGrid})
            if (f->present) others.push_back(*f);
        if (others.empty()) fail(dist, "one of distribution=, values= or grid= (how the parameter varies)");
        failContradiction(others.back(), {others.front()}, "only one of distribution=, values= and grid=");
    }
}

// Any of fields given: refused, as `because` leaves it no meaning.
void refuseAll(std::initializer_list<const Field*> fields, const Field& because) {
    for (const Field* f : fields)
        if (f->present) failContradiction(*f, {because}, "absent (it has no meaning here)");
}

// values="A, B, C": each item's text, and its SI value where it reads as a quantity (NaN if not).
void readList(SweepParameter& p, const Field& fValues, const std::string& values) {
    p.variation = Variation::List;
    for (const std::string& item : splitList(values)) {
        if (item.empty()) fail(fValues, "a comma-separated list of values, none empty");
        Dimension d;
        double si = NAN;
        if (!inferQuantity(item, d, si)) si = NAN;
        p.listTexts.push_back(item);
        p.listSi.push_back(si);
    }
}

// grid="LOW HIGH COUNT".
void readGrid(SweepParameter& p, const Field& fGrid, const std::string& grid) {
    p.variation = Variation::Grid;
    std::string lo, hi, count;
    if (!splitGrid(grid, lo, hi, count)) fail(fGrid, "\"LOW HIGH COUNT\", e.g. \"210 N 390 N 5\"");
    Dimension dl, dh;
    p.low = quantityOf(fGrid, lo, dl);
    p.high = quantityOf(fGrid, hi, dh);
    if (dl != dh) fail(fGrid, "LOW and HIGH of one dimension");
    p.dimension = dl;
    long long n = 0;
    try {
        n = parseInteger(count);
    } catch (const std::exception&) {
        n = 0;
    }
    if (n < 2) fail(fGrid, "a COUNT of at least 2 grid points");
    if (n > 100000) fail(fGrid, "a COUNT of at most 100000 grid points (a sweep has at most 1000000 samples)");
    if (!(p.low < p.high)) fail(fGrid, "LOW < HIGH");
    p.gridCount = int(n);
}

// distribution="normal": mean= and std=, and low= with high= for a truncated normal.
void readNormal(SweepParameter& p, const Field& fMean, const std::string& mean, const Field& fStd,
                const std::string& stdText, const Field& fLow, const std::string& low, const Field& fHigh,
                const std::string& high) {
    if (!fMean.present) fail(fMean, "the normal distribution's mean (required)");
    if (!fStd.present) fail(fStd, "the normal distribution's standard deviation (required)");
    p.mean = quantityOf(fMean, mean, p.dimension);
    Dimension d;
    p.std = quantityOf(fStd, stdText, d);
    sameDimension(fStd, d, fMean, p.dimension);
    if (!(p.std > 0)) fail(fStd, "a standard deviation > 0");
    if (fLow.present != fHigh.present)
        fail(fLow.present ? fHigh : fLow, "both low= and high= (a truncated normal) or neither");
    if (fLow.present) {
        p.truncated = true;
        readBounds(p, fLow, low, fHigh, high, &fMean);
    }
}

SweepParameter readParameter(ElementReader& r) {
    SweepParameter p;
    p.where = r.where();
    const Field path = r.text("path", p.path);
    if (!path.present || trim(p.path).empty()) fail(path, "a --set path such as plant.friction.fs (required)");
    int kind = -1;
    const Field dist = r.choiceIndex("distribution", {"uniform", "log_uniform", "normal"}, kind, false);
    std::string values, grid, low, high, mean, stdText;
    const Field fValues = r.text("values", values);
    const Field fGrid = r.text("grid", grid);
    const Field fLow = r.text("low", low);
    const Field fHigh = r.text("high", high);
    const Field fMean = r.text("mean", mean);
    const Field fStd = r.text("std", stdText);
    requireOneWay(dist, fValues, fGrid);
    if (fValues.present) {
        refuseAll({&fLow, &fHigh, &fMean, &fStd}, fValues);
        readList(p, fValues, values);
        return p;
    }
    if (fGrid.present) {
        refuseAll({&fLow, &fHigh, &fMean, &fStd}, fGrid);
        readGrid(p, fGrid, grid);
        return p;
    }
    p.variation = kind == 0 ? Variation::Uniform : kind == 1 ? Variation::LogUniform : Variation::Normal;
    if (p.variation == Variation::Normal) {
        readNormal(p, fMean, mean, fStd, stdText, fLow, low, fHigh, high);
        return p;
    }
    refuseAll({&fMean, &fStd}, dist);
    if (!fLow.present) fail(fLow, "the distribution's lower bound (required)");
    if (!fHigh.present) fail(fHigh, "the distribution's upper bound (required)");
    readBounds(p, fLow, low, fHigh, high, nullptr);
    if (p.variation == Variation::LogUniform && !(p.low > 0)) fail(fLow, "a lower bound > 0 (log_uniform)");
    return p;
}

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

} // namespace

const char* toString(SweepDesign d) {
    switch (d) {
        case SweepDesign::Random: return "random";
        case SweepDesign::LatinHypercube: return "latin_hypercube";
        case SweepDesign::Grid: return "grid";
    }
    return "?";
}

SweepSpec loadSweep(const std::string& file) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the sweep file: " + why);
    return parseSweep(text, file);
}

SweepSpec parseSweep(const std::string& xmlText, const std::string& file) {
    XmlOrigin origin(file);
    tinyxml2::XMLDocument dom;
    parseXml(dom, xmlText, origin);
    const tinyxml2::XMLElement* root = dom.RootElement();
    if (std::string(root->Name()) != "sweep")
        throw InputError(origin.at(root->GetLineNum()) + ": expected the root element <sweep>, got <" + root->Name() +
                         ">");
    SweepSpec s;
    s.file = file;
    const fs::path base = fs::path(file).parent_path();
    ElementReader r(*root, origin);
    s.where = r.where();
    const Field name = r.text("name", s.name);
    if (!name.present || trim(s.name).empty()) fail(name, "the sweep's name (required)");
    // Its default folder is out/sweep_<name>, kept between runs: a name must not lead out of out/.
    if (!isPlainName(s.name))
        fail(name,
             "a plain name (letters, digits, '_', '-', '.', '+', at most 100, not starting with '.'), "
             "since it names the folder out/sweep_<name>");
    const Field samples = r.integer("samples", s.samples, 1, 1000000);
    const Field seed = r.integer("seed", s.seed, 0, 9223372036854775807LL);
    r.choice("design",
             {{"random", SweepDesign::Random},
              {"latin_hypercube", SweepDesign::LatinHypercube},
              {"grid", SweepDesign::Grid}},
             s.design);
    const bool hasCompare = r.child("compare", [&](ElementReader& c) {
        s.compare = true;
        s.sourceWhere = c.where();
        // mechanism="excavator": scenarios/<excavator>_{ofalugre,ofac,esoc,pi}.xml (`compare excavator`).
        const Field mechanism = c.text("mechanism", s.mechanism);
        if (mechanism.present) {
            if (trim(s.mechanism).empty())
                fail(mechanism, "the name of a mechanism whose four files are in scenarios=");
            if (c.element().Attribute("trajectory"))
                c.failHere("<compare> with both trajectory= and mechanism=: expected one of them");
        } else {
            int t = -1;
            c.choiceIndex("trajectory", {"normal", "slow"}, t, true);
            s.trajectory = t == 0 ? "normal" : "slow";
        }
        std::string dir = ".";
        c.text("scenarios", dir);
        s.scenariosDir = (base / dir).lexically_normal().string();
    });
    const bool hasScenario = r.child("scenario", [&](ElementReader& c) {
        s.sourceWhere = c.where();
        const Field f = c.text("file", s.scenarioFile);
        if (!f.present || s.scenarioFile.empty()) fail(f, "a scenario file (required)");
        s.scenarioFile = (base / s.scenarioFile).lexically_normal().string();
        if (hasCompare) c.failHere("<scenario> and <compare> in one sweep: expected one of them");
    });
    if (!hasCompare && !hasScenario) r.failHere("<sweep>: expected a <compare> or a <scenario> child (what to run)");
    std::set<std::string> paths;
    r.children("parameter", [&](ElementReader& c) {
        SweepParameter p = readParameter(c);
        if (!paths.insert(p.path).second) c.failHere("<parameter> path '" + p.path + "' is given twice");
        s.parameters.push_back(std::move(p));
    });
    r.finish();
    if (s.parameters.empty()) r.failHere("<sweep>: expected at least one <parameter>");
    if (s.design == SweepDesign::Grid) {
        long long product = 1;
        for (const SweepParameter& p : s.parameters) {
            if (p.isDistribution())
                throw InputError(p.where + ": <parameter> path '" + p.path +
                                 "': a distribution in design=\"grid\"; expected values= or grid=");
            product *= p.variation == Variation::Grid ? p.gridCount : (long long)p.listTexts.size();
            if (product > 1000000) fail(samples, "a grid of at most 1000000 samples");
        }
        if (samples.present && s.samples != product)
            fail(samples, "absent or the grid's number of samples, " + std::to_string(product));
        s.samples = int(product);
    } else {
        for (const SweepParameter& p : s.parameters)
            if (p.variation == Variation::Grid)
                throw InputError(p.where + ": <parameter> path '" + p.path + "': grid= needs design=\"grid\"");
        if (!samples.present) fail(samples, "the number of samples (required unless design=\"grid\")");
    }
    (void)seed;
    return s;
}

double unitUniform(std::mt19937_64& g) { return (double(g() >> 11) + 0.5) * 0x1.0p-53; }

std::uint64_t uniformIndex(std::mt19937_64& g, std::uint64_t n) { return g() % n; }

double inverseNormalCdf(double u) {
    // P. J. Acklam's algorithm (relative error 1.15e-9), then one Halley step.
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double pLow = 0.02425;
    double x;
    if (u < pLow) {
        const double q = std::sqrt(-2 * std::log(u));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (u <= 1 - pLow) {
        const double q = u - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    } else {
        const double q = std::sqrt(-2 * std::log(1 - u));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    const double e = normalCdf(x) - u;
    const double step = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
    return x - step / (1 + x * step / 2);
}

double valueAt(const SweepParameter& p, double u, std::size_t* listIndex) {
    switch (p.variation) {
        case Variation::Uniform: return p.low + u * (p.high - p.low);
        case Variation::LogUniform: return std::exp(std::log(p.low) + u * (std::log(p.high) - std::log(p.low)));
        case Variation::Normal: {
            if (p.truncated) {
                const double a = normalCdf((p.low - p.mean) / p.std), b = normalCdf((p.high - p.mean) / p.std);
                u = a + u * (b - a);
            }
            return p.mean + p.std * inverseNormalCdf(u);
        }
        case Variation::List:
        case Variation::Grid: break;
    }
    const std::size_t n = p.variation == Variation::List ? p.listTexts.size() : std::size_t(p.gridCount);
    const std::size_t k = std::min(n - 1, std::size_t(u * double(n)));
    if (listIndex) *listIndex = k;
    return p.variation == Variation::List ? p.listSi[k] : p.low + double(k) * (p.high - p.low) / double(n - 1);
}

std::string overrideText(double si, Dimension d) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", si);
    const std::string unit = siUnit(d);
    return unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

std::vector<SweepSample> generateSamples(const SweepSpec& s) {
    const std::size_t n = std::size_t(s.samples), P = s.parameters.size();
    std::vector<SweepSample> out(n, SweepSample{std::vector<std::string>(P), std::vector<double>(P, NAN)});
    auto set = [&](std::size_t i, std::size_t k, double u) {
        const SweepParameter& p = s.parameters[k];
        std::size_t index = 0;
        const double v = valueAt(p, u, &index);
        out[i].si[k] = v;
        out[i].texts[k] = p.variation == Variation::List ? p.listTexts[index] : overrideText(v, p.dimension);
    };
    if (s.design == SweepDesign::Grid) {
        // The Cartesian product, the first parameter varying slowest.
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t rest = i;
            for (std::size_t k = P; k-- > 0;) {
                const SweepParameter& p = s.parameters[k];
                const std::size_t m = p.variation == Variation::List ? p.listTexts.size() : std::size_t(p.gridCount);
                set(i, k, (double(rest % m) + 0.5) / double(m));
                rest /= m;
            }
        }
        return out;
    }
    std::mt19937_64 g(s.seed);
    if (s.design == SweepDesign::Random) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = 0; k < P; ++k) set(i, k, unitUniform(g));
        return out;
    }
    // Latin hypercube: per parameter in file order, a permutation of the N bins (Fisher-Yates,
    // j = uniformIndex(g, m + 1) for m = N-1 .. 1), then sample i's u = (bin[i] + unitUniform(g)) / N.
    for (std::size_t k = 0; k < P; ++k) {
        std::vector<std::size_t> bin(n);
        std::iota(bin.begin(), bin.end(), std::size_t(0));
        for (std::size_t m = n; m-- > 1;) std::swap(bin[m], bin[std::size_t(uniformIndex(g, m + 1))]);
        for (std::size_t i = 0; i < n; ++i) set(i, k, (double(bin[i]) + unitUniform(g)) / double(n));
    }
    return out;
}

} // namespace hydrosim
