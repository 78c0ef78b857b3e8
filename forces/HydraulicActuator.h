#pragma once
// Electro-hydraulic servo actuator as a Simbody force element (PLANT.md).
//
// Acts between a station on one body (the barrel) and a station on another (the rod end), along
// the line between them; stroke s = |p_rod - p_barrel| - midLength, so s = 0 at mid-stroke.
//   mechanics     force on the rod end along the line  F = PL A - Ff - F_stop + Fe   (paper Eq. 1)
//   two chambers  P1' = (be/V1)(Q1 - A s' - Ci(P1-P2) - Ce P1),  V1 = Vt/2 + A s
//                 P2' = (be/V2)(-Q2 + A s' + Ci(P1-P2) - Ce P2), V2 = Vt/2 - A s
//   reduced plant (Vt/4be) PL' = -A s' - Ct PL + QL               (paper Eq. 4-5)
//   valve         Q = kq xv sroot(dp) per land (physics/OrificeFlow.h);
//                 xv'' = wv^2 (u/u_r - xv) - 2 zv wv xv'  (order 2), xv' = wv (u/u_r - xv) (order 1)
//   friction      modified LuGre, paper Eq. 2-3 (physics/LuGreFriction.h)
//   end stops     Hunt-Crossley contact beyond +-stroke/2
//
// Continuous states (Z variables of the GeneralForceSubsystem, stored scaled so that Simbody's
// default unit error weights give a uniform relative accuracy):
//   P1/Ps, P2/Ps          two-chamber plant        [-]   (P1, P2 in Pa)
//   PL/Ps                 load-pressure plant      [-]
//   z sigma0/fc           LuGre only               [-]   (z in m)
//   xv                    valve order >= 1         [-]   (normalised spool position)
//   xv'/wv                valve order 2            [-]
// Discrete variable: the valve command u [V], held between writes (Stage::Dynamics).
#include <hydrosim/physics/ActuatorParameters.h>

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
    double actuatorForce_N = 0;  // net force on the rod end along the line (extending positive)
};

class HydraulicActuator : public SimTK::Force::Custom {
public:
    // Fe(t) [N] along the line on the rod end, extending positive; empty = none.
    using ExternalLoad = std::function<double(double t_s)>;

    // midLength_m is the station distance at mid-stroke (s = 0). Throws std::invalid_argument
    // for parameters outside physical range.
    HydraulicActuator(SimTK::GeneralForceSubsystem& forces,
                      const SimTK::MobilizedBody& barrelBody, const SimTK::Vec3& barrelStation,
                      const SimTK::MobilizedBody& rodBody, const SimTK::Vec3& rodStation,
                      double midLength_m, const ActuatorParameters& params,
                      ExternalLoad externalLoad = {});
    HydraulicActuator() = default;

    const ActuatorParameters& getParameters() const;

    // Initial conditions; need a state realized to Stage::Model.
    void setCommand(SimTK::State& s, double u_V) const;
    void setChamberPressures(SimTK::State& s, double P1_Pa, double P2_Pa) const;  // PL = P1-P2 for the reduced plant
    void setBristle(SimTK::State& s, double z_m) const;
    void setSpool(SimTK::State& s, double xv, double xvRate_per_s = 0) const;
    // At rest: P1 = P2 = Ps/2 (PL = 0), z = 0, spool centred, command 0.
    void setRestState(SimTK::State& s) const;

    // Readouts; need a state realized to Stage::Velocity.
    // They read one evaluation of the model cached in the state per realization (the one
    // calcForce used), so asking for several costs one evaluation at most.
    ActuatorReadout getReadout(const SimTK::State& s) const;
    double getStroke(const SimTK::State& s) const;       // [m], needs Stage::Position
    double getStrokeRate(const SimTK::State& s) const;   // [m/s]
    double getCommand(const SimTK::State& s) const;      // [V]
    double getP1(const SimTK::State& s) const { return getReadout(s).P1_Pa; }
    double getP2(const SimTK::State& s) const { return getReadout(s).P2_Pa; }
    double getFrictionForce(const SimTK::State& s) const { return getReadout(s).frictionForce_N; }
    double getBristle(const SimTK::State& s) const { return getReadout(s).bristle_m; }

private:
    // A Force::Custom handle may hold no data: everything lives in the implementation.
    const HydraulicActuatorImpl& impl() const;
};

} // namespace hydrosim
