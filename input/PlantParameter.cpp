// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/input/PlantParameter.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace hydrosim {

namespace {

using D = Dimension;

// Stiffness fields are bounded where a rigid-body plant stops making sense: 1e12 N/m is a steel
// bar 5 m2 in section and 1 m long (EA/L), beyond any end cap, rod or contact of a bench; as a
// bristle stiffness it makes the deflection fc/sigma0 at a Coulomb level of 100 N an atom's size.
const Range kStiffness = Range::between(0.0, false, 1e12, true);
// Frequencies likewise: the fastest servo valves reach 1-2 kHz, and a load above 1e5 rad/s
// (16 kHz) excites the structure a rigid body does not have (an ideal valve is order="0").
const Range kFrequency = Range::between(0.0, false, 1e5, true);
// Mineral oils have 1.4-1.8 GPa, water 2.2 GPa: 10 GPa bounds any liquid. Servo hydraulics run
// at up to 42 MPa, rarely 70: 100 MPa bounds them.
const Range kBulkModulus = Range::between(0.0, false, 1e10, true);
// Entrained air: a fraction below 1 (a0 = 1 is no liquid); n from isothermal to adiabatic.
const Range kAirFraction = Range::between(0.0, true, 1.0, false);
const Range kPolytropicIndex = Range::between(1.0, true, 1.4, true);
const Range kSupply = Range::between(-INFINITY, false, 1e8, true);
const Range kReturn = Range::between(0.0, true, 1e8, true);
const Range kPositive = Range::positive(), kNonNegative = Range::nonNegative(), kAny = Range::any();

using Member = std::function<double&(PlantSpec&)>;

PlantParameter quantity(const char* element, const char* attribute, D d, Range range, Member member,
                        Field PlantFields::*field, const char* shownUnit, const char* doc) {
    PlantParameter p;
    p.element = element;
    p.attribute = attribute;
    p.dimension = d;
    p.range = range;
    p.quantity = std::move(member);
    p.field = field;
    p.shownUnit = shownUnit;
    p.doc = doc;
    return p;
}

PlantParameter scoped(PlantParameter p, CylinderScope scope, bool required = false) {
    p.scope = scope;
    p.requiredForSingleRod = required;
    return p;
}

template <class E> PlantParameter choice(const char* element, const char* attribute, std::vector<const char*> options,
                                         E& (*member)(PlantSpec&), Field PlantFields::*field, const char* doc) {
    PlantParameter p;
    p.element = element;
    p.attribute = attribute;
    p.kind = ParameterKind::Choice;
    p.options = std::move(options);
    p.getChoice = [member](PlantSpec& s) { return static_cast<int>(member(s)); };
    p.setChoice = [member](PlantSpec& s, int index) { member(s) = static_cast<E>(index); };
    p.field = field;
    p.doc = doc;
    return p;
}

// <mechanics>: the bench's load (a mechanism's loads are its links); <cylinder>.
void mechanicsAndCylinderRows(std::vector<PlantParameter>& t) {
    using F = PlantFields;
    t.push_back(quantity(
        "mechanics", "mass", D::Mass, kPositive, [](PlantSpec& p) -> double& { return p.mass_kg; }, &F::mass, "kg",
        "load mass M moved with the rod (the bench; not used on a mechanism)"));
    t.push_back(quantity(
        "mechanics", "initial_stroke", D::Length, kAny, [](PlantSpec& p) -> double& { return p.initialStroke_m; },
        &F::initialStroke, "mm", "stroke s at t = 0 from mid-stroke, at rest, within +-stroke/2"));
    // <cylinder>: the model and type first, since the type decides which geometry applies.
    t.push_back(choice<HydraulicsModel>(
        "cylinder", "model", {"two_chamber", "load_pressure"},
        [](PlantSpec& p) -> HydraulicsModel& { return p.actuator.hydraulics; }, &F::hydraulics,
        "chambers P1, P2 with volumes varying with the stroke, or the paper's reduced PL (Eq. 4-5, double rod)"));
    t.push_back(choice<CylinderType>(
        "cylinder", "type", {"double_rod", "single_rod"},
        [](PlantSpec& p) -> CylinderType& { return p.actuator.cylinder; }, &F::cylinderType,
        "equal areas both sides, or a differential cylinder (cap side 1, rod side 2)"));
    t.push_back(
        scoped(quantity(
                   "cylinder", "area", D::Area, kPositive, [](PlantSpec& p) -> double& { return p.actuator.area_m2; },
                   &F::area, "mm2", "ram area A of either side"),
               CylinderScope::DoubleRod));
    t.push_back(quantity(
        "cylinder", "stroke", D::Length, kPositive, [](PlantSpec& p) -> double& { return p.actuator.stroke_m; },
        &F::stroke, "mm", "full stroke S: the rod travels +-S/2 about mid-stroke"));
    t.push_back(scoped(quantity(
                           "cylinder", "total_volume", D::Volume, kPositive,
                           [](PlantSpec& p) -> double& { return p.actuator.totalVolume_m3; }, &F::volume, "cm3",
                           "Vt, both chambers and their lines at mid-stroke; > area*stroke"),
                       CylinderScope::DoubleRod));
    t.push_back(scoped(quantity("cylinder", "bore", D::Length, kPositive, nullptr, nullptr, "mm",
                                "piston diameter, with rod (or area1 and area2, not both)"),
                       CylinderScope::SingleRod));
    t.push_back(scoped(quantity("cylinder", "rod", D::Length, kPositive, nullptr, nullptr, "mm",
                                "rod diameter, < bore: A2 = A1 - pi rod^2/4"),
                       CylinderScope::SingleRod));
    t.push_back(scoped(quantity("cylinder", "area1", D::Area, kPositive, nullptr, nullptr, "mm2",
                                "cap-side area A1 (with area2, instead of bore and rod)"),
                       CylinderScope::SingleRod));
    t.push_back(scoped(
        quantity("cylinder", "area2", D::Area, kPositive, nullptr, nullptr, "mm2", "rod-side annulus area A2 <= area1"),
        CylinderScope::SingleRod));
    t.push_back(scoped(quantity(
                           "cylinder", "dead_volume_cap", D::Volume, kPositive,
                           [](PlantSpec& p) -> double& { return p.actuator.capDeadVolume_m3; }, &F::deadVolumeCap,
                           "cm3", "V01, chamber 1 fully retracted, lines included"),
                       CylinderScope::SingleRod, /*required=*/true));
    t.push_back(scoped(quantity(
                           "cylinder", "dead_volume_rod", D::Volume, kPositive,
                           [](PlantSpec& p) -> double& { return p.actuator.rodDeadVolume_m3; }, &F::deadVolumeRod,
                           "cm3", "V02, chamber 2 fully extended, lines included"),
                       CylinderScope::SingleRod, /*required=*/true));
}

// <fluid>, <supply> and <valve>.
void hydraulicsRows(std::vector<PlantParameter>& t) {
    using F = PlantFields;
    t.push_back(quantity(
        "fluid", "bulk_modulus", D::Pressure, kBulkModulus,
        [](PlantSpec& p) -> double& { return p.actuator.bulkModulus_Pa; }, &F::bulkModulus, "MPa",
        "effective bulk modulus beta_e, oil with entrained air and hoses; with air_fraction > 0, the liquid's"));
    t.push_back(quantity(
        "fluid", "air_fraction", D::Dimensionless, kAirFraction,
        [](PlantSpec& p) -> double& { return p.actuator.airFraction; }, &F::airFraction, "",
        "undissolved air, its volume fraction at atmospheric pressure: each chamber's modulus then follows its "
        "own absolute pressure, down to n p near vacuum (docs/plant.md); 0 is a constant bulk_modulus"));
    t.push_back(quantity(
        "fluid", "polytropic_index", D::Dimensionless, kPolytropicIndex,
        [](PlantSpec& p) -> double& { return p.actuator.airPolytropicIndex; }, nullptr, "",
        "n of the air's compression, 1 (isothermal) to 1.4 (adiabatic)"));
    t.push_back(quantity(
        "supply", "Ps", D::Pressure, kSupply, [](PlantSpec& p) -> double& { return p.actuator.supplyPressure_Pa; },
        &F::ps, "MPa", "supply pressure, > Pr"));
    t.push_back(quantity(
        "supply", "Pr", D::Pressure, kReturn, [](PlantSpec& p) -> double& { return p.actuator.returnPressure_Pa; },
        &F::pr, "MPa", "return (tank) pressure"));
    PlantParameter order;
    order.element = "valve";
    order.attribute = "order";
    order.kind = ParameterKind::Integer;
    order.low = 0;
    order.high = 2;
    order.integer = [](PlantSpec& p) -> int& { return p.actuator.valve.order; };
    order.doc = "spool dynamics: 0 ideal, 1 first order, 2 second order";
    t.push_back(order);
    t.push_back(quantity(
        "valve", "rated_flow", D::Flow, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.valve.ratedFlow_m3_per_s; }, &F::ratedFlow, "L/min",
        "flow at rated_input and rated_drop"));
    t.push_back(quantity(
        "valve", "rated_drop", D::Pressure, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.valve.ratedDrop_Pa; }, nullptr, "bar",
        "the drop over both lands at rated flow"));
    t.push_back(quantity(
        "valve", "rated_input", D::Voltage, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.valve.ratedInput_V; }, nullptr, "V",
        "the command that opens the spool fully (xv = 1)"));
    t.push_back(quantity(
        "valve", "max_input", D::Voltage, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.valve.maxInput_V; }, nullptr, "V",
        "the command is saturated at +-max_input"));
    t.push_back(quantity(
        "valve", "natural_frequency", D::AngularFrequency, kFrequency,
        [](PlantSpec& p) -> double& { return p.actuator.valve.naturalFrequency_rad_per_s; }, &F::valveFrequency, "Hz",
        "spool omega_v (the bandwidth of order 1)"));
    t.push_back(quantity(
        "valve", "damping_ratio", D::Dimensionless, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.valve.dampingRatio; }, nullptr, "", "spool zeta_v, order 2"));
    t.push_back(quantity(
        "valve", "laminar_drop", D::Pressure, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.valve.laminarDrop_Pa; }, nullptr, "bar",
        "half-width of each orifice's laminar region (the root made smooth)"));
}

