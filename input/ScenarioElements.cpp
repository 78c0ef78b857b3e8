// SPDX-License-Identifier: Apache-2.0
// The scenario elements input/ScenarioElements.h declares that are neither the plant's
// (input/PlantReader.cpp) nor the controller's (input/ControllerReader.cpp): the document, the name,
// the reference trajectory, sensor, simulation and <expect>, and the run's sampling checked.
#include <hydrosim/input/ScenarioElements.h>

#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hydrosim {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

namespace {

using D = Dimension;

} // namespace

std::unique_ptr<XmlDocument> parseXmlDocument(const std::string& text, const std::string& fileName,
                                              const char* rootName) {
    auto doc = std::make_unique<XmlDocument>(fileName);
    parseXml(doc->dom, text, doc->origin);
    const XMLElement& root = doc->root();
    if (std::strcmp(root.Name(), rootName) != 0)
        throw InputError(doc->origin.at(root.GetLineNum()) + ": expected the root element <" + rootName + ">, got <" +
                         root.Name() + ">");
    // tinyxml2 accepts several top-level elements; a second one is most likely a misplaced child.
    if (const XMLElement* extra = root.NextSiblingElement())
        throw InputError(doc->origin.at(extra->GetLineNum()) + ": unexpected element <" + extra->Name() +
                         "> after the root element <" + rootName + ">");
    return doc;
}

std::string readScenarioName(ElementReader& r) {
    std::string value = fs::path(r.origin().fileName()).stem().string();
    const Field name = r.text("name", value);
    // The name becomes a folder (out/<name>) and a plot title: a plain file name, so that it can
    // neither leave out/ ("..", "a/b") nor carry anything a shell or gnuplot would read.
    const std::string plainName = "a plain name: letters, digits and . _ + - only, at most 100, not starting with '.'";
    if (!isPlainName(value)) {
        if (name.present) fail(name, plainName);
        r.failHere("<scenario> has no name and its file name '" + value + "' is not " + plainName +
                   ": give <scenario name=\"...\">");
    }
    return value;
}

bool isPlainName(const std::string& name) {
    return !name.empty() && name.size() <= 100 && name[0] != '.' && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
               c == '+' || c == '-';
    });
}

std::string resolveBeside(const std::string& referringFile, const std::string& file) {
    const fs::path p(file), dir = fs::path(referringFile).parent_path();
    return p.is_absolute() || dir.empty() ? file : (dir / p).lexically_normal().string();
}

namespace {

// ---- trajectory -----------------------------------------------------------------------------

// A reference table: CSV rows "t,x" in s and m (a first line that is not numbers is a header),
// at least 6 (a quintic spline's points), times strictly increasing from t >= 0. Errors name the
// table file and line, after the attribute that names it.
void readTrajectoryTable(const Field& f, const std::string& path, TrajectorySpec& t, D value) {
    std::string text, why;
    if (!readInputFile(path, text, why)) fail(f, "a readable CSV file (" + path + ": " + why + ")");
    t.tableFile = path;
    t.tableTimes_s.clear();
    t.tableValues_m.clear();
    auto bad = [&](std::size_t line, const std::string& what) {
        fail(f, "a table of t [s], x [" + std::string(siUnit(value)) + "] rows (" + path + ":" + std::to_string(line) +
                    ": " + what + ")");
    };
    constexpr std::size_t kMaxRows = 1000000;
    std::size_t lineNo = 0;
    for (std::size_t begin = 0; begin < text.size();) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        std::string line = trim(text.substr(begin, end - begin));
        begin = end + 1;
        ++lineNo;
        if (line.empty()) continue;
        const std::size_t comma = line.find(',');
        if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos) {
            if (lineNo == 1 && t.tableTimes_s.empty()) continue; // a header
            bad(lineNo, "expected two comma-separated numbers, got " + shownText(line));
        }
        double tt = 0, x = 0;
        try {
            tt = parseQuantity(line.substr(0, comma), D::Time);
            x = parseQuantity(line.substr(comma + 1), value);
        } catch (const QuantityError& q) {
            if (lineNo == 1 && t.tableTimes_s.empty()) continue; // a header such as "t,x"
            bad(lineNo, std::string("expected ") + q.what() + ", got " + shownText(line));
        }
        if (tt < 0) bad(lineNo, "a time must not be negative");
        if (!t.tableTimes_s.empty() && !(tt > t.tableTimes_s.back())) bad(lineNo, "times must increase strictly");
        if (t.tableTimes_s.size() == kMaxRows) bad(lineNo, "more than " + std::to_string(kMaxRows) + " rows");
        t.tableTimes_s.push_back(tt);
        t.tableValues_m.push_back(x);
    }
    if (t.tableTimes_s.size() < 6)
        fail(f, "a table of at least 6 rows, for its quintic spline (" + path + " has " +
                    std::to_string(t.tableTimes_s.size()) + ")");
}

} // namespace

