# SPDX-License-Identifier: Apache-2.0
# Mechanisms driven by the actuators, the optional top layer (it needs urdfdom): URDF files read
# with urdfdom (the lines for messages with tinyxml2) and built as Simbody MobilizedBodies; their
# kinematics and statics; mechanism scenario files, their Simbody system, run and outputs. urdfdom
# stays out of the headers: consumers link it, never include it.
hydrosim_layer(mechanism
  SOURCES
    UrdfMechanism.cpp
    UrdfReader.cpp
    KinematicMap.cpp
    ActuatorJacobian.cpp
    StaticForces.cpp
    CoordinateMotion.cpp
    StrokeReference.cpp
    BenchMechanism.cpp
    MechanismLoader.cpp
    MechanismSystem.cpp
    MechanismSimulation.cpp
    MechanismLoadModel.cpp
    MechanismOutputs.cpp
    MechanismComparison.cpp
  PUBLIC hydrosim::report hydrosim::run hydrosim::model hydrosim::forces hydrosim::input)
target_link_libraries(hydrosim_mechanism PRIVATE urdfdom::urdfdom_model)
