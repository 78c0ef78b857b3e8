// SPDX-License-Identifier: Apache-2.0
// The top-level parse only: a scenario's elements in their order, --set overrides routed to the
// scenario's DOM or the plant's, and the checks across elements; each element's reader is elsewhere.
#include <hydrosim/input/ScenarioLoader.h>

#include <hydrosim/input/ReaderSupport.h>
#include <hydrosim/input/ScenarioElements.h>
#include <hydrosim/input/TimeScales.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <memory>
#include <string>
#include <vector>

namespace hydrosim {

using tinyxml2::XMLElement;

namespace {

using D = Dimension;

ScenarioSpec readScenario(ElementReader& r, const XmlDocument* plantDoc) {
    ScenarioSpec s;
    s.sourceFile = r.origin().fileName();
    s.name = readScenarioName(r);

    PlantFields pf;
    Field ts, delay;
    r.requiredChild("plant", [&](ElementReader& e) { s.plant = readPlantElement(e, plantDoc, pf); });
    TrajectoryFields trajectory;
    r.requiredChild("trajectory", [&](ElementReader& e) { trajectory = readTrajectory(e, s.trajectory); });
    const Field &amplitude = trajectory.amplitude, &trajectoryType = trajectory.type, &frequency = trajectory.frequency;
    r.requiredChild("controller", [&](ElementReader& e) { ts = readController(e, s.controller); });
    r.child("sensor", [&](ElementReader& e) { delay = readSensor(e, s.sensor); });
    SimulationFields sim;
    r.requiredChild("simulation", [&](ElementReader& e) { sim = readSimulation(e, s.simulation); });
    const Field &duration = sim.duration, &integrator = sim.integrator;
    r.child("expect", [&](ElementReader& e) { s.expect = readExpect(e, {kBenchActuatorName, "worst"}); });
    r.finish();

    const double halfStroke = s.plant.actuator.halfStroke_m();
    if (!(s.trajectory.peak_m() < halfStroke))
        failContradiction(
            amplitude, {pf.stroke},
            std::string(s.trajectory.type == TrajectoryType::Table ? "a table whose |x| stays" : "|amplitude|") +
                " < stroke/2 = " + formatQuantity(halfStroke, D::Length) + " of the plant");
    checkSampling(s.simulation, sim, s.controller.samplePeriod_s, ts, s.sensor.delaySamples, delay);
    // The indexes are taken over the reference's last period: a shorter run would give them over
    // part of one, which compares with nothing. 1e-5 relative is the 6 digits the message shows
    // the period with, so that the value it names is accepted.
    const double period = s.trajectory.period_s();
    if (!(s.simulation.duration_s >= period * (1 - 1e-5))) {
        if (s.trajectory.type == TrajectoryType::Table)
            failContradiction(
                duration, {amplitude},
                "at least the table's span " + formatQuantity(period, D::Time) + " (the indexes are taken over it)");
        if (s.trajectory.type == TrajectoryType::AtanSine || s.trajectory.type == TrajectoryType::Sine)
            failContradiction(duration, {frequency},
                              "at least one reference period 2*pi/w = " + formatQuantity(period, D::Time) +
                                  " (the indexes are taken over the last period)");
        failContradiction(duration, {trajectoryType},
                          "at least " + formatQuantity(period, D::Time) +
                              " (the indexes of a constant reference are taken over the last second)");
    }
    checkTimeScales(s, pf, ts, integrator);
    return s;
}

} // namespace

ScenarioSpec parseScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                           const std::vector<Override>& overrides) {
    const auto scenario = parseXmlDocument(xmlText, fileNameForMessages, "scenario");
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
    ScenarioSpec s = readScenario(reader, plantDoc.get());
    s.designPlant = s.plant;
    if (!plantTargets.empty()) {
        // The design model's plant: the file's, read again from a document that has only the
        // overrides outside the plant (so plant.file= too). A plant only overrides make is the
        // design's as well.
        const auto fresh = parseXmlDocument(xmlText, fileNameForMessages, "scenario");
        for (const Target& t : scenarioTargets)
            applyOverride(fresh->root(), fresh->origin, t.elements, t.attribute, t.value, t.setText);
        if (const XMLElement* p = fresh->root().FirstChildElement("plant")) {
            const auto doc = loadReferencedPlant(*p, fresh->origin);
            ElementReader plant(*p, fresh->origin);
            PlantFields pf;
            s.designPlant = readPlantElement(plant, doc.get(), pf);
            if (!doc) plant.finish();
        }
    }
    if (s.controller.designBulkModulus_Pa > 0)
        s.designPlant.actuator.bulkModulus_Pa = s.controller.designBulkModulus_Pa;
    return s;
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
    const auto doc = parseXmlDocument(xmlText, fileNameForMessages, "plant");
    ElementReader reader(doc->root(), doc->origin);
    PlantFields fields;
    PlantSpec p = readPlant(reader, fields);
    reader.finish();
    p.sourceFile = fileNameForMessages;
    return p;
}

} // namespace hydrosim
