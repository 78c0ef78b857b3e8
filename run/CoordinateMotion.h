// SPDX-License-Identifier: Apache-2.0
#pragma once
// A mechanism's reference motion in its own coordinates (KinematicMap's), docs/design/mechanisms.md
// "References": q(t) = q(0) + offset(t) per coordinate that has a reference, q(0) for the others,
// with the first three time derivatives (the offsets' own, ReferenceTrajectory::sample).
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/model/ReferenceTrajectory.h>

#include <memory>
#include <utility>
#include <vector>

namespace hydrosim {

class CoordinateMotion {
public:
    struct Offset {
        std::size_t coordinate; // index in KinematicMap::coordinateNames()
        std::shared_ptr<const ReferenceTrajectory> offset; // SI: rad or m (its x_m field carries either)
    };
    CoordinateMotion(std::vector<double> initialPose, std::vector<Offset> offsets);

    CoordinateSample at(double t_s) const;
    const std::vector<double>& initialPose() const { return q0_; }

private:
    std::vector<double> q0_;
    std::vector<Offset> offsets_;
};

} // namespace hydrosim
