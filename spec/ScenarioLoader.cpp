#include <hydrosim/spec/ScenarioLoader.h>

#include <hydrosim/spec/Units.h>
#include <hydrosim/spec/XmlFile.h>
#include <hydrosim/spec/XmlSchema.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace hydrosim {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

namespace {

using D = Dimension;

// A parsed file and where its elements came from. Not movable: the origin keys on element addresses.
struct Document {
    explicit Document(std::string fileName) : origin(std::move(fileName)) {}
    tinyxml2::XMLDocument dom;
    XmlOrigin origin;
    XMLElement& root() { return *dom.RootElement(); }
};

std::unique_ptr<Document> parseDocument(const std::string& text, const std::string& fileName, const char* rootName) {
    auto doc = std::make_unique<Document>(fileName);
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

// ---- plant ----------------------------------------------------------------------------------

// The identified curve g_s and bristle stiffness: the plant's <friction> and a controller's
// <nominal_friction> both carry it, with the same checks.
void readStribeckCurve(ElementReader& e, LuGreParameters& f) {
    const Range positive = Range::positive(), nonNegative = Range::nonNegative();
    const Field fs = e.quantity("fs", D::Force, f.fs_N);
    const Field fc = e.quantity("fc", D::Force, f.fc_N, positive);
    const Field b1 = e.quantity("b1", D::InverseVelocity, f.b1_s_per_m);
    const Field b2 = e.quantity("b2", D::InverseVelocity, f.b2_s_per_m, nonNegative);
    e.quantity("b3", D::InverseVelocity, f.b3_s_per_m, positive);
    e.quantity("sigma0", D::Stiffness, f.sigma0_N_per_m, positive);
    if (!(f.fs_N >= f.fc_N)) failContradiction(fs, {fc}, "a force >= fc = " + formatQuantity(f.fc_N, D::Force));
    if (!(f.b1_s_per_m >= f.b2_s_per_m))
        failContradiction(b1, {b2}, "an inverse velocity >= b2 = " + formatQuantity(f.b2_s_per_m, D::InverseVelocity));
}

// Reads the children of a plant root (a plant file's <plant>, or the inline <plant> of a scenario).
// stroke is returned for the scenario's check of the trajectory amplitude against it.
PlantSpec readPlant(ElementReader& r, Field& stroke) {
    PlantSpec p;
    ActuatorParameters& a = p.actuator;
    LuGreParameters& f = a.lugre;
    auto absent = [&r](const char* element, const char* attribute, double value, D d) {
        return r.absentField(element, attribute, formatQuantity(value, d));
    };
    Field initialStroke = absent("mechanics", "initial_stroke", p.initialStroke_m, D::Length);
    Field area = absent("cylinder", "area", a.area_m2, D::Area);
    Field volume = absent("cylinder", "total_volume", a.totalVolume_m3, D::Volume);
    Field ps = absent("supply", "Ps", a.supplyPressure_Pa, D::Pressure);
    Field pr = absent("supply", "Pr", a.returnPressure_Pa, D::Pressure);
    stroke = absent("cylinder", "stroke", a.stroke_m, D::Length);
    const Range positive = Range::positive(), nonNegative = Range::nonNegative();

    r.child("mechanics", [&](ElementReader& e) {
        e.quantity("mass", D::Mass, p.mass_kg, positive);
        initialStroke = e.quantity("initial_stroke", D::Length, p.initialStroke_m);
    });
    r.child("cylinder", [&](ElementReader& e) {
        e.choice("model",
                 {{"two_chamber", HydraulicsModel::TwoChamber}, {"load_pressure", HydraulicsModel::LoadPressure}},
                 a.hydraulics);
        area = e.quantity("area", D::Area, a.area_m2, positive);
        stroke = e.quantity("stroke", D::Length, a.stroke_m, positive);
        volume = e.quantity("total_volume", D::Volume, a.totalVolume_m3, positive);
    });
    // Physical ranges: mineral oils have 1.4-1.8 GPa, water 2.2 GPa (10 GPa bounds any liquid);
    // servo hydraulics run at up to 42 MPa, rarely 70 (100 MPa bounds them).
    r.child("fluid", [&](ElementReader& e) {
        e.quantity("bulk_modulus", D::Pressure, a.bulkModulus_Pa, Range::between(0.0, false, 1e10, true));
    });
    r.child("supply", [&](ElementReader& e) {
        ps = e.quantity("Ps", D::Pressure, a.supplyPressure_Pa, Range::between(-INFINITY, false, 1e8, true));
        pr = e.quantity("Pr", D::Pressure, a.returnPressure_Pa, Range::between(0.0, true, 1e8, true));
    });
    r.child("valve", [&](ElementReader& e) {
        ValveParameters& v = a.valve;
        e.integer("order", v.order, 0, 2);
        e.quantity("rated_flow", D::Flow, v.ratedFlow_m3_per_s, positive);
        e.quantity("rated_drop", D::Pressure, v.ratedDrop_Pa, positive);
        e.quantity("rated_input", D::Voltage, v.ratedInput_V, positive);
        e.quantity("max_input", D::Voltage, v.maxInput_V, positive);
        e.quantity("natural_frequency", D::AngularFrequency, v.naturalFrequency_rad_per_s, positive);
        e.quantity("damping_ratio", D::Dimensionless, v.dampingRatio, positive);
        e.quantity("laminar_drop", D::Pressure, v.laminarDrop_Pa, positive);
    });
    r.child("leakage", [&](ElementReader& e) {
        e.quantity("internal", D::Leakage, a.internalLeakage_m3_per_s_Pa, nonNegative);
        e.quantity("external", D::Leakage, a.externalLeakage_m3_per_s_Pa, nonNegative);
    });
    // Parameters of the models not chosen are still read and checked, so that switching the model
    // with --set never turns a valid file into an invalid one.
    r.child("friction", [&](ElementReader& e) {
        e.choice("model",
                 {{"lugre", FrictionModel::LuGre}, {"viscous", FrictionModel::Viscous}, {"none", FrictionModel::None}},
                 a.friction);
        readStribeckCurve(e, f);
        e.quantity("sigma1", D::Damping, f.sigma1_Ns_per_m, nonNegative);
        e.quantity("sigma2", D::Damping, f.sigma2_Ns_per_m, nonNegative);
        e.quantity("bristle_rate_cap", D::Rate, a.bristleRateCap_per_s, positive, /*allowInfinity=*/true);
    });
    r.child("end_stops", [&](ElementReader& e) {
        e.boolean("enabled", a.endStops.enabled);
        e.quantity("stiffness", D::Stiffness, a.endStops.stiffness_N_per_m, positive);
        e.quantity("damping", D::InverseVelocity, a.endStops.damping_s_per_m, nonNegative);
    });
    r.child("external_load", [&](ElementReader& e) {
        ExternalLoadSpec& l = p.externalLoad;
        e.choice("type",
                 {{"none", ExternalLoadType::None},
                  {"constant", ExternalLoadType::Constant},
                  {"sine", ExternalLoadType::Sine}},
                 l.type);
        e.quantity("force", D::Force, l.force_N);
        Field w = e.quantity("frequency", D::AngularFrequency, l.frequency_rad_per_s, nonNegative);
        if (l.type == ExternalLoadType::Sine && !(l.frequency_rad_per_s > 0))
            fail(w, "an angular frequency > 0 rad/s for <external_load type=\"sine\">");
    });

    if (!(a.totalVolume_m3 > a.area_m2 * a.stroke_m))
        failContradiction(volume, {area, stroke},
                          "a volume > area*stroke = " + formatQuantity(a.area_m2 * a.stroke_m, D::Volume) +
                              ", else a chamber empties at an end of the stroke");
    if (!(a.supplyPressure_Pa > a.returnPressure_Pa))
        failContradiction(ps, {pr}, "a pressure > Pr = " + formatQuantity(a.returnPressure_Pa, D::Pressure));
    if (!(std::abs(p.initialStroke_m) < a.halfStroke_m()))
        failContradiction(initialStroke, {stroke},
                          "|initial_stroke| < stroke/2 = " + formatQuantity(a.halfStroke_m(), D::Length));
    return p;
}

std::string resolveBeside(const std::string& referringFile, const std::string& file) {
    const fs::path p(file), dir = fs::path(referringFile).parent_path();
    return p.is_absolute() || dir.empty() ? file : (dir / p).lexically_normal().string();
}

// The document of <plant file="...">, loaded before validation so that plant.* overrides can be
// written into it. Null for an inline plant.
std::unique_ptr<Document> loadReferencedPlant(const XMLElement& plant, const XmlOrigin& scenario) {
    ElementReader r(plant, scenario);
    std::string file;
    const Field f = r.text("file", file);
    if (!f.present) return nullptr;
    if (file.empty()) fail(f, "the name of a plant file");
    const std::string path = resolveBeside(scenario.fileName(), file);
    std::string text, why;
    if (!readInputFile(path, text, why)) fail(f, "a readable plant file (" + path + ": " + why + ")");
    return parseDocument(text, path, "plant");
}

// ---- scenario -------------------------------------------------------------------------------

// A controller type: its type= name, which is also the name of its gains element. Adding a
// controller is one row here and one gains reader.
struct ControllerKind {
    ControllerType type;
    void (*readGains)(ElementReader&, ControllerSpec&);
};

void readPIGains(ElementReader& e, ControllerSpec& c) {
    e.quantity("kp", D::ProportionalGain, c.pi.kp_V_per_m, Range::nonNegative());
    e.quantity("ki", D::IntegralGain, c.pi.ki_V_per_m_s, Range::nonNegative());
}

// OFALuGre and OFAC share their gains; the type decides the friction compensation.
void readARCGains(ElementReader& e, ControllerSpec& c) {
    OFALuGreParameters& a = c.arc;
    const Range positive = Range::positive(), nonNegative = Range::nonNegative();
    e.quantity("k1", D::Rate, a.k1_per_s, positive);
    e.quantity("k2s", D::Rate, a.k2s_per_s, nonNegative);
    e.quantity("k3s", D::VoltPerAcceleration, a.k3s_V_s2_per_m, nonNegative);
    e.quantity("k4s", D::Rate, a.k4s_per_s, nonNegative);
    e.quantity("omega0", D::AngularFrequency, a.omega0_rad_per_s, Range::between(1.0, false, INFINITY, false));
    e.quantity("omega1", D::Acceleration, a.omega1_m_per_s2, nonNegative);
    e.quantity("r1", D::Dimensionless, a.observer.r1, nonNegative);
    e.quantity("r2", D::Time, a.observer.r2_s, nonNegative);
    e.quantity("z_min", D::Length, a.observer.zMin_m, Range::between(-INFINITY, false, 0.0, true));
    e.quantity("z_max", D::Length, a.observer.zMax_m, Range::between(0.0, false, INFINITY, false));
    e.boolean("adaptation", a.adaptation);
    e.choice("velocity_rate",
             {{"measured", OFALuGreParameters::VelocityRate::Measured},
              {"observer", OFALuGreParameters::VelocityRate::Observer}},
             a.velocityRate);
    e.quantity("friction_bandwidth", D::AngularFrequency, a.frictionBandwidth_rad_per_s, positive, /*allowInfinity=*/true);
    e.choice("friction_velocity", {{"estimated", false}, {"reference", true}}, a.frictionFromReference);
    e.choice("state_observer",
             {{"paper", OFALuGreParameters::StateObserver::Paper}, {"eso", OFALuGreParameters::StateObserver::ESO}},
             a.stateObserver);
    e.quantity("eso_omega0", D::AngularFrequency, a.esoOmega0_rad_per_s, positive);
    const D thetaDims[3] = {D::RateSquared, D::Rate, D::Rate};
    for (int i = 0; i < 3; ++i) {
        const std::string name = "theta" + std::to_string(i + 1);
        e.child(name.c_str(), [&](ElementReader& t) {
            const Field lo = t.quantity("min", thetaDims[i], a.thetaMin[i]);
            const Field hi = t.quantity("max", thetaDims[i], a.thetaMax[i]);
            const Field initial = t.quantity("initial", thetaDims[i], a.theta0[i]);
            t.quantity("gamma", D::Dimensionless, a.gamma[i], nonNegative);
            if (!(a.thetaMin[i] <= a.theta0[i] && a.theta0[i] <= a.thetaMax[i]))
                failContradiction(initial, {lo, hi}, "min <= initial <= max");
        });
    }
    e.child("nominal_friction", [&](ElementReader& f) { readStribeckCurve(f, a.nominalFriction); });
}

void readESOCGains(ElementReader& e, ControllerSpec& c) {
    ESOCParameters& p = c.eso;
    const Range positive = Range::positive(), nonNegative = Range::nonNegative();
    e.quantity("v1", D::Rate, p.v1_per_s, positive);
    e.quantity("v2", D::Rate, p.v2_per_s, nonNegative);
    e.quantity("v3", D::Rate, p.v3_per_s, nonNegative);
    e.quantity("omega0", D::AngularFrequency, p.observer.omega0_rad_per_s, positive);
    e.quantity("nominal_viscous", D::Damping, p.observer.nominalViscous_Ns_per_m, nonNegative);
    e.quantity("nominal_coulomb", D::Force, p.observer.nominalCoulomb_N, nonNegative);
    e.quantity("coulomb_shape", D::InverseVelocity, p.observer.coulombShape_s_per_m, nonNegative);
}

const ControllerKind kControllers[] = {
    {ControllerType::OFALuGre, readARCGains},
    {ControllerType::OFAC, readARCGains},
    {ControllerType::ESOC, readESOCGains},
    {ControllerType::PI, readPIGains},
};

Field readController(ElementReader& r, ControllerSpec& c) {
    std::vector<std::string> names;
    for (const auto& k : kControllers) names.emplace_back(toString(k.type));
    int index = -1;
    const Field type = r.choiceIndex("type", names, index, /*required=*/true);
    const ControllerKind& chosen = kControllers[index];
    c.type = chosen.type;
    c.arc.frictionCompensation = c.type != ControllerType::OFAC;
    const Field ts = r.quantity("Ts", D::Time, c.samplePeriod_s, Range::positive());
    for (const auto& k : kControllers) {
        const char* name = toString(k.type);
        if (&k == &chosen) {
            r.child(name, [&](ElementReader& g) { k.readGains(g, c); });
        } else if (const XMLElement* other = r.claimChild(name)) {
            const std::string where = type.overridden ? type.where : r.origin().locate(*other);
            throw InputError(where + ": <" + name + "> in <controller> contradicts " + type.name() + " at " +
                             type.where + " = " + type.got + ": expected only the gains element <" +
                             toString(chosen.type) + ">");
        }
    }
    return ts;
}

// 10^7 samples: 5000 s at 2 kHz, 320 MB of samples; 2x10^6 rows: 2000 s at 1 ms, about 400 MB.
constexpr double kMaxSamples = 1e7, kMaxOutputRows = 2e6;

ScenarioSpec readScenario(ElementReader& r, const Document* plantDoc) {
    using I = IntegratorType;
    ScenarioSpec s;
    s.sourceFile = r.origin().fileName();
    s.name = fs::path(s.sourceFile).stem().string();
    const Field name = r.text("name", s.name);
    // The name becomes a folder (out/<name>) and a plot title: a plain file name, so that it can
    // neither leave out/ ("..", "a/b") nor carry anything a shell or gnuplot would read.
    const std::string plainName = "a plain name: letters, digits and . _ + - only, at most 100, not starting with '.'";
    const bool plain = !s.name.empty() && s.name.size() <= 100 && s.name[0] != '.' &&
                       std::all_of(s.name.begin(), s.name.end(), [](char c) {
                           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                                  c == '.' || c == '_' || c == '+' || c == '-';
                       });
    if (!plain) {
        if (name.present) fail(name, plainName);
        r.failHere("<scenario> has no name and its file name '" + s.name + "' is not " + plainName +
                   ": give <scenario name=\"...\">");
    }

    Field stroke, amplitude, ts, outputInterval, duration, delay;
    r.requiredChild("plant", [&](ElementReader& e) {
        std::string file;
        const Field fileField = e.text("file", file);
        if (!plantDoc) {
            s.plant = readPlant(e, stroke);
            s.plant.sourceFile = s.sourceFile;
            return;
        }
        if (const XMLElement* c = e.firstChildElement())
            fail(fileField, "either file= or inline plant elements, not both (<" + std::string(c->Name()) + "> at " +
                                e.origin().locate(*c) + ")");
        ElementReader plant(*plantDoc->dom.RootElement(), plantDoc->origin);
        s.plant = readPlant(plant, stroke);
        plant.finish();
        s.plant.sourceFile = plantDoc->origin.fileName();
    });
    r.requiredChild("trajectory", [&](ElementReader& e) {
        TrajectorySpec& t = s.trajectory;
        e.choice("type",
                 {{toString(TrajectoryType::AtanSine), TrajectoryType::AtanSine},
                  {toString(TrajectoryType::Constant), TrajectoryType::Constant}},
                 t.type, /*required=*/true);
        amplitude = e.quantity("amplitude", D::Length, t.amplitude_m);
        e.quantity("frequency", D::AngularFrequency, t.frequency_rad_per_s, Range::positive());
        e.quantity("ramp_time_constant", D::Time, t.rampTimeConstant_s, Range::positive());
    });
    r.requiredChild("controller", [&](ElementReader& e) { ts = readController(e, s.controller); });
    r.child("sensor", [&](ElementReader& e) {
        e.quantity("quantization", D::Length, s.sensor.quantization_m, Range::nonNegative());
        e.quantity("noise_std", D::Length, s.sensor.noiseStd_m, Range::nonNegative());
        delay = e.integer("delay_samples", s.sensor.delaySamples, 0, INT_MAX);
    });
    r.requiredChild("simulation", [&](ElementReader& e) {
        SimulationSpec& m = s.simulation;
        duration = e.quantity("duration", D::Time, m.duration_s, Range::positive());
        e.choice("integrator",
                 {{toString(I::RungeKuttaMerson), I::RungeKuttaMerson},
                  {toString(I::RungeKutta3), I::RungeKutta3},
                  {toString(I::RungeKutta2), I::RungeKutta2},
                  {toString(I::CPodes), I::CPodes},
                  {toString(I::Verlet), I::Verlet}},
                 m.integrator);
        e.quantity("accuracy", D::Dimensionless, m.accuracy, Range::between(0.0, false, 0.1, true));
        outputInterval = e.quantity("output_interval", D::Time, m.outputInterval_s, Range::positive());
        e.integer("seed", m.seed, 0, LLONG_MAX);
    });
    r.finish();

    const double halfStroke = s.plant.actuator.halfStroke_m();
    if (!(std::abs(s.trajectory.amplitude_m) < halfStroke))
        failContradiction(amplitude, {stroke},
                          "|amplitude| < stroke/2 = " + formatQuantity(halfStroke, D::Length) + " of the plant");
    const double Ts = s.controller.samplePeriod_s, interval = s.simulation.outputInterval_s;
    const double samples = std::round(interval / Ts);
    if (samples < 1 || std::abs(interval - samples * Ts) > 1e-9 * interval)
        failContradiction(outputInterval, {ts},
                          "an integer multiple of Ts = " + formatQuantity(Ts, D::Time) + " within 1e-9 relative");
    // A run is recorded in memory (every sample for the indexes, every output row for the files),
    // so its size is bounded here rather than by an allocation failure after the fact.
    const double runSamples = s.simulation.duration_s / Ts;
    if (!(runSamples >= 2))
        failContradiction(duration, {ts}, "at least 2 sample periods Ts = " + formatQuantity(Ts, D::Time) +
                                              ", so that the run has samples to take indexes over");
    if (runSamples > kMaxSamples)
        failContradiction(duration, {ts}, "at most " + std::to_string(long(kMaxSamples)) +
                                              " controller samples (duration / Ts) in one run");
    if (s.simulation.duration_s / interval > kMaxOutputRows)
        failContradiction(duration, {outputInterval}, "at most " + std::to_string(long(kMaxOutputRows)) +
                                                          " output rows (duration / output_interval)");
    if (s.sensor.delaySamples >= runSamples)
        failContradiction(delay, {duration, ts}, "fewer delay samples than the run has samples (duration / Ts)");
    return s;
}

// ---- overrides ------------------------------------------------------------------------------

std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    for (;;) {
        const std::size_t dot = path.find('.', begin);
        parts.push_back(path.substr(begin, dot - begin));
        if (dot == std::string::npos) return parts;
        begin = dot + 1;
    }
}

// Writes one override into a DOM below start, creating missing elements (validation then rejects
// those that are unknown or required, blaming the override).
void applyOverride(XMLElement& start, XmlOrigin& origin, const std::vector<std::string>& elements,
                   const std::string& attribute, const std::string& value, const std::string& setText) {
    XMLElement* e = &start;
    for (const std::string& name : elements) {
        XMLElement* c = e->FirstChildElement(name.c_str());
        if (!c) {
            c = e->InsertNewChildElement(name.c_str());
            origin.recordCreated(c, setText);
        }
        e = c;
    }
    e->SetAttribute(attribute.c_str(), value.c_str());
    origin.recordOverride(e, attribute, setText);
}

[[noreturn]] void throwBadOverride(const std::string& text, const std::string& why = "") {
    throw InputError("--set " + shownText(text) +
                     ": expected PATH=VALUE with PATH dot-separated element names then the attribute "
                     "(e.g. controller.Ts=0.2ms)" + why);
}

// The deepest path a scenario has is element.element.element.attribute; a path of thousands of
// parts would build as many nested elements before being rejected.
constexpr std::size_t kMaxPathParts = 6;

void checkOverride(const Override& o, const std::string& text) {
    const std::vector<std::string> parts = splitPath(o.path);
    if (parts.size() > kMaxPathParts)
        throwBadOverride(text, ", of at most " + std::to_string(kMaxPathParts) + " parts; this one has " +
                                   std::to_string(parts.size()));
    bool emptyPart = o.value.empty();
    for (const auto& part : parts) emptyPart = emptyPart || part.empty();
    if (emptyPart || o.path.find('=') != std::string::npos) throwBadOverride(text);
}

} // namespace

