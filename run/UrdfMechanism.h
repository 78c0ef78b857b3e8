// SPDX-License-Identifier: Apache-2.0
#pragma once
// A mechanism described by a URDF file (ROS's Unified Robot Description Format, version 1.0),
// read with urdfdom (mechanism/UrdfFile.h) and built as Simbody MobilizedBodies in a
// SimbodyMatterSubsystem.
//
// Units: URDF's, which are SI: lengths m, angles rad, masses kg, inertias kg m^2; q and u of a
// joint are rad and rad/s for rotations, m and m/s for translations.
//
// What is read: <robot name> with its <link>s and <joint>s. A link's <inertial> (<origin xyz rpy>,
// <mass value>, <inertia ixx ixy ixz iyy iyz izz>); a joint's type, <origin xyz rpy>,
// <parent link>, <child link> and <axis xyz> (default 1 0 0). <visual>, <collision>, <material>,
// <limit> (which urdfdom requires on revolute and prismatic joints), <safety_controller>,
// <calibration> and other elements are accepted and not modelled: joint limits are not enforced
// (in hydrosim the cylinders' end stops bound the motion). <dynamics damping> is a linear damper on
// the joint's coordinate, <dynamics friction> a regularized Coulomb friction (run/JointFriction),
// <mimic joint multiplier offset> a coupler constraint q = multiplier q_joint + offset (Simbody's
// Constraint::CoordinateCoupler). Closed loops, which URDF cannot say, come from a scenario's
// <constraint>s (LoopClosure below).
//
// Conventions:
//   - Ground. A root link named "world" is Ground (it must have no <inertial>). Any other root
//     link is welded to Ground at the Ground origin, its frame Ground's: a fixed base. A floating
//     base is an explicit `floating` joint from "world". Gravity is not part of the file: add a
//     Force::Gravity to the system.
//   - Frames, exactly as URDF defines them: a joint's <origin xyz rpy> is the pose of the joint
//     frame J in the parent link's frame P; the child link's frame coincides with J at q = 0;
//     <axis> is given in J (normalised here). rpy are fixed-axis roll (x), pitch (y), yaw (z):
//     R = Rz(yaw) Ry(pitch) Rx(roll).
//   - Mobilizers: revolute and continuous -> MobilizedBody::Pin, prismatic -> Slider, fixed ->
//     Weld, floating -> Free, planar -> Planar. The mobilizer's own axis (Pin and Planar: z,
//     Slider: x) is turned onto the URDF axis by the smallest rotation that does it (a half turn
//     about J's x when the axis is J's -z, or about J's z when it is J's -x), the same rotation on
//     the inboard frame F (in P) and on the outboard frame M (in the child), so F = M at q = 0 and
//     q = 0 is URDF's zero. A positive q turns about (right-hand rule) or moves along +axis.
//   - Coordinates. Pin, Slider: one q (angle, displacement) and one u. Planar: q = (angle about
//     the axis, then translations along the plane's two axes: J's x and y turned by the same
//     smallest rotation, so J's own x and y for an axis along J's z), u their rates. Free
//     (Simbody's default quaternion mode): q = (quaternion w x y z of the child frame in J, then
//     the child origin in J), u = (angular velocity in J, velocity of the child origin in J): 7 q
//     and 6 u; MobilizedBody::setQToFitTransform sets a pose. Weld: none.
//   - Mass: <inertial><origin xyz rpy> is the centre of mass and the orientation of the inertia
//     frame in the link frame; the inertia is about the centre of mass in that frame. It is turned
//     into the link frame (R I R^T) and shifted to the link origin for Simbody's MassProperties.
//     Every link a joint moves must have an <inertial> with mass > 0 and a physically valid
//     inertia (no negative principal moment, each at most the sum of the other two: a point mass
//     and a slender rod are the limits, and valid). The root and a link under a fixed joint may
//     have none, or a mass of 0 (CAD exports write that), and are then massless frames.
//   - Order: links and joints in tree order, depth first from the root, children in the order of
//     their joints in the file; the MobilizedBodies are added in that order.
//
// Every error in the file is an InputError with a one-line message naming the file, the line and
// the element: "FILE:LINE: <joint name='j'> attribute 'type': expected ..., got '...'".
#include <hydrosim/forces/SimbodyAbi.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

enum class UrdfJointType { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };

