# SPDX-License-Identifier: Apache-2.0
# Simbody-free physics shared by the plant and the controllers: parameters, LuGre, orifice flow.
hydrosim_layer(physics)
