// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/StrokeReference.h>

namespace hydrosim {

StrokeReference::StrokeReference(std::shared_ptr<const KinematicMap> map,
                                 std::shared_ptr<const CoordinateMotion> motion, Station barrel, Station rod,
                                 double midLength_m)
    : map_(std::move(map)), motion_(std::move(motion)), barrel_(std::move(barrel)), rod_(std::move(rod)),
      midLength_m_(midLength_m) {}

ReferenceSample StrokeReference::sample(double t_s) const {
    const LengthSample l = map_->length(barrel_, rod_, motion_->at(t_s));
    return {l.l_m - midLength_m_, l.ldot_m_per_s, l.lddot_m_per_s2, l.ldddot_m_per_s3};
}

} // namespace hydrosim
