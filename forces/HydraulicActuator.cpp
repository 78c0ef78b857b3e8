// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/forces/HydraulicActuator.h>

#include <hydrosim/forces/HydraulicSupply.h>

#include <hydrosim/physics/EndStops.h>
#include <hydrosim/physics/ServoValve.h>
#include <hydrosim/physics/TwoChamberCylinder.h>

#include <algorithm>
#include <stdexcept>
#include <string>

using namespace SimTK;

namespace hydrosim {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("HydraulicActuator: " + what);
}

void validate(const ActuatorParameters& p, double midLength) {
    require(p.stroke_m > 0, "stroke must be > 0 m");
    if (p.doubleRod()) {
        require(p.area_m2 > 0, "area must be > 0 m^2");
        require(p.totalVolume_m3 > p.area_m2 * p.stroke_m,
                "total volume must exceed the swept volume area*stroke (a chamber would empty)");
    } else {
        require(p.capArea_m2 > 0, "single-rod cap-side area A1 must be > 0 m^2");
        require(p.annulusArea_m2 > 0 && p.annulusArea_m2 <= p.capArea_m2,
                "single-rod annulus area A2 must be > 0 m^2 and <= the cap-side area A1");
        require(p.capDeadVolume_m3 > 0 && p.rodDeadVolume_m3 > 0,
                "single-rod dead volumes V01, V02 must be > 0 m^3 (a chamber would empty at an end of the stroke)");
        require(p.hydraulics == HydraulicsModel::TwoChamber,
                "the reduced load-pressure plant is the double-rod cylinder's: a single-rod cylinder needs the "
                "two-chamber plant");
    }
    require(p.bulkModulus_Pa > 0, "bulk modulus must be > 0 Pa");
    require(p.airFraction >= 0 && p.airFraction < 1, "air fraction must be >= 0 and < 1");
    require(p.airPolytropicIndex >= 1 && p.airPolytropicIndex <= 1.4,
            "air polytropic index must be between 1 (isothermal) and 1.4 (adiabatic)");
    require(p.airFraction == 0 || p.hydraulics == HydraulicsModel::TwoChamber,
            "entrained air needs the two-chamber plant (each chamber's modulus at its own pressure)");
    require(p.supplyPressure_Pa > p.returnPressure_Pa, "supply pressure must exceed return pressure");
    require(p.internalLeakage_m3_per_s_Pa >= 0 && p.externalLeakage_m3_per_s_Pa >= 0,
            "leakage coefficients must be >= 0");
    const ValveParameters& v = p.valve;
    require(v.order >= 0 && v.order <= 2, "valve order must be 0, 1 or 2");
    require(v.ratedFlow_m3_per_s > 0 && v.ratedDrop_Pa > 0 && v.ratedInput_V > 0 && v.maxInput_V > 0,
            "valve rating (flow, drop, input, max input) must be > 0");
    require(v.order == 0 || v.naturalFrequency_rad_per_s > 0, "valve natural frequency must be > 0");
    require(v.order < 2 || v.dampingRatio > 0, "valve damping ratio must be > 0");
    require(v.laminarDrop_Pa > 0, "laminar pressure drop must be > 0 Pa");
    if (p.friction == FrictionModel::LuGre) {
        const LuGreParameters& f = p.lugre;
        require(f.fc_N > 0 && f.fs_N >= f.fc_N, "LuGre needs fs >= fc > 0");
        require(f.b1_s_per_m >= f.b2_s_per_m && f.b2_s_per_m >= 0 && f.b3_s_per_m > 0,
                "LuGre needs b1 >= b2 >= 0 and b3 > 0");
        require(f.sigma0_N_per_m > 0 && f.sigma1_Ns_per_m >= 0, "LuGre needs sigma0 > 0, sigma1 >= 0");
        require(p.bristleRateCap_per_s > 0, "bristle rate cap must be > 0 1/s (infinity for exact LuGre)");
    }
    require(p.lugre.sigma2_Ns_per_m >= 0, "viscous coefficient sigma2 must be >= 0");
    require(!p.endStops.enabled || (p.endStops.stiffness_N_per_m > 0 && p.endStops.damping_s_per_m >= 0),
            "end stop stiffness must be > 0 and damping >= 0");
    require(midLength > 0.5 * p.stroke_m, "mid-stroke station distance must exceed half the stroke");
}

} // namespace

