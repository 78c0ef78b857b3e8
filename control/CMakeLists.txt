# SPDX-License-Identifier: Apache-2.0
# Controllers, their estimators and numerics; no Simbody (a controller could run on a rig).
hydrosim_layer(control
  SOURCES
    PIController.cpp
    Sensor.cpp
    ComposedController.cpp
    ControllerComposition.cpp
    ControllerFactory.cpp
    AtanSineReference.cpp
    estimators/PaperStateEstimator.cpp
    estimators/ESOStateEstimator.cpp
    estimators/PressureChannelIdentifier.cpp
    estimators/PayloadWeigher.cpp
    friction/LuGreCompensation.cpp
    friction/NominalFriction.cpp
    friction/ViscousCompensation.cpp
    friction/NoFriction.cpp
    adaptation/ProjectionAdaptation.cpp
    estimators/VelocityObserver.cpp
    estimators/DualFrictionObserver.cpp
    estimators/ExtendedStateObserver.cpp
    numerics/ExactDiscretization.cpp
  PUBLIC hydrosim::physics Eigen3::Eigen)
