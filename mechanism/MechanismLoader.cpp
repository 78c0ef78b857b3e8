// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/MechanismLoader.h>

#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/PoseAssembly.h>
#include <hydrosim/input/ScenarioElements.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlFile.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <map>
#include <sstream>

namespace hydrosim {

using tinyxml2::XMLElement;
using D = Dimension;
using SimTK::BodyOrSpaceType;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::UnitVec3;
using SimTK::Vec3;
using SimTK::XAxis;
using SimTK::YAxis;
using SimTK::ZAxis;

double MechanismSpec::period_s() const {
    double period = 0;
    bool any = !references.empty();
    for (const CoordinateReferenceSpec& r : references) period = std::max(period, r.offset.period_s());
    for (const MechanismActuatorSpec& a : actuators)
        if (a.strokeOffset) {
            period = std::max(period, a.strokeOffset->period_s());
            any = true;
        }
    if (any) return period;
    TrajectorySpec hold;
    hold.type = TrajectoryType::Constant;
    return hold.period_s();
}

namespace {

std::string joinedNames(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
    return out;
}

// An actuator's name prefixes its columns ("boom.s"): a plain name without dots.
bool isColumnPrefix(const std::string& name) { return isPlainName(name) && name.find('.') == std::string::npos; }

struct Coordinates {
    const KinematicMap& map;
    Dimension dimension(std::size_t i) const { return map.isAngle(i) ? D::Angle : D::Length; }
    // The index of the coordinate named by f, or InputError listing the mechanism's coordinates.
    std::size_t index(const Field& f, const std::string& name) const {
        const int i = map.coordinateIndex(name);
        if (i < 0)
            fail(f, map.coordinateCount() == 0
                        ? std::string("no coordinate: the mechanism has none")
                        : "one of the mechanism's coordinates " + joinedNames(map.coordinateNames()));
        return std::size_t(i);
    }
};

// <barrel> or <rod>: link= and the point x= y= z= in the link's frame.
Station readStation(ElementReader& e, const UrdfMechanism& urdf) {
    Station s;
    const Field link = e.text("link", s.link);
    if (!link.present) throw InputError(link.where + ": " + link.name() + " is required: the link it is mounted on");
    std::vector<std::string> links;
    for (const UrdfLink& l : urdf.links()) links.push_back(l.name);
    if (std::find(links.begin(), links.end(), s.link) == links.end())
        fail(link, "one of the links of " + urdf.fileName() + ": " + joinedNames(links));
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) e.quantity(axes[i], D::Length, s.point[i]);
    return s;
}

struct ActuatorFields {
    Field name, midLength, ts, delay, designMass, designMassExponent;
};

// --set overrides of actuator[<name>].plant.* for an actuator whose plant is a file: written into
// that file's document, as plant.* is on the bench.
using PlantFileOverrides = std::map<std::string, std::vector<Override>>;

// <actuator joint=>: the cylinder along a prismatic joint, its stroke the joint's coordinate less
// q_mid (mid_length: the coordinate at mid-stroke, by default its initial value). Mounted as
// stations on the joint's line: the rod eye at the child link's origin, which moves along the axis,
// and the barrel pin L back along the axis from the joint frame in the parent link, so that the
// length is L + q. L = max(0.5 m, |q_mid| + stroke) keeps the length positive over the stroke (any
// L does: the force is along the joint either way); the bench's slider is the 0.5 m case.
void mountOnJoint(const Field& jointField, const std::string& name, const UrdfMechanism& urdf, const KinematicMap& map,
                  const std::vector<double>& initialPose, const std::string& mid, const Field& midField,
                  MechanismActuatorSpec& a) {
    std::vector<std::string> prismatic;
    for (const UrdfJoint& j : urdf.joints())
        if (j.type == UrdfJointType::Prismatic && !j.locked) prismatic.push_back(j.name);
    if (std::find(prismatic.begin(), prismatic.end(), name) == prismatic.end())
        fail(jointField, prismatic.empty()
                             ? std::string("a prismatic joint, not locked: the mechanism has none")
                             : "one of the mechanism's prismatic joints not locked " + joinedNames(prismatic));
    const UrdfJoint& j = urdf.joint(name);
    double qMid = initialPose.at(std::size_t(map.coordinateIndex(name)));
    if (mid != "initial_pose") {
        try {
            qMid = parseQuantity(mid, D::Length);
        } catch (const QuantityError& q) {
            fail(midField, std::string("'initial_pose' or the joint's coordinate at mid-stroke, ") + q.what());
        }
    }
    const double L = std::max(0.5, std::abs(qMid) + 2 * a.plant.actuator.halfStroke_m());
    a.barrel = {j.parentLink, j.X_PJ.p() - L * (j.X_PJ.R() * SimTK::Vec3(j.axis))};
    a.rod = {j.childLink, SimTK::Vec3(0)};
    a.midLengthAtInitialPose = false;
    a.midLength_m = L + qMid;
}

MechanismActuatorSpec readActuator(ElementReader& e, const UrdfMechanism& urdf, const KinematicMap& map,
                                   const std::vector<double>& initialPose, ActuatorFields& af,
                                   const PlantFileOverrides& plantOverrides) {
    MechanismActuatorSpec a;
    a.where = e.where();
    af.name = e.text("name", a.name);
    if (!af.name.present) throw InputError(af.name.where + ": " + af.name.name() + " is required");
    if (!isColumnPrefix(a.name))
        fail(af.name, "a plain name: letters, digits and _ + - only (it prefixes the actuator's columns, e.g. '" +
                          std::string("boom.s'), at most 100, not starting with '.'"));
    std::string mid = "initial_pose", joint;
    af.midLength = e.text("mid_length", mid);
    const Field jointField = e.text("joint", joint);
    if (mid != "initial_pose" && !jointField.present) {
        try {
            a.midLength_m = parseQuantity(mid, D::Length);
        } catch (const QuantityError& q) {
            fail(af.midLength, std::string("'initial_pose' or ") + q.what());
        }
        if (!(a.midLength_m > 0)) fail(af.midLength, "'initial_pose' or a length > 0 m");
        a.midLengthAtInitialPose = false;
    }
    a.midLengthWhere = af.midLength.where + ": " + af.midLength.name();
    af.designMass = e.quantity("design_mass", D::Mass, a.designMass_kg, Range::positive());
    af.designMassExponent =
        e.quantity("design_mass_exponent", D::Dimensionless, a.designMassExponent, Range::nonNegative());
    if (af.designMass.present && af.designMassExponent.present)
        failContradiction(af.designMassExponent, {af.designMass},
                          "design_mass_exponent on a computed design mass, not on a given design_mass");

    PlantFields pf;
    std::unique_ptr<XmlDocument> plantDoc;
    if (const XMLElement* plant = e.element().FirstChildElement("plant"))
        plantDoc = loadReferencedPlant(*plant, e.origin());
    if (const auto it = plantOverrides.find(a.name); plantDoc && it != plantOverrides.end())
        applyOverrides(plantDoc->root(), plantDoc->origin, it->second, 2);
    e.requiredChild("plant", [&](ElementReader& p) { a.plant = readPlantElement(p, plantDoc.get(), pf); });
    a.designPlant = a.plant;
    if (a.plant.externalLoad.type != ExternalLoadType::None)
        fail(pf.externalLoadType, "'none' in a mechanism, whose loads are its bodies and gravity");
    if (a.plant.initialStroke_m != 0) fail(pf.initialStroke, "0 m in a mechanism, whose initial pose sets each stroke");
    if (jointField.present) {
        for (const char* station : {"barrel", "rod"})
            if (const XMLElement* x = e.element().FirstChildElement(station))
                throw InputError(e.origin().locate(*x) + ": <" + station + "> in an <actuator joint='" + joint +
                                 "'>: expected either joint= or <barrel> and <rod>, not both");
        mountOnJoint(jointField, joint, urdf, map, initialPose, mid, af.midLength, a);
    } else {
        std::string barrelWhere;
        e.requiredChild("barrel", [&](ElementReader& s) {
            a.barrel = readStation(s, urdf);
            barrelWhere = s.where();
        });
        e.requiredChild("rod", [&](ElementReader& s) {
            a.rod = readStation(s, urdf);
            if (a.rod.link == a.barrel.link)
                throw InputError(s.where() + ": <rod> attribute 'link': expected a link other than the barrel's '" +
                                 a.barrel.link + "' (at " + barrelWhere +
                                 "): an actuator between two points of one body never changes its length");
        });
    }
    e.requiredChild("controller", [&](ElementReader& c) { af.ts = readController(c, a.controller); });
    af.delay = e.absentField("sensor", "delay_samples", "0");
    e.child("sensor", [&](ElementReader& s) { af.delay = readSensor(s, a.sensor); });
    return a;
}

// <mechanism urdf=>: the URDF file, read beside the scenario, and its kinematic map.
std::unique_ptr<KinematicMap> readMechanismUrdf(ElementReader& e, MechanismSpec& m) {
    std::unique_ptr<KinematicMap> map;
    std::string file;
    const Field urdf = e.text("urdf", file);
    if (!urdf.present || file.empty()) fail(urdf, "the URDF file of the mechanism");
    const std::string path = resolveBeside(m.sourceFile, file);
    std::string text, why;
    if (!readInputFile(path, text, why)) fail(urdf, "a readable URDF file (" + path + ": " + why + ")");
    UrdfOptions options;
    e.boolean("balance_inertia", options.balanceInertia);
    m.urdf = std::make_shared<const UrdfMechanism>(parseUrdf(text, path, options, &m.inertiaBalanced));
    return std::make_unique<KinematicMap>(*m.urdf);
}

void readPayload(ElementReader& e, MechanismSpec& m) {
    // A payload the plant carries and the controllers do not know: link=, mass=, x= y= z=.
    e.child("payload", [&](ElementReader& p) {
        PayloadSpec payload;
        payload.where = p.where();
        const Field mass = p.quantity("mass", D::Mass, payload.mass_kg, Range::nonNegative());
        if (!mass.present) throw InputError(mass.where + ": " + mass.name() + " is required");
        payload.point = readStation(p, *m.urdf);
        if (payload.point.link == m.urdf->rootLink() && m.urdf->rootIsGround())
            throw InputError(payload.where +
                             ": <payload> attribute 'link': expected a link that moves, got 'world' (Ground)");
        m.payload = payload;
    });
}

// <payload_weighing link= x= y= z= min= max= initial= forget_time= rest_weight= resolution= frozen=>: the
// model-based controllers weigh a payload at that point (run/MechanismSpec.h), and each takes the
// estimate (ControllerComposition::weighsPayload).
void readPayloadWeighing(ElementReader& r, MechanismSpec& m) {
    r.child("payload_weighing", [&](ElementReader& e) {
        PayloadWeighingSpec w;
        w.where = e.where();
        w.point = readStation(e, *m.urdf);
        if (w.point.link == m.urdf->rootLink() && m.urdf->rootIsGround())
            throw InputError(w.where +
                             ": <payload_weighing> attribute 'link': expected a link that moves, got 'world' (Ground)");
        PayloadWeigherParameters& p = w.parameters;
        const Field min = e.quantity("min", D::Mass, p.min_kg, Range::nonNegative());
        const Field max = e.quantity("max", D::Mass, p.max_kg, Range::nonNegative());
        if (!max.present)
            throw InputError(max.where + ": " + max.name() + " is required: the heaviest payload to expect");
        p.initial_kg = p.min_kg;
        const Field initial = e.quantity("initial", D::Mass, p.initial_kg, Range::nonNegative());
        if (!(p.min_kg <= p.initial_kg && p.initial_kg <= p.max_kg))
            failContradiction(initial, {min, max}, "min <= initial <= max");
        e.quantity("forget_time", D::Time, p.forgetTime_s, Range::nonNegative());
        e.quantity("rest_weight", D::Time, p.restWeight_s, Range::nonNegative());
        e.quantity("resolution", D::Mass, p.resolution_kg, Range::nonNegative());
        e.boolean("frozen", p.frozen);
        m.payloadWeighing = w;
    });
    if (!m.payloadWeighing) return;
    for (MechanismActuatorSpec& a : m.actuators)
        if (!a.controller.composition.isPI()) a.controller.composition.weighsPayload = true;
}

// <initial_pose>: each <coordinate>'s value= (held), or its guess= (where constraints couple the
// coordinates: a start from which the pose is assembled). The guesses' fields, for a mechanism
// without constraints, which has nothing to assemble.
struct InitialPose {
    std::vector<bool> held; // per coordinate: given by value= (the unlisted ones are guesses of 0)
    std::vector<Field> guesses;
};

InitialPose readInitialPose(ElementReader& e, const KinematicMap& map, MechanismSpec& m) {
    const Coordinates coordinates{map};
    std::vector<std::string> seen;
    InitialPose pose;
    pose.held.assign(map.coordinateCount(), false);
    e.child("initial_pose", [&](ElementReader& p) {
        p.children("coordinate", [&](ElementReader& c) {
            std::string name;
            const Field nameField = c.text("name", name);
            const std::size_t i = coordinates.index(nameField, name);
            if (std::find(seen.begin(), seen.end(), name) != seen.end())
                fail(nameField, "each coordinate once in <initial_pose>");
            seen.push_back(name);
            const Field value = c.quantity("value", coordinates.dimension(i), m.initialPose[i]);
            const Field guess = c.quantity("guess", coordinates.dimension(i), m.initialPose[i]);
            if (value.present && guess.present)
                fail(guess,
                     "value= or guess=, not both (value= holds the coordinate, guess= starts the assembly of "
                     "a constrained pose from it)");
            if (!value.present && !guess.present)
                throw InputError(value.where + ": " + value.name() + " is required (or guess= where constraints " +
                                 "couple the coordinate)");
            pose.held[i] = value.present;
            if (guess.present) pose.guesses.push_back(guess);
        });
    });
    return pose;
}

// <lock joint=>s: each a revolute, continuous or prismatic joint, once, held at its initial value
// (so that a one-cylinder study of a many-joint file starts); m.urdf becomes the locked copy.
void readLocks(ElementReader& e, const KinematicMap& map, MechanismSpec& m) {
    UrdfMechanism locked = *m.urdf;
    e.children("lock", [&](ElementReader& l) {
        std::string name;
        const Field joint = l.text("joint", name);
        if (!joint.present) throw InputError(joint.where + ": " + joint.name() + " is required: the joint it holds");
        std::vector<std::string> oneCoordinate;
        for (const UrdfJoint& j : m.urdf->joints())
            if (j.numQ == 1) oneCoordinate.push_back(j.name);
        if (std::find(oneCoordinate.begin(), oneCoordinate.end(), name) == oneCoordinate.end())
            fail(joint,
                 "one of the mechanism's revolute, continuous or prismatic joints " + joinedNames(oneCoordinate));
        if (std::find(m.lockedJoints.begin(), m.lockedJoints.end(), name) != m.lockedJoints.end())
            fail(joint, "each joint once in a <lock>");
        locked.lock(name, m.initialPose[std::size_t(map.coordinateIndex(name))]);
        m.lockedJoints.push_back(name);
    });
    if (!m.lockedJoints.empty()) m.urdf = std::make_shared<const UrdfMechanism>(std::move(locked));
}

// One end of a <constraint>: <on link= x= y= z=> (a station), with roll= pitch= yaw= for a weld's
// frame, or dx= dy= dz= for a point_on_line's line direction (on its first <on>).
void readConstraintEnd(ElementReader& on, const UrdfMechanism& urdf, LoopClosure& c, int end) {
    const Station s = readStation(on, urdf);
    (end == 0 ? c.link1 : c.link2) = s.link;
    Transform& frame = end == 0 ? c.frame1 : c.frame2;
    frame.updP() = s.point;
    if (c.type == LoopClosure::Type::Weld) {
        double rpy[3] = {0, 0, 0};
        on.quantity("roll", D::Angle, rpy[0]);
        on.quantity("pitch", D::Angle, rpy[1]);
        on.quantity("yaw", D::Angle, rpy[2]);
        frame.updR() = Rotation(BodyOrSpaceType::SpaceRotationSequence, rpy[0], XAxis, rpy[1], YAxis, rpy[2], ZAxis);
    }
    if (c.type == LoopClosure::Type::PointOnLine && end == 0) {
        Vec3 d(0);
        const char* axes[] = {"dx", "dy", "dz"};
        Field last;
        for (int i = 0; i < 3; ++i) last = on.quantity(axes[i], D::Dimensionless, d[i]);
        if (!(d.norm() > 0)) fail(last, "a line direction dx= dy= dz= (in the link's frame) that is not zero");
        c.direction1 = UnitVec3(d);
    }
}

// <constraint name= type="ball|weld|point_on_line"> with two <on>s: a loop closure the URDF's
// tree cannot say; m.urdf becomes the closed copy.
void readConstraints(ElementReader& e, MechanismSpec& m) {
    UrdfMechanism closed = *m.urdf;
    std::vector<std::string> names;
    const int count = e.children("constraint", [&](ElementReader& r) {
        LoopClosure c;
        c.where = r.where();
        const Field nameField = r.text("name", c.name);
        if (!nameField.present) throw InputError(nameField.where + ": " + nameField.name() + " is required");
        if (std::find(names.begin(), names.end(), c.name) != names.end())
            fail(nameField, "a name no other <constraint> has");
        names.push_back(c.name);
        const Field type = r.choice("type",
                                    {{"ball", LoopClosure::Type::Ball},
                                     {"weld", LoopClosure::Type::Weld},
                                     {"point_on_line", LoopClosure::Type::PointOnLine}},
                                    c.type, /*required=*/true);
        int ends = 0;
        r.children("on", [&](ElementReader& on) {
            if (ends == 2) on.failHere("<on>: expected two <on>s in a <constraint>, one per link it joins, not more");
            readConstraintEnd(on, *m.urdf, c, ends++);
        });
        if (ends != 2)
            r.failHere("<constraint>: expected two <on> elements (link= x= y= z=), one per link it joins, got " +
                       std::to_string(ends));
        if (c.link1 == c.link2)
            r.failHere("<constraint>: expected two different links in its <on>s, got '" + c.link1 +
                       "' twice: a constraint within one body holds always or never");
        closed.close(c);
        (void)type;
    });
    if (count) m.urdf = std::make_shared<const UrdfMechanism>(std::move(closed));
}

// <mechanism>: the URDF, gravity, the payload, the initial pose, locks and constraints; the URDF's
// kinematic map. Where constraints couple the coordinates, the initial pose is assembled from the
// coordinates given by value=.
std::unique_ptr<KinematicMap> readMechanismElement(ElementReader& e, MechanismSpec& m) {
    std::unique_ptr<KinematicMap> map = readMechanismUrdf(e, m);
    m.initialPose.assign(map->coordinateCount(), 0.0);
    e.requiredChild("gravity", [&](ElementReader& g) {
        const char* axes[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) g.quantity(axes[i], D::Acceleration, m.gravity[i]);
    });
    readPayload(e, m);
    const InitialPose pose = readInitialPose(e, *map, m);
    readLocks(e, *map, m);
    readConstraints(e, m);
    if (!m.urdf->isConstrained()) {
        if (!pose.guesses.empty())
            fail(pose.guesses.front(),
                 "value=: guess= is for coordinates that constraints (a <mimic> or a "
                 "<constraint>) couple, and this mechanism has none");
        return map;
    }
    try {
        m.initialPose = assemblePose(*m.urdf, m.initialPose, pose.held);
    } catch (const std::runtime_error& ex) {
        throw InputError(e.where() + ": <mechanism>: the initial pose: " + ex.what() +
                         " (give the coordinates a constraint moves by guess= near the pose, not value=)");
    }
    return map;
}

// The <actuator>s, at least one, each named once; their fields, for later messages.
std::vector<ActuatorFields> readActuators(ElementReader& r, const KinematicMap& map, MechanismSpec& m,
                                          const PlantFileOverrides& plantOverrides) {
    std::vector<ActuatorFields> fields;
    const int count = r.children("actuator", [&](ElementReader& e) {
        ActuatorFields af;
        MechanismActuatorSpec a = readActuator(e, *m.urdf, map, m.initialPose, af, plantOverrides);
        for (const MechanismActuatorSpec& other : m.actuators)
            if (other.name == a.name)
                fail(af.name, "a name no other <actuator> has ('" + a.name + "' is at " + other.where + ")");
        m.actuators.push_back(std::move(a));
        fields.push_back(af);
    });
    if (count == 0) r.failHere("a mechanism scenario needs at least one <actuator> (none in <scenario>)");
    return fields;
}

// <reference>: each coordinate's offset trajectory and each <stroke>'s actuator's; the first
// one's frequency field.
std::optional<Field> readReferences(ElementReader& r, const Coordinates& coordinates, MechanismSpec& m) {
    m.referenceWhere = r.where();
    std::optional<Field> firstFrequency;
    r.child("reference", [&](ElementReader& e) {
        m.referenceWhere = e.where();
        e.children("coordinate", [&](ElementReader& c) {
            CoordinateReferenceSpec ref;
            const Field nameField = c.text("name", ref.coordinate);
            ref.index = coordinates.index(nameField, ref.coordinate);
            // A constrained pose does not follow from some of its coordinates without an assembly
            // at every sample; the actuators' own strokes say the motion without one.
            if (m.urdf->isConstrained())
                c.failHere(
                    "<coordinate>: expected a <stroke actuator=> reference for each actuator that moves "
                    "instead: constraints (a <mimic> or a <constraint>) couple this mechanism's coordinates, so "
                    "a motion of some of them does not give the others");
            if (std::find(m.lockedJoints.begin(), m.lockedJoints.end(), ref.coordinate) != m.lockedJoints.end())
                fail(nameField, "a coordinate no <lock> holds ('" + ref.coordinate +
                                    "' is locked at its initial value in <mechanism>)");
            for (const CoordinateReferenceSpec& other : m.references)
                if (other.index == ref.index) fail(nameField, "each coordinate once in <reference>");
            const TrajectoryFields tf = readTrajectory(c, ref.offset, coordinates.dimension(ref.index));
            if (!firstFrequency) firstFrequency = tf.frequency;
            m.references.push_back(std::move(ref));
        });
        e.children("stroke", [&](ElementReader& c) {
            std::string name;
            const Field nameField = c.text("actuator", name);
            if (!nameField.present)
                fail(nameField, "the name of the <actuator> whose stroke this is (attribute 'actuator' is required)");
            MechanismActuatorSpec* a = nullptr;
            std::vector<std::string> names;
            for (MechanismActuatorSpec& candidate : m.actuators) {
                names.push_back(candidate.name);
                if (candidate.name == name) a = &candidate;
            }
            if (!a) fail(nameField, "one of the actuators " + joinedNames(names));
            if (a->strokeOffset) fail(nameField, "each actuator once in <reference>");
            TrajectorySpec offset;
            const TrajectoryFields tf = readTrajectory(c, offset, D::Length);
            if (!firstFrequency) firstFrequency = tf.frequency;
            a->strokeOffset = offset;
            a->strokeWhere = c.where();
            c.boolean("into_end_stop", a->strokeIntoEndStop);
        });
    });
    // A coordinate reference that no actuator follows would be a motion asked for and ignored.
    if (!m.references.empty() &&
        std::all_of(m.actuators.begin(), m.actuators.end(), [](const auto& a) { return bool(a.strokeOffset); }))
        throw InputError(m.referenceWhere +
                         ": <reference>: expected <coordinate> references only where an actuator "
                         "follows them, got a <stroke> for every actuator: each tracks its own "
                         "stroke, and no actuator follows the <coordinate>s");
    return firstFrequency;
}

// The controllers' one sample clock, each one's sampling against the simulation, and a duration
// of at least the reference's longest period.
void checkTiming(const MechanismSpec& m, const SimulationFields& sim, const std::vector<ActuatorFields>& fields,
                 const std::optional<Field>& firstFrequency) {
    // One sample clock for all (run/MechanismSystem.h): a real machine's controller board has one.
    for (std::size_t i = 1; i < m.actuators.size(); ++i)
        if (m.actuators[i].controller.samplePeriod_s != m.actuators[0].controller.samplePeriod_s)
            failContradiction(fields[i].ts, {fields[0].ts},
                              "the Ts of the first actuator's controller, " +
                                  formatQuantity(m.actuators[0].controller.samplePeriod_s, D::Time) +
                                  ": a mechanism's controllers sample together");
    for (std::size_t i = 0; i < m.actuators.size(); ++i) {
        const MechanismActuatorSpec& a = m.actuators[i];
        checkSampling(m.simulation, sim, a.controller.samplePeriod_s, fields[i].ts, a.sensor.delaySamples,
                      fields[i].delay);
    }
    const double period = m.period_s();
    if (!(m.simulation.duration_s >= period * (1 - 1e-5)))
        failContradiction(sim.duration, firstFrequency ? std::vector<Field>{*firstFrequency} : std::vector<Field>{},
                          "at least the reference's longest period " + formatQuantity(period, D::Time) +
                              " (the indexes are taken over the last one)");
}

// <circuit feeds="a b ..."> with <node volume=>, <pump type="fixed|pressure_compensated|load_sensing" ...>,
// and optionally <relief> and <accumulator>: a supply the named actuators share.
void readCircuit(ElementReader& r, MechanismSpec& m) {
    r.child("circuit", [&](ElementReader& e) {
        CircuitSpec c;
        c.where = e.where();
        SupplyParameters& p = c.supply;
        std::string feeds;
        const Field feedsField = e.text("feeds", feeds);
        if (!feedsField.present)
            throw InputError(feedsField.where + ": " + feedsField.name() + " is required: the actuators it feeds");
        std::vector<std::string> names;
        for (const MechanismActuatorSpec& a : m.actuators) names.push_back(a.name);
        std::istringstream words(feeds);
        for (std::string name; words >> name;) {
            const auto at = std::find(names.begin(), names.end(), name);
            if (at == names.end()) fail(feedsField, "the names of the scenario's actuators " + joinedNames(names));
            const std::size_t i = std::size_t(at - names.begin());
            if (std::find(c.feeds.begin(), c.feeds.end(), i) != c.feeds.end()) fail(feedsField, "each actuator once");
            if (m.actuators[i].plant.actuator.hydraulics != HydraulicsModel::TwoChamber)
                fail(feedsField, "actuators with the two-chamber plant ('" + name + "' has the reduced one)");
            c.feeds.push_back(i);
        }
        if (c.feeds.empty()) fail(feedsField, "at least one actuator's name");
        p.returnPressure_Pa = m.actuators[c.feeds.front()].plant.actuator.returnPressure_Pa;
        e.requiredChild("node", [&](ElementReader& n) {
            const Field v = n.quantity("volume", D::Volume, p.nodeVolume_m3, Range::positive());
            if (!v.present)
                throw InputError(v.where + ": " + v.name() + " is required: the hoses' and outlet's volume");
            n.quantity("bulk_modulus", D::Pressure, p.bulkModulus_Pa, Range::positive());
            n.quantity("air_fraction", D::Dimensionless, p.airFraction, Range::between(0.0, true, 1.0, false));
        });
        e.requiredChild("pump", [&](ElementReader& q) {
            PumpParameters& pump = p.pump;
            q.choice("type",
                     {{"fixed", PumpParameters::Kind::Fixed},
                      {"pressure_compensated", PumpParameters::Kind::PressureCompensated},
                      {"load_sensing", PumpParameters::Kind::LoadSensing}},
                     pump.kind, /*required=*/true);
            if (pump.kind == PumpParameters::Kind::Fixed) {
                const Field f = q.quantity("flow", D::Flow, pump.flow_m3_per_s, Range::nonNegative());
                if (!f.present) throw InputError(f.where + ": " + f.name() + " is required: displacement times speed");
                q.quantity("leakage", D::Leakage, pump.leakage_m3_per_s_Pa, Range::nonNegative());
            } else {
                const Field f = q.quantity("max_flow", D::Flow, pump.maxFlow_m3_per_s, Range::nonNegative());
                const Field pc =
                    q.quantity("compensator_pressure", D::Pressure, pump.compensatorPressure_Pa, Range::positive());
                for (const Field* x : {&f, &pc})
                    if (!x->present) throw InputError(x->where + ": " + x->name() + " is required");
                const Field band = q.quantity("band", D::Pressure, pump.compensatorBand_Pa, Range::positive());
                if (pump.kind == PumpParameters::Kind::LoadSensing) {
                    const Field m = q.quantity("margin", D::Pressure, pump.margin_Pa, Range::positive());
                    if (!m.present)
                        throw InputError(m.where + ": " + m.name() +
                                         " is required: how far above the highest load the pump holds the node");
                    if (!(pump.margin_Pa > pump.compensatorBand_Pa))
                        failContradiction(m, {band},
                                          "a margin above the compensator's band (" +
                                              formatQuantity(pump.compensatorBand_Pa, D::Pressure) + ")");
                }
            }
        });
        e.child("relief", [&](ElementReader& v) {
            p.relief.present = true;
            const Field a =
                v.quantity("cracking_pressure", D::Pressure, p.relief.crackingPressure_Pa, Range::positive());
            const Field b = v.quantity("rated_flow", D::Flow, p.relief.ratedFlow_m3_per_s, Range::positive());
            const Field o = v.quantity("override", D::Pressure, p.relief.override_Pa, Range::positive());
            for (const Field* x : {&a, &b, &o})
                if (!x->present) throw InputError(x->where + ": " + x->name() + " is required");
        });
        e.child("accumulator", [&](ElementReader& v) {
            p.accumulator.present = true;
            const Field a =
                v.quantity("precharge_absolute", D::Pressure, p.accumulator.prechargeAbsolute_Pa, Range::positive());
            const Field b = v.quantity("gas_volume", D::Volume, p.accumulator.gasVolume_m3, Range::positive());
            for (const Field* x : {&a, &b})
                if (!x->present) throw InputError(x->where + ": " + x->name() + " is required");
            v.quantity("polytropic_index", D::Dimensionless, p.accumulator.polytropicIndex,
                       Range::between(1.0, true, 1.4, true));
        });
        m.circuit = c;
    });
}

MechanismSpec readMechanismScenario(ElementReader& r, const PlantFileOverrides& plantOverrides) {
    MechanismSpec m;
    m.sourceFile = r.origin().fileName();
    m.name = readScenarioName(r);
    std::unique_ptr<KinematicMap> map;
    r.requiredChild("mechanism", [&](ElementReader& e) { map = readMechanismElement(e, m); });
    const Coordinates coordinates{*map};

    const std::vector<ActuatorFields> fields = readActuators(r, *map, m, plantOverrides);
    readCircuit(r, m);
    readPayloadWeighing(r, m);
    for (const ActuatorFields& af : fields)
        if (af.designMassExponent.present && !m.payloadWeighing)
            fail(af.designMassExponent,
                 "a <payload_weighing> in the scenario: the exponent moves the design mass by "
                 "the weighed payload's share, and nothing weighs one");
    const std::optional<Field> firstFrequency = readReferences(r, coordinates, m);

    SimulationFields sim;
    r.requiredChild("simulation", [&](ElementReader& e) { sim = readSimulation(e, m.simulation); });
    std::vector<std::string> qualifiers{"worst"};
    for (const MechanismActuatorSpec& a : m.actuators) qualifiers.push_back(a.name);
    r.child("expect", [&](ElementReader& e) { m.expect = readExpect(e, qualifiers); });
    r.finish();

    checkTiming(m, sim, fields, firstFrequency);
    for (std::size_t i = 0; i < m.actuators.size(); ++i) {
        MechanismActuatorSpec& a = m.actuators[i];
        if (a.midLengthAtInitialPose) a.midLength_m = map->length(a.barrel, a.rod, m.initialPose);
        // The pins at mid-stroke farther apart than half the stroke, else a retracted cylinder
        // would be shorter than nothing.
        const double half = a.plant.actuator.halfStroke_m();
        if (!(a.midLength_m > half)) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%.4g mm apart %s, not more than half its stroke, %.4g mm",
                          a.midLength_m * 1e3, a.midLengthAtInitialPose ? "at the initial pose" : "at mid-stroke",
                          half * 1e3);
            throw InputError(a.midLengthWhere + ": expected a mid-stroke length > half the stroke of actuator '" +
                             a.name + "': its barrel pin and rod eye are " + buf);
        }
    }
    return m;
}

} // namespace

