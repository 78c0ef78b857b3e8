// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/BenchMechanism.h>

#include <hydrosim/model/BenchSystem.h>

#include <memory>
#include <string>

namespace hydrosim {

namespace {

// BenchSystem's slider as URDF would give it: a massless "world" root (Ground) and the load on a
// prismatic joint along x whose frame is kMidLength_m out. Its inertia only has to be valid (the
// load only translates): M times the unit inertia, as BenchSystem's.
UrdfMechanism slider(double mass_kg, const std::string& file) {
    UrdfLink world, load;
    world.name = "world";
    world.massless = true;
    load.name = "load";
    load.parentJoint = "rod";
    load.massProperties = SimTK::MassProperties(mass_kg, SimTK::Vec3(0), SimTK::Inertia(mass_kg));
    UrdfJoint rod;
    rod.name = "rod";
    rod.type = UrdfJointType::Prismatic;
    rod.parentLink = "world";
    rod.childLink = "load";
    rod.X_PJ = SimTK::Transform(SimTK::Vec3(BenchSystem::kMidLength_m, 0, 0));
    rod.axis = SimTK::UnitVec3(1, 0, 0);
    rod.numQ = rod.numU = 1;
    return UrdfMechanism::fromParts("bench", file + " (its bench as a slider)", {world, load}, {rod});
}

} // namespace

MechanismSpec benchAsMechanism(const ScenarioSpec& bench) {
    MechanismSpec m;
    m.name = bench.name;
    m.sourceFile = bench.sourceFile;
    m.urdf = std::make_shared<const UrdfMechanism>(slider(bench.plant.mass_kg, bench.sourceFile));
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
    m.bench = std::make_shared<const ScenarioSpec>(bench);
    return m;
}

} // namespace hydrosim