// URDF's name of a joint type: "revolute", ...
namespace urdf_reader {
// 'text', as messages quote text from a file.
std::string inQuotes(const std::string& text);
// "a, b, c" for messages, at most 20 names.
std::string nameList(const std::vector<std::string>& names);
} // namespace urdf_reader

const char* urdfJointTypeName(UrdfJointType type);
// How many KinematicMap coordinates a joint of this type has: 1 (revolute, continuous,
// prismatic), 6 (floating), 3 (planar), 0 (fixed).
int mapCoordinateCount(UrdfJointType type);

struct UrdfLink {
    std::string name;
    int line = 0; // of its <link> element
    std::string parentJoint; // "" for the root
    bool massless = false; // no <inertial>, or a mass of 0: the root, or a link under a fixed joint
    // In the link frame, about the link origin (Simbody's convention); zero when massless.
    SimTK::MassProperties massProperties{0, SimTK::Vec3(0), SimTK::Inertia(0)};
};

struct UrdfJoint {
    std::string name;
    int line = 0; // of its <joint> element
    UrdfJointType type = UrdfJointType::Fixed;
    std::string parentLink, childLink;
    SimTK::Transform X_PJ; // the joint frame in the parent link frame (<origin>)
    SimTK::UnitVec3 axis{1, 0, 0}; // in the joint frame, normalised (unused by fixed and floating)
    int numQ = 0, numU = 0; // coordinates and speeds of its mobilizer (Free: 7 and 6)
    // <dynamics damping>: a linear damper on the one coordinate, N*m*s/rad (revolute, continuous)
    // or N*s/m (prismatic); 0 = none.
    double damping = 0;
    // <dynamics friction>: the Coulomb friction force on the one coordinate, N*m (revolute,
    // continuous) or N (prismatic), regularized as run/JointFriction says; 0 = none.
    double friction = 0;
    // <mimic>: this joint's coordinate follows another one-coordinate joint's,
    // q = multiplier q_leader + offset [rad or m], as a holonomic constraint.
    struct Mimic {
        std::string joint;
        double multiplier = 1, offset = 0;
        int line = 0; // of the <mimic> element
    };
    std::optional<Mimic> mimic;
    // A scenario's <lock>: the joint held at this value [rad or m] (built as a Weld there).
    std::optional<double> locked;
};

// A loop closure between two links, which a URDF tree cannot say (a scenario's <constraint>):
//   Ball         point1 on link1 and point2 on link2 coincide (3 equations; in a planar linkage
//                one is redundant, which Simbody's constraint solver accepts)
//   Weld         frame1 on link1 and frame2 on link2 coincide (6 equations)
//   PointOnLine  point2 on link2 stays on the line through point1 along direction1 of link1 (2)
// Points and frames in the links' frames [m].
struct LoopClosure {
    enum class Type { Ball, Weld, PointOnLine };
    Type type = Type::Ball;
    std::string name, where; // where: "FILE:LINE" of its element, for messages
    std::string link1, link2;
    SimTK::Transform frame1, frame2; // Ball, PointOnLine: their origins are the points
    SimTK::UnitVec3 direction1{1, 0, 0}; // PointOnLine's line direction in link1's frame
};

// A link whose inertia a reader replaced, when asked to (mechanism/UrdfFile.h UrdfOptions::balanceInertia).
struct UrdfInertiaBalance {
    std::string link;
    std::string where; // "FILE:LINE" of its <inertia>
    SimTK::Vec3 principalMoments_kg_m2; // as the file gives them, about the centre of mass, ascending
    double balanced_kg_m2 = 0; // each of the three now: their mean
};

// R_JF, the frame F of a joint's Simbody mobilizer in the URDF joint frame J: the smallest
// rotation taking the Pin's and the Planar's z, or the Slider's x, onto the joint's axis (the
// identity for fixed and floating joints). A planar joint moves along F's x and y.
SimTK::Rotation mobilizerRotation(const UrdfJoint& j);

class UrdfMechanism {
public:
    // From its links in tree order, root first, and its joints in tree order, as a URDF file gives
    // them (mechanism/UrdfFile.h reads and checks one: loadUrdf, parseUrdf), or made in code (the
    // bench's slider, run/BenchMechanism), unchecked. robotLine: of the <robot> element, for messages.
    static UrdfMechanism fromParts(std::string name, std::string fileNameForMessages, std::vector<UrdfLink> links,
                                   std::vector<UrdfJoint> joints, int robotLine = 0);

