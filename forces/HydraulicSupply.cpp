// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/forces/HydraulicSupply.h>

#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/physics/SupplyNode.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace SimTK;

namespace hydrosim {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("HydraulicSupply: " + what);
}

void validate(const SupplyParameters& p) {
    require(p.nodeVolume_m3 > 0, "node volume must be > 0 m^3");
    require(p.bulkModulus_Pa > 0, "bulk modulus must be > 0 Pa");
    require(p.airFraction >= 0 && p.airFraction < 1, "air fraction must be >= 0 and < 1");
    const PumpParameters& q = p.pump;
    if (q.kind == PumpParameters::Kind::Fixed)
        require(q.flow_m3_per_s >= 0 && q.leakage_m3_per_s_Pa >= 0, "a fixed pump needs a flow and a leakage >= 0");
    else if (q.kind == PumpParameters::Kind::LoadSensing)
        require(q.maxFlow_m3_per_s >= 0 && q.compensatorPressure_Pa > p.returnPressure_Pa && q.compensatorBand_Pa > 0 &&
                    q.margin_Pa > q.compensatorBand_Pa,
                "a load-sensing pump needs Q_max >= 0, a cut-off > Pr, a band > 0 and a margin above the band");
    else
        require(q.maxFlow_m3_per_s >= 0 && q.compensatorPressure_Pa > p.returnPressure_Pa && q.compensatorBand_Pa > 0,
                "a compensated pump needs Q_max >= 0, p_comp > Pr and a band > 0");
    if (p.relief.present)
        require(p.relief.crackingPressure_Pa > p.returnPressure_Pa && p.relief.ratedFlow_m3_per_s > 0 &&
                    p.relief.override_Pa > 0,
                "a relief valve needs p_crack > Pr, a rated flow > 0 and an override > 0");
    if (p.accumulator.present)
        require(p.accumulator.prechargeAbsolute_Pa > 0 && p.accumulator.gasVolume_m3 > 0 &&
                    p.accumulator.polytropicIndex >= 1 && p.accumulator.polytropicIndex <= 1.4,
                "an accumulator needs a precharge > 0 Pa absolute, a gas volume > 0 and n_g in [1, 1.4]");
}

} // namespace

class HydraulicSupplyImpl : public Force::Custom::Implementation, public SupplyPressureSource {
public:
    HydraulicSupplyImpl(GeneralForceSubsystem& forces, const SupplyParameters& p)
        : forces_(forces), node_(p), steady_(node_.steadyPressure_Pa(p.returnPressure_Pa)),
          highest_(node_.steadyPressure_Pa(std::numeric_limits<double>::infinity())),
          scale_(highest_ > 1e5 ? highest_ : 1e5) {}

    const SupplyParameters& params() const { return node_.parameters(); }
    void feed(const SupplyDraw& a) { fed_.push_back(&a); }
    double steady() const { return steady_; }
    double highest() const { return highest_; }

    void realizeTopology(State& s) const override { zIndex_ = forces_.allocateZ(s, Vector(1, steady_ / scale_)); }
    double pressure(const State& s) const { return scale_ * forces_.getZ(s)[zIndex_]; }
    double supplyPressure_Pa(const State& s) const override { return pressure(s); }
    void setPressure(State& s, double Ps) const { forces_.updZ(s)[zIndex_] = Ps / scale_; }
    // What the valves draw in all [m^3/s] and the load-sensing signal, the highest pressure an
    // open valve feeds (Pr with all centred) [Pa]: one pass over the fed actuators.
    struct Draw {
        double flow_m3_per_s, signal_Pa;
    };
    Draw draw(const State& s) const {
        Draw d{0, params().returnPressure_Pa};
        for (const SupplyDraw* a : fed_) {
            const ActuatorReadout& r = a->supplyReadout(s);
            d.flow_m3_per_s += r.supplyFlow_m3_per_s;
            d.signal_Pa = std::max(d.signal_Pa, r.fedPressure_Pa);
        }
        return d;
    }
    double drawn(const State& s) const { return draw(s).flow_m3_per_s; }
    double pumpFlow(const State& s) const { return node_.pumpFlow_m3_per_s(pressure(s), draw(s).signal_Pa); }
    double reliefFlow(const State& s) const { return node_.reliefFlow_m3_per_s(pressure(s)); }
    double accumulatorOil(const State& s) const { return node_.accumulatorOil_m3(pressure(s)); }

    double pressureRate(const State& s) const {
        const Draw d = draw(s);
        return node_.pressureRate(pressure(s), d.flow_m3_per_s, d.signal_Pa);
    }
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector&) const override {
        forces_.updZDot(s)[zIndex_] = pressureRate(s) / scale_;
    }
    CircuitPowers powers(const State& s) const {
        const SupplyNode::Powers n = node_.powers(pressure(s), pressureRate(s), draw(s).signal_Pa);
        CircuitPowers c{n.pump_W, n.relief_W, n.nodeStorage_W, n.accumulatorStorage_W, {}};
        for (const SupplyDraw* a : fed_) c.actuators.push_back(a->supplyReadout(s).powers);
        return c;
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    GeneralForceSubsystem& forces_;
    SupplyNode node_;
    double steady_, highest_, scale_; // [Pa]: with the valves centred, the highest it holds, the state's scale
    std::vector<const SupplyDraw*> fed_; // the actuators' implementations (forces/SupplyLink.h)
    mutable ZIndex zIndex_;
};

HydraulicSupply::HydraulicSupply(GeneralForceSubsystem& forces, const SupplyParameters& params)
    : Force::Custom(forces, (validate(params), new HydraulicSupplyImpl(forces, params))) {}

const HydraulicSupplyImpl& HydraulicSupply::impl() const {
    return static_cast<const HydraulicSupplyImpl&>(getImplementation());
}
const SupplyParameters& HydraulicSupply::getParameters() const { return impl().params(); }
void HydraulicSupply::feed(HydraulicActuator& actuator) {
    actuator.connectSupply(*this);
    static_cast<HydraulicSupplyImpl&>(updImplementation()).feed(actuator.supplyDraw());
}
const SupplyPressureSource& HydraulicSupply::pressureSource() const { return impl(); }
void HydraulicSupply::setPressure(State& s, double Ps) const { impl().setPressure(s, Ps); }
double HydraulicSupply::getSteadyPressure() const { return impl().steady(); }
double HydraulicSupply::getHighestPressure() const { return impl().highest(); }
CircuitPowers HydraulicSupply::getPowers(const State& s) const { return impl().powers(s); }
double HydraulicSupply::getPressure(const State& s) const { return impl().pressure(s); }
double HydraulicSupply::getPumpFlow(const State& s) const { return impl().pumpFlow(s); }
double HydraulicSupply::getReliefFlow(const State& s) const { return impl().reliefFlow(s); }
double HydraulicSupply::getDrawnFlow(const State& s) const { return impl().drawn(s); }
double HydraulicSupply::getAccumulatorOil(const State& s) const { return impl().accumulatorOil(s); }

} // namespace hydrosim
