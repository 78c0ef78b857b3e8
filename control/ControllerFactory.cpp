// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/ControllerFactory.h>

#include <hydrosim/control/ComposedController.h>
#include <hydrosim/control/friction/NoFriction.h>

#include <stdexcept>

namespace hydrosim {

namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

} // namespace

std::unique_ptr<Controller> makeController(const ControllerComposition& c, const HydraulicDesignModel& model,
                                           double Ts) {
    return makeController(c, model, Ts, BlockOverrides());
}

std::unique_ptr<FrictionCompensation> makeFrictionCompensation(const ControllerComposition& c,
                                                               const HydraulicDesignModel& model) {
    return std::visit(Overloaded{[](const NoFrictionParameters&) -> std::unique_ptr<FrictionCompensation> {
                                     return std::make_unique<NoFriction>();
                                 },
                                 [](const LuGreCompensationParameters& p) -> std::unique_ptr<FrictionCompensation> {
                                     return std::make_unique<LuGreCompensation>(p);
                                 },
                                 [](const ViscousCompensationParameters& p) -> std::unique_ptr<FrictionCompensation> {
                                     return std::make_unique<ViscousCompensation>(p);
                                 },
                                 [&](const NominalFrictionParameters& p) -> std::unique_ptr<FrictionCompensation> {
                                     return std::make_unique<NominalFriction>(p, model.mass_kg);
                                 }},
                      c.friction);
}

std::unique_ptr<StateEstimator> makeStateEstimator(const ControllerComposition& c, const HydraulicDesignModel& model,
                                                   double Ts) {
    return std::visit(Overloaded{[](const NoEstimator&) -> std::unique_ptr<StateEstimator> { return nullptr; },
                                 [&](const PaperEstimatorParameters& p) -> std::unique_ptr<StateEstimator> {
                                     return std::make_unique<PaperStateEstimator>(p, model, Ts);
                                 },
                                 [&](const ESOEstimatorParameters& p) -> std::unique_ptr<StateEstimator> {
                                     // The ESO's linear model holds the friction block's viscous part.
                                     return std::make_unique<ESOStateEstimator>(
                                         p, makeFrictionCompensation(c, model)->observerViscous_Ns_per_m(), model, Ts);
                                 }},
                      c.estimator);
}

std::unique_ptr<Adaptation> makeAdaptation(const ControllerComposition& c, const HydraulicDesignModel& model) {
    return std::visit(Overloaded{[](const NoAdaptation&) -> std::unique_ptr<Adaptation> { return nullptr; },
                                 [&](const ProjectionAdaptationParameters& p) -> std::unique_ptr<Adaptation> {
                                     return std::make_unique<ProjectionAdaptation>(perUnitMass(p, model.mass_kg));
                                 },
                                 [&](const FrozenAdaptationParameters& p) -> std::unique_ptr<Adaptation> {
                                     return std::make_unique<FrozenAdaptation>(perUnitMass(p, model.mass_kg));
                                 }},
                      c.adaptation);
}

std::unique_ptr<Controller> makeController(const ControllerComposition& c, const HydraulicDesignModel& model, double Ts,
                                           BlockOverrides overrides) {
    if (const std::string why = compositionError(c); !why.empty())
        throw std::invalid_argument("controller '" + c.name + "': " + why);
    if (const auto* pi = std::get_if<PIGains>(&c.law)) {
        if (overrides.estimator || overrides.adaptation)
            throw std::invalid_argument("controller '" + c.name +
                                        "': a PI law has no estimator or adaptation to replace");
        return std::make_unique<PIController>(*pi, Ts);
    }
    if (overrides.adaptation && std::holds_alternative<NoAdaptation>(c.adaptation))
        throw std::invalid_argument(
            "controller '" + c.name +
            "': its friction model is fixed (no <adaptation>), so there is no adaptation to replace");
    std::unique_ptr<FrictionCompensation> friction = makeFrictionCompensation(c, model);
    std::unique_ptr<StateEstimator> estimator =
        overrides.estimator ? std::move(overrides.estimator) : makeStateEstimator(c, model, Ts);
    std::unique_ptr<Adaptation> adaptation =
        overrides.adaptation ? std::move(overrides.adaptation) : makeAdaptation(c, model);
    std::optional<BandLimit> band;
    if (c.bandLimit) band.emplace(*c.bandLimit);
    ComposedController::Law law = std::visit(
        Overloaded{[](const PIGains&) -> ComposedController::Law { throw std::logic_error("makeController: PI"); },
                   [&](ARCLawParameters p) -> ComposedController::Law {
                       if (p.k3sPhysical) p.k3s_V_s2_per_m *= model.mass_kg;
                       p.k3sPhysical = false;
                       return ARCLaw(p);
                   },
                   [](const ESOCLawParameters& p) -> ComposedController::Law { return ESOCLaw(p); }},
        c.law);
    return std::make_unique<ComposedController>(
        c.name, std::move(estimator), std::move(friction), std::move(adaptation), std::move(band), law, model, Ts,
        c.valveLead ? std::optional<ValveLead>(ValveLead(*c.valveLead, Ts)) : std::nullopt, c.weighsPayload);
}

} // namespace hydrosim
