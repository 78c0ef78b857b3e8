// SPDX-License-Identifier: Apache-2.0
#pragma once
// A circuit's energy over a run (physics/CircuitEnergy.h): the trapezoid over every internal step
// of the integrator, of the powers HydraulicSupply::getPowers gives at the step's ends, and at a
// controller's sample from the powers just before its command to those just after, so that a
// command's jump (an ideal spool's) is not smeared over the step. Kept outside the integrator: as
// Z variables its integrals would enter the integrator's RMS error norm and move every step.
// The node's and the accumulator's stored energies are functions of Ps (physics/SupplyNode.h):
// their changes are taken from the first and last states, not summed, so that the balance's
// residual is the integration's error. A chamber's is summed: with its volume moving, the
// chamber equation's p~ (V/b) P' is the power of no function of the state.
#include <hydrosim/forces/HydraulicSupply.h>
#include <hydrosim/physics/CircuitEnergy.h>

#include <hydrosim/forces/SimbodyAbi.h>

namespace hydrosim {

class EnergyLedger {
public:
    EnergyLedger(const SimTK::MultibodySystem& system, const HydraulicSupply& supply)
        : system_(system), supply_(supply) {}

    void reset();
    // The powers at s (realized here to Stage::Velocity) close the interval since the last call.
    void at(const SimTK::State& s);
    CircuitEnergy energy() const;

private:
    const SimTK::MultibodySystem& system_;
    const HydraulicSupply& supply_;
    bool started_ = false;
    double t_s_ = 0, Ps0_Pa_ = 0, Ps_Pa_ = 0;
    CircuitPowers last_;
    CircuitEnergy energy_;
};

} // namespace hydrosim
