// SPDX-License-Identifier: Apache-2.0
#pragma once
// Electro-hydraulic servo actuator as a Simbody force element (docs/design/plant.md; the cylinder in general
// as docs/design/mechanisms.md "Single-rod (differential) cylinder", of which docs/design/plant.md's double rod is the
// case A1 = A2 = A, V1mid = V2mid = Vt/2).
//
// Acts between a station on one body (the barrel) and a station on another (the rod end), along
// the line between them; stroke s = |p_rod - p_barrel| - midLength, so s = 0 at mid-stroke.
//   mechanics     force on the rod end along the line, extending positive
//                   F = P1 A1 - P2 A2 - Ff - F_stop + Fe            (double rod: PL A - ..., paper Eq. 1)
//   two chambers  P1' = (be/V1)(Q1 - A1 s' - Ci(P1-P2) - Ce P1),  V1 = V01 + A1 (S/2 + s) = V1mid + A1 s
//                 P2' = (be/V2)(-Q2 + A2 s' + Ci(P1-P2) - Ce P2), V2 = V02 + A2 (S/2 - s) = V2mid - A2 s
//                 (chamber 1 on the cap side; double rod V1,2 = Vt/2 +- A s)
//   reduced plant (Vt/4be) PL' = -A s' - Ct PL + QL               (paper Eq. 4-5; double rod only)
//   valve         Q = kq xv sroot(dp) per land (physics/OrificeFlow.h), the same kq on both lands;
//                 xv'' = wv^2 (u/u_r - xv) - 2 zv wv xv'  (order 2), xv' = wv (u/u_r - xv) (order 1)
//   friction      modified LuGre, paper Eq. 2-3 (physics/LuGreFriction.h)
//   end stops     Hunt-Crossley contact beyond +-stroke/2
//   fluid         be at each chamber's own absolute pressure with entrained air (physics/Fluid.h)
// Each is a Simbody-free component in physics/ that evaluates its own rates (ServoValve,
// TwoChamberCylinder, LoadPressureCylinder, EndStops, LuGreFriction, Fluid); this element holds
// their states and applies the force.
//
// Continuous states (Z variables of the GeneralForceSubsystem, stored scaled so that Simbody's
// default unit error weights give a uniform relative accuracy):
//   P1/Ps, P2/Ps          two-chamber plant        [-]   (P1 cap side, P2 rod side, in Pa)
//   PL/Ps                 load-pressure plant      [-]
//   z sigma0/fc           LuGre only               [-]   (z in m)
//   xv                    valve order >= 1         [-]   (normalised spool position)
//   xv'/wv                valve order 2            [-]
// Discrete variable: the valve command u [V], held between writes (Stage::Dynamics).
#include <hydrosim/physics/ActuatorParameters.h>
#include <hydrosim/physics/ActuatorPowers.h>

#include <hydrosim/forces/SimbodyAbi.h>

#include <functional>

namespace hydrosim {

class HydraulicActuatorImpl;

// Everything the element computes at one state, in SI units.
struct ActuatorReadout {
    double stroke_m = 0, strokeRate_m_per_s = 0;
    double P1_Pa = 0, P2_Pa = 0, loadPressure_Pa = 0;
    double Q1_m3_per_s = 0, Q2_m3_per_s = 0, loadFlow_m3_per_s = 0;
    double command_V = 0, spool = 0;
    double bristle_m = 0, bristleRate_m_per_s = 0, frictionForce_N = 0;
    double endStopForce_N = 0, externalForce_N = 0;
    double supplyPressure_Pa = 0, supplyFlow_m3_per_s = 0; // what the valve sees and draws (P->A or P->B)
    double fedPressure_Pa = 0; // the valve's load signal (physics/ServoValve.h)
    ActuatorPowers powers; // fed by a HydraulicSupply only, else zero (physics/ActuatorPowers.h)
    double pressureForce_N = 0; // P1 A1 - P2 A2 (reduced plant: PL A), extending positive
    double actuatorForce_N = 0; // net force on the rod end along the line (extending positive)
};

class HydraulicActuator : public SimTK::Force::Custom {
public:
    // Fe(t) [N] along the line on the rod end, extending positive; empty = none.
    using ExternalLoad = std::function<double(double t_s)>;

    // midLength_m is the station distance at mid-stroke (s = 0). Throws std::invalid_argument
    // for parameters outside physical range.
    HydraulicActuator(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& barrelBody,
                      const SimTK::Vec3& barrelStation, const SimTK::MobilizedBody& rodBody,
                      const SimTK::Vec3& rodStation, double midLength_m, const ActuatorParameters& params,
                      ExternalLoad externalLoad = {});
    HydraulicActuator() = default;

    const ActuatorParameters& getParameters() const;

    // Initial conditions; need a state realized to Stage::Model.
    void setCommand(SimTK::State& s, double u_V) const;
    void setChamberPressures(SimTK::State& s, double P1_Pa, double P2_Pa) const; // PL = P1-P2 for the reduced plant
    void setBristle(SimTK::State& s, double z_m) const;
    void setSpool(SimTK::State& s, double xv, double xvRate_per_s = 0) const;
    // At rest with the pressures static for a pressure force F [N] (docs/design/mechanisms.md "Static
    // initial pressures"): P1 A1 - P2 A2 = F and P1 + P2 = Ps + Pr (reduced plant: PL A = F);
    // z = 0, spool centred, command 0. F balances the other forces on the rod end along the line
    // at rest (friction at rest is zero): -Fe for an external load Fe, the rod's share of gravity.
    // With the valve closed (spool and command 0) and no leakage the rod then stays at rest. The
    // valve model has no null leakage, so internal leakage Ci (P1 - P2) is not balanced: a single
    // rod, whose static P1 != P2, creeps (the C50/30 with the bench's Ci at F = 0: ~10 mm/s out,
    // both pressures falling) on the time scale 1/(be Ci (1/V1 + 1/V2)) ~ 0.1 s, until a
    // controller acts.
    void setStaticState(SimTK::State& s, double pressureForce_N) const;
    // setStaticState(s, 0): P1 A1 = P2 A2 (double rod: P1 = P2 = (Ps + Pr)/2, PL = 0).
    void setRestState(SimTK::State& s) const;

    // Readouts; need a state realized to Stage::Velocity.
    // They read one evaluation of the model cached in the state per realization (the one
    // calcForce used), so asking for several costs one evaluation at most.
    ActuatorReadout getReadout(const SimTK::State& s) const;
    double getStroke(const SimTK::State& s) const; // [m], needs Stage::Position
    double getStrokeRate(const SimTK::State& s) const; // [m/s]
    double getCommand(const SimTK::State& s) const; // [V]
    double getP1(const SimTK::State& s) const { return getReadout(s).P1_Pa; }
    double getP2(const SimTK::State& s) const { return getReadout(s).P2_Pa; }
    double getFrictionForce(const SimTK::State& s) const { return getReadout(s).frictionForce_N; }
    double getBristle(const SimTK::State& s) const { return getReadout(s).bristle_m; }

    // The valve sees the supply's node pressure instead of its own ideal Ps (HydraulicSupply::feed
    // calls this); two-chamber plant only. Before the topology is realized.
    void connectSupply(const class HydraulicSupply& supply);
    // What its valve draws, for the supply that feeds it (forces/SupplyLink.h).
    const class SupplyDraw& supplyDraw() const;

private:
    // A Force::Custom handle may hold no data: everything lives in the implementation.
    const HydraulicActuatorImpl& impl() const;
};

} // namespace hydrosim
