// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/BenchMechanism.h>

#include <hydrosim/model/BenchSystem.h>

#include <cstdio>
#include <memory>
#include <string>

namespace hydrosim {

namespace {

// %.17g: the mass read back is the scenario's, to the bit.
std::string exact(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

// The slider of BenchSystem: its inertia only has to be valid (the load only translates), M times
// the unit inertia as there.
std::string sliderUrdf(double mass_kg) {
    const std::string m = exact(mass_kg);
    return "<robot name=\"bench\">\n  <link name=\"world\"/>\n  <link name=\"load\">\n    <inertial><mass value=\"" +
           m + "\"/><inertia ixx=\"" + m + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + m + "\" iyz=\"0\" izz=\"" + m +
           "\"/></inertial>\n  </link>\n  <joint name=\"rod\" type=\"prismatic\">\n    <origin xyz=\"" +
           exact(BenchSystem::kMidLength_m) +
           " 0 0\"/>\n    <parent link=\"world\"/><child link=\"load\"/>\n    <axis xyz=\"1 0 0\"/>\n"
           "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n</robot>\n";
}

} // namespace

MechanismSpec benchAsMechanism(const ScenarioSpec& bench) {
    MechanismSpec m;
    m.name = bench.name;
    m.sourceFile = bench.sourceFile;
    m.urdf = std::make_shared<const UrdfMechanism>(
        UrdfMechanism::parse(sliderUrdf(bench.plant.mass_kg), bench.sourceFile + " (its bench as a slider)"));
    m.initialPose = {bench.plant.initialStroke_m};
    MechanismActuatorSpec a;
    a.name = kBenchActuatorName;
    a.where = bench.sourceFile;
    a.plant = bench.plant;
    a.designPlant = bench.designPlant;
    a.barrel = {"world", SimTK::Vec3(0)};
    a.rod = {"load", SimTK::Vec3(0)};
    a.midLengthAtInitialPose = false;
    a.midLength_m = BenchSystem::kMidLength_m;
    a.midLengthWhere = bench.sourceFile;
    a.controller = bench.controller;
    a.sensor = bench.sensor;
    a.designMass_kg = bench.designPlant.mass_kg;
    a.strokeOffset = bench.trajectory;
    a.strokeWhere = bench.sourceFile + ": <trajectory>";
    a.strokeFromMidStroke = true;
    m.actuators.push_back(std::move(a));
    m.referenceWhere = bench.sourceFile;
    m.simulation = bench.simulation;
    m.expect = bench.expect;
    return m;
}

} // namespace hydrosim
