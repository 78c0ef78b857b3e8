# Mechanisms from URDF files: read with urdfdom (the lines for messages with tinyxml2), built as
# Simbody MobilizedBodies; their kinematics, statics and scenario files. urdfdom stays out of the
# headers: consumers link it, never include it.
hydrosim_layer(mechanism SOURCES UrdfMechanism.cpp KinematicMap.cpp StaticForces.cpp ActuatorJacobian.cpp MechanismLoader.cpp
               CoordinateMotion.cpp StrokeReference.cpp
               PUBLIC hydrosim::model hydrosim::forces hydrosim::spec)
target_link_libraries(hydrosim_mechanism PRIVATE urdfdom::urdfdom_model)