// Everything one evaluation of the model gives, cached per realization.
struct ActuatorEvaluation {
    ActuatorReadout readout;
    Vec3 lineUnit{0}; // barrel -> rod end, in Ground
    double zdot[5] = {}; // rates of the scaled Z states, in their storage order
};

class HydraulicActuatorImpl : public Force::Custom::Implementation, public SupplyDraw {
public:
    HydraulicActuatorImpl(GeneralForceSubsystem& forces, const MobilizedBody& barrel, const Vec3& barrelStation,
                          const MobilizedBody& rod, const Vec3& rodStation, double midLength,
                          const ActuatorParameters& p, HydraulicActuator::ExternalLoad load)
        : forces_(forces), barrel_(barrel), rod_(rod), barrelStation_(barrelStation), rodStation_(rodStation),
          midLength_(midLength), p_(p), valve_(p.valve), chambers_(p), reduced_(p),
          endStops_(p.endStops, p.halfStroke_m()), friction_(p.lugre), load_(std::move(load)),
          frictionScale_(p.lugre.fc_N / p.lugre.sigma0_N_per_m), A1_(p.area1_m2()), A2_(p.area2_m2()),
          Arod_(A1_ - A2_) {
        int n = 0;
        if (p_.hydraulics == HydraulicsModel::TwoChamber) {
            iP1_ = n++;
            iP2_ = n++;
        } else iPL_ = n++;
        if (p_.friction == FrictionModel::LuGre) iZ_ = n++;
        if (p_.valve.order >= 1) iXv_ = n++;
        if (p_.valve.order == 2) iXvRate_ = n++;
        nz_ = n;
    }

    const ActuatorParameters& params() const { return p_; }
    void connectSupply(const HydraulicSupply& supply) {
        if (p_.hydraulics != HydraulicsModel::TwoChamber)
            throw std::invalid_argument("HydraulicActuator: a shared supply needs the two-chamber plant");
        supply_ = &supply.pressureSource();
    }
    const ActuatorReadout& supplyReadout(const State& s) const override { return evaluation(s).readout; }

    void realizeTopology(State& s) const override {
        // The default state is the docs/design/plant.md initial state: at rest, P1 A1 = P2 A2 with
        // P1 + P2 = Ps + Pr (double rod: P1 = P2 = (Ps+Pr)/2), z = 0, spool centred, command 0.
        Vector z0(nz_, 0.0);
        double P1, P2;
        staticPressures(0.0, P1, P2);
        if (iP1_ >= 0) {
            z0[iP1_] = P1 / p_.supplyPressure_Pa;
            z0[iP2_] = P2 / p_.supplyPressure_Pa;
        }
        z0Index_ = forces_.allocateZ(s, z0);
        commandIndex_ = forces_.allocateDiscreteVariable(s, Stage::Dynamics, new Value<Real>(0.0));
        // One evaluation per realization: valid from Stage::Velocity until the time, q, u, a Z
        // variable or the command changes. calcForce fills it; the getters reuse it.
        const SubsystemIndex sub = forces_.getMySubsystemIndex();
        evaluationIndex_ = s.allocateCacheEntryWithPrerequisites(sub, Stage::Velocity, Stage::Infinity, false, false,
                                                                 /*z=*/true, {DiscreteVarKey(sub, commandIndex_)}, {},
                                                                 new Value<ActuatorEvaluation>());
    }

    // The evaluation at s, computed at most once per realization; needs Stage::Velocity.
    const ActuatorEvaluation& evaluation(const State& s) const {
        const SubsystemIndex sub = forces_.getMySubsystemIndex();
        if (!s.isCacheValueRealized(sub, evaluationIndex_)) {
            ActuatorEvaluation& e = Value<ActuatorEvaluation>::updDowncast(s.updCacheEntry(sub, evaluationIndex_));
            evaluate(s, e.readout, &e.lineUnit, e.zdot);
            s.markCacheValueRealized(sub, evaluationIndex_);
        }
        return Value<ActuatorEvaluation>::downcast(s.getCacheEntry(sub, evaluationIndex_));
    }

