// SPDX-License-Identifier: Apache-2.0
// <controller>: a named composition of the paper's or one of the user's own, and each block slot's
// element (estimator, friction, adaptation, law), read into control/ControllerComposition.
#include <hydrosim/input/ReaderSupport.h>
#include <hydrosim/input/ScenarioElements.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlSchema.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <string>
#include <variant>
#include <vector>

namespace hydrosim {

namespace {

using D = Dimension;

// ---- controller: a composition of blocks (control/ControllerComposition) ------------------------

// One block element's kind: its type= among the slot's kinds. For a named composition the kind is
// fixed (type= may repeat it); for an own composition it is required. Returns the kind's index.
int readKind(ElementReader& e, const std::vector<std::string>& kinds, int current, const Field& named) {
    int index = -1;
    const Field kind = e.choiceIndex("type", kinds, index, /*required=*/!named.present);
    if (!named.present) return index;
    if (kind.present && index != current)
        failContradiction(kind, {named},
                          "'" + kinds[current] + "', the kind of the paper's " + named.got +
                              " (for another composition, name the controller with name= instead of type=)");
    return current;
}

std::vector<std::string> kindNames(std::initializer_list<const char*> names) { return {names.begin(), names.end()}; }

// The slot's parameters of kind T: its own if it has that kind, else T's defaults (the paper's).
template <class T, class Slot> T& parametersOf(Slot& slot) {
    if (!std::holds_alternative<T>(slot)) slot = T{};
    return std::get<T>(slot);
}

void readVelocity(ElementReader& e, FrictionVelocity& v) {
    e.choice("velocity", {{"estimate", FrictionVelocity::Estimate}, {"reference", FrictionVelocity::Reference}}, v);
}

void readEstimator(ElementReader& e, EstimatorChoice& slot, const Field& named) {
    const int kind = readKind(e, kindNames({"none", "paper", "eso"}), int(slot.index()), named);
    if (kind == 0) slot = NoEstimator{};
    if (kind == 1) {
        auto& p = parametersOf<PaperEstimatorParameters>(slot);
        e.quantity("omega0", D::AngularFrequency, p.omega0_rad_per_s, Range::between(1.0, false, INFINITY, false));
        e.quantity("omega1", D::Acceleration, p.omega1_m_per_s2, Range::nonNegative());
        e.quantity("k4s", D::Rate, p.k4s_per_s, Range::nonNegative());
        e.choice("velocity_rate",
                 {{"observer", PaperEstimatorParameters::VelocityRate::Observer},
                  {"measured", PaperEstimatorParameters::VelocityRate::Measured}},
                 p.velocityRate);
    }
    if (kind == 2) {
        auto& p = parametersOf<ESOEstimatorParameters>(slot);
        e.quantity("omega0", D::AngularFrequency, p.omega0_rad_per_s, Range::positive());
        // <identify leakage_min= leakage_max= flow_gain_min= flow_gain_max= time_constant=>: the
        // pressure channel's Ct and kt estimated from x4 (control/estimators/PressureChannelIdentifier.h).
        e.child("identify", [&](ElementReader& l) {
            if (!p.identify) p.identify = PressureChannelIdentifierParameters{};
            PressureChannelIdentifierParameters& q = *p.identify;
            const Field lo = l.quantity("leakage_min", D::Leakage, q.leakageMin_m3_per_s_Pa, Range::nonNegative());
            const Field hi = l.quantity("leakage_max", D::Leakage, q.leakageMax_m3_per_s_Pa, Range::positive());
            const Field klo =
                l.quantity("flow_gain_min", D::Dimensionless, q.flowGainMin, Range::between(0.0, false, 1.0, true));
            const Field khi =
                l.quantity("flow_gain_max", D::Dimensionless, q.flowGainMax, Range::between(1.0, true, 10.0, true));
            l.quantity("time_constant", D::Time, q.timeConstant_s, Range::positive());
            if (!(q.leakageMin_m3_per_s_Pa < q.leakageMax_m3_per_s_Pa))
                failContradiction(hi, {lo}, "leakage_max > leakage_min");
            if (!(q.flowGainMin < q.flowGainMax)) failContradiction(khi, {klo}, "flow_gain_max > flow_gain_min");
        });
    }
}

void readFriction(ElementReader& e, FrictionChoice& slot, const Field& named) {
    const int kind = readKind(e, kindNames({"none", "lugre", "viscous", "nominal"}), int(slot.index()), named);
    if (kind == 0) slot = NoFrictionParameters{};
    if (kind == 1) {
        auto& p = parametersOf<LuGreCompensationParameters>(slot);
        readVelocity(e, p.velocity);
        e.quantity("r1", D::Dimensionless, p.observer.r1, Range::nonNegative());
        e.quantity("r2", D::Time, p.observer.r2_s, Range::nonNegative());
        e.quantity("z_min", D::Length, p.observer.zMin_m, Range::between(-INFINITY, false, 0.0, true));
        e.quantity("z_max", D::Length, p.observer.zMax_m, Range::between(0.0, false, INFINITY, false));
        e.child("nominal", [&](ElementReader& f) { readStribeckCurve(f, p.nominal); });
    }
    if (kind == 2) {
        readVelocity(e, parametersOf<ViscousCompensationParameters>(slot).velocity);
    }
    if (kind == 3) {
        auto& p = parametersOf<NominalFrictionParameters>(slot);
        e.quantity("viscous", D::Damping, p.viscous_Ns_per_m, Range::nonNegative());
        e.quantity("coulomb", D::Force, p.coulomb_N, Range::nonNegative());
        e.quantity("coulomb_shape", D::InverseVelocity, p.coulombShape_s_per_m, Range::nonNegative());
    }
}

// <theta1> .. <theta3>: initial= always; min=, max= and gamma= for the projection only. Each in
// the paper's units per unit design mass (1/s2, 1/s; a bare number) or physical ones (N/m,
// N*s/m), the same for all of one theta's fields; physical[i] says which. <payload>: the payload
// mass [kg] (docs/design/mechanism-control.md), physical always.
void readThetas(ElementReader& e, Theta& initial, Theta* lo, Theta* hi, Theta* gamma, std::array<bool, 4>& physical) {
    const D perMass[3] = {D::RateSquared, D::Rate, D::Rate}, force[3] = {D::Stiffness, D::Damping, D::Damping};
    for (int i = 0; i < 4; ++i) {
        const std::string name = i < 3 ? "theta" + std::to_string(i + 1) : "payload";
        e.child(name.c_str(), [&](ElementReader& t) {
            std::vector<Field> fields;
            int units = -1;
            const auto read = [&](const char* attribute, double& value) {
                int which = physical[i] ? 1 : 0;
                const Field f = i < 3 ? t.quantityEither(attribute, perMass[i], force[i], value, which)
                                      : t.quantity(attribute, D::Mass, value, Range::nonNegative());
                if (!f.present) return f;
                if (i < 3 && units >= 0 && which != units)
                    failContradiction(f, {fields.front()},
                                      "the units of " + fields.front().name() +
                                          " (per unit mass or physical, not both in one <" + name + ">)");
                if (i < 3) units = which;
                fields.push_back(f);
                return f;
            };
            const std::size_t expected = lo ? 3 : 1;
            Field min, max;
            if (lo) {
                min = read("min", (*lo)[i]);
                max = read("max", (*hi)[i]);
            }
            const Field init = read("initial", initial[i]);
            if (lo) t.quantity("gamma", D::Dimensionless, (*gamma)[i], Range::nonNegative());
            // Units that change leave no default behind in the others.
            if (i < 3 && units >= 0 && (units == 1) != physical[i] && fields.size() != expected)
                t.failHere("<" + name + "> in " + (units ? "physical units" : "units per unit mass") + " needs " +
                           (lo ? "min=, max= and initial=" : "initial=") + " all in them: the defaults are " +
                           (physical[i] ? "physical" : "per unit mass"));
            if (i < 3 && units >= 0) physical[i] = units == 1;
            if (lo && !((*lo)[i] <= initial[i] && initial[i] <= (*hi)[i]))
                failContradiction(init, {min, max}, "min <= initial <= max");
        });
    }
}

void readAdaptation(ElementReader& e, AdaptationChoice& slot, const Field& named) {
    const int kind = readKind(e, kindNames({"none", "projection", "frozen"}), int(slot.index()), named);
    if (kind == 0) slot = NoAdaptation{};
    if (kind == 1) {
        auto& p = parametersOf<ProjectionAdaptationParameters>(slot);
        readThetas(e, p.theta0, &p.thetaMin, &p.thetaMax, &p.gamma, p.physical);
    }
    if (kind == 2) {
        auto& p = parametersOf<FrozenAdaptationParameters>(slot);
        readThetas(e, p.theta0, nullptr, nullptr, nullptr, p.physical);
    }
}

void readLaw(ElementReader& e, LawChoice& slot, const Field& named) {
    const int kind = readKind(e, kindNames({"pi", "arc", "esoc"}), int(slot.index()), named);
    const Range positive = Range::positive(), nonNegative = Range::nonNegative();
    if (kind == 0) {
        auto& p = parametersOf<PIGains>(slot);
        e.quantity("kp", D::ProportionalGain, p.kp_V_per_m, nonNegative);
        e.quantity("ki", D::IntegralGain, p.ki_V_per_m_s, nonNegative);
    }
    if (kind == 1) {
        auto& p = parametersOf<ARCLawParameters>(slot);
        e.quantity("k1", D::Rate, p.k1_per_s, positive);
        e.quantity("k2s", D::Rate, p.k2s_per_s, nonNegative);
        int which = p.k3sPhysical ? 1 : 0;
        e.quantityEither("k3s", D::VoltPerAcceleration, D::VoltPerForce, p.k3s_V_s2_per_m, which, nonNegative);
        p.k3sPhysical = which == 1;
        e.quantity("k2s_mass_exponent", D::Dimensionless, p.k2sMassExponent, nonNegative);
    }
    if (kind == 2) {
        auto& p = parametersOf<ESOCLawParameters>(slot);
        e.quantity("v1", D::Rate, p.v1_per_s, positive);
        e.quantity("v2", D::Rate, p.v2_per_s, nonNegative);
        e.quantity("v3", D::Rate, p.v3_per_s, nonNegative);
    }
}

} // namespace

Field readController(ElementReader& r, ControllerSpec& c) {
    std::vector<std::string> names;
    for (const char* const* n = namedCompositionNames(); *n; ++n) names.emplace_back(*n);
    int index = -1;
    const Field type = r.choiceIndex("type", names, index, /*required=*/false);
    std::string own;
    const Field name = r.text("name", own);
    if (type.present && name.present)
        failContradiction(name, {type}, "either type= (one of the paper's compositions) or name= (your own), not both");
    if (!type.present && !name.present) {
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        r.failHere("<controller> needs type= (" + list +
                   ": the paper's compositions) or name= (your own composition of blocks)");
    }
    if (type.present) {
        c.composition = *namedComposition(names[index]);
    } else {
        if (!isPlainName(own))
            fail(name, "a plain name (letters, digits, '_', '-', '.'; the controller's label in outputs)");
        c.composition = ControllerComposition{};
        c.composition.name = own;
    }
    const Field ts = r.quantity("Ts", D::Time, c.samplePeriod_s, Range::positive());
    ControllerComposition& k = c.composition;
    r.child("estimator", [&](ElementReader& e) { readEstimator(e, k.estimator, type); });
    r.child("friction", [&](ElementReader& e) { readFriction(e, k.friction, type); });
    r.child("adaptation", [&](ElementReader& e) { readAdaptation(e, k.adaptation, type); });
    const bool hadBand = k.bandLimit.has_value();
    r.child("band_limit", [&](ElementReader& e) {
        if (type.present && !hadBand)
            e.failHere("<band_limit> contradicts " + type.name() + " at " + type.where + " = " + type.got +
                       ": the paper's " + names[index] +
                       " has none (for another composition, name the controller with name= instead of type=)");
        if (!k.bandLimit) k.bandLimit = BandLimitParameters{};
        e.quantity("bandwidth", D::AngularFrequency, k.bandLimit->bandwidth_rad_per_s, Range::positive());
    });
    r.child("valve_lead", [&](ElementReader& e) {
        if (type.present)
            e.failHere("<valve_lead> contradicts " + type.name() + " at " + type.where + " = " + type.got +
                       ": the paper's " + names[index] +
                       " has none (for another composition, name the controller with name= instead of type=)");
        if (!k.valveLead) k.valveLead = ValveLeadParameters{};
        const Field tau = e.quantity("time_constant", D::Time, k.valveLead->timeConstant_s, Range::nonNegative());
        if (!tau.present) e.failHere("<valve_lead>: expected time_constant= (the lead's tau, e.g. \"0.45 ms\")");
    });
    const auto readLawChild = [&](ElementReader& e) { readLaw(e, k.law, type); };
    if (type.present) r.child("law", readLawChild);
    else r.requiredChild("law", readLawChild);
    r.child("design_model", [&](ElementReader& e) {
        if (k.isPI()) e.failHere("<design_model> in a PI controller, which has no design model");
        const Field b =
            e.quantity("bulk_modulus", D::Pressure, c.designBulkModulus_Pa, Range::between(0.0, false, 1e10, true));
        if (!b.present) e.failHere("<design_model>: expected bulk_modulus= (the design model's beta_e)");
    });
    if (const std::string why = compositionError(k); !why.empty()) r.failHere("<controller> '" + k.name + "': " + why);
    return ts;
}

} // namespace hydrosim
