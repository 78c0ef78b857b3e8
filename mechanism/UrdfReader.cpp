// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/UrdfReader.h>

#include <hydrosim/input/ScenarioLoader.h> // InputError
#include <hydrosim/input/XmlFile.h>
#include <hydrosim/input/XmlSchema.h>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

using namespace SimTK;
using tinyxml2::XMLElement;

namespace hydrosim {
namespace urdf_reader {

namespace {

constexpr const char* kWorld = "world";
const std::array<UrdfJointType, 6> kJointTypes = {UrdfJointType::Revolute,  UrdfJointType::Continuous,
                                                  UrdfJointType::Prismatic, UrdfJointType::Fixed,
                                                  UrdfJointType::Floating,  UrdfJointType::Planar};

// urdfdom's messages on one line, whole up to 600 characters (they quote the file's text).
std::string oneLine(std::string text) {
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    if (text.size() > 600) text = text.substr(0, 600) + "... (" + std::to_string(text.size()) + " characters)";
    return text;
}

// The tinyxml2 view of the file: lines, elements and attribute texts as written, for messages.
struct Source {
    Source(std::string fileName, UrdfOptions options) : origin(std::move(fileName)), options(options) {}
    tinyxml2::XMLDocument dom;
    XmlOrigin origin;
    UrdfOptions options;
    mutable std::vector<UrdfInertiaBalance> balanced; // what options.balanceInertia changed
    const XMLElement* robot = nullptr;
    std::vector<const XMLElement*> links, joints; // in document order
    std::map<std::string, std::size_t> linkByName, jointByName;