    // The static chamber pressures for a pressure force F = P1 A1 - P2 A2 [N] with
    // P1 + P2 = Ps + Pr (docs/design/mechanisms.md "Static initial pressures"): P1,2 = (Ps + Pr)/2 +- d,
    // d = (F - (Ps + Pr)(A1 - A2)/2) / (A1 + A2). For the double rod at F = 0, d = 0 exactly.
    void staticPressures(double F, double& P1, double& P2) const {
        const double sum = p_.supplyPressure_Pa + p_.returnPressure_Pa;
        const double d = (F - 0.5 * sum * Arod_) / (A1_ + A2_);
        P1 = 0.5 * sum + d;
        P2 = 0.5 * sum - d;
    }

    // Initial-state writers (the state's Z is live from Stage::Model).
    void setStatic(State& s, double F) const {
        if (iP1_ >= 0) {
            double P1, P2;
            staticPressures(F, P1, P2);
            setPressures(s, P1, P2);
        } else {
            forces_.updZ(s)[z0Index_ + iPL_] = F / A1_ / p_.supplyPressure_Pa; // PL A = F
        }
        if (iZ_ >= 0) setBristle(s, 0.0);
        if (iXv_ >= 0) setSpool(s, 0.0, 0.0);
        setCommand(s, 0.0);
    }
    void setPressures(State& s, double P1, double P2) const {
        Vector& z = forces_.updZ(s);
        if (iP1_ >= 0) {
            z[z0Index_ + iP1_] = P1 / p_.supplyPressure_Pa;
            z[z0Index_ + iP2_] = P2 / p_.supplyPressure_Pa;
        } else z[z0Index_ + iPL_] = (P1 - P2) / p_.supplyPressure_Pa;
    }
    void setBristle(State& s, double zm) const {
        if (iZ_ < 0) throw std::logic_error("HydraulicActuator::setBristle: friction model has no bristle state");
        forces_.updZ(s)[z0Index_ + iZ_] = zm / frictionScale_;
    }
    void setSpool(State& s, double xv, double xvRate) const {
        if (iXv_ < 0) throw std::logic_error("HydraulicActuator::setSpool: an order-0 valve has no spool state");
        Vector& z = forces_.updZ(s);
        z[z0Index_ + iXv_] = xv;
        if (iXvRate_ >= 0) z[z0Index_ + iXvRate_] = xvRate / p_.valve.naturalFrequency_rad_per_s;
    }
    void setCommand(State& s, double u) const {
        Value<Real>::updDowncast(forces_.updDiscreteVariable(s, commandIndex_)) = u;
    }
    double command(const State& s) const {
        return Value<Real>::downcast(forces_.getDiscreteVariable(s, commandIndex_));
    }

    double stroke(const State& s) const {
        const Vec3 d =
            rod_.findStationLocationInGround(s, rodStation_) - barrel_.findStationLocationInGround(s, barrelStation_);
        return d.norm() - midLength_;
    }

