# Controllers, their estimators and numerics; no Simbody (a controller could run on a rig).
hydrosim_layer(control
  SOURCES
    PIController.cpp
    Sensor.cpp
    ESOController.cpp
    OFALuGreController.cpp
    estimators/VelocityObserver.cpp
    estimators/DualFrictionObserver.cpp
    estimators/ExtendedStateObserver.cpp
    numerics/ExactDiscretization.cpp
  PUBLIC hydrosim::physics Eigen3::Eigen)