    std::string at(const XMLElement& e) const { return origin.at(e.GetLineNum()); }
    // "FILE:LINE: <link name='x'>"
    std::string named(const XMLElement& e) const {
        const char* n = e.Attribute("name");
        return at(e) + ": <" + e.Name() + (n ? " name=" + inQuotes(n) : std::string()) + ">";
    }
    // "FILE:LINE: <mass> of link 'x'"
    std::string inside(const XMLElement& e, const char* ownerKind, const std::string& owner) const {
        return at(e) + ": <" + e.Name() + "> of " + ownerKind + " " + inQuotes(owner);
    }
    std::vector<std::string> linkNames() const {
        std::vector<std::string> out;
        for (const XMLElement* l : links) out.push_back(l->Attribute("name"));
        return out;
    }
};

[[noreturn]] void failAttribute(const std::string& element, const XMLElement& e, const char* attribute,
                                const std::string& expected) {
    const char* got = e.Attribute(attribute);
    throw InputError(element + " attribute '" + attribute + "': expected " + expected + ", got " +
                     (got ? inQuotes(got) : std::string("nothing")));
}

// The child element `name` of e, at most one; null if there is none.
const XMLElement* uniqueChild(const Source& src, const XMLElement& e, const char* name, const std::string& owner) {
    const XMLElement* c = e.FirstChildElement(name);
    if (c)
        if (const XMLElement* again = c->NextSiblingElement(name))
            throw InputError(src.at(*again) + ": <" + name + "> of " + owner +
                             ": expected at most one, got another at line " + std::to_string(c->GetLineNum()) +
                             " before it");
    return c;
}

// ---- structure, from the DOM alone ----------------------------------------------------------

void readStructure(Source& src) {
    const XMLElement& robot = *src.dom.RootElement();
    if (std::strcmp(robot.Name(), "robot") != 0)
        throw InputError(src.at(robot) + ": expected the root element <robot> of a URDF file, got <" + robot.Name() +
                         ">");
    if (const XMLElement* extra = robot.NextSiblingElement())
        throw InputError(src.at(*extra) + ": unexpected element <" + extra->Name() +
                         "> after the root element <robot>");
    const char* robotName = robot.Attribute("name");
    if (!robotName || !*robotName) failAttribute(src.at(robot) + ": <robot>", robot, "name", "the robot's name");
    src.robot = &robot;

    for (const XMLElement* l = robot.FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
        const char* n = l->Attribute("name");
        if (!n || !*n) failAttribute(src.at(*l) + ": <link>", *l, "name", "the link's name");
        if (const auto it = src.linkByName.find(n); it != src.linkByName.end())
            failAttribute(src.at(*l) + ": <link>", *l, "name",
                          "a name no other link has (the link at line " +
                              std::to_string(src.links[it->second]->GetLineNum()) + " has it)");
        src.linkByName[n] = src.links.size();
        src.links.push_back(l);
    }
    if (src.links.empty()) throw InputError(src.named(robot) + ": expected at least one <link>, got none");

    for (const XMLElement* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
        const char* n = j->Attribute("name");
        if (!n || !*n) failAttribute(src.at(*j) + ": <joint>", *j, "name", "the joint's name");
        if (const auto it = src.jointByName.find(n); it != src.jointByName.end())
            failAttribute(src.at(*j) + ": <joint>", *j, "name",
                          "a name no other joint has (the joint at line " +
                              std::to_string(src.joints[it->second]->GetLineNum()) + " has it)");
        src.jointByName[n] = src.joints.size();
        src.joints.push_back(j);
    }
}

UrdfJointType jointTypeOf(const Source& src, const XMLElement& j) {
    const char* type = j.Attribute("type");
    for (UrdfJointType t : kJointTypes)
        if (type && std::strcmp(type, urdfJointTypeName(t)) == 0) return t;
    failAttribute(src.named(j), j, "type", "one of revolute, continuous, prismatic, fixed, floating, planar");
}

// The link named by <parent link> or <child link> of joint j.
std::size_t jointLink(const Source& src, const XMLElement& j, const char* which) {
    const std::string joint = j.Attribute("name");
    const XMLElement* e = uniqueChild(src, j, which, "joint " + inQuotes(joint));
    if (!e) throw InputError(src.named(j) + ": expected a <" + which + " link=\"...\"/> element, got none");
    const char* link = e->Attribute("link");
    const auto it = link ? src.linkByName.find(link) : src.linkByName.end();
    if (it == src.linkByName.end())
        failAttribute(src.inside(*e, "joint", joint), *e, "link",
                      "the name of a link (" + nameList(src.linkNames()) + ")");
    return it->second;
}

// ---- urdfdom, with its messages caught ------------------------------------------------------

// console_bridge's output goes to one global handler: parses are serialised and their messages
// collected instead of printed.
class MessageCatcher : public console_bridge::OutputHandler {
public:
    std::vector<std::string> errors;
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
    }
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text, std::vector<std::string>& errors) {
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    MessageCatcher catcher;
    console_bridge::useOutputHandler(&catcher);
    struct Restore {
        ~Restore() { console_bridge::restorePreviousOutputHandler(); }
    } restore;
    urdf::ModelInterfaceSharedPtr model;
    try {
        model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
        catcher.errors.push_back(e.what());
        model.reset();
    }
    errors = catcher.errors;
    return model;
}

// The element urdfdom's messages blame: they name links and joints in brackets ("Could not parse
// inertial element for Link [boom]"). The robot if none does.
std::string blamedElement(const Source& src, const std::vector<std::string>& errors) {
    for (const std::string& m : errors) {
        const bool aboutJoint = m.find("oint") != std::string::npos;
        for (std::size_t open = m.find('['); open != std::string::npos; open = m.find('[', open + 1)) {
            const std::size_t close = m.find(']', open);
            if (close == std::string::npos) break;
            const std::string name = m.substr(open + 1, close - open - 1);
            const auto joint = src.jointByName.find(name);
            const auto link = src.linkByName.find(name);
            if (joint != src.jointByName.end() && (aboutJoint || link == src.linkByName.end()))
                return src.named(*src.joints[joint->second]);
            if (link != src.linkByName.end()) return src.named(*src.links[link->second]);
        }
    }
    return src.named(*src.robot);
}

// ---- values, from urdfdom's model, blamed on the DOM ----------------------------------------

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A pose from <origin>, checked finite; rotation R = Rz(yaw) Ry(pitch) Rx(roll) as urdfdom's
// quaternion gives it.
Transform poseOf(const Source& src, const urdf::Pose& pose, const XMLElement* origin, const char* ownerKind,
                 const std::string& owner) {
    if (!finite(pose.position))
        failAttribute(src.inside(*origin, ownerKind, owner), *origin, "xyz", "three finite numbers (m)");
    const urdf::Rotation& r = pose.rotation;
    if (!(std::isfinite(r.w) && std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z)))
        failAttribute(src.inside(*origin, ownerKind, owner), *origin, "rpy", "three finite angles (rad)");
    const Quaternion q(r.w, r.x, r.y, r.z); // normalised by the constructor
    return Transform(Rotation(q), Vec3(pose.position.x, pose.position.y, pose.position.z));
}

// Eigenvalues of a symmetric 3x3 matrix, ascending (the trigonometric closed form).
Vec3 symmetricEigenvalues(const Mat33& A) {
    const double p1 = A(0, 1) * A(0, 1) + A(0, 2) * A(0, 2) + A(1, 2) * A(1, 2);
    Vec3 e(A(0, 0), A(1, 1), A(2, 2));
    if (p1 != 0) {
        const double q = (A(0, 0) + A(1, 1) + A(2, 2)) / 3;
        const double p = std::sqrt((square(A(0, 0) - q) + square(A(1, 1) - q) + square(A(2, 2) - q) + 2 * p1) / 6);
        // B = (A - q 1)/p, r = det(B)/2
        const double b00 = (A(0, 0) - q) / p, b11 = (A(1, 1) - q) / p, b22 = (A(2, 2) - q) / p;
        const double b01 = A(0, 1) / p, b02 = A(0, 2) / p, b12 = A(1, 2) / p;
        const double detB =
            b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
        const double phi = std::acos(std::clamp(detB / 2, -1.0, 1.0)) / 3;
        const double hi = q + 2 * p * std::cos(phi), lo = q + 2 * p * std::cos(phi + 2 * Pi / 3);
        e = Vec3(lo, 3 * q - hi - lo, hi);
    }
    std::sort(&e[0], &e[0] + 3);
    return e;
}

struct LinkMass {
    bool present = false;
    MassProperties mp{0, Vec3(0), Inertia(0)};
};

// mayBeMassless: the root, or a link under a fixed joint, which a mass of 0 leaves a frame (as no
// <inertial> does): CAD exports and robot descriptions write <mass value="0"> for such frames.
LinkMass massOf(const Source& src, const XMLElement& linkElement, const urdf::Link& link, bool mayBeMassless) {
    LinkMass out;
    const std::string name = link.name;
    const XMLElement* inertial = uniqueChild(src, linkElement, "inertial", "link " + inQuotes(name));
    if (!inertial || !link.inertial) return out;
    const std::string owner = "link " + inQuotes(name);
    const XMLElement* origin = uniqueChild(src, *inertial, "origin", owner);
    const XMLElement* massElement = uniqueChild(src, *inertial, "mass", owner);
    const XMLElement* inertiaElement = uniqueChild(src, *inertial, "inertia", owner);
    const urdf::Inertial& in = *link.inertial;
    const Transform X_LI = origin ? poseOf(src, in.origin, origin, "link", name) : Transform();
    if (in.mass == 0 && mayBeMassless) return out;
    if (!(std::isfinite(in.mass) && in.mass > 0))
        failAttribute(src.inside(*massElement, "link", name), *massElement, "value",
                      mayBeMassless ? "a mass >= 0 (kg)"
                                    : "a mass > 0 (kg): a joint moves this link (0 only for the root or a link "
                                      "under a fixed joint)");
    const std::array<std::pair<const char*, double>, 6> moments = {std::pair<const char*, double>{"ixx", in.ixx},
                                                                   {"ixy", in.ixy},
                                                                   {"ixz", in.ixz},
                                                                   {"iyy", in.iyy},
                                                                   {"iyz", in.iyz},
                                                                   {"izz", in.izz}};
    for (const auto& [attribute, value] : moments)
        if (!std::isfinite(value))
            failAttribute(src.inside(*inertiaElement, "link", name), *inertiaElement, attribute,
                          "a finite number (kg m^2)");
    // About the centre of mass, in the inertia frame I, then in the link frame L: R I R^T.
    const Mat33 I_I(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
    const Vec3 principal = symmetricEigenvalues(I_I);
    const double sum = principal[0] + principal[1] + principal[2];
    // The limits are valid: a point mass (all three 0) and a slender rod (one 0, the others equal).
    const bool nonNegative = principal[0] >= -1e-12 * std::abs(principal[2]);
    const bool triangle = principal[0] + principal[1] >= principal[2] - 1e-9 * sum;
    Mat33 I_C = I_I; // what the link gets
    if (nonNegative && !triangle && src.options.balanceInertia) {
        const double mean = sum / 3;
        src.balanced.push_back({name, src.at(*inertiaElement), principal, mean});
        I_C = Mat33(mean, 0, 0, 0, mean, 0, 0, 0, mean);
    } else if (!nonNegative || !triangle) {
        std::ostringstream got;
        got.precision(6);
        for (const auto& [attribute, value] : moments) {
            const char* text = inertiaElement->Attribute(attribute);
            got << attribute << "=" << inQuotes(text ? text : "") << " ";
        }
        got << "(principal moments " << principal[0] << ", " << principal[1] << ", " << principal[2] << ")";
        throw InputError(src.inside(*inertiaElement, "link", name) +
                         ": expected a physically valid inertia about the centre of mass (no negative principal "
                         "moment, each at most the sum of the other two), got " +
                         got.str() +
                         (nonNegative ? "; balance_inertia=\"true\" in the scenario's <mechanism> replaces them by "
                                        "their mean"
                                      : ""));
    }
    const Mat33 R = X_LI.R().asMat33();
    const Mat33 I_L = R * I_C * ~R;
    const SymMat33 sym(I_L(0, 0), 0.5 * (I_L(1, 0) + I_L(0, 1)), I_L(1, 1), 0.5 * (I_L(2, 0) + I_L(0, 2)),
                       0.5 * (I_L(2, 1) + I_L(1, 2)), I_L(2, 2));
    const Vec3 com = X_LI.p();
    out.present = true;
    out.mp = MassProperties(in.mass, com, Inertia(sym).shiftFromMassCenter(com, in.mass));
    return out;
}

UnitVec3 axisOf(const Source& src, const XMLElement& jointElement, const urdf::Joint& joint) {
    const std::string name = joint.name;
    const XMLElement* axis = uniqueChild(src, jointElement, "axis", "joint " + inQuotes(name));
    const urdf::Vector3& a = joint.axis;
    if (!axis) return UnitVec3(1, 0, 0); // URDF's default, as urdfdom sets it
    if (!finite(a)) failAttribute(src.inside(*axis, "joint", name), *axis, "xyz", "three finite numbers");
    const double scale = std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)});
    if (!(scale > 0)) failAttribute(src.inside(*axis, "joint", name), *axis, "xyz", "a non-zero direction");
    return UnitVec3(Vec3(a.x, a.y, a.z) / scale);
}

