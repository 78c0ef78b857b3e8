// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/KinematicMap.h>

#include <algorithm>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <stdexcept>

namespace hydrosim {

namespace {

using D1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
using D2 = Eigen::AutoDiffScalar<Eigen::Matrix<D1, 1, 1>>;
using D3 = Eigen::AutoDiffScalar<Eigen::Matrix<D2, 1, 1>>;

// A constant in a (nested) AutoDiff type: nested AutoDiff mixes only with its own scalar type.
template <class T> struct Lift {
    static T of(double c) { return T(Lift<typename T::Scalar>::of(c)); }
};
template <> struct Lift<double> {
    static double of(double c) { return c; }
};
template <class T> T lift(double c) { return Lift<T>::of(c); }

// Time seeded at every nesting level with dt/dt = 1, at 0.
D3 seedTime() {
    const D1 t1(0.0, Eigen::Matrix<double, 1, 1>::Constant(1.0));
    const D2 t2(t1, Eigen::Matrix<D1, 1, 1>::Constant(D1(1.0)));
    return D3(t2, Eigen::Matrix<D2, 1, 1>::Constant(D2(D1(1.0))));
}

template <class T> using V3 = std::array<T, 3>;

template <class T> V3<T> rotate(const std::array<double, 9>& R, const V3<T>& v) {
    V3<T> out;
    for (int i = 0; i < 3; ++i)
        out[i] = lift<T>(R[3 * i]) * v[0] + lift<T>(R[3 * i + 1]) * v[1] + lift<T>(R[3 * i + 2]) * v[2];
    return out;
}

// Rodrigues: v turned by angle about the unit axis k: v cos + (k x v) sin + k (k.v)(1 - cos).
template <class T> V3<T> turn(const std::array<double, 3>& k, const T& angle, const V3<T>& v) {
    using std::cos;
    using std::sin;
    const T c = cos(angle), s = sin(angle);
    const T kx = lift<T>(k[0]), ky = lift<T>(k[1]), kz = lift<T>(k[2]);
    const T kv = kx * v[0] + ky * v[1] + kz * v[2];
    const V3<T> kxv = {ky * v[2] - kz * v[1], kz * v[0] - kx * v[2], kx * v[1] - ky * v[0]};
    const T one = lift<T>(1.0);
    return {v[0] * c + kxv[0] * s + kx * kv * (one - c), v[1] * c + kxv[1] * s + ky * kv * (one - c),
            v[2] * c + kxv[2] * s + kz * kv * (one - c)};
}

template <class T> V3<T> turnAbout(int axis, const T& angle, const V3<T>& v) {
    std::array<double, 3> k = {0, 0, 0};
    k[axis] = 1;
    return turn(k, angle, v);
}

double valueOf(const D3& x) { return x.value().value().value(); }

} // namespace

KinematicMap::KinematicMap(const UrdfMechanism& m) {
    const auto& links = m.links();
    for (std::size_t i = 0; i < links.size(); ++i) linkIndex_[links[i].name] = int(i);
    jointOfLink_.assign(links.size(), -1);
    int coordinate = 0;
    for (const UrdfJoint& j : m.joints()) {
        Joint k;
        k.type = j.type;
        k.parentLink = linkIndex(j.parentLink);
        const SimTK::Rotation& R = j.X_PJ.R();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) k.R_PJ[3 * r + c] = R[r][c];
        for (int i = 0; i < 3; ++i) {
            k.p_PJ[i] = j.X_PJ.p()[i];
            k.axis[i] = j.axis[i];
        }
        const SimTK::Rotation R_JF = mobilizerRotation(j);
        for (int i = 0; i < 3; ++i) {
            k.planeX[std::size_t(i)] = R_JF[i][0];
            k.planeY[std::size_t(i)] = R_JF[i][1];
        }
        k.firstCoordinate = coordinate;
        switch (j.type) {
            case UrdfJointType::Revolute:
            case UrdfJointType::Continuous:
            case UrdfJointType::Prismatic:
                names_.push_back(j.name);
                angular_.push_back(j.type != UrdfJointType::Prismatic);
                coordinate += 1;
                break;
            case UrdfJointType::Floating:
                for (const char* c : {"x", "y", "z", "roll", "pitch", "yaw"}) names_.push_back(j.name + "." + c);
                angular_.insert(angular_.end(), {false, false, false, true, true, true});
                coordinate += 6;
                break;
            case UrdfJointType::Planar:
                for (const char* c : {"x", "y", "angle"}) names_.push_back(j.name + "." + c);
                angular_.insert(angular_.end(), {false, false, true});
                coordinate += 3;
                break;
            case UrdfJointType::Fixed: break;
        }
        jointOfLink_[std::size_t(linkIndex(j.childLink))] = int(joints_.size());
        joints_.push_back(k);
    }
}