// <leakage> and <friction>.
void frictionRows(std::vector<PlantParameter>& t) {
    using F = PlantFields;
    t.push_back(quantity(
        "leakage", "internal", D::Leakage, kNonNegative,
        [](PlantSpec& p) -> double& { return p.actuator.internalLeakage_m3_per_s_Pa; }, &F::internalLeakage, "",
        "Ci, chamber 1 to 2 (the paper's Ct)"));
    t.push_back(quantity(
        "leakage", "external", D::Leakage, kNonNegative,
        [](PlantSpec& p) -> double& { return p.actuator.externalLeakage_m3_per_s_Pa; }, &F::externalLeakage, "",
        "Ce, each chamber to drain"));
    t.push_back(choice<FrictionModel>(
        "friction", "model", {"lugre", "viscous", "none"},
        [](PlantSpec& p) -> FrictionModel& { return p.actuator.friction; }, nullptr,
        "the modified LuGre of the paper's Eq. 2-3, sigma2 v alone, or none"));
    t.push_back(quantity(
        "friction", "fs", D::Force, kAny, [](PlantSpec& p) -> double& { return p.actuator.lugre.fs_N; }, nullptr, "N",
        "static friction of the Stribeck curve g_s, >= fc"));
    t.push_back(quantity(
        "friction", "fc", D::Force, kPositive, [](PlantSpec& p) -> double& { return p.actuator.lugre.fc_N; }, &F::fc,
        "N", "Coulomb friction"));
    t.push_back(quantity(
        "friction", "b1", D::InverseVelocity, kAny, [](PlantSpec& p) -> double& { return p.actuator.lugre.b1_s_per_m; },
        nullptr, "s/m", "Stribeck shape b1, >= b2"));
    t.push_back(quantity(
        "friction", "b2", D::InverseVelocity, kNonNegative,
        [](PlantSpec& p) -> double& { return p.actuator.lugre.b2_s_per_m; }, nullptr, "s/m", "Stribeck shape b2"));
    t.push_back(quantity(
        "friction", "b3", D::InverseVelocity, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.lugre.b3_s_per_m; }, nullptr, "s/m", "Stribeck shape b3"));
    t.push_back(quantity(
        "friction", "sigma0", D::Stiffness, kStiffness,
        [](PlantSpec& p) -> double& { return p.actuator.lugre.sigma0_N_per_m; }, &F::sigma0, "N/m",
        "bristle stiffness"));
    t.push_back(quantity(
        "friction", "sigma1", D::Damping, kNonNegative,
        [](PlantSpec& p) -> double& { return p.actuator.lugre.sigma1_Ns_per_m; }, nullptr, "N*s/m", "bristle damping"));
    t.push_back(quantity(
        "friction", "sigma2", D::Damping, kNonNegative,
        [](PlantSpec& p) -> double& { return p.actuator.lugre.sigma2_Ns_per_m; }, &F::sigma2, "N*s/m",
        "viscous friction"));
    PlantParameter cap = quantity(
        "friction", "bristle_rate_cap", D::Rate, kPositive,
        [](PlantSpec& p) -> double& { return p.actuator.bristleRateCap_per_s; }, &F::bristleRateCap, "1/s",
        "the bristle's relaxation rate cap (docs/plant.md); inf = exact LuGre");
    cap.allowInfinity = true;
    t.push_back(cap);
}