// ---- the tree, from the DOM alone -----------------------------------------------------------

// The tree the joints make: each joint's type and links, the joint that moves each link (-1 for
// the root), the root link and the tree order.
struct Tree {
    std::vector<UrdfJointType> types;
    std::vector<std::size_t> parentOf, childOf;
    std::vector<int> movedBy;
    int root = -1;
    std::vector<std::size_t> linkOrder, jointOrder;
};

// Each joint's type and links, each link moved by at most one joint.
void readJointLinks(const Source& src, Tree& t) {
    const std::size_t nl = src.links.size(), nj = src.joints.size();
    std::vector<UrdfJointType> types(nj);
    std::vector<std::size_t> parentOf(nj), childOf(nj);
    std::vector<int> movedBy(nl, -1);
    for (std::size_t j = 0; j < nj; ++j) {
        const XMLElement& e = *src.joints[j];
        const std::string name = e.Attribute("name");
        types[j] = jointTypeOf(src, e);
        parentOf[j] = jointLink(src, e, "parent");
        childOf[j] = jointLink(src, e, "child");
        const XMLElement& childElement = *e.FirstChildElement("child");
        const std::string child = src.links[childOf[j]]->Attribute("name");
        if (childOf[j] == parentOf[j])
            failAttribute(src.inside(childElement, "joint", name), childElement, "link",
                          "a link other than the parent " + inQuotes(child));
        if (child == kWorld)
            failAttribute(src.inside(childElement, "joint", name), childElement, "link",
                          "a link other than 'world', which is Ground and moves with no joint");
        if (movedBy[childOf[j]] >= 0) {
            const XMLElement& first = *src.joints[std::size_t(movedBy[childOf[j]])];
            failAttribute(src.inside(childElement, "joint", name), childElement, "link",
                          "a link no other joint has as its child (URDF is a tree), but joint " +
                              inQuotes(first.Attribute("name")) + " at line " + std::to_string(first.GetLineNum()) +
                              " has");
        }
        movedBy[childOf[j]] = int(j);
    }
    t.types = std::move(types);
    t.parentOf = std::move(parentOf);
    t.childOf = std::move(childOf);
    t.movedBy = std::move(movedBy);
}

