// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/EnergyLedger.h>

#include <hydrosim/physics/SupplyNode.h>

namespace hydrosim {

void EnergyLedger::reset() {
    started_ = false;
    energy_ = CircuitEnergy();
}

void EnergyLedger::at(const SimTK::State& s) {
    system_.realize(s, SimTK::Stage::Velocity);
    CircuitPowers now = supply_.getPowers(s);
    Ps_Pa_ = supply_.getPressure(s);
    if (started_) energy_.add(last_, now, s.getTime() - t_s_);
    else {
        energy_.add(now, now, 0); // sized, still zero
        Ps0_Pa_ = Ps_Pa_;
    }
    started_ = true;
    t_s_ = s.getTime();
    last_ = std::move(now);
}

CircuitEnergy EnergyLedger::energy() const {
    CircuitEnergy e = energy_;
    const SupplyNode node(supply_.getParameters());
    e.nodeStored_J = node.nodeStoredEnergy_J(Ps_Pa_) - node.nodeStoredEnergy_J(Ps0_Pa_);
    e.accumulatorStored_J = node.accumulatorStoredEnergy_J(Ps_Pa_) - node.accumulatorStoredEnergy_J(Ps0_Pa_);
    return e;
}

} // namespace hydrosim
