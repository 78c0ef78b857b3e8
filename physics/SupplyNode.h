// SPDX-License-Identifier: Apache-2.0
#pragma once
// One supply node shared by several valves (docs/design/circuits.md "Supply node, pump, relief
// valve, accumulator"): its pressure Ps [Pa, gauge] rises with what the pump delivers and falls
// with what the relief valve passes and the valves draw,
//   Ps' = (Q_pump - Q_relief - sum Q_S,i) / (V_s/b_eff(Ps) + C_acc(Ps))
// with the accumulator as part of the node (no orifice, no state of its own): its oil volume
//   V_oil(Ps) = V0 (1 - (p0/p)^(1/n_g)) for p = Ps + p_atm > p0, else 0,
// its capacitance C_acc = dV_oil/dPs = V0 p0^(1/n_g) / (n_g p^(1+1/n_g)). The pump and the relief:
//   fixed pump           Q = D w - C_lp (Ps - Pr)
//   compensated pump     Q = Q_max r((p_comp - Ps)/dp_comp)
//   load-sensing pump    the same at min(p_LS + margin, p_comp), p_LS = max_i P_fed,i the highest
//                        pressure a fed valve opens its supply land to (Pr with every valve centred)
//   relief               Q = Q_rated r((Ps - p_crack)/dp_ov) sqrt((Ps - Pr)/(p_crack + dp_ov - Pr))
// r(x) the clamp to [0, 1] made C^1 by quadratic blends over |x| < 0.05 and |x - 1| < 0.05, so
// that the integrator sees no kink. Its powers, pressures from the tank (p~s = Ps - Pr), are the
// node's equation times p~s: p~s Q_pump = p~s Q_relief + p~s (V_s/b) Ps' + p~s C_acc Ps' + p~s sum Q_S,i.
// State (the force element's): Ps.
#include <hydrosim/physics/Fluid.h>
#include <hydrosim/physics/SupplyParameters.h>

namespace hydrosim {

class SupplyNode {
public:
    explicit SupplyNode(const SupplyParameters& p);

    const SupplyParameters& parameters() const { return p_; }
    // loadSense_Pa: p_LS, which only the load-sensing pump reads.
    double pumpFlow_m3_per_s(double Ps, double loadSense_Pa) const;
    double reliefFlow_m3_per_s(double Ps) const;
    double accumulatorOil_m3(double Ps) const; // V_oil
    double accumulatorCapacitance_m3_per_Pa(double Ps) const; // C_acc
    // Ps' [Pa/s] with the valves drawing draw_m3_per_s from the node in all.
    double pressureRate(double Ps, double draw_m3_per_s, double loadSense_Pa) const;
    // Where the pump's flow equals the relief's with no valve drawing [Pa] (bisection on
    // [Pr, 10 p]), at the load signal loadSense_Pa: at Pr, the node's steady pressure with the
    // valves centred (a load-sensing pump's standby); at infinity, the highest it holds.
    double steadyPressure_Pa(double loadSense_Pa) const;

    struct Powers {
        double pump_W, relief_W, nodeStorage_W, accumulatorStorage_W;
    };
    // At Ps rising at PsDot [Pa/s] (physics/CircuitEnergy.h).
    Powers powers(double Ps, double PsDot, double loadSense_Pa) const;
    // The energy stored at Ps [J] from the tank's pressure up, the integrals of nodeStorage_W and
    // accumulatorStorage_W as functions of the state:
    //   node         V_s int_Pr^Ps (p - Pr)/b(p) dp   (V_s p~s^2/(2 bl) without air; Simpson's rule with)
    //   accumulator  int p~ dV_oil = G(p) - G(p0) - (p_atm + Pr) V_oil,  G(p) = V0 p0^(1/n) p^(1-1/n)/(n - 1)
    //                (V0 p0 ln p for n = 1), p = max(Ps + p_atm, p0)
    double nodeStoredEnergy_J(double Ps) const;
    double accumulatorStoredEnergy_J(double Ps) const;

    // The C^1 ramp r(x).
    static double ramp(double x);

private:
    SupplyParameters p_;
    Fluid fluid_;
};

} // namespace hydrosim