// The one root link: the link that is no joint's child.
void findRoot(const Source& src, Tree& t) {
    const std::size_t nl = src.links.size();
    const std::vector<int>& movedBy = t.movedBy;
    int root = -1;
    for (std::size_t l = 0; l < nl; ++l) {
        if (movedBy[l] >= 0) continue;
        if (root >= 0)
            throw InputError(src.named(*src.links[l]) +
                             ": expected one root link (a link that is no joint's child), but "
                             "link " +
                             inQuotes(src.links[std::size_t(root)]->Attribute("name")) + " at line " +
                             std::to_string(src.links[std::size_t(root)]->GetLineNum()) +
                             " is one too: join them with a joint");
        root = int(l);
    }
    if (root < 0)
        throw InputError(src.named(*src.robot) +
                         ": expected one root link (a link that is no joint's child), got none: "
                         "the joints form a cycle");
    t.root = root;
}

// The tree order, with every link reached from the root.
void orderTree(const Source& src, Tree& t) {
    const std::size_t nl = src.links.size(), nj = src.joints.size();
    const std::vector<std::size_t>&parentOf = t.parentOf, &childOf = t.childOf;
    const std::vector<int>& movedBy = t.movedBy;
    const int root = t.root;
    // Tree order: depth first from the root, children in the order of their joints in the file.
    std::vector<std::vector<std::size_t>> childJoints(nl);
    for (std::size_t j = 0; j < nj; ++j) childJoints[parentOf[j]].push_back(j);
    std::vector<std::size_t> linkOrder, jointOrder;
    std::vector<std::size_t> stack = {std::size_t(root)};
    std::vector<bool> reached(nl, false);
    while (!stack.empty()) {
        const std::size_t l = stack.back();
        stack.pop_back();
        reached[l] = true;
        linkOrder.push_back(l);
        if (movedBy[l] >= 0) jointOrder.push_back(std::size_t(movedBy[l]));
        for (auto it = childJoints[l].rbegin(); it != childJoints[l].rend(); ++it) stack.push_back(childOf[*it]);
    }
    for (std::size_t l = 0; l < nl; ++l)
        if (!reached[l]) {
            const XMLElement& j = *src.joints[std::size_t(movedBy[l])];
            throw InputError(src.named(j) + ": expected a tree, but its child link " +
                             inQuotes(src.links[l]->Attribute("name")) +
                             " is on a cycle of joints that does not reach "
                             "the root link " +
                             inQuotes(src.links[std::size_t(root)]->Attribute("name")));
        }
    t.linkOrder = std::move(linkOrder);
    t.jointOrder = std::move(jointOrder);
}

