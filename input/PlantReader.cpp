// SPDX-License-Identifier: Apache-2.0
// A plant, from its file or an inline <plant>: each element's attributes as the table of
// input/PlantParameter.h declares them, then the checks across that element's fields.
#include <hydrosim/input/PlantParameter.h>
#include <hydrosim/input/ReaderSupport.h>
#include <hydrosim/input/ScenarioElements.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace hydrosim {

using tinyxml2::XMLElement;

namespace {

using D = Dimension;

// The Stribeck curve's checks across its fields, for a plant's <friction> and a controller's <nominal>.
void checkStribeckCurve(const LuGreParameters& f, const Field& fs, const Field& fc, const Field& b1, const Field& b2) {
    if (!(f.fs_N >= f.fc_N)) failContradiction(fs, {fc}, "a force >= fc = " + formatQuantity(f.fc_N, D::Force));
    if (!(f.b1_s_per_m >= f.b2_s_per_m))
        failContradiction(b1, {b2}, "an inverse velocity >= b2 = " + formatQuantity(f.b2_s_per_m, D::InverseVelocity));
}

} // namespace

std::pair<Field, Field> readStribeckCurve(ElementReader& e, LuGreParameters& f) {
    // The plant's rows, read into a plant that carries f, so that each field is declared once.
    PlantSpec carrier;
    carrier.actuator.lugre = f;
    auto read = [&](const char* attribute) {
        return readPlantParameter(e, plantParameter("friction", attribute), carrier);
    };
    const Field fs = read("fs"), fc = read("fc"), b1 = read("b1"), b2 = read("b2");
    read("b3");
    const Field sigma0 = read("sigma0");
    f = carrier.actuator.lugre;
    checkStribeckCurve(f, fs, fc, b1, b2);
    return {fc, sigma0};
}