TrajectoryFields readTrajectory(ElementReader& e, TrajectorySpec& t, D value) {
    TrajectoryFields f;
    f.type = e.choice("type",
                      {{toString(TrajectoryType::AtanSine), TrajectoryType::AtanSine},
                       {toString(TrajectoryType::Constant), TrajectoryType::Constant},
                       {toString(TrajectoryType::Sine), TrajectoryType::Sine},
                       {toString(TrajectoryType::Table), TrajectoryType::Table}},
                      t.type, /*required=*/true);
    // The shape attributes are read for every type, and ignored by those they do not shape,
    // so that --set trajectory.type=... can switch a file's type; a table's file is not.
    f.amplitude = e.quantity("amplitude", value, t.amplitude_m);
    f.frequency = e.quantity("frequency", D::AngularFrequency, t.frequency_rad_per_s, Range::positive());
    e.quantity("ramp_time_constant", D::Time, t.rampTimeConstant_s, Range::positive());
    e.quantity("phase", D::Angle, t.phase_rad, Range::between(-2 * M_PI, true, 2 * M_PI, true));
    std::string file;
    const Field fileField = e.text("file", file);
    if (t.type == TrajectoryType::Table) {
        if (!fileField.present)
            fail(fileField, "a CSV file of t [s], x [" + std::string(siUnit(value)) + "] rows for <" +
                                e.element().Name() + " type=\"table\">");
        readTrajectoryTable(fileField, resolveBeside(e.origin().fileName(), file), t, value);
        f.amplitude = fileField;
    } else if (fileField.present) {
        fail(fileField, "no file: only <" + std::string(e.element().Name()) + " type=\"table\"> reads one");
    }
    return f;
}

Field readSensor(ElementReader& e, SensorParameters& s) {
    e.quantity("quantization", D::Length, s.quantization_m, Range::nonNegative());
    e.quantity("noise_std", D::Length, s.noiseStd_m, Range::nonNegative());
    return e.integer("delay_samples", s.delaySamples, 0, INT_MAX);
}

SimulationFields readSimulation(ElementReader& e, SimulationSpec& m) {
    using I = IntegratorType;
    SimulationFields f;
    f.duration = e.quantity("duration", D::Time, m.duration_s, Range::positive());
    f.integrator = e.choice("integrator",
                            {{toString(I::RungeKuttaMerson), I::RungeKuttaMerson},
                             {toString(I::RungeKutta3), I::RungeKutta3},
                             {toString(I::RungeKutta2), I::RungeKutta2},
                             {toString(I::CPodes), I::CPodes},
                             {toString(I::Verlet), I::Verlet}},
                            m.integrator);
    // Below 1e-14 no integrator can meet the accuracy in double precision (CPodes then prints
    // its own complaints on stderr, rk3 shrinks its step to nothing).
    e.quantity("accuracy", D::Dimensionless, m.accuracy, Range::between(1e-14, true, 0.1, true));
    f.outputInterval = e.quantity("output_interval", D::Time, m.outputInterval_s, Range::positive());
    e.integer("seed", m.seed, 0, LLONG_MAX);
    return f;
}