// ---- the values -----------------------------------------------------------------------------

// urdfdom's model of the file, or InputError with its messages, blamed on an element.
urdf::ModelInterfaceSharedPtr readWithUrdfdom(const Source& src, const std::string& xmlText) {
    // urdfdom reads the values (and whatever else it checks: numbers, limits, geometry). It logs
    // some errors and still returns a model (a number it cannot read in an <inertial> leaves the
    // whole inertial zero): any error it logs is one.
    std::vector<std::string> errors;
    const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(xmlText, errors);
    if (!model || !errors.empty()) {
        std::string what;
        for (const std::string& m : errors) what += (what.empty() ? "" : "; ") + m;
        throw InputError(blamedElement(src, errors) +
                         ": urdfdom cannot read it: " + oneLine(what.empty() ? std::string("no reason given") : what));
    }
    return model;
}

// Link l with its mass properties; a mass for every link a non-fixed joint moves.
UrdfLink readLink(const Source& src, const Tree& t, const urdf::ModelInterface& model, std::size_t l) {
    const int root = t.root;
    const std::vector<int>& movedBy = t.movedBy;
    const std::vector<UrdfJointType>& types = t.types;
    const XMLElement& e = *src.links[l];
    UrdfLink link;
    link.name = e.Attribute("name");
    link.line = e.GetLineNum();
    const urdf::LinkConstSharedPtr ul = model.getLink(link.name);
    if (!ul) throw InputError(src.named(e) + ": urdfdom did not read this link");
    const bool isRoot = int(l) == root;
    if (isRoot && link.name == kWorld && e.FirstChildElement("inertial"))
        throw InputError(src.inside(*e.FirstChildElement("inertial"), "link", link.name) +
                         ": expected none: the root link 'world' is Ground, which has no mass");
    const bool underFixed = !isRoot && types[std::size_t(movedBy[l])] == UrdfJointType::Fixed;
    const LinkMass mass = massOf(src, e, *ul, isRoot || underFixed);
    if (!isRoot) {
        const XMLElement& j = *src.joints[std::size_t(movedBy[l])];
        link.parentJoint = j.Attribute("name");
        const UrdfJointType type = types[std::size_t(movedBy[l])];
        if (!mass.present && type != UrdfJointType::Fixed)
            throw InputError(src.named(e) + ": expected an <inertial> element (mass and inertia), since the " +
                             urdfJointTypeName(type) + " joint " + inQuotes(link.parentJoint) + " at line " +
                             std::to_string(j.GetLineNum()) +
                             " moves it; only a link under a fixed joint may be massless");
    }
    link.massless = !mass.present;
    link.massProperties = mass.mp;
    return link;
}

