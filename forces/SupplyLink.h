// SPDX-License-Identifier: Apache-2.0
#pragma once
// How a HydraulicSupply and the HydraulicActuators it feeds see each other, through their
// implementations, which live in the same GeneralForceSubsystem and go with it. Plain pointers,
// not Force handles: Simbody's handles count references, and two that held each other would keep
// the whole system alive.
#include <hydrosim/forces/SimbodyAbi.h>

namespace hydrosim {

struct ActuatorReadout;

// The node's pressure Ps [Pa, gauge] at a state (its Z variable).
class SupplyPressureSource {
public:
    virtual ~SupplyPressureSource() = default;
    virtual double supplyPressure_Pa(const SimTK::State& s) const = 0;
};

// What a fed actuator shows its supply at a state (needs Stage::Velocity): what its valve draws,
// its load signal and where its power goes (ActuatorReadout's supplyFlow_m3_per_s, fedPressure_Pa,
// powers).
class SupplyDraw {
public:
    virtual ~SupplyDraw() = default;
    virtual const ActuatorReadout& supplyReadout(const SimTK::State& s) const = 0;
};

} // namespace hydrosim
