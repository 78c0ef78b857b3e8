# SPDX-License-Identifier: Apache-2.0
# Simbody-free physics shared by the plant and the controllers: parameters, the fluid, LuGre,
# orifice flow, and the plant's components (cylinder chambers, servo valve, end stops), each
# evaluating its own rates; forces/HydraulicActuator is the Simbody adapter over them.
hydrosim_layer(physics SOURCES ServoValve.cpp TwoChamberCylinder.cpp SupplyNode.cpp)