bool isMechanismScenario(const std::string& xmlText) {
    tinyxml2::XMLDocument dom;
    if (dom.Parse(xmlText.data(), xmlText.size()) != tinyxml2::XML_SUCCESS) return false;
    const XMLElement* root = dom.RootElement();
    return root && std::string(root->Name()) == "scenario" && root->FirstChildElement("mechanism");
}

MechanismSpec parseMechanismScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                                     const std::vector<Override>& overrides) {
    const auto doc = parseXmlDocument(xmlText, fileNameForMessages, "scenario");
    // actuator[<name>].plant.<...> (but .plant.file) may reach into a plant file, known only once
    // the rest is applied: those go last, into the file's document or, inline, into the scenario's.
    std::vector<Override> direct, plantPaths;
    for (const Override& o : overrides) {
        const std::size_t close = o.path.find(']');
        const bool plant = o.path.rfind("actuator[", 0) == 0 && close != std::string::npos &&
                           o.path.compare(close, 8, "].plant.") == 0 && o.path.substr(close + 8) != "file";
        (plant ? plantPaths : direct).push_back(o);
    }
    applyOverrides(doc->root(), doc->origin, direct);
    PlantFileOverrides intoFiles;
    std::vector<Override> inline_;
    for (const Override& o : plantPaths) {
        const std::string name = o.path.substr(9, o.path.find(']') - 9);
        const XMLElement* a = doc->root().FirstChildElement("actuator");
        while (a && !(a->Attribute("name") && name == a->Attribute("name"))) a = a->NextSiblingElement("actuator");
        const XMLElement* plant = a ? a->FirstChildElement("plant") : nullptr;
        if (plant && plant->Attribute("file")) intoFiles[name].push_back(o);
        else inline_.push_back(o);
    }
    applyOverrides(doc->root(), doc->origin, inline_);
    ElementReader reader(doc->root(), doc->origin);
    MechanismSpec m = readMechanismScenario(reader, intoFiles);
    if (!plantPaths.empty()) {
        // The design models' plants: the file's, read again without the plant overrides.
        const auto fresh = parseXmlDocument(xmlText, fileNameForMessages, "scenario");
        applyOverrides(fresh->root(), fresh->origin, direct);
        ElementReader nominal(fresh->root(), fresh->origin);
        const MechanismSpec n = readMechanismScenario(nominal, {});
        for (std::size_t i = 0; i < m.actuators.size(); ++i) m.actuators[i].designPlant = n.actuators[i].plant;
    }
    for (MechanismActuatorSpec& a : m.actuators)
        if (a.controller.designBulkModulus_Pa > 0)
            a.designPlant.actuator.bulkModulus_Pa = a.controller.designBulkModulus_Pa;
    return m;
}

MechanismSpec loadMechanismScenario(const std::string& file, const std::vector<Override>& overrides) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the scenario file: " + why);
    return parseMechanismScenario(text, file, overrides);
}

MechanismSpec parseAnyScenario(const std::string& xmlText, const std::string& fileNameForMessages,
                               const std::vector<Override>& overrides) {
    if (isMechanismScenario(xmlText)) return parseMechanismScenario(xmlText, fileNameForMessages, overrides);
    return benchAsMechanism(parseScenario(xmlText, fileNameForMessages, overrides));
}

MechanismSpec loadAnyScenario(const std::string& file, const std::vector<Override>& overrides) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the scenario file: " + why);
    return parseAnyScenario(text, file, overrides);
}

} // namespace hydrosim
