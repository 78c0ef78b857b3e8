# SPDX-License-Identifier: Apache-2.0
# Mechanism files, the optional layer that needs urdfdom: URDF files read with urdfdom (the lines
# for messages with tinyxml2) into run/UrdfMechanism; mechanism scenario files checked against
# their URDF into run/MechanismSpec; a mechanism run's outputs and the comparison of its four
# controllers. urdfdom stays out of the headers: consumers link it, never include it.
hydrosim_layer(mechanism
  SOURCES
    UrdfReader.cpp
    UrdfFile.cpp
    MechanismLoader.cpp
    MechanismOutputs.cpp
    MechanismComparison.cpp
  PUBLIC hydrosim::report hydrosim::run hydrosim::model hydrosim::forces hydrosim::input)
target_link_libraries(hydrosim_mechanism PRIVATE urdfdom::urdfdom_model)