// <end_stops> and <external_load>.
void loadRows(std::vector<PlantParameter>& t) {
    using F = PlantFields;
    PlantParameter enabled;
    enabled.element = "end_stops";
    enabled.attribute = "enabled";
    enabled.kind = ParameterKind::Boolean;
    enabled.flag = [](PlantSpec& p) -> bool& { return p.actuator.endStops.enabled; };
    enabled.doc = "Hunt-Crossley contacts beyond +-stroke/2";
    t.push_back(enabled);
    t.push_back(quantity(
        "end_stops", "stiffness", D::Stiffness, kStiffness,
        [](PlantSpec& p) -> double& { return p.actuator.endStops.stiffness_N_per_m; }, &F::stopStiffness, "N/m",
        "contact stiffness k: F = k d (1 + c d'), never pulling"));
    t.push_back(quantity(
        "end_stops", "damping", D::InverseVelocity, kNonNegative,
        [](PlantSpec& p) -> double& { return p.actuator.endStops.damping_s_per_m; }, nullptr, "s/m",
        "contact damping c"));
    t.push_back(choice<ExternalLoadType>(
        "external_load", "type", {"none", "constant", "sine"},
        [](PlantSpec& p) -> ExternalLoadType& { return p.externalLoad.type; }, &F::externalLoadType,
        "a force Fe along the rod (the bench; none on a mechanism)"));
    t.push_back(quantity(
        "external_load", "force", D::Force, kAny, [](PlantSpec& p) -> double& { return p.externalLoad.force_N; },
        nullptr, "N", "constant: Fe; sine: its amplitude"));
    t.push_back(quantity(
        "external_load", "frequency", D::AngularFrequency, Range::between(0.0, true, kFrequency.high, true),
        [](PlantSpec& p) -> double& { return p.externalLoad.frequency_rad_per_s; }, &F::loadFrequency, "rad/s",
        "sine: its angular frequency, > 0"));
}

