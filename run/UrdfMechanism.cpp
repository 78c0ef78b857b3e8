// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/UrdfMechanism.h>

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
    if (forces)
        for (const UrdfJoint& j : joints_)
            if (j.damping != 0)
                Force::MobilityLinearDamper(*forces, bodies[std::size_t(linkIndex(j.childLink))], MobilizerUIndex(0),
                                            j.damping);
    bodies_ = std::move(bodies);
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

} // namespace hydrosim