    const std::string& name() const { return name_; } // <robot name>
    const std::string& fileName() const { return fileName_; }
    const std::string& rootLink() const { return links_.front().name; }
    bool rootIsGround() const { return links_.front().name == "world"; }

    const std::vector<UrdfLink>& links() const { return links_; } // tree order, root first
    const std::vector<UrdfJoint>& joints() const { return joints_; } // tree order
    // By name; InputError naming the file, the <robot> element and the names there are.
    const UrdfLink& link(const std::string& name) const;
    const UrdfJoint& joint(const std::string& name) const;
    std::vector<std::string> jointNames() const; // tree order

    // Holds a revolute, continuous or prismatic joint at q [rad or m]: addTo then builds it as a Weld
    // in that pose, so it has no coordinate in Simbody's state (KinematicMap keeps it, constant).
    // std::invalid_argument for another joint type, or after addTo.
    void lock(const std::string& joint, double q);

    // Adds a loop closure, built by addTo; std::invalid_argument after addTo or for an unknown link.
    void close(const LoopClosure& closure);
    const std::vector<LoopClosure>& loopClosures() const { return closures_; }
    // Whether any constraint couples its coordinates (a <mimic> or a loop closure): then its
    // coordinates are not independent, and a pose must be assembled (run/PoseAssembly).
    bool isConstrained() const;

    // Adds one MobilizedBody per link but a "world" root (which is Ground) to matter, once: to
    // build the same file into several systems, copy the UrdfMechanism before calling this.
    // std::logic_error if called twice. With forces, each joint's <dynamics damping> becomes a
    // Force::MobilityLinearDamper there and its friction a JointFriction (without, none: a model
    // for statics needs none). The <mimic> couplers and the loop closures are added either way.
    void addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem* forces = nullptr);
    bool isAdded() const { return !bodies_.empty(); }

    // After addTo (std::logic_error before). The link's MobilizedBody; Ground for a "world" root.
    const SimTK::MobilizedBody& body(const std::string& link) const;
    SimTK::MobilizedBody& updBody(const std::string& link);
    // The MobilizedBody a joint moves: its child link's.
    const SimTK::MobilizedBody& jointBody(const std::string& joint) const;

    // A joint's coordinates and speeds in a state realized to at least Stage::Model.
    SimTK::QIndex firstQIndex(const SimTK::State& s, const std::string& joint) const;
    SimTK::UIndex firstUIndex(const SimTK::State& s, const std::string& joint) const;
    int numQ(const SimTK::State& s, const std::string& joint) const;
    int numU(const SimTK::State& s, const std::string& joint) const;
    // One-coordinate joints (revolute, continuous, prismatic); InputError for any other.
    void setQ(SimTK::State& s, const std::string& joint, double q) const;
    double getQ(const SimTK::State& s, const std::string& joint) const;
    void setU(SimTK::State& s, const std::string& joint, double u) const;
    double getU(const SimTK::State& s, const std::string& joint) const;
    // Any joint: all its q (or u); InputError if the length is not the joint's numQ (numU).
    void setQ(SimTK::State& s, const std::string& joint, const SimTK::Vector& q) const;
    SimTK::Vector getQVector(const SimTK::State& s, const std::string& joint) const;
    void setU(SimTK::State& s, const std::string& joint, const SimTK::Vector& u) const;
    SimTK::Vector getUVector(const SimTK::State& s, const std::string& joint) const;

    // The whole pose in KinematicMap's coordinates (its order and units; a locked joint's value
    // is read and skipped), after addTo: into a state realized to at least Stage::Model, and out of
    // one (q.size() = the map's coordinateCount()).
    void setCoordinates(SimTK::State& s, const std::vector<double>& q) const;
    void getCoordinates(const SimTK::State& s, double* q) const;

private:
    UrdfMechanism() = default;
    int linkIndex(const std::string& name) const;
    int jointIndex(const std::string& name) const;
    const SimTK::MobilizedBody& bodyOf(int linkIndex) const;
    const UrdfJoint& oneCoordinateJoint(const std::string& name) const;

    std::string name_, fileName_;
    int robotLine_ = 0;
    std::vector<UrdfLink> links_;
    std::vector<UrdfJoint> joints_;
    std::vector<LoopClosure> closures_;
    std::map<std::string, int> linkIndex_, jointIndex_;
    std::vector<SimTK::MobilizedBody> bodies_; // per link, after addTo
};

} // namespace hydrosim
