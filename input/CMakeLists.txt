# SPDX-License-Identifier: Apache-2.0
# Scenario and plant files: what they say (specs), units, the strict XML reader, the loader.
hydrosim_layer(input
  SOURCES
    ScenarioSpec.cpp
    Units.cpp
    XmlSchema.cpp
    XmlFile.cpp
    ScenarioLoader.cpp
    ScenarioElements.cpp
    PlantParameter.cpp
    PlantReader.cpp
    ControllerReader.cpp
    TimeScales.cpp
    Overrides.cpp
  PUBLIC hydrosim::control hydrosim::physics tinyxml2::tinyxml2)