    // The whole model at one state. Writes the Z derivatives when zdot is given.
    void evaluate(const State& s, ActuatorReadout& r, Vec3* lineUnit, double* zdot) const {
        const Vec3 d =
            rod_.findStationLocationInGround(s, rodStation_) - barrel_.findStationLocationInGround(s, barrelStation_);
        const double L = d.norm();
        if (!(L > 0)) throw std::runtime_error("HydraulicActuator: the two stations coincide");
        const Vec3 e = d / L;
        const Vec3 relVel =
            rod_.findStationVelocityInGround(s, rodStation_) - barrel_.findStationVelocityInGround(s, barrelStation_);
        const double x = L - midLength_, v = dot(relVel, e);
        r.stroke_m = x;
        r.strokeRate_m_per_s = v;
        if (lineUnit) *lineUnit = e;

        const Vector& zs = forces_.getZ(s);
        const double* z = &zs[z0Index_];
        // The pressure states are stored over the file's Ps; the valve sees the supply's node
        // where there is one.
        const double scale = p_.supplyPressure_Pa, Pr = p_.returnPressure_Pa;
        const double Ps = supply_ ? supply_->supplyPressure_Pa(s) : scale;
        r.supplyPressure_Pa = Ps;

        // The servo amplifier saturates the command (docs/design/plant.md), whoever wrote it.
        r.command_V = valve_.saturated(command(s));
        const double spoolTarget = valve_.spoolTarget(r.command_V);
        const double xv = iXv_ >= 0 ? z[iXv_] : spoolTarget;
        r.spool = xv;

        if (iP1_ >= 0) {
            const double P1 = scale * z[iP1_], P2 = scale * z[iP2_];
            // A shared supply's valve holds its load with a check valve in its P port.
            const ServoValve::Flows q = valve_.chamberFlows(xv, P1, P2, Ps, Pr, /*loadCheck=*/supply_ != nullptr);
            r.supplyFlow_m3_per_s = xv >= 0 ? q.Q1_m3_per_s : -q.Q2_m3_per_s;
            r.P1_Pa = P1;
            r.P2_Pa = P2;
            r.loadPressure_Pa = P1 - P2;
            r.Q1_m3_per_s = q.Q1_m3_per_s;
            r.Q2_m3_per_s = q.Q2_m3_per_s;
            r.loadFlow_m3_per_s = 0.5 * (q.Q1_m3_per_s + q.Q2_m3_per_s);
            r.pressureForce_N = chambers_.pressureForce_N(P1, P2);
            r.fedPressure_Pa = ServoValve::fedPressure_Pa(xv, P1, P2, Pr);
            if (zdot) {
                double P1dot, P2dot;
                chambers_.pressureRates(P1, P2, x, v, q.Q1_m3_per_s, q.Q2_m3_per_s, P1dot, P2dot);
                zdot[iP1_] = P1dot / scale;
                zdot[iP2_] = P2dot / scale;
                // Only a circuit's energy ledger reads them: kept off the ideal supply's hot path.
                if (supply_) {
                    chambers_.powers(P1, P2, x, v, P1dot, P2dot, Pr, r.powers);
                    r.powers.valveLoss_W = ServoValve::throttlingLoss_W(xv, q, P1, P2, Ps, Pr);
                }
            }
        } else {
            // Reduced plant: P1 + P2 = Ps + Pr, each land sees half of Ps - Pr -+ PL.
            const double PL = scale * z[iPL_];
            const double QL = valve_.loadFlow(xv, PL, Ps, Pr);
            r.supplyFlow_m3_per_s = std::abs(QL);
            r.P1_Pa = 0.5 * (Ps + Pr + PL);
            r.P2_Pa = 0.5 * (Ps + Pr - PL);
            r.loadPressure_Pa = PL;
            r.Q1_m3_per_s = r.Q2_m3_per_s = r.loadFlow_m3_per_s = QL;
            r.pressureForce_N = reduced_.pressureForce_N(PL);
            if (zdot) zdot[iPL_] = reduced_.loadPressureRate(PL, v, QL) / scale;
        }

        friction(z, v, r, zdot);

        if (zdot && iXv_ >= 0) {
            double xvDot, wDot;
            valve_.spoolRates(spoolTarget, xv, iXvRate_ >= 0 ? z[iXvRate_] : 0.0, xvDot, wDot);
            zdot[iXv_] = xvDot;
            if (iXvRate_ >= 0) zdot[iXvRate_] = wDot;
        }

        r.endStopForce_N = endStops_.force(x, v);
        r.externalForce_N = load_ ? load_(s.getTime()) : 0.0;
        r.actuatorForce_N = r.pressureForce_N - r.frictionForce_N - r.endStopForce_N + r.externalForce_N;
    }

