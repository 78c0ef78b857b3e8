#pragma once
// The paper's adaptation law (Eq. 11-14, 29): theta' = Proj(-Gamma phi e^2), each estimate kept in
// [theta_min, theta_max] by the discontinuous projection (control/numerics/Projection.h). Across a
// sample, one projected Euler step (the rates are slow). State: theta [1/s^2, 1/s, 1/s].
#include <hydrosim/control/adaptation/Adaptation.h>

namespace hydrosim {

struct ProjectionAdaptationParameters {
    // Paper Sect. 4.
    Theta thetaMin{-1e7, 500, 100}, thetaMax{1e7, 1500, 200}, theta0{8e6, 1200, 150};
    Theta gamma{2e7, 4e8, 2e3};  // Gamma's diagonal [-]
};

class ProjectionAdaptation : public Adaptation {
public:
    explicit ProjectionAdaptation(const ProjectionAdaptationParameters& p);
    std::unique_ptr<Adaptation> clone() const override { return std::make_unique<ProjectionAdaptation>(*this); }
    void reset() override { theta_ = p_.theta0; }
    const Theta& theta() const override { return theta_; }
    Theta rates(const Regressor& phi, double e2) const override;
    void advance(const Theta& rates, double dt) override;

private:
    ProjectionAdaptationParameters p_;
    Theta theta_;
};

} // namespace hydrosim