namespace {

// A single rod's attribute that its geometry needs; why: what it gives, for the message.
void requireForSingleRod(const Field& f, const std::string& why) {
    if (!f.present) throw InputError(f.where + ": " + f.name() + " is required for a single_rod cylinder" + why);
}

// The other cylinder type's attribute, consumed as text, unparsed, and refused if it is there: a
// file that names both types' geometry says two different things.
void refuseOtherType(ElementReader& e, const PlantParameter& row, const ActuatorParameters& a, const PlantFields& pf) {
    std::string ignored;
    const Field f = e.text(row.attribute, ignored);
    if (!f.present) return;
    const std::string type = a.doubleRod() ? "double_rod" : "single_rod";
    const std::string geometry = a.doubleRod()
                                     ? "area, stroke and total_volume"
                                     : "stroke, bore and rod (or area1 and area2), dead_volume_cap and dead_volume_rod";
    failContradiction(
        f, {pf.cylinderType},
        std::string("no ") + row.attribute + " on a " + type + " cylinder, which is given by " + geometry);
}

// What an element's rows gave, by attribute: every field as read, for the checks across them, and
// the values no member takes (a single rod's bore, rod, area1, area2) for its reader to combine.
struct ReadRows {
    std::map<std::string, Field> fields;
    std::map<std::string, double> combined;
    const Field& field(const char* a) const { return fields.at(a); }
    double value(const char* a) const { return combined.at(a); }
};

// Every row of element, in the table's order.
ReadRows readRows(ElementReader& e, const std::string& element, PlantSpec& p, PlantFields& pf) {
    ReadRows read;
    for (const PlantParameter& row : plantParameters()) {
        if (element != row.element) continue;
        if (!row.appliesTo(p.actuator.doubleRod())) {
            refuseOtherType(e, row, p.actuator, pf);
        } else if (row.kind == ParameterKind::Quantity && !row.quantity) {
            double value = 0;
            read.fields[row.attribute] = readQuantityParameter(e, row, value);
            read.combined[row.attribute] = value;
        } else {
            const Field f = readPlantParameter(e, row, p);
            read.fields[row.attribute] = f;
            if (row.field) pf.*row.field = f;
        }
    }
    return read;
}

// A single rod's cap-side and rod-side areas: from bore and rod, or area1 and area2, not both.
void combineSingleRodAreas(const ReadRows& c, ActuatorParameters& a, PlantFields& pf) {
    const Field &boreField = c.field("bore"), &rodField = c.field("rod"), &area1Field = c.field("area1"),
                &area2Field = c.field("area2");
    const double bore = c.value("bore"), rod = c.value("rod"), area1 = c.value("area1"), area2 = c.value("area2");
    const bool diameters = boreField.present || rodField.present, areas = area1Field.present || area2Field.present;
    if (diameters && areas)
        failContradiction(area1Field.present ? area1Field : area2Field, {boreField.present ? boreField : rodField},
                          "the areas given one way only: bore and rod, or area1 and area2, not both");
    if (!areas) {
        const std::string why = " (its areas are given by bore and rod, or by area1 and area2)";
        requireForSingleRod(boreField, why);
        requireForSingleRod(rodField, why);
        if (!(rod < bore))
            failContradiction(rodField, {boreField}, "a diameter < bore = " + formatQuantity(bore, D::Length));
        a.capArea_m2 = ActuatorParameters::circleArea_m2(bore);
        a.annulusArea_m2 = a.capArea_m2 - ActuatorParameters::circleArea_m2(rod);
        pf.area1 = boreField;
        pf.area2 = rodField;
    } else {
        const std::string why = " (area1 the cap side's, area2 the rod side's annulus)";
        requireForSingleRod(area1Field, why);
        requireForSingleRod(area2Field, why);
        if (!(area2 <= area1))
            failContradiction(area2Field, {area1Field},
                              "an annulus area <= area1 = " + formatQuantity(area1, D::Area) +
                                  " (the rod side's area is the cap side's less the rod's)");
        a.capArea_m2 = area1;
        a.annulusArea_m2 = area2;
        pf.area1 = area1Field;
        pf.area2 = area2Field;
    }
}

// <cylinder>, once its rows are read: a double rod is given by area, stroke and total_volume (the
// table's defaults); a single rod by its stroke, its areas one way and both dead volumes.
void checkCylinder(const ReadRows& c, ActuatorParameters& a, PlantFields& pf) {
    if (a.doubleRod()) return;
    if (a.hydraulics == HydraulicsModel::LoadPressure)
        failContradiction(pf.hydraulics, {pf.cylinderType},
                          "two_chamber: the reduced load_pressure plant (paper Eq. 4-5) is the double-rod cylinder's");
    combineSingleRodAreas(c, a, pf);
    const std::string why = " (the chamber's volume with the rod at that end of the stroke, lines included)";
    for (const PlantParameter& row : plantParameters())
        if (row.requiredForSingleRod) requireForSingleRod(pf.*row.field, why);
}

// Each field as an absent element leaves it, the default named, for the checks that blame it.
void defaultPlantFields(const ElementReader& r, PlantFields& pf) {
    for (const PlantParameter& row : plantParameters())
        if (row.field) pf.*row.field = r.absentField(row.element, row.attribute, defaultText(row, /*shown=*/false));
}

// The checks across one element's fields, after its rows.
void checkElement(const std::string& element, const ReadRows& r, PlantSpec& p, PlantFields& pf) {
    if (element == "cylinder") checkCylinder(r, p.actuator, pf);
    if (element == "friction")
        checkStribeckCurve(p.actuator.lugre, r.field("fs"), r.field("fc"), r.field("b1"), r.field("b2"));
    if (element == "external_load" && p.externalLoad.type == ExternalLoadType::Sine &&
        !(p.externalLoad.frequency_rad_per_s > 0))
        fail(pf.loadFrequency, "an angular frequency > 0 rad/s for <external_load type=\"sine\">");
}

// The plant's checks across its elements.
void checkPlant(const PlantSpec& p, const PlantFields& pf) {
    const ActuatorParameters& a = p.actuator;
    const Field &volume = pf.volume, &area = pf.area, &stroke = pf.stroke, &ps = pf.ps, &pr = pf.pr,
                &initialStroke = pf.initialStroke;
    // A single rod's dead volumes are > 0, so neither chamber empties within the stroke.
    if (a.doubleRod() && !(a.totalVolume_m3 > a.area_m2 * a.stroke_m))
        failContradiction(volume, {area, stroke},
                          "a volume > area*stroke = " + formatQuantity(a.area_m2 * a.stroke_m, D::Volume) +
                              ", else a chamber empties at an end of the stroke");
    if (a.airFraction > 0 && a.hydraulics == HydraulicsModel::LoadPressure)
        failContradiction(pf.airFraction, {pf.hydraulics},
                          "0 with the reduced load_pressure plant, which has no chamber pressures of its own (the "
                          "two_chamber plant gives each chamber its modulus)");
    if (!(a.supplyPressure_Pa > a.returnPressure_Pa))
        failContradiction(ps, {pr}, "a pressure > Pr = " + formatQuantity(a.returnPressure_Pa, D::Pressure));
    if (!(std::abs(p.initialStroke_m) < a.halfStroke_m()))
        failContradiction(initialStroke, {stroke},
                          "|initial_stroke| < stroke/2 = " + formatQuantity(a.halfStroke_m(), D::Length));
}

} // namespace

PlantSpec readPlant(ElementReader& r, PlantFields& pf) {
    PlantSpec p;
    defaultPlantFields(r, pf);
    for (const std::string& element : plantElements())
        r.child(element.c_str(), [&](ElementReader& e) { checkElement(element, readRows(e, element, p, pf), p, pf); });
    checkPlant(p, pf);
    return p;
}

std::unique_ptr<XmlDocument> loadReferencedPlant(const XMLElement& plant, const XmlOrigin& scenario) {
    ElementReader r(plant, scenario);
    std::string file;
    const Field f = r.text("file", file);
    if (!f.present) return nullptr;
    if (file.empty()) fail(f, "the name of a plant file");
    const std::string path = resolveBeside(scenario.fileName(), file);
    std::string text, why;
    if (!readInputFile(path, text, why)) fail(f, "a readable plant file (" + path + ": " + why + ")");
    return parseXmlDocument(text, path, "plant");
}

PlantSpec readPlantElement(ElementReader& e, const XmlDocument* plantDoc, PlantFields& pf) {
    std::string file;
    const Field fileField = e.text("file", file);
    if (!plantDoc) {
        PlantSpec p = readPlant(e, pf);
        p.sourceFile = e.origin().fileName();
        return p;
    }
    if (const XMLElement* c = e.firstChildElement())
        fail(fileField, "either file= or inline plant elements, not both (<" + std::string(c->Name()) + "> at " +
                            e.origin().locate(*c) + ")");
    ElementReader plant(*plantDoc->dom.RootElement(), plantDoc->origin);
    PlantSpec p = readPlant(plant, pf);
    plant.finish();
    p.sourceFile = plantDoc->origin.fileName();
    return p;
}

} // namespace hydrosim
