// SPDX-License-Identifier: Apache-2.0
#pragma once
// A controller as a composition of blocks (docs/controllers.md), as data: which estimator,
// friction compensation, adaptation, band limit, law and valve lead, each with its parameters. The factory
// (control/ControllerFactory) checks that the blocks make sense together and builds the
// controller; the scenario loader fills this from nested XML. The paper's controllers are
// named compositions with the paper's parameters (namedComposition):
//   OFALuGre  paper estimator + LuGre dual observer on x^2 + projection + ARC law
//   OFAC      paper estimator + viscous on x^2        + projection + ARC law
//   ESOC      ESO            + nominal friction (bv, fc atan)      + ESOC law
//   PI        PI law alone
#include <hydrosim/control/PIController.h>
#include <hydrosim/control/adaptation/FrozenAdaptation.h>
#include <hydrosim/control/adaptation/ProjectionAdaptation.h>
#include <hydrosim/control/estimators/ESOStateEstimator.h>
#include <hydrosim/control/estimators/PaperStateEstimator.h>
#include <hydrosim/control/friction/BandLimit.h>
#include <hydrosim/control/friction/LuGreCompensation.h>
#include <hydrosim/control/friction/NominalFriction.h>
#include <hydrosim/control/friction/ViscousCompensation.h>
#include <hydrosim/control/laws/ARCLaw.h>
#include <hydrosim/control/laws/ESOCLaw.h>
#include <hydrosim/control/laws/ValveLead.h>

#include <optional>
#include <string>
#include <variant>

namespace hydrosim {

struct NoEstimator {};
struct NoFrictionParameters {};
struct NoAdaptation {};

using EstimatorChoice = std::variant<NoEstimator, PaperEstimatorParameters, ESOEstimatorParameters>;
using FrictionChoice = std::variant<NoFrictionParameters, LuGreCompensationParameters, ViscousCompensationParameters,
                                    NominalFrictionParameters>;
using AdaptationChoice = std::variant<NoAdaptation, ProjectionAdaptationParameters, FrozenAdaptationParameters>;
using LawChoice = std::variant<PIGains, ARCLawParameters, ESOCLawParameters>;

struct ControllerComposition {
    std::string name = "PI"; // the controller's label in outputs
    EstimatorChoice estimator;
    FrictionChoice friction;
    AdaptationChoice adaptation;
    std::optional<BandLimitParameters> bandLimit;
    LawChoice law;
    std::optional<ValveLeadParameters> valveLead; // a lead on the law's command (none: u as the law gives it)
    // A mechanism's <payload_weighing> gives the payload's estimate in each sample's load, in place
    // of the adaptation's theta4, and the controller logs it (payload_hat_kg).
    bool weighsPayload = false;

    bool isPI() const { return std::holds_alternative<PIGains>(law); }
};

// The block kinds as the XML names them (estimator "paper"/"eso", friction "none"/"lugre"/
// "viscous"/"nominal", adaptation "none"/"projection"/"frozen", law "pi"/"arc"/"esoc").
const char* kindName(const EstimatorChoice&);
const char* kindName(const FrictionChoice&);
const char* kindName(const AdaptationChoice&);
const char* kindName(const LawChoice&);

// The paper's compositions with the paper's parameters; std::nullopt for another name.
std::optional<ControllerComposition> namedComposition(const std::string& name);
// The names namedComposition knows, in the order docs/controllers.md lists them.
const char* const* namedCompositionNames(); // null-terminated

// Empty when the blocks make sense together; otherwise what is wrong, naming the block
// ("<friction type=\"nominal\"> needs <law type=\"esoc\">: ...").
std::string compositionError(const ControllerComposition&);

} // namespace hydrosim
