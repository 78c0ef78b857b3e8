// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/ComposedController.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace hydrosim {

namespace {

const Theta kNoTheta{};

} // namespace

ComposedController::ComposedController(std::string name, std::unique_ptr<StateEstimator> estimator,
                                       std::unique_ptr<FrictionCompensation> friction,
                                       std::unique_ptr<Adaptation> adaptation, std::optional<BandLimit> bandLimit,
                                       Law law, const HydraulicDesignModel& model, double Ts,
                                       std::optional<ValveLead> valveLead, bool weighsPayload)
    : name_(std::move(name)), estimator_(std::move(estimator)), friction_(std::move(friction)),
      adaptation_(std::move(adaptation)), bandLimit_(std::move(bandLimit)), law_(law), valveLead_(std::move(valveLead)),
      model_(model), Ts_(Ts), weighsPayload_(weighsPayload) {
    if (!(Ts > 0)) throw std::invalid_argument("ComposedController: sample period must be > 0 s");
    if (!estimator_ || !friction_)
        throw std::invalid_argument("ComposedController: needs an estimator and a friction block");
    if (friction_->adaptive() != bool(adaptation_))
        throw std::invalid_argument(
            "ComposedController: an adaptive friction model needs an adaptation, a fixed one none");
    reset();
}

ComposedController::ComposedController(const ComposedController& o)
    : name_(o.name_), estimator_(o.estimator_->clone()), friction_(o.friction_->clone()),
      adaptation_(o.adaptation_ ? o.adaptation_->clone() : nullptr), bandLimit_(o.bandLimit_), law_(o.law_),
      valveLead_(o.valveLead_), model_(o.model_), Ts_(o.Ts_), weighsPayload_(o.weighsPayload_), started_(o.started_),
      thetaRate_(o.thetaRate_), x2_(o.x2_), vd_(o.vd_), e2_(o.e2_), friction_m_per_s2_(o.friction_m_per_s2_),
      observerFriction_(o.observerFriction_), a2_(o.a2_), a2dot_(o.a2dot_), load_m_per_s2_(o.load_m_per_s2_),
      at_(o.at_), dir_(o.dir_), weighed_kg_(o.weighed_kg_) {}

const Theta& ComposedController::theta() const { return adaptation_ ? adaptation_->theta() : kNoTheta; }

void ComposedController::reset() {
    estimator_->reset();
    friction_->reset();
    if (adaptation_) adaptation_->reset();
    if (bandLimit_) bandLimit_->reset();
    if (valveLead_) valveLead_->reset();
    started_ = false;
    thetaRate_ = {};
    x2_ = vd_ = e2_ = friction_m_per_s2_ = observerFriction_ = a2_ = a2dot_ = load_m_per_s2_ = 0;
    at_ = dir_ = Point{};
    weighed_kg_ = 0;
    if (ARCLaw* arc = std::get_if<ARCLaw>(&law_)) arc->scheduleK2s(1.0);
}

// Across the sample that just ended, with the values held over it and the command applied.
void ComposedController::advance(const ControllerInput& in) {
    friction_->advance(x2_, vd_, e2_, Ts_);
    if (adaptation_) adaptation_->advance(thetaRate_, Ts_);
    if (bandLimit_) bandLimit_->advance(friction_m_per_s2_, Ts_);
    estimator_->advance(in.y_m, in.t_s, HeldSample{in.uApplied_V, observerFriction_, a2_});
}

template <class T> T ComposedController::alpha2(const Point& a, const Point& d, double s) const {
    auto arg = [&](double Point::*m) -> T {
        if constexpr (std::is_same_v<T, DirectionalScalar>) return seeded(a.*m, d.*m);
        else return a.*m + s * d.*m;
    };
    const T x1 = arg(&Point::x1), x2 = arg(&Point::x2), xd = arg(&Point::xd), vd = arg(&Point::vd),
            ad = arg(&Point::ad);
    T friction;
    if (bandLimit_) {
        friction = arg(&Point::F);
    } else if constexpr (std::is_same_v<T, DirectionalScalar>) {
        friction = friction_->perMass(FrictionArguments<T>{x2, vd, arg(&Point::theta1), arg(&Point::theta2),
                                                           arg(&Point::theta3), arg(&Point::z1), arg(&Point::z2)});
    } else {
        // The double evaluation goes through the AutoDiff one with no direction.
        const auto c = [](const T& v) { return seeded(v, 0.0); };
        friction = friction_
                       ->perMass(FrictionArguments<DirectionalScalar>{c(x2), c(vd), c(arg(&Point::theta1)),
                                                                      c(arg(&Point::theta2)), c(arg(&Point::theta3)),
                                                                      c(arg(&Point::z1)), c(arg(&Point::z2))})
                       .value();
    }
    // The load: on the bench 0 + 0 * 0, which leaves the friction's bits as they are.
    friction = friction + (arg(&Point::p) + arg(&Point::theta4) * arg(&Point::gamma));
    return std::visit([&](const auto& law) { return law.alpha2(x1, x2, xd, vd, ad, friction); }, law_);
}