// Revolute, continuous and prismatic joints: those with one coordinate.
bool isOneCoordinate(UrdfJointType type) {
    return type == UrdfJointType::Revolute || type == UrdfJointType::Continuous || type == UrdfJointType::Prismatic;
}

// Joint j with its frame, axis, numbers of coordinates, damping, friction and <mimic>.
UrdfJoint readJoint(const Source& src, const Tree& t, const urdf::ModelInterface& model, std::size_t j) {
    const XMLElement& e = *src.joints[j];
    UrdfJoint joint;
    joint.name = e.Attribute("name");
    joint.line = e.GetLineNum();
    joint.type = t.types[j];
    joint.parentLink = src.links[t.parentOf[j]]->Attribute("name");
    joint.childLink = src.links[t.childOf[j]]->Attribute("name");
    const urdf::JointConstSharedPtr uj = model.getJoint(joint.name);
    if (!uj) throw InputError(src.named(e) + ": urdfdom did not read this joint");
    const std::string owner = "joint " + inQuotes(joint.name);
    if (const XMLElement* origin = uniqueChild(src, e, "origin", owner))
        joint.X_PJ = poseOf(src, uj->parent_to_joint_origin_transform, origin, "joint", joint.name);
    if (joint.type != UrdfJointType::Fixed && joint.type != UrdfJointType::Floating) joint.axis = axisOf(src, e, *uj);
    if (const XMLElement* d = uniqueChild(src, e, "dynamics", owner); d && uj->dynamics) {
        // damping and friction: each >= 0, and 0 where the joint has not one coordinate to act on.
        const auto perCoordinate = [&](const char* attribute, double value, const char* what, const char* units) {
            if (value != 0 && !isOneCoordinate(joint.type))
                failAttribute(src.inside(*d, "joint", joint.name), *d, attribute,
                              std::string("0 or none on a ") + urdfJointTypeName(joint.type) + " joint (" + what +
                                  " acts on one coordinate: revolute, continuous or prismatic)");
            if (!(std::isfinite(value) && value >= 0))
                failAttribute(src.inside(*d, "joint", joint.name), *d, attribute,
                              std::string("a ") + attribute + " >= 0 (" + units + ")");
            return value;
        };
        joint.damping = perCoordinate("damping", uj->dynamics->damping, "a damper",
                                      "N*m*s/rad on a revolute joint, N*s/m on a prismatic one");
        joint.friction = perCoordinate("friction", uj->dynamics->friction, "a Coulomb friction",
                                       "N*m on a revolute joint, N on a prismatic one");
    }
    if (const XMLElement* m = uniqueChild(src, e, "mimic", owner)) {
        const std::string where = src.inside(*m, "joint", joint.name);
        if (!isOneCoordinate(joint.type))
            throw InputError(where + ": expected none on a " + urdfJointTypeName(joint.type) +
                             " joint: a <mimic> couples one coordinate (revolute, continuous or prismatic)");
        if (!uj->mimic) throw InputError(where + ": urdfdom did not read this <mimic>");
        const char* leaderName = m->Attribute("joint");
        if (!leaderName) throw InputError(where + ": attribute 'joint' is required: the joint it follows");
        const auto found = src.jointByName.find(leaderName);
        const std::size_t leader = found == src.jointByName.end() ? src.joints.size() : found->second;
        std::vector<std::string> names;
        for (std::size_t k = 0; k < src.joints.size(); ++k)
            if (k != j && isOneCoordinate(t.types[k])) names.push_back(src.joints[k]->Attribute("name"));
        if (leader == src.joints.size() || leader == j || !isOneCoordinate(t.types[leader]))
            failAttribute(where, *m, "joint",
                          "another revolute, continuous or prismatic joint of the file (" + nameList(names) + ")");
        const double multiplier = uj->mimic->multiplier, offset = uj->mimic->offset;
        if (!std::isfinite(multiplier)) failAttribute(where, *m, "multiplier", "a finite number");
        if (!std::isfinite(offset)) failAttribute(where, *m, "offset", "a finite number (rad or m)");
        joint.mimic = UrdfJoint::Mimic{leaderName, multiplier, offset, m->GetLineNum()};
    }
    switch (joint.type) {
        case UrdfJointType::Revolute:
        case UrdfJointType::Continuous:
        case UrdfJointType::Prismatic: joint.numQ = joint.numU = 1; break;
        case UrdfJointType::Planar: joint.numQ = joint.numU = 3; break;
        case UrdfJointType::Floating:
            joint.numQ = 7;
            joint.numU = 6;
            break;
        case UrdfJointType::Fixed: break;
    }
    return joint;
}

