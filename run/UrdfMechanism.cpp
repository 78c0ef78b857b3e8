// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/UrdfMechanism.h>

#include <hydrosim/run/JointFriction.h>

#include <hydrosim/input/ScenarioLoader.h> // InputError
#include <hydrosim/input/XmlSchema.h> // shownText

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace SimTK;

namespace hydrosim {

namespace urdf_reader {

// 'text', as messages quote text from a file.
std::string inQuotes(const std::string& text) { return "'" + shownText(text) + "'"; }

// "a, b, c" for messages, at most 20 names.
std::string nameList(const std::vector<std::string>& names) {
    if (names.empty()) return "none";
    std::string out;
    const std::size_t shown = std::min<std::size_t>(names.size(), 20);
    for (std::size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + shownText(names[i]);
    if (names.size() > shown) out += " and " + std::to_string(names.size() - shown) + " more";
    return out;
}

} // namespace urdf_reader

using urdf_reader::inQuotes;
using urdf_reader::nameList;

int mapCoordinateCount(UrdfJointType type) {
    switch (type) {
        case UrdfJointType::Floating: return 6;
        case UrdfJointType::Planar: return 3;
        case UrdfJointType::Fixed: return 0;
        default: return 1;
    }
}

const char* urdfJointTypeName(UrdfJointType type) {
    switch (type) {
        case UrdfJointType::Revolute: return "revolute";
        case UrdfJointType::Continuous: return "continuous";
        case UrdfJointType::Prismatic: return "prismatic";
        case UrdfJointType::Fixed: return "fixed";
        case UrdfJointType::Floating: return "floating";
        case UrdfJointType::Planar: return "planar";
    }
    return "?";
}

namespace {

// The smallest rotation taking unit vector `from` onto unit vector `to`; a half turn about
// `halfTurnAxis` when they are opposite.
Rotation smallestRotation(const UnitVec3& from, const UnitVec3& to, const UnitVec3& halfTurnAxis) {
    const double c = std::clamp(dot(from, to), -1.0, 1.0);
    const Vec3 s = cross(from, to);
    const double sn = s.norm();
    if (sn < 1e-14) return c > 0 ? Rotation() : Rotation(Pi, halfTurnAxis);
    return Rotation(std::atan2(sn, c), UnitVec3(s / sn));
}

} // namespace

Rotation mobilizerRotation(const UrdfJoint& j) {
    const UnitVec3 x(1, 0, 0), z(0, 0, 1);
    switch (j.type) {
        case UrdfJointType::Revolute:
        case UrdfJointType::Continuous:
        case UrdfJointType::Planar: return smallestRotation(z, j.axis, x);
        case UrdfJointType::Prismatic: return smallestRotation(x, j.axis, z);
        case UrdfJointType::Fixed:
        case UrdfJointType::Floating: break;
    }
    return Rotation();
}

// ---- UrdfMechanism --------------------------------------------------------------------------

UrdfMechanism UrdfMechanism::fromParts(std::string name, std::string fileName, std::vector<UrdfLink> links,
                                       std::vector<UrdfJoint> joints, int robotLine) {
    UrdfMechanism m;
    m.name_ = std::move(name);
    m.fileName_ = std::move(fileName);
    m.robotLine_ = robotLine;
    m.links_ = std::move(links);
    m.joints_ = std::move(joints);
    for (std::size_t i = 0; i < m.links_.size(); ++i) m.linkIndex_[m.links_[i].name] = int(i);
    for (std::size_t i = 0; i < m.joints_.size(); ++i) m.jointIndex_[m.joints_[i].name] = int(i);
    return m;
}

int UrdfMechanism::linkIndex(const std::string& name) const {
    if (const auto it = linkIndex_.find(name); it != linkIndex_.end()) return it->second;
    std::vector<std::string> names;
    for (const UrdfLink& l : links_) names.push_back(l.name);
    throw InputError(fileName_ + ":" + std::to_string(robotLine_) + ": <robot name=" + inQuotes(name_) +
                     "> has no link " + inQuotes(name) + "; its links are " + nameList(names));
}

int UrdfMechanism::jointIndex(const std::string& name) const {
    if (const auto it = jointIndex_.find(name); it != jointIndex_.end()) return it->second;
    throw InputError(fileName_ + ":" + std::to_string(robotLine_) + ": <robot name=" + inQuotes(name_) +
                     "> has no joint " + inQuotes(name) + "; its joints are " + nameList(jointNames()));
}

const UrdfLink& UrdfMechanism::link(const std::string& name) const { return links_[std::size_t(linkIndex(name))]; }
const UrdfJoint& UrdfMechanism::joint(const std::string& name) const { return joints_[std::size_t(jointIndex(name))]; }

std::vector<std::string> UrdfMechanism::jointNames() const {
    std::vector<std::string> names;
    for (const UrdfJoint& j : joints_) names.push_back(j.name);
    return names;
}

void UrdfMechanism::addTo(SimbodyMatterSubsystem& matter, GeneralForceSubsystem* forces) {
    if (isAdded())
        throw std::logic_error("UrdfMechanism::addTo: " + fileName_ +
                               " is already in a system; copy the UrdfMechanism before addTo to build it again");
    const auto bodyInfo = [](const UrdfLink& l) -> Body {
        if (l.massless) return Body::Massless();
        return Body::Rigid(l.massProperties);
    };
    std::vector<MobilizedBody> bodies(links_.size());
    if (rootIsGround()) bodies[0] = matter.updGround();
    else // a fixed base: the root link's frame is Ground's
        bodies[0] = MobilizedBody::Weld(matter.updGround(), Transform(), bodyInfo(links_[0]), Transform());
    for (const UrdfJoint& j : joints_) {
        MobilizedBody& parent = bodies[std::size_t(linkIndex(j.parentLink))];
        const std::size_t child = std::size_t(linkIndex(j.childLink));
        const Body info = bodyInfo(links_[child]);
        if (j.locked) {
            // The mobilizer's pose at the locked value, X_PF X_FM(q), welded: X_PB = X_PF X_FM X_BM^-1.
            const Transform X_JF(mobilizerRotation(j));
            const Transform X_FM = j.type == UrdfJointType::Prismatic ? Transform(Vec3(*j.locked, 0, 0))
                                                                      : Transform(Rotation(*j.locked, ZAxis));
            bodies[child] = MobilizedBody::Weld(parent, j.X_PJ * X_JF * X_FM, info, X_JF);
            continue;
        }
        switch (j.type) {
            case UrdfJointType::Revolute:
            case UrdfJointType::Continuous: {
                const Transform X_JF(mobilizerRotation(j)); // Pin's z onto the axis
                bodies[child] = MobilizedBody::Pin(parent, j.X_PJ * X_JF, info, X_JF);
                break;
            }
            case UrdfJointType::Prismatic: {
                const Transform X_JF(mobilizerRotation(j)); // Slider's x onto the axis
                bodies[child] = MobilizedBody::Slider(parent, j.X_PJ * X_JF, info, X_JF);
                break;
            }
            case UrdfJointType::Planar: {
                const Transform X_JF(mobilizerRotation(j)); // Planar's normal z onto the axis
                bodies[child] = MobilizedBody::Planar(parent, j.X_PJ * X_JF, info, X_JF);
                break;
            }
            case UrdfJointType::Fixed: bodies[child] = MobilizedBody::Weld(parent, j.X_PJ, info, Transform()); break;
            case UrdfJointType::Floating: bodies[child] = MobilizedBody::Free(parent, j.X_PJ, info, Transform()); break;
        }
    }
    const auto bodyOfJoint = [&](const std::string& joint) -> MobilizedBody& {
        return bodies[std::size_t(linkIndex(joints_[std::size_t(jointIndex(joint))].childLink))];
    };
    if (forces)
        for (const UrdfJoint& j : joints_) {
            if (j.locked) continue;
            if (j.damping != 0)
                Force::MobilityLinearDamper(*forces, bodyOfJoint(j.name), MobilizerUIndex(0), j.damping);
            if (j.friction != 0) Force::Custom(*forces, new JointFriction(bodyOfJoint(j.name), j.friction));
        }
    for (const UrdfJoint& j : joints_) {
        if (!j.mimic) continue;
        // f(q_leader, q) = multiplier q_leader - q + offset = 0 (Function::Linear's last coefficient
        // is its constant term).
        Vector c(3);
        c[0] = j.mimic->multiplier;
        c[1] = -1;
        c[2] = j.mimic->offset;
        const std::vector<MobilizedBodyIndex> coordinateBodies{bodyOfJoint(j.mimic->joint).getMobilizedBodyIndex(),
                                                               bodyOfJoint(j.name).getMobilizedBodyIndex()};
        Constraint::CoordinateCoupler(matter, new Function::Linear(c), coordinateBodies,
                                      std::vector<MobilizerQIndex>{MobilizerQIndex(0), MobilizerQIndex(0)});
    }
    for (const LoopClosure& c : closures_) {
        MobilizedBody &b1 = bodies[std::size_t(linkIndex(c.link1))], &b2 = bodies[std::size_t(linkIndex(c.link2))];
        switch (c.type) {
            case LoopClosure::Type::Ball: Constraint::Ball(b1, c.frame1.p(), b2, c.frame2.p()); break;
            case LoopClosure::Type::Weld: Constraint::Weld(b1, c.frame1, b2, c.frame2); break;
            case LoopClosure::Type::PointOnLine:
                Constraint::PointOnLine(b1, c.direction1, c.frame1.p(), b2, c.frame2.p());
                break;
        }
    }
    bodies_ = std::move(bodies);
}

void UrdfMechanism::close(const LoopClosure& closure) {
    if (isAdded()) throw std::invalid_argument("UrdfMechanism::close: " + fileName_ + " is already in a system");
    for (const std::string* link : {&closure.link1, &closure.link2})
        if (linkIndex_.find(*link) == linkIndex_.end())
            throw std::invalid_argument("UrdfMechanism::close: no link '" + *link + "'");
    closures_.push_back(closure);
}

bool UrdfMechanism::isConstrained() const {
    if (!closures_.empty()) return true;
    for (const UrdfJoint& j : joints_)
        if (j.mimic) return true;
    return false;
}

const MobilizedBody& UrdfMechanism::bodyOf(int index) const {
    if (!isAdded()) throw std::logic_error("UrdfMechanism: " + fileName_ + " has no bodies before addTo");
    return bodies_[std::size_t(index)];
}

const MobilizedBody& UrdfMechanism::body(const std::string& link) const { return bodyOf(linkIndex(link)); }
MobilizedBody& UrdfMechanism::updBody(const std::string& link) {
    return const_cast<MobilizedBody&>(bodyOf(linkIndex(link)));
}
const MobilizedBody& UrdfMechanism::jointBody(const std::string& j) const { return body(joint(j).childLink); }

QIndex UrdfMechanism::firstQIndex(const State& s, const std::string& j) const { return jointBody(j).getFirstQIndex(s); }
UIndex UrdfMechanism::firstUIndex(const State& s, const std::string& j) const { return jointBody(j).getFirstUIndex(s); }
int UrdfMechanism::numQ(const State& s, const std::string& j) const { return jointBody(j).getNumQ(s); }
int UrdfMechanism::numU(const State& s, const std::string& j) const { return jointBody(j).getNumU(s); }

const UrdfJoint& UrdfMechanism::oneCoordinateJoint(const std::string& name) const {
    const UrdfJoint& j = joint(name);
    if (j.numQ != 1)
        throw InputError(fileName_ + ":" + std::to_string(j.line) + ": <joint name=" + inQuotes(j.name) + ">: is " +
                         urdfJointTypeName(j.type) + " with " + std::to_string(j.numQ) +
                         " coordinates, not one: give all of them");
    return j;
}

void UrdfMechanism::lock(const std::string& name, double q) {
    if (isAdded()) throw std::invalid_argument("UrdfMechanism::lock: " + fileName_ + " is already in a system");
    for (UrdfJoint& j : joints_)
        if (j.name == name) {
            if (j.numQ != 1)
                throw std::invalid_argument("UrdfMechanism::lock: joint '" + name + "' has not one coordinate");
            if (j.mimic) throw std::invalid_argument("UrdfMechanism::lock: joint '" + name + "' follows a <mimic>");
            for (const UrdfJoint& other : joints_)
                if (other.mimic && other.mimic->joint == name)
                    throw std::invalid_argument("UrdfMechanism::lock: joint '" + other.name + "' mimics joint '" +
                                                name + "'");
            j.locked = q;
            return;
        }
    throw std::invalid_argument("UrdfMechanism::lock: no joint '" + name + "'");
}

void UrdfMechanism::setQ(State& s, const std::string& j, double q) const {
    body(oneCoordinateJoint(j).childLink).setOneQ(s, 0, q);
}
double UrdfMechanism::getQ(const State& s, const std::string& j) const {
    return body(oneCoordinateJoint(j).childLink).getOneQ(s, 0);
}
void UrdfMechanism::setU(State& s, const std::string& j, double u) const {
    body(oneCoordinateJoint(j).childLink).setOneU(s, 0, u);
}
double UrdfMechanism::getU(const State& s, const std::string& j) const {
    return body(oneCoordinateJoint(j).childLink).getOneU(s, 0);
}

void UrdfMechanism::setQ(State& s, const std::string& j, const Vector& q) const {
    const MobilizedBody& b = jointBody(j);
    if (q.size() != b.getNumQ(s))
        throw InputError(fileName_ + ":" + std::to_string(joint(j).line) + ": <joint name=" + inQuotes(j) +
                         ">: expected " + std::to_string(b.getNumQ(s)) + " coordinates, got " +
                         std::to_string(q.size()));
    b.setQFromVector(s, q);
}
Vector UrdfMechanism::getQVector(const State& s, const std::string& j) const { return jointBody(j).getQAsVector(s); }
void UrdfMechanism::setU(State& s, const std::string& j, const Vector& u) const {
    const MobilizedBody& b = jointBody(j);
    if (u.size() != b.getNumU(s))
        throw InputError(fileName_ + ":" + std::to_string(joint(j).line) + ": <joint name=" + inQuotes(j) +
                         ">: expected " + std::to_string(b.getNumU(s)) + " speeds, got " + std::to_string(u.size()));
    b.setUFromVector(s, u);
}
Vector UrdfMechanism::getUVector(const State& s, const std::string& j) const { return jointBody(j).getUAsVector(s); }

void UrdfMechanism::setCoordinates(State& s, const std::vector<double>& q) const {
    const std::vector<double>& q0 = q;
    std::size_t c = 0;
    for (const UrdfJoint& j : joints_) {
        if (j.locked) { // welded at its initial value
            ++c;
            continue;
        }
        switch (j.type) {
            case UrdfJointType::Revolute:
            case UrdfJointType::Continuous:
            case UrdfJointType::Prismatic: setQ(s, j.name, q0[c++]); break;
            case UrdfJointType::Floating: {
                const Rotation R(BodyOrSpaceType::SpaceRotationSequence, q0[c + 3], XAxis, q0[c + 4], YAxis, q0[c + 5],
                                 ZAxis);
                jointBody(j.name).setQToFitTransform(s, Transform(R, Vec3(q0[c], q0[c + 1], q0[c + 2])));
                c += 6;
                break;
            }
            case UrdfJointType::Planar: {
                // Simbody's Planar q: the angle, then the translation (KinematicMap's x, y, angle).
                const MobilizedBody& b = jointBody(j.name);
                b.setOneQ(s, 0, q0[c + 2]);
                b.setOneQ(s, 1, q0[c]);
                b.setOneQ(s, 2, q0[c + 1]);
                c += 3;
                break;
            }
            case UrdfJointType::Fixed: break;
        }
    }
}

void UrdfMechanism::getCoordinates(const State& s, double* out) const {
    for (const UrdfJoint& j : joints_) {
        if (j.type == UrdfJointType::Fixed) continue;
        if (j.locked) {
            *out++ = *j.locked;
            continue;
        }
        if (j.type == UrdfJointType::Planar) {
            const MobilizedBody& b = jointBody(j.name);
            for (int k : {1, 2, 0}) *out++ = b.getOneQ(s, k);
            continue;
        }
        if (j.type != UrdfJointType::Floating) {
            *out++ = getQ(s, j.name);
            continue;
        }
        const Transform X = jointBody(j.name).getMobilizerTransform(s);
        const Vec3 rpy = X.R().convertThreeAxesRotationToThreeAngles(SpaceRotationSequence, XAxis, YAxis, ZAxis);
        for (int k = 0; k < 3; ++k) *out++ = X.p()[k];
        for (int k = 0; k < 3; ++k) *out++ = rpy[k];
    }
}

} // namespace hydrosim
