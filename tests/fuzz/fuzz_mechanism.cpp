// SPDX-License-Identifier: Apache-2.0
// libFuzzer target over the mechanism loaders (the second of tests/fuzz, built with Simbody and
// urdfdom): URDF files, mechanism scenario files with the checks against the URDF they name, and
// --set overrides on a real mechanism scenario. What loads is then built as the run builds it
// (MechanismSystem: bodies, cylinders and their mounts, the static start, the controllers and
// their load model), since that is where a pose the actuators cannot hold or a cylinder that
// cannot reach its stroke must be refused. The first byte picks the entry point ('0' to '2', see
// below), the rest is the text. Bad input must end in InputError or QuantityError (exit 2); any
// other exception (a Simbody one included), a crash, a leak or undefined behaviour is a finding.
// Built and run by tests/fuzz/run_fuzz.cmake; docs/tests.md "Fuzzing".
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/UrdfMechanism.h>

#include "FuzzText.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#ifndef HYDROSIM_MECHANISM_DIR
#error "HYDROSIM_MECHANISM_DIR: scenarios/mechanisms, so that the URDF references of scenarios resolve"
#endif

namespace {

const std::string kMechanismDir = HYDROSIM_MECHANISM_DIR;

// The three-actuator excavator with the model-based controllers: the overrides' target.
const std::string kBaseFile = kMechanismDir + "/excavator_ofalugre.xml";
const std::string& baseScenarioText() {
    static const std::string text = hydrosim::fuzz::readFile(kBaseFile);
    return text;
}

// As a run builds it, up to its initial state (the static start).
void build(const hydrosim::MechanismSpec& spec) {
    hydrosim::MechanismSystem m(spec, std::vector<std::shared_ptr<hydrosim::SampleSink>>(spec.actuators.size()));
    m.makeInitialState();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        switch (data[0] % 3) {
            case 0: // '0': a mechanism scenario file beside the shipped URDFs
                build(hydrosim::parseMechanismScenario(text, kMechanismDir + "/fuzz-input.xml"));
                break;
            case 1: { // '1': a URDF file, built into a Simbody system with its joint dampers
                hydrosim::UrdfMechanism urdf = hydrosim::parseUrdf(text, kMechanismDir + "/fuzz-input.urdf");
                SimTK::MultibodySystem system;
                SimTK::SimbodyMatterSubsystem matter(system);
                SimTK::GeneralForceSubsystem forces(system);
                urdf.addTo(matter, &forces);
                SimTK::State s = system.realizeTopology();
                system.realize(s, SimTK::Stage::Acceleration);
                break;
            }
            case 2: { // '2': --set overrides, one a line, on the excavator
                std::vector<hydrosim::Override> overrides;
                for (const std::string& l : hydrosim::fuzz::lines(text))
                    overrides.push_back(hydrosim::parseOverride(l));
                build(hydrosim::parseMechanismScenario(baseScenarioText(), kBaseFile, overrides));
                break;
            }
        }
    } catch (const hydrosim::InputError&) {
    } catch (const hydrosim::QuantityError&) {}
    return 0;
}
