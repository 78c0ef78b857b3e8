// SPDX-License-Identifier: Apache-2.0
#pragma once
// One actuator's stroke reference from the mechanism's reference motion (docs/design/mechanisms.md
// "References"): s_ref(t) = l(q(t)) - l_mid with l the distance between its barrel pin and rod
// eye (KinematicMap), and its first three time derivatives, exact up to rounding (nested forward
// AutoDiff along the motion's Taylor polynomial), which the adaptive controllers need.
#include <hydrosim/run/CoordinateMotion.h>
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/model/ReferenceTrajectory.h>

#include <memory>

namespace hydrosim {

class StrokeReference : public ReferenceTrajectory {
public:
    StrokeReference(std::shared_ptr<const KinematicMap> map, std::shared_ptr<const CoordinateMotion> motion,
                    Station barrel, Station rod, double midLength_m);
    ReferenceSample sample(double t_s) const override;

private:
    std::shared_ptr<const KinematicMap> map_;
    std::shared_ptr<const CoordinateMotion> motion_;
    Station barrel_, rod_;
    double midLength_m_;
};

} // namespace hydrosim