std::vector<PlantParameter> makeTable() {
    std::vector<PlantParameter> t;
    mechanicsAndCylinderRows(t);
    hydraulicsRows(t);
    frictionRows(t);
    loadRows(t);
    return t;
}

// "%.6g" of x, the way every quantity in a message is written.
std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

} // namespace

const std::vector<PlantParameter>& plantParameters() {
    static const std::vector<PlantParameter> table = makeTable();
    return table;
}

std::vector<std::string> plantElements() {
    std::vector<std::string> elements;
    for (const PlantParameter& p : plantParameters())
        if (elements.empty() || elements.back() != p.element) elements.push_back(p.element);
    return elements;
}

const PlantParameter& plantParameter(const std::string& element, const std::string& attribute) {
    for (const PlantParameter& p : plantParameters())
        if (element == p.element && attribute == p.attribute) return p;
    throw std::logic_error("plantParameter: no " + element + "." + attribute + " in the table");
}

Field readQuantityParameter(ElementReader& e, const PlantParameter& row, double& target) {
    return e.quantity(row.attribute, row.dimension, target, row.range, row.allowInfinity);
}

Field readPlantParameter(ElementReader& e, const PlantParameter& row, PlantSpec& p) {
    switch (row.kind) {
        case ParameterKind::Quantity: return readQuantityParameter(e, row, row.quantity(p));
        case ParameterKind::Integer: return e.integer(row.attribute, row.integer(p), row.low, row.high);
        case ParameterKind::Boolean: return e.boolean(row.attribute, row.flag(p));
        case ParameterKind::Choice: {
            std::vector<std::string> names(row.options.begin(), row.options.end());
            int index = -1;
            const Field f = e.choiceIndex(row.attribute, names, index, /*required=*/false);
            if (index >= 0) row.setChoice(p, index);
            return f;
        }
    }
    throw std::logic_error("readPlantParameter: an unknown kind");
}

