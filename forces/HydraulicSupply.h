// SPDX-License-Identifier: Apache-2.0
#pragma once
// A supply circuit shared by several HydraulicActuators, as a Simbody force element
// (docs/design/circuits.md "Supply node, pump, relief valve, accumulator"; the physics in
// physics/SupplyNode.h): one node whose pressure Ps the actuators' valves see in place of their
// own ideal supply, fed by a pump, relieved by a relief valve, buffered by an accumulator, and
// drawn on by every valve it feeds (P->A when the spool is positive, P->B when negative).
// Continuous state (a Z variable of the GeneralForceSubsystem): Ps/Ps_highest [-] (Ps in Pa, gauge).
// It applies no force. Add the actuators with feed() before the system's topology is realized.
#include <hydrosim/physics/CircuitEnergy.h>
#include <hydrosim/physics/SupplyParameters.h>

#include <hydrosim/forces/SimbodyAbi.h>
#include <hydrosim/forces/SupplyLink.h>

namespace hydrosim {

class HydraulicActuator;
class HydraulicSupplyImpl;

class HydraulicSupply : public SimTK::Force::Custom {
public:
    // std::invalid_argument for parameters outside their physical range.
    HydraulicSupply(SimTK::GeneralForceSubsystem& forces, const SupplyParameters& params);
    HydraulicSupply() = default;

    const SupplyParameters& getParameters() const;
    // The actuator's valve draws from this node from now on (its own supply pressure is then only
    // the scale of its pressure states and its static start's P1 + P2 = Ps + Pr).
    void feed(HydraulicActuator& actuator);

    // Needs a state realized to Stage::Model.
    void setPressure(SimTK::State& s, double Ps_Pa) const;
    // The node's steady pressure with every valve centred: pump flow = relief flow [Pa] (a
    // load-sensing pump's standby).
    double getSteadyPressure() const;
    // The highest steady pressure it holds [Pa]: the steady one, or a load-sensing pump's cut-off
    // (where its actuators' pressure states are scaled and their static start is set).
    double getHighestPressure() const;
    // Where the pump's power goes at s (physics/CircuitEnergy.h); needs Stage::Velocity. Their
    // integrals over a run are run/EnergyLedger's.
    CircuitPowers getPowers(const SimTK::State& s) const;
    double getPressure(const SimTK::State& s) const; // [Pa]
    // The pump's (needs Stage::Velocity: a load-sensing pump reads its valves) and the relief's flows
    // [m^3/s], the accumulator's oil [m^3].
    double getPumpFlow(const SimTK::State& s) const;
    double getReliefFlow(const SimTK::State& s) const;
    double getAccumulatorOil(const SimTK::State& s) const;
    // Needs Stage::Velocity: what the valves it feeds draw, in all [m^3/s].
    double getDrawnFlow(const SimTK::State& s) const;

    // Its pressure, for the actuators it feeds (forces/SupplyLink.h).
    const SupplyPressureSource& pressureSource() const;

private:
    const HydraulicSupplyImpl& impl() const;
};

} // namespace hydrosim