int KinematicMap::linkIndex(const std::string& link) const {
    const auto it = linkIndex_.find(link);
    if (it == linkIndex_.end()) throw std::invalid_argument("KinematicMap: no link '" + link + "'");
    return it->second;
}

// Up the tree from the station's link: in each joint's frame the joint's motion, then the joint
// frame's pose in its parent. The root's frame is Ground's ("world", or a base welded there).
template <class T> std::array<T, 3> KinematicMap::position(const Station& s, const std::vector<T>& q) const {
    if (q.size() != names_.size())
        throw std::invalid_argument("KinematicMap: " + std::to_string(q.size()) +
                                    " coordinates given, the mechanism has " + std::to_string(names_.size()));
    V3<T> p = {lift<T>(s.point[0]), lift<T>(s.point[1]), lift<T>(s.point[2])};
    for (int link = linkIndex(s.link); jointOfLink_[std::size_t(link)] >= 0;) {
        const Joint& j = joints_[std::size_t(jointOfLink_[std::size_t(link)])];
        const int c = j.firstCoordinate;
        switch (j.type) {
            case UrdfJointType::Revolute:
            case UrdfJointType::Continuous: p = turn(j.axis, q[std::size_t(c)], p); break;
            case UrdfJointType::Prismatic:
                for (int i = 0; i < 3; ++i)
                    p[std::size_t(i)] = p[std::size_t(i)] + lift<T>(j.axis[std::size_t(i)]) * q[std::size_t(c)];
                break;
            case UrdfJointType::Floating:
                p = turnAbout(0, q[std::size_t(c + 3)], p);
                p = turnAbout(1, q[std::size_t(c + 4)], p);
                p = turnAbout(2, q[std::size_t(c + 5)], p);
                for (int i = 0; i < 3; ++i) p[std::size_t(i)] = p[std::size_t(i)] + q[std::size_t(c + i)];
                break;
            case UrdfJointType::Planar:
                // X_JB = (R about the axis by the angle, x planeX + y planeY).
                p = turn(j.axis, q[std::size_t(c + 2)], p);
                for (int i = 0; i < 3; ++i)
                    p[std::size_t(i)] = p[std::size_t(i)] + lift<T>(j.planeX[std::size_t(i)]) * q[std::size_t(c)] +
                                        lift<T>(j.planeY[std::size_t(i)]) * q[std::size_t(c + 1)];
                break;
            case UrdfJointType::Fixed: break;
        }
        p = rotate(j.R_PJ, p);
        for (int i = 0; i < 3; ++i) p[std::size_t(i)] = p[std::size_t(i)] + lift<T>(j.p_PJ[std::size_t(i)]);
        link = j.parentLink;
    }
    return p;
}

SimTK::Vec3 KinematicMap::stationInGround(const Station& s, const std::vector<double>& q) const {
    const V3<double> p = position(s, q);
    return {p[0], p[1], p[2]};
}

double KinematicMap::length(const Station& a, const Station& b, const std::vector<double>& q) const {
    return (stationInGround(b, q) - stationInGround(a, q)).norm();
}

LengthSample KinematicMap::length(const Station& a, const Station& b, const CoordinateSample& c) const {
    const std::size_t n = c.q.size();
    if (c.qdot.size() != n || c.qddot.size() != n || c.qdddot.size() != n)
        throw std::invalid_argument("KinematicMap: a coordinate sample needs q and three derivatives of the same size");
    // q(t + tau) to third order in tau; the derivatives at tau = 0 are the length's.
    const D3 tau = seedTime();
    std::vector<D3> q(n);
    for (std::size_t i = 0; i < n; ++i)
        q[i] = lift<D3>(c.q[i]) +
               tau * (lift<D3>(c.qdot[i]) + tau * (lift<D3>(0.5 * c.qddot[i]) + tau * lift<D3>(c.qdddot[i] / 6.0)));
    const V3<D3> pa = position(a, q), pb = position(b, q);
    D3 squared = lift<D3>(0.0);
    for (int i = 0; i < 3; ++i) {
        const D3 d = pb[std::size_t(i)] - pa[std::size_t(i)];
        squared = squared + d * d;
    }
    using std::sqrt;
    const D3 l = sqrt(squared);
    LengthSample r;
    r.l_m = valueOf(l);
    r.ldot_m_per_s = l.derivatives()(0).value().value();
    r.lddot_m_per_s2 = l.derivatives()(0).derivatives()(0).value();
    r.ldddot_m_per_s3 = l.derivatives()(0).derivatives()(0).derivatives()(0);
    return r;
}

int KinematicMap::coordinateIndex(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? -1 : int(it - names_.begin());
}

} // namespace hydrosim