ExpectSpec readExpect(ElementReader& e, const std::vector<std::string>& qualifiers) {
    ExpectSpec x;
    x.present = true;
    x.where = e.where();
    std::string baseline, tolerance;
    const Field baselineField = e.text("baseline", baseline);
    const Field toleranceField = e.text("tolerance", tolerance);
    if (baselineField.present) {
        if (baseline.empty()) fail(baselineField, "the name of a baseline JSON file");
        x.baselineFile = resolveBeside(e.origin().fileName(), baseline);
    }
    if (toleranceField.present) {
        if (!baselineField.present) fail(toleranceField, "no tolerance without a baseline=");
        const std::string t = trim(tolerance);
        const bool percent = !t.empty() && t.back() == '%';
        try {
            x.tolerance =
                parseQuantity(percent ? t.substr(0, t.size() - 1) : t, D::Dimensionless) / (percent ? 100 : 1);
        } catch (const QuantityError& q) {
            fail(toleranceField, std::string("a relative tolerance such as '5 %' or 0.05 (") + q.what() + ")");
        }
        if (!(x.tolerance >= 0 && x.tolerance <= 10)) fail(toleranceField, "a relative tolerance from 0 to 1000 %");
    }
    const std::vector<std::string>& names = expectableIndexes();
    std::vector<std::string> allowed = names;
    for (const std::string& q : qualifiers)
        for (const std::string& n : names) allowed.push_back(q + "." + n);
    e.children("index", [&](ElementReader& i) {
        IndexExpectation ie;
        ie.where = i.where();
        const Field name = i.text("name", ie.index);
        if (!name.present) throw InputError(name.where + ": " + name.name() + " is required");
        if (std::find(allowed.begin(), allowed.end(), ie.index) == allowed.end()) {
            std::string list;
            for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
            std::string prefixes;
            for (const std::string& q : qualifiers) prefixes += (prefixes.empty() ? "" : ", ") + q;
            fail(name, "an index of the run's summary: " + list +
                           (qualifiers.empty() ? std::string("")
                                               : ", alone (the worst) or after one of " + prefixes + " and a dot"));
        }
        double lo = 0, hi = 0;
        const Field minField = i.quantity("min", D::Dimensionless, lo);
        const Field maxField = i.quantity("max", D::Dimensionless, hi);
        if (!minField.present && !maxField.present)
            throw InputError(ie.where + ": <index name='" + ie.index + "'>: expected min=, max= or both");
        if (minField.present) ie.min = lo;
        if (maxField.present) ie.max = hi;
        if (ie.min && ie.max && *ie.min > *ie.max) failContradiction(maxField, {minField}, "max >= min");
        x.indexes.push_back(ie);
    });
    e.child("status", [&](ElementReader& st) {
        const Field is = st.choice("is", {{"ok", false}, {"diverged", true}}, x.expectDiverged, /*required=*/true);
        if (x.expectDiverged && baselineField.present)
            failContradiction(is, {baselineField},
                              "'ok' with a baseline: a run expected to diverge leaves no indexes to hold to one");
    });
    return x;
}

namespace {

// 10^7 samples: 5000 s at 2 kHz, 320 MB of samples; 2x10^6 rows: 2000 s at 1 ms, about 400 MB.
constexpr double kMaxSamples = 1e7, kMaxOutputRows = 2e6;

} // namespace

void checkSampling(const SimulationSpec& m, const SimulationFields& f, double Ts, const Field& ts, int delaySamples,
                   const Field& delay) {
    const Field &duration = f.duration, &outputInterval = f.outputInterval;
    const double interval = m.outputInterval_s;
    const double samples = std::round(interval / Ts);
    if (samples < 1 || std::abs(interval - samples * Ts) > 1e-9 * interval)
        failContradiction(outputInterval, {ts},
                          "an integer multiple of Ts = " + formatQuantity(Ts, D::Time) + " within 1e-9 relative");
    // A run is recorded in memory (every sample for the indexes, every output row for the files),
    // so its size is bounded here rather than by an allocation failure after the fact.
    const double runSamples = m.duration_s / Ts;
    if (!(runSamples >= 2))
        failContradiction(duration, {ts},
                          "at least 2 sample periods Ts = " + formatQuantity(Ts, D::Time) +
                              ", so that the run has samples to take indexes over");
    if (runSamples > kMaxSamples)
        failContradiction(
            duration, {ts},
            "at most " + std::to_string(long(kMaxSamples)) + " controller samples (duration / Ts) in one run");
    if (m.duration_s / interval > kMaxOutputRows)
        failContradiction(
            duration, {outputInterval},
            "at most " + std::to_string(long(kMaxOutputRows)) + " output rows (duration / output_interval)");
    if (delaySamples >= runSamples)
        failContradiction(delay, {duration, ts}, "fewer delay samples than the run has samples (duration / Ts)");
}

} // namespace hydrosim
