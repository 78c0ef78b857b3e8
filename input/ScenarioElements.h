// SPDX-License-Identifier: Apache-2.0
#pragma once
// The readers of a scenario file's elements, shared by the bench's scenarios (input/ScenarioLoader)
// and the mechanisms' (mechanism/MechanismLoader), so that a <plant>, <controller>, <sensor>,
// trajectory or <simulation> means the same and is checked the same wherever it appears.
// Each reads one element through an ElementReader (input/XmlSchema.h) and returns the fields a
// caller needs to blame in a contradiction.
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <memory>
#include <string>
#include <vector>

namespace hydrosim {

// A parsed file and where its elements came from. Not movable: the origin keys on element addresses.
struct XmlDocument {
    explicit XmlDocument(std::string fileName) : origin(std::move(fileName)) {}
    tinyxml2::XMLDocument dom;
    XmlOrigin origin;
    tinyxml2::XMLElement& root() { return *dom.RootElement(); }
};

// text parsed (input/XmlFile.h parseXml), with the root element rootName and nothing after it.
std::unique_ptr<XmlDocument> parseXmlDocument(const std::string& text, const std::string& fileName,
                                              const char* rootName);

// <scenario name=>, by default the file's stem; InputError unless a plain name (isPlainName).
std::string readScenarioName(ElementReader& r);
// Letters, digits and . _ + - only, at most 100, not starting with '.': safe as a folder, a plot
// title and a column prefix.
bool isPlainName(const std::string& name);

// file relative to the directory of referringFile (unless absolute).
std::string resolveBeside(const std::string& referringFile, const std::string& file);

// The plant's fields as read, for the scenario's checks against it: the trajectory amplitude
// against the stroke, the time scales against the sample period.
struct PlantFields {
    Field mass, initialStroke, area, stroke, volume, bulkModulus, airFraction, ps, pr;
    // The cylinder's type and hydraulics model; a single rod's cap-side and rod-side areas (bore
    // and rod, or area1 and area2) and dead volumes.
    Field cylinderType, hydraulics, area1, area2, deadVolumeCap, deadVolumeRod;
    Field ratedFlow, valveFrequency, fc, sigma0, sigma2, bristleRateCap;
    Field stopStiffness, internalLeakage, externalLeakage, loadFrequency;
    Field externalLoadType;
};

// Reads the children of a plant root (a plant file's <plant>, or an inline <plant>); the caller
// finishes r.
PlantSpec readPlant(ElementReader& r, PlantFields& pf);
// The document of <plant file="...">, loaded before validation so that plant.* overrides can be
// written into it. Null for an inline plant.
std::unique_ptr<XmlDocument> loadReferencedPlant(const tinyxml2::XMLElement& plant, const XmlOrigin& referrer);
// A <plant> element, inline or file= (plantDoc, from loadReferencedPlant): the plant it gives,
// its sourceFile set.
PlantSpec readPlantElement(ElementReader& e, const XmlDocument* plantDoc, PlantFields& pf);

// <controller type= Ts=> with its one gains element. Returns the Ts field.
Field readController(ElementReader& r, ControllerSpec& c);

struct TrajectoryFields {
    Field type, amplitude, frequency; // for a table, amplitude is its file=
};
// A trajectory element (type atan_sine, constant, sine or table). value is the dimension of what
// it gives: Length for a stroke, Angle for a joint angle; TrajectorySpec's amplitude_m and
// tableValues_m then hold that dimension's SI unit (rad for an angle).
TrajectoryFields readTrajectory(ElementReader& e, TrajectorySpec& t, Dimension value = Dimension::Length);

// <sensor>; returns its delay_samples field.
Field readSensor(ElementReader& e, SensorParameters& s);

struct SimulationFields {
    Field duration, integrator, outputInterval;
};
SimulationFields readSimulation(ElementReader& e, SimulationSpec& m);

// <expect> (input/ExpectSpec.h). qualifiers: the prefixes an index may take ("boom", "worst" for
// a mechanism; none for the bench); a mechanism also takes a bare index (its worst).
ExpectSpec readExpect(ElementReader& e, const std::vector<std::string>& qualifiers);

// --set overrides written into a scenario's DOM below root (input/ScenarioLoader.h Override), so
// that validation then treats them as the file. A path part "name[key]" selects the child
// <name name="key">, which must exist. skipParts: the first path parts name where root is (as
// "actuator[boom].plant" for the root of that actuator's plant file) and are not followed;
// messages still quote the whole path.
void applyOverrides(tinyxml2::XMLElement& root, XmlOrigin& origin, const std::vector<Override>& overrides,
                    std::size_t skipParts = 0);

// The run's sampling checked: output_interval a multiple of Ts, at least 2 samples, at most the
// samples and output rows a run may hold, fewer delay samples than samples.
void checkSampling(const SimulationSpec& m, const SimulationFields& f, double samplePeriod_s, const Field& ts,
                   int delaySamples, const Field& delay);

} // namespace hydrosim
