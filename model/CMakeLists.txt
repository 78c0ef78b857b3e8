# Simbody assembly: references, the controller adapter.
hydrosim_layer(model
  SOURCES
    AtanSineTrajectory.cpp
    ReferenceTrajectory.cpp
    ControllerEventHandler.cpp
  PUBLIC hydrosim::forces hydrosim::control)
