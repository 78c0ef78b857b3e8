# SPDX-License-Identifier: Apache-2.0
# Mechanism files, the optional layer that needs urdfdom: URDF files read with urdfdom (the lines
# for messages with tinyxml2) into run/UrdfMechanism; mechanism scenario files checked against
# their URDF into run/MechanismSpec, and any scenario file loaded as a MechanismSpec; the comparison
# of a mechanism's four controllers. urdfdom stays out of the headers: consumers link it, never include it.
hydrosim_layer(mechanism
  SOURCES
    UrdfReader.cpp
    UrdfFile.cpp
    MechanismLoader.cpp
    MechanismComparison.cpp
  PUBLIC hydrosim::report hydrosim::run hydrosim::model hydrosim::forces hydrosim::input)
target_link_libraries(hydrosim_mechanism PRIVATE urdfdom::urdfdom_model)
