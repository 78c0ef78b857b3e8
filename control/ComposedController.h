// SPDX-License-Identifier: Apache-2.0
#pragma once
// A model-based controller composed of blocks (control/ControllerComposition): an estimator, a
// friction compensation, an adaptation (for an adaptive friction model), an optional band limit
// on the friction feedforward, and a backstepping law (ARCLaw or ESOCLaw). At each sample:
//   estimates   x^2, x^3, d from the estimator; e^2 from the law
//   friction    phi and F/M = theta^T phi (or the fixed model) at x^2 or x1d'
//   load        L = (p + m^_p gamma)/M, the mechanism's known load p(q) and the payload's
//               estimate m^_p/M = theta4 (or as weighed: control/estimators/PayloadWeigher, with
//               k2s scheduled on its inertia) on its regressor gamma(q) (ControllerInput::load;
//               docs/design/mechanism-control.md), added to the friction wherever the law and the
//               estimator use it; 0 on the bench
//   adaptation  theta' = Proj(-Gamma phi e^2), phi4 = gamma
//   a2, a2'c    the law's alpha2 evaluated once on AutoDiff scalars seeded with the rates
//               (x1 -> x^2, x^2 -> x^2', theta -> theta', z^ -> z^', x1d -> its rates, F -> F')
//   command     the law's u, through the valve lead if there is one
// and across each sample every block advances with what was held over it and the command
// actually applied. State: the blocks' (copyable: the controller can be copied), the values held
// from the last sample, and whether the first sample has been seen.
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/ControllerComposition.h>

#include <memory>
#include <variant>

namespace hydrosim {

class ComposedController : public Controller {
public:
    using Law = std::variant<ARCLaw, ESOCLaw>;
    ComposedController(std::string name, std::unique_ptr<StateEstimator> estimator,
                       std::unique_ptr<FrictionCompensation> friction, std::unique_ptr<Adaptation> adaptation,
                       std::optional<BandLimit> bandLimit, Law law, const HydraulicDesignModel& model,
                       double samplePeriod_s, std::optional<ValveLead> valveLead = std::nullopt,
                       bool weighsPayload = false);
    ComposedController(const ComposedController& other);
    ComposedController& operator=(const ComposedController&) = delete;

    std::string name() const override { return name_; }
    std::unique_ptr<Controller> clone() const override { return std::make_unique<ComposedController>(*this); }
    void reset() override;
    double update(const ControllerInput& in) override;
    // The ARC law logs the paper's variables (theta1..3_hat, x2_hat, x3_hat, z1_hat, z2_hat,
    // alpha2, alpha2_rate); the ESOC law its estimator's states.
    std::vector<std::string> signalNames() const override;
    void signalValues(double* out) const override;

    // a2 at the last sample's arguments moved by s along its direction, as a double: for a test
    // that compares a2'c with a central difference of the same function.
    double alpha2Along(double s) const;
    double lastAlpha2Rate() const { return a2dot_; }
    const Theta& theta() const;

private:
    // Everything a2 depends on; at a sample as values, and their rates as the direction.
    struct Point {
        double x1, x2, theta1, theta2, theta3, z1, z2, xd, vd, ad, F;
        double theta4, p, gamma; // payload m_p/M [-], load p/M [m/s^2], payload regressor [m/s^2]
    };
    template <class T> T alpha2(const Point& at, const Point& dir, double s) const;
    void advance(const ControllerInput& in);

    std::string name_;
    std::unique_ptr<StateEstimator> estimator_;
    std::unique_ptr<FrictionCompensation> friction_;
    std::unique_ptr<Adaptation> adaptation_; // null for a fixed friction model
    std::optional<BandLimit> bandLimit_;
    Law law_;
    std::optional<ValveLead> valveLead_;
    HydraulicDesignModel model_;
    double Ts_;
    bool weighsPayload_; // the load brings a weighed payload (LoadSample::payloadWeighed), logged

    bool started_ = false;
    // Held from the last sample for the advance across the next one.
    Theta thetaRate_{};
    double x2_ = 0, vd_ = 0, e2_ = 0, friction_m_per_s2_ = 0, observerFriction_ = 0, a2_ = 0, a2dot_ = 0;
    double load_m_per_s2_ = 0; // L at the last sample
    Point at_{}, dir_{};
    double weighed_kg_ = 0; // the last sample's weighed payload [kg]
};

} // namespace hydrosim