std::string defaultText(const PlantParameter& row, bool shown) {
    PlantSpec defaults;
    switch (row.kind) {
        case ParameterKind::Quantity: {
            if (!row.quantity || (row.requiredForSingleRod && row.quantity(defaults) == 0)) return "";
            const double si = row.quantity(defaults);
            if (std::isinf(si)) return "inf";
            if (shown && *row.shownUnit) return number(toUnit(si, row.dimension, row.shownUnit)) + " " + row.shownUnit;
            return formatQuantity(si, row.dimension);
        }
        case ParameterKind::Integer: return std::to_string(row.integer(defaults));
        case ParameterKind::Boolean: return row.flag(defaults) ? "true" : "false";
        case ParameterKind::Choice: {
            const char* quote = shown ? "`" : "'";
            return quote + std::string(row.options.at(std::size_t(row.getChoice(defaults)))) + quote;
        }
    }
    throw std::logic_error("defaultText: an unknown kind");
}

std::string plantParameterTable() {
    std::string t = "| `--set plant.` path | default | accepted | what |\n|---|---|---|---|\n";
    for (const PlantParameter& p : plantParameters()) {
        std::string accepted;
        switch (p.kind) {
            case ParameterKind::Quantity: {
                const std::string range = p.range.describe(p.dimension);
                accepted = dimensionNoun(p.dimension) + (range.empty() ? "" : " " + range) +
                           (p.allowInfinity ? ", or inf" : "");
                break;
            }
            case ParameterKind::Integer: accepted = number(double(p.low)) + " to " + number(double(p.high)); break;
            case ParameterKind::Boolean: accepted = "true or false"; break;
            case ParameterKind::Choice:
                for (const char* o : p.options) accepted += (accepted.empty() ? "" : ", ") + std::string("`") + o + "`";
                break;
        }
        std::string def = defaultText(p, /*shown=*/true);
        if (def.empty()) def = p.requiredForSingleRod ? "required" : "–";
        const char* scope = p.scope == CylinderScope::DoubleRod   ? "double rod: "
                            : p.scope == CylinderScope::SingleRod ? "single rod: "
                                                                  : "";
        t += "| `" + p.path() + "` | " + def + " | " + accepted + " | " + scope + p.doc + " |\n";
    }
    return t;
}

} // namespace hydrosim