double ComposedController::alpha2Along(double s) const { return alpha2<double>(at_, dir_, s); }

double ComposedController::update(const ControllerInput& in) {
    const double M = model_.mass_kg;
    const LoadSample& load = in.load;
    if (started_) advance(in);
    // The known load per unit design mass (p + m^_p gamma)/M, m^_p as this sample's advance left it,
    // or as the pressure transducers weigh it.
    const double payload = load.payloadWeighed ? load.payloadEstimate_kg / M : theta()[kPayload];
    if (load.payloadWeighed) {
        weighed_kg_ = load.payloadEstimate_kg;
        if (ARCLaw* arc = std::get_if<ARCLaw>(&law_)) arc->scheduleK2s(load.payloadInertiaRatio);
    }
    const double L = load.force_N / M + payload * load.payloadRegressor_N_per_kg;
    if (!started_) estimator_->start(in.y_m, in.t_s, L);
    started_ = true;

    const ReferenceSample& r = in.ref;
    const double x1 = in.y_m, x2 = estimator_->velocity(), x3 = estimator_->pressureAcceleration();
    const double e2 = std::visit([&](const auto& law) { return law.velocityError(x1, x2, r.x_m, r.v_m_per_s); }, law_);
    const Theta& theta = this->theta();
    FrictionCompensation::Evaluation f = friction_->evaluate(x2, r.v_m_per_s, theta);
    f.phi[kPayload] = load.payloadRegressor_N_per_kg;
    thetaRate_ = adaptation_ ? adaptation_->rates(f.phi, e2) : Theta{};
    const std::array<double, 2> z = friction_->states(), zRate = friction_->stateRates(x2, r.v_m_per_s, e2);

    at_ = {x1,
           x2,
           theta[0],
           theta[1],
           theta[2],
           z[0],
           z[1],
           r.x_m,
           r.v_m_per_s,
           r.a_m_per_s2,
           bandLimit_ ? bandLimit_->value() : 0.0,
           payload,
           load.force_N / M,
           load.payloadRegressor_N_per_kg};
    dir_ = {x2,
            estimator_->velocityRate(in.y_m, f.perMass + L),
            thetaRate_[0],
            thetaRate_[1],
            thetaRate_[2],
            zRate[0],
            zRate[1],
            r.v_m_per_s,
            r.a_m_per_s2,
            r.j_m_per_s3,
            bandLimit_ ? bandLimit_->rate(f.perMass) : 0.0,
            load.payloadWeighed ? 0.0 : thetaRate_[kPayload],
            load.rate_N_per_s / M,
            load.payloadRegressorRate_N_per_kg_s};
    const DirectionalScalar a2 = alpha2<DirectionalScalar>(at_, dir_, 0.0);
    a2_ = a2.value();
    a2dot_ = rateOf(a2);
    const double d = estimator_->disturbance();
    const double u = std::visit(
        [&](const auto& law) {
            if (const PressureChannelIdentifier* id = estimator_->identifier())
                return law.command(id->corrected(model_), x2, x3, d, a2_, a2dot_);
            return law.command(model_, x2, x3, d, a2_, a2dot_);
        },
        law_);

    x2_ = x2;
    vd_ = r.v_m_per_s;
    e2_ = e2;
    friction_m_per_s2_ = f.perMass;
    load_m_per_s2_ = L;
    observerFriction_ = friction_->observerInput(r.v_m_per_s, f.perMass) + L;
    return valveLead_ ? valveLead_->apply(u) : u;
}

std::vector<std::string> ComposedController::signalNames() const {
    if (std::holds_alternative<ESOCLaw>(law_)) return estimator_->signalNames();
    std::vector<std::string> names{"theta1_hat_per_s2", "theta2_hat_per_s", "theta3_hat_per_s",
                                   "x2_hat_m_per_s",    "x3_hat_m_per_s2",  "z1_hat_m",
                                   "z2_hat_m",          "alpha2_m_per_s2",  "alpha2_rate_m_per_s3"};
    if (weighsPayload_ || (adaptation_ && adaptation_->carriesPayload())) names.push_back("payload_hat_kg");
    if (estimator_->identifier()) names.insert(names.end(), {"leakage_hat_m3_per_s_Pa", "flow_gain_hat"});
    return names;
}

void ComposedController::signalValues(double* out) const {
    if (std::holds_alternative<ESOCLaw>(law_)) return estimator_->signalValues(out);
    const Theta& th = theta();
    const std::array<double, 2> z = friction_->states();
    const double v[] = {th[0], th[1], th[2], x2_, estimator_->pressureAcceleration(), z[0], z[1], a2_, a2dot_};
    out = std::copy(std::begin(v), std::end(v), out);
    if (weighsPayload_) *out++ = weighed_kg_;
    else if (adaptation_ && adaptation_->carriesPayload()) *out++ = th[kPayload] * model_.mass_kg;
    if (const PressureChannelIdentifier* id = estimator_->identifier()) {
        out[0] = id->leakage();
        out[1] = id->flowGain();
    }
}

} // namespace hydrosim