Override parseOverride(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throwBadOverride(text);
    const Override o{trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
    checkOverride(o, text);
    return o;
}

ScenarioSpec parseScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                           const std::vector<Override>& overrides) {
    const auto scenario = parseDocument(xmlText, fileNameForMessages, "scenario");
    XMLElement& root = scenario->root();

    // Overrides go into the DOM first, so that they are validated exactly like the file. plant.*
    // goes into the plant's DOM, which for plant file= is known only once the scenario part
    // (plant.file included) has been applied.
    struct Target {
        std::vector<std::string> elements;
        std::string attribute, value, setText;
    };
    std::vector<Target> scenarioTargets, plantTargets;
    for (const Override& o : overrides) {
        checkOverride(o, o.path + "=" + o.value);
        Target t{splitPath(o.path), "", o.value, "--set " + o.path + "=" + o.value};
        t.attribute = t.elements.back();
        t.elements.pop_back();
        const bool plant =
            !t.elements.empty() && t.elements[0] == "plant" && !(t.elements.size() == 1 && t.attribute == "file");
        (plant ? plantTargets : scenarioTargets).push_back(t);
    }
    for (const Target& t : scenarioTargets)
        applyOverride(root, scenario->origin, t.elements, t.attribute, t.value, t.setText);

    const XMLElement* plantElement = root.FirstChildElement("plant");
    const auto plantDoc = plantElement ? loadReferencedPlant(*plantElement, scenario->origin) : nullptr;
    for (Target t : plantTargets) {
        if (plantDoc) {
            t.elements.erase(t.elements.begin());
            applyOverride(plantDoc->root(), plantDoc->origin, t.elements, t.attribute, t.value, t.setText);
        } else {
            applyOverride(root, scenario->origin, t.elements, t.attribute, t.value, t.setText);
        }
    }

    ElementReader reader(root, scenario->origin);
    return readScenario(reader, plantDoc.get());
}

ScenarioSpec loadScenario(const std::string& file, const std::vector<Override>& overrides) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the scenario file: " + why);
    return parseScenario(text, file, overrides);
}

PlantSpec loadPlant(const std::string& file) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the plant file: " + why);
    return parsePlant(text, file);
}

PlantSpec parsePlant(const std::string& xmlText, const std::string& fileNameForMessages) {
    const auto doc = parseDocument(xmlText, fileNameForMessages, "plant");
    ElementReader reader(doc->root(), doc->origin);
    Field stroke;
    PlantSpec p = readPlant(reader, stroke);
    reader.finish();
    p.sourceFile = fileNameForMessages;
    return p;
}

} // namespace hydrosim
