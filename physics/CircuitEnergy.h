// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a supply circuit's pump power goes (docs/design/circuits.md "Energy"), pressures from the
// tank: at one instant [W] (CircuitPowers, from physics/SupplyNode.h and each fed actuator's
// physics/ActuatorPowers.h) and over a run [J] (CircuitEnergy, their time integrals). The pump's
// work goes into the rods, the valves', the relief's and the leakage's losses and the stored
// energy of the oil, the air and the accumulator's gas; what is left, residual_J(), is the
// integrator's and the quadrature's error. No state.
#include <hydrosim/physics/ActuatorPowers.h>

#include <vector>

namespace hydrosim {

struct CircuitPowers {
    double pump_W = 0; // p~s Q_pump, delivered (the shaft's is that over the pump's efficiency)
    double relief_W = 0; // p~s Q_relief
    double nodeStorage_W = 0; // p~s (V_s/b(Ps)) Ps': the node's oil (and air)
    double accumulatorStorage_W = 0; // p~s C_acc(Ps) Ps': the gas
    std::vector<ActuatorPowers> actuators; // in the order the circuit feeds them
};

struct CircuitEnergy {
    struct Actuator {
        double rodWork_J = 0, valveLoss_J = 0, leakageLoss_J = 0, chamberStored_J = 0;
    };
    double pumpWork_J = 0, reliefLoss_J = 0, nodeStored_J = 0, accumulatorStored_J = 0;
    std::vector<Actuator> actuators;

    // The trapezoid from powers a to powers b over h_s [s].
    void add(const CircuitPowers& a, const CircuitPowers& b, double h_s) {
        const double k = 0.5 * h_s;
        pumpWork_J += k * (a.pump_W + b.pump_W);
        reliefLoss_J += k * (a.relief_W + b.relief_W);
        nodeStored_J += k * (a.nodeStorage_W + b.nodeStorage_W);
        accumulatorStored_J += k * (a.accumulatorStorage_W + b.accumulatorStorage_W);
        actuators.resize(a.actuators.size());
        for (std::size_t i = 0; i < actuators.size(); ++i) {
            const ActuatorPowers &p = a.actuators[i], &q = b.actuators[i];
            Actuator& e = actuators[i];
            e.rodWork_J += k * (p.rod_W + q.rod_W);
            e.valveLoss_J += k * (p.valveLoss_W + q.valveLoss_W);
            e.leakageLoss_J += k * (p.leakageLoss_W + q.leakageLoss_W);
            e.chamberStored_J += k * (p.chamberStorage_W + q.chamberStorage_W);
        }
    }

    // Over every actuator: total(&Actuator::rodWork_J) is the work on all the rods.
    double total(double Actuator::*field) const {
        double w = 0;
        for (const Actuator& a : actuators) w += a.*field;
        return w;
    }
    // The change of stored energy: node, accumulator and every actuator's chambers.
    double storedChange_J() const { return nodeStored_J + accumulatorStored_J + total(&Actuator::chamberStored_J); }
    double residual_J() const {
        return pumpWork_J - reliefLoss_J - total(&Actuator::rodWork_J) - total(&Actuator::valveLoss_J) -
               total(&Actuator::leakageLoss_J) - storedChange_J();
    }
};

} // namespace hydrosim
