# SPDX-License-Identifier: Apache-2.0
# The Simbody force element.
hydrosim_layer(forces SOURCES HydraulicActuator.cpp HydraulicSupply.cpp PUBLIC hydrosim::physics SimTKsimbody)
hydrosim_match_simbody_ndebug(hydrosim_forces ${HYDROSIM_SIMBODY_NDEBUG})
