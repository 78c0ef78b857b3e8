# SPDX-License-Identifier: Apache-2.0
# Running a scenario: its Simbody system (one builder for the bench and the mechanisms: a
# mechanism's bodies from its URDF's links and joints, its cylinders, controllers and their load
# model; the bench as the mechanism with one slider), the simulation with its checks, the indexes.
hydrosim_layer(run
  SOURCES
    ScenarioParts.cpp
    RunRecorder.cpp
    Simulation.cpp
    IntegratorFailure.cpp
    Metrics.cpp
    MemoryLimit.cpp
    UrdfMechanism.cpp
    JointFriction.cpp
    PoseAssembly.cpp
    KinematicMap.cpp
    ActuatorJacobian.cpp
    StaticForces.cpp
    CoordinateMotion.cpp
    StrokeReference.cpp
    MechanismSystem.cpp
    MechanismSimulation.cpp
    OutputColumns.cpp
    MechanismLoadModel.cpp
    BenchMechanism.cpp
    EnergyLedger.cpp
  PUBLIC hydrosim::model hydrosim::input)
