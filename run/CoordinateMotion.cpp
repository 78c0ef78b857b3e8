// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/CoordinateMotion.h>

#include <stdexcept>

namespace hydrosim {

CoordinateMotion::CoordinateMotion(std::vector<double> initialPose, std::vector<Offset> offsets)
    : q0_(std::move(initialPose)), offsets_(std::move(offsets)) {
    for (const Offset& o : offsets_)
        if (o.coordinate >= q0_.size() || !o.offset)
            throw std::invalid_argument("CoordinateMotion: an offset of a coordinate the pose does not have");
}

CoordinateSample CoordinateMotion::at(double t_s) const {
    CoordinateSample c;
    c.q = q0_;
    c.qdot.assign(q0_.size(), 0.0);
    c.qddot.assign(q0_.size(), 0.0);
    c.qdddot.assign(q0_.size(), 0.0);
    for (const Offset& o : offsets_) {
        const ReferenceSample r = o.offset->sample(t_s);
        c.q[o.coordinate] += r.x_m;
        c.qdot[o.coordinate] = r.v_m_per_s;
        c.qddot[o.coordinate] = r.a_m_per_s2;
        c.qdddot[o.coordinate] = r.j_m_per_s3;
    }
    return c;
}

} // namespace hydrosim