// Mimics may follow mimics, but a chain must end at a joint that follows none.
void checkMimicChains(const Source& src, const std::vector<UrdfJoint>& joints) {
    std::map<std::string, const UrdfJoint*> byName;
    for (const UrdfJoint& j : joints) byName[j.name] = &j;
    for (const UrdfJoint& j : joints) {
        const UrdfJoint* at = &j;
        std::vector<std::string> chain{j.name};
        while (at->mimic) {
            at = byName.at(at->mimic->joint);
            if (at == &j)
                throw InputError(src.origin.at(j.mimic->line) + ": <mimic> of joint " + inQuotes(j.name) +
                                 ": expected a chain of <mimic>s that ends at a joint that " +
                                 "follows none, got a cycle: " + nameList(chain) + ", " + j.name);
            chain.push_back(at->name);
            if (chain.size() > joints.size()) break; // a cycle that does not pass through j: found from its own joints
        }
    }
}

} // namespace

UrdfContents read(const std::string& xmlText, const std::string& fileName, const UrdfOptions& options) {
    Source src(fileName, options);
    parseXml(src.dom, xmlText, src.origin);
    readStructure(src);

    // The tree: each joint's links, each link moved by at most one joint, one root.
    Tree tree;
    readJointLinks(src, tree);
    findRoot(src, tree);
    orderTree(src, tree);

    const urdf::ModelInterfaceSharedPtr model = readWithUrdfdom(src, xmlText);
    UrdfContents out;
    out.name = model->getName();
    out.robotLine = src.robot->GetLineNum();
    for (std::size_t l : tree.linkOrder) out.links.push_back(readLink(src, tree, *model, l));
    for (std::size_t j : tree.jointOrder) out.joints.push_back(readJoint(src, tree, *model, j));
    checkMimicChains(src, out.joints);
    out.balanced = std::move(src.balanced);
    return out;
}

} // namespace urdf_reader
} // namespace hydrosim
