// SPDX-License-Identifier: Apache-2.0
#pragma once
// From a mechanism's own coordinates to an actuator's length (docs/design/mechanisms.md "References"): a
// reference given as joint angles or a platform pose q(t) becomes each actuator's length
// l(q(t)), the distance between two stations (points fixed on links), with its first three time
// derivatives, which the adaptive controllers need for the stroke reference s = l - l_mid. The
// forward kinematics is written once over a scalar type and evaluated on Eigen's forward-mode
// AutoDiff nested three deep along time (q(t) entered as its Taylor polynomial to third order),
// so the derivatives are exact: no finite differences, no hand-derived Jacobians.
//
// Mechanism coordinates, in the order of UrdfMechanism::joints(): one per revolute or continuous
// joint (its angle [rad], about +axis), one per prismatic joint (its displacement [m] along
// +axis), six per floating joint (the child frame's origin x, y, z [m] in the joint frame, then
// its roll, pitch, yaw [rad], URDF's R = Rz(yaw) Ry(pitch) Rx(roll)), none for a fixed joint.
// Unlike Simbody's Free mobilizer (a quaternion), a floating joint's pose is given as URDF
// writes poses. Three per planar joint: its translations <joint>.x, <joint>.y [m] along the plane's
// directions (those of Simbody's Planar mobilizer: mobilizerRotation's x and y; the joint frame's
// own x and y when the axis is its z), then its <joint>.angle [rad] about +axis.
#include <hydrosim/run/UrdfMechanism.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace hydrosim {

// A point fixed on a link, in the link's frame [m].
struct Station {
    std::string link;
    SimTK::Vec3 point;
};

// The mechanism's coordinates and their first three time derivatives (SI per coordinate).
struct CoordinateSample {
    std::vector<double> q, qdot, qddot, qdddot;
};

struct LengthSample {
    double l_m = 0, ldot_m_per_s = 0, lddot_m_per_s2 = 0, ldddot_m_per_s3 = 0;
};

class KinematicMap {
public:
    explicit KinematicMap(const UrdfMechanism& mechanism);

    std::size_t coordinateCount() const { return names_.size(); }
    // "boom" for a one-coordinate joint; "platform.x", ..., "platform.yaw" for a floating one.
    const std::vector<std::string>& coordinateNames() const { return names_; }
    // Whether a coordinate is an angle [rad] (else a length [m]).
    bool isAngle(std::size_t coordinate) const { return angular_.at(coordinate); }
    // Its index in coordinateNames(); -1 if there is none of that name.
    int coordinateIndex(const std::string& name) const;

    // A station's position in Ground [m] at coordinates q; std::invalid_argument for an unknown
    // link or a wrong number of coordinates.
    SimTK::Vec3 stationInGround(const Station& s, const std::vector<double>& q) const;
    // |b - a| [m] at q.
    double length(const Station& a, const Station& b, const std::vector<double>& q) const;
    // |b - a| and its first three time derivatives along the coordinates' motion c.
    LengthSample length(const Station& a, const Station& b, const CoordinateSample& c) const;

private:
    struct Joint {
        UrdfJointType type;
        int parentLink; // -1: Ground
        std::array<double, 9> R_PJ; // row-major
        std::array<double, 3> p_PJ, axis;
        std::array<double, 3> planeX, planeY; // a planar joint's directions of translation, in J
        int firstCoordinate;
    };
    template <class T> std::array<T, 3> position(const Station& s, const std::vector<T>& q) const;
    int linkIndex(const std::string& link) const;

    std::vector<int> jointOfLink_; // the joint moving each link; -1 for the root
    std::vector<Joint> joints_;
    std::map<std::string, int> linkIndex_;
    std::vector<std::string> names_;
    std::vector<bool> angular_;
};

} // namespace hydrosim