    // The friction force along the rod and, for LuGre, the bristle's rate.
    void friction(const double* z, double v, ActuatorReadout& r, double* zdot) const {
        switch (p_.friction) {
            case FrictionModel::LuGre: {
                const double zb = frictionScale_ * z[iZ_];
                const LuGreFriction::CappedBristle b = friction_.capped(v, zb, p_.bristleRateCap_per_s);
                r.bristle_m = zb;
                r.bristleRate_m_per_s = b.zdot_m_per_s;
                r.frictionForce_N = b.force_N;
                if (zdot) zdot[iZ_] = b.zdot_m_per_s / frictionScale_;
                break;
            }
            case FrictionModel::Viscous: r.frictionForce_N = p_.lugre.sigma2_Ns_per_m * v; break;
            case FrictionModel::None: break;
        }
    }

    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const override {
        const ActuatorEvaluation& ev = evaluation(s);
        Vector& zd = forces_.updZDot(s);
        for (int i = 0; i < nz_; ++i) zd[z0Index_ + i] = ev.zdot[i];
        const Vec3 f = ev.readout.actuatorForce_N * ev.lineUnit;
        rod_.applyForceToBodyPoint(s, rodStation_, f, bodyForces);
        barrel_.applyForceToBodyPoint(s, barrelStation_, -f, bodyForces);
    }

    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    GeneralForceSubsystem& forces_; // a copy of the handle would copy the subsystem
    MobilizedBody barrel_, rod_;
    Vec3 barrelStation_, rodStation_;
    double midLength_;
    ActuatorParameters p_;
    // The plant's Simbody-free components (physics/), each evaluating its own rates; this class
    // holds their states in Simbody's Z and applies the force.
    ServoValve valve_;
    TwoChamberCylinder chambers_;
    LoadPressureCylinder reduced_;
    EndStops endStops_;
    LuGreFriction friction_;
    HydraulicActuator::ExternalLoad load_;
    double frictionScale_; // z [m] per unit of the stored bristle state
    const SupplyPressureSource* supply_ = nullptr; // none: the ideal supply at p_.supplyPressure_Pa
    double A1_, A2_, Arod_; // A1, A2, A1 - A2 [m^2], for the static pressures
    int iP1_ = -1, iP2_ = -1, iPL_ = -1, iZ_ = -1, iXv_ = -1, iXvRate_ = -1, nz_ = 0;
    mutable ZIndex z0Index_;
    mutable DiscreteVariableIndex commandIndex_;
    mutable CacheEntryIndex evaluationIndex_;
};

HydraulicActuator::HydraulicActuator(GeneralForceSubsystem& forces, const MobilizedBody& barrelBody,
                                     const Vec3& barrelStation, const MobilizedBody& rodBody, const Vec3& rodStation,
                                     double midLength_m, const ActuatorParameters& params, ExternalLoad externalLoad)
    : Force::Custom(forces, (validate(params, midLength_m),
                             new HydraulicActuatorImpl(forces, barrelBody, barrelStation, rodBody, rodStation,
                                                       midLength_m, params, std::move(externalLoad)))) {}

const HydraulicActuatorImpl& HydraulicActuator::impl() const {
    return static_cast<const HydraulicActuatorImpl&>(getImplementation());
}
const ActuatorParameters& HydraulicActuator::getParameters() const { return impl().params(); }
void HydraulicActuator::setCommand(State& s, double u) const { impl().setCommand(s, u); }
const SupplyDraw& HydraulicActuator::supplyDraw() const { return impl(); }
void HydraulicActuator::connectSupply(const HydraulicSupply& supply) {
    static_cast<HydraulicActuatorImpl&>(updImplementation()).connectSupply(supply);
}
void HydraulicActuator::setChamberPressures(State& s, double P1, double P2) const { impl().setPressures(s, P1, P2); }
void HydraulicActuator::setBristle(State& s, double z) const { impl().setBristle(s, z); }
void HydraulicActuator::setSpool(State& s, double xv, double rate) const { impl().setSpool(s, xv, rate); }
void HydraulicActuator::setRestState(State& s) const { impl().setStatic(s, 0.0); }
void HydraulicActuator::setStaticState(State& s, double F) const { impl().setStatic(s, F); }
double HydraulicActuator::getCommand(const State& s) const { return impl().command(s); }
double HydraulicActuator::getStroke(const State& s) const { return impl().stroke(s); }
double HydraulicActuator::getStrokeRate(const State& s) const { return getReadout(s).strokeRate_m_per_s; }
ActuatorReadout HydraulicActuator::getReadout(const State& s) const { return impl().evaluation(s).readout; }

} // namespace hydrosim
