// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/MechanismSystem.h>

#include <hydrosim/physics/SupplyNode.h>

#include <hydrosim/run/StaticForces.h>
#include <hydrosim/run/StrokeReference.h>
#include <hydrosim/run/ScenarioParts.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/input/ScenarioLoader.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

using namespace SimTK;

namespace hydrosim {

namespace {

std::shared_ptr<const CoordinateMotion> motionOf(const MechanismSpec& spec) {
    std::vector<CoordinateMotion::Offset> offsets;
    for (const CoordinateReferenceSpec& r : spec.references)
        offsets.push_back({r.index, std::shared_ptr<const ReferenceTrajectory>(makeReference(r.offset))});
    return std::make_shared<const CoordinateMotion>(spec.initialPose, std::move(offsets));
}

std::string mm(double x_m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g mm", x_m * 1e3);
    return buf;
}

// Each mobility as a message names it, with the unit of its generalized force: {"joint
// 'boom_joint'", "N*m"}; a floating joint's six as its angular then linear components (Simbody's
// Free mobilizer).
std::vector<std::pair<std::string, std::string>> mobilityNames(const UrdfMechanism& urdf, const State& s) {
    std::vector<std::pair<std::string, std::string>> names(std::size_t(s.getNU()));
    for (const UrdfJoint& j : urdf.joints()) {
        if (j.type == UrdfJointType::Fixed || j.locked) continue;
        const int u0 = urdf.jointBody(j.name).getFirstUIndex(s);
        const std::string joint = "joint '" + j.name + "'";
        if (j.type == UrdfJointType::Floating) {
            const char* parts[] = {"(moment x)", "(moment y)", "(moment z)", "(force x)", "(force y)", "(force z)"};
            for (int k = 0; k < 6; ++k) names.at(std::size_t(u0 + k)) = {joint + " " + parts[k], k < 3 ? "N*m" : "N"};
        } else if (j.type == UrdfJointType::Planar) {
            names.at(std::size_t(u0)) = {joint + " (angle)", "N*m"};
            names.at(std::size_t(u0 + 1)) = {joint + " (x)", "N"};
            names.at(std::size_t(u0 + 2)) = {joint + " (y)", "N"};
        } else {
            names.at(std::size_t(u0)) = {joint, j.type == UrdfJointType::Prismatic ? "N" : "N*m"};
        }
    }
    return names;
}

// An actuator's <stroke> reference: its stroke at the initial pose plus the offset.
class ShiftedReference : public ReferenceTrajectory {
public:
    ShiftedReference(double s0_m, std::unique_ptr<ReferenceTrajectory> offset)
        : s0_m_(s0_m), offset_(std::move(offset)) {}
    ReferenceSample sample(double t_s) const override {
        ReferenceSample r = offset_->sample(t_s);
        r.x_m += s0_m_;
        return r;
    }

private:
    double s0_m_;
    std::unique_ptr<ReferenceTrajectory> offset_;
};

// Each actuator's own stroke reference, null for one that follows the coordinates' reference.
std::vector<std::shared_ptr<const ReferenceTrajectory>> strokeReferencesOf(const MechanismSpec& spec,
                                                                           const KinematicMap& map) {
    std::vector<std::shared_ptr<const ReferenceTrajectory>> out;
    for (const MechanismActuatorSpec& a : spec.actuators) {
        if (!a.strokeOffset) out.push_back(nullptr);
        else if (a.strokeFromMidStroke) out.push_back(makeReference(*a.strokeOffset));
        else
            out.push_back(std::make_shared<const ShiftedReference>(
                map.length(a.barrel, a.rod, spec.initialPose) - a.midLength_m, makeReference(*a.strokeOffset)));
    }
    return out;
}

// A reference that leaves a cylinder's stroke asks for what the end stops forbid: each actuator's
// stroke reference (its own, or the coordinates' through the linkage), at the initial pose and
// every output interval of the run (at most 20000 points), within +-stroke/2, else InputError
// naming the actuator, when and how far.
void checkStrokes(const MechanismSpec& spec, const KinematicMap& map, const CoordinateMotion& motion,
                  const std::vector<std::shared_ptr<const ReferenceTrajectory>>& own) {
    const double T = spec.simulation.duration_s;
    const std::size_t n = std::size_t(std::min(20000.0, std::ceil(T / spec.simulation.outputInterval_s))) + 1;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = T * double(k) / double(n - 1);
        const std::vector<double> q = motion.at(t).q;
        for (std::size_t i = 0; i < spec.actuators.size(); ++i) {
            const MechanismActuatorSpec& a = spec.actuators[i];
            const double s = own[i] ? own[i]->sample(t).x_m : map.length(a.barrel, a.rod, q) - a.midLength_m;
            const double half = a.plant.actuator.halfStroke_m();
            if (std::abs(s) < half || (k > 0 && own[i] && a.strokeIntoEndStop)) continue;
            if (k == 0)
                throw InputError(a.midLengthWhere +
                                 ": expected a mid-stroke length that puts the initial pose within the stroke +-" +
                                 mm(half) + " of actuator '" + a.name + "', got s = " + mm(s) + " there");
            char when[64];
            std::snprintf(when, sizeof when, "t = %.4g s", t);
            if (own[i])
                throw InputError(a.strokeWhere + ": <stroke>: expected a stroke reference within the stroke +-" +
                                 mm(half) + " of actuator '" + a.name + "', got s = " + mm(s) + " at " + when);
            throw InputError(spec.referenceWhere + ": <reference>: expected a motion that keeps actuator '" + a.name +
                             "' (" + a.where + ") within its stroke +-" + mm(half) + ", got s = " + mm(s) + " at " +
                             when);
        }
    }
}

// Every actuator's sample at one instant, in order; then the controllers' model of the mechanism
// finds the pose the sampled strokes give and the load there (if a controller uses it); then
// every controller commands, in order, and the callback runs.
class Sampler : public PeriodicEventHandler {
public:
    Sampler(double Ts, const std::vector<std::unique_ptr<ControllerEventHandler>>& handlers, MechanismLoadModel* model,
            PayloadWeigher* weigher, EnergyLedger* ledger, const MechanismSystem::SampleCallback& after)
        : PeriodicEventHandler(Ts), handlers_(handlers), model_(model), weigher_(weigher), ledger_(ledger),
          after_(after), records_(handlers.size()), strokes_(handlers.size()), forces_(handlers.size()),
          refs_(handlers.size()) {}
    void handleEvent(State& s, Real, bool& shouldTerminate) const override {
        if (ledger_) ledger_->at(s);
        for (std::size_t i = 0; i < handlers_.size(); ++i) records_[i] = handlers_[i]->sample(s);
        const std::vector<LoadSample>* loads = nullptr;
        if (model_) {
            for (std::size_t i = 0; i < handlers_.size(); ++i) strokes_[i] = records_[i].yMeasured_m;
            try {
                loads = &model_->update(strokes_, s.getTime());
            } catch (const std::runtime_error& e) {
                throw SimulationFailure(s.getTime(), e.what());
            }
            if (weigher_) loads = &weigh(*loads);
        }
        for (std::size_t i = 0; i < handlers_.size(); ++i)
            if (!handlers_[i]->command(s, records_[i], loads ? (*loads)[i] : LoadSample{})) shouldTerminate = true;
        if (ledger_) ledger_->at(s);
        if (after_ && !after_(s, std::lround(s.getTime() / getEventInterval()))) shouldTerminate = true;
    }

private:
    // The pressure transducers' forces P1 A1 - P2 A2 into the weigher; its estimate, and the
    // payload's share of each actuator's inertia at this pose, into every controller's load.
    const std::vector<LoadSample>& weigh(const std::vector<LoadSample>& loads) const {
        for (std::size_t i = 0; i < handlers_.size(); ++i) {
            forces_[i] = records_[i].plant.pressureForce_N;
            refs_[i] = records_[i].ref;
        }
        weigher_->update(forces_, loads, refs_);
        const double m = weigher_->estimate_kg();
        // The ratios follow the estimate, which moves in its resolution's steps: the gain is
        // scheduled on the payload, at the pose where it was last weighed, not on the pose (a
        // mass matrix per sample).
        if (ratios_.empty() || m != ratiosAt_kg_) {
            ratios_ = model_->payloadInertiaRatios(m);
            ratiosAt_kg_ = m;
        }
        weighed_ = loads;
        for (std::size_t i = 0; i < weighed_.size(); ++i) {
            weighed_[i].payloadWeighed = true;
            weighed_[i].payloadEstimate_kg = m;
            weighed_[i].payloadInertiaRatio = ratios_[i];
        }
        return weighed_;
    }

    const std::vector<std::unique_ptr<ControllerEventHandler>>& handlers_;
    MechanismLoadModel* model_;
    PayloadWeigher* weigher_;
    EnergyLedger* ledger_;
    const MechanismSystem::SampleCallback& after_;
    mutable std::vector<SampleRecord> records_;
    mutable std::vector<double> strokes_, forces_;
    mutable std::vector<ReferenceSample> refs_;
    mutable std::vector<LoadSample> weighed_;
    mutable std::vector<double> ratios_; // payloadInertiaRatios at ratiosAt_kg_
    mutable double ratiosAt_kg_ = 0;
};

} // namespace

MechanismSystem::MechanismSystem(const MechanismSpec& spec, const std::vector<std::shared_ptr<SampleSink>>& sinks,
                                 const ControllerMaker& maker)
    : spec_(spec), urdf_(*spec.urdf), map_(std::make_shared<const KinematicMap>(*spec.urdf)), motion_(motionOf(spec)),
      matter_(system_), forces_(system_) {
    if (sinks.size() != spec_.actuators.size())
        throw std::invalid_argument("MechanismSystem: one sink (or null) per actuator");
    strokeReferences_ = strokeReferencesOf(spec_, *map_);
    if (!spec_.bench) checkStrokes(spec_, *map_, *motion_, strokeReferences_);
    urdf_.addTo(matter_, &forces_);
    if (spec_.payload) addPayloadMass();
    Force::Gravity(forces_, matter_, spec_.gravity);
    // The circuit's actuators start as if at the highest pressure it holds (P1 + P2 = Ps + Pr there,
    // and the push and pull they can give): its steady pressure with the valves centred, or a
    // load-sensing pump's cut-off, where its valves' check valves have held them.
    if (spec_.circuit) {
        const double Ps = SupplyNode(spec_.circuit->supply).steadyPressure_Pa(std::numeric_limits<double>::infinity());
        for (std::size_t i : spec_.circuit->feeds) spec_.actuators[i].plant.actuator.supplyPressure_Pa = Ps;
    }
    addActuators();
    addCircuit();
    setInitialPose();
    makeLoadModel();
    addControllers(sinks, maker);
    makeJointColumns();
}

void MechanismSystem::addPayloadMass() {
    // The payload as a point mass on its link: mass, centre of mass and inertia about the
    // link origin combined (the parallel-axis term of a point mass).
    MobilizedBody& body = urdf_.updBody(spec_.payload->point.link);
    const MassProperties& mp = body.getDefaultMassProperties();
    const double m = mp.getMass(), mp_kg = spec_.payload->mass_kg;
    const Vec3& r = spec_.payload->point.point;
    const Vec3 com = (m * mp.getMassCenter() + mp_kg * r) / (m + mp_kg);
    body.setDefaultMassProperties(MassProperties(m + mp_kg, com, mp.calcInertia() + Inertia::pointMassAt(r, mp_kg)));
}

void MechanismSystem::addActuators() {
    for (const MechanismActuatorSpec& a : spec_.actuators) {
        const MobilizedBody &barrel = urdf_.body(a.barrel.link), &rod = urdf_.body(a.rod.link);
        actuators_.emplace_back(forces_, barrel, a.barrel.point, rod, a.rod.point, a.midLength_m, a.plant.actuator,
                                makeExternalLoad(a.plant.externalLoad));
        mounts_.push_back(
            {{barrel.getMobilizedBodyIndex(), a.barrel.point}, {rod.getMobilizedBodyIndex(), a.rod.point}});
    }
}

void MechanismSystem::addCircuit() {
    if (!spec_.circuit) return;
    supply_ = HydraulicSupply(forces_, spec_.circuit->supply);
    for (std::size_t i : spec_.circuit->feeds) supply_.feed(actuators_[i]);
    ledger_ = std::make_unique<EnergyLedger>(system_, supply_);
    circuitColumns_ = {"circuit.Ps", "circuit.Q_pump", "circuit.Q_relief", "circuit.Q_valves", "circuit.V_acc"};
}

void MechanismSystem::circuitValues(const State& s, double* out) const {
    if (!spec_.circuit) return;
    const double Ps = supply_.getPressure(s);
    *out++ = Ps;
    *out++ = supply_.getPumpFlow(s);
    *out++ = supply_.getReliefFlow(s);
    *out++ = supply_.getDrawnFlow(s);
    *out++ = supply_.getAccumulatorOil(s);
}

void MechanismSystem::setInitialPose() {
    // The initial pose, for the effective masses the controllers' design models need and the
    // static forces; the controllers are added after (which invalidates the topology once more).
    system_.realizeTopology();
    initialPose_ = system_.getDefaultState();
    urdf_.setCoordinates(initialPose_, spec_.initialPose);
    for (const HydraulicActuator& a : actuators_) a.setRestState(initialPose_);
    system_.realize(initialPose_, Stage::Position);
    effectiveMasses_ = effectiveActuatorMasses(matter_, initialPose_, mounts_);
    if (spec_.bench) {
        // The bench starts at rest pressures, P1 A1 = P2 A2, whatever its external load: docs/design/plant.md.
        staticForces_.assign(mounts_.size(), 0.0);
        return;
    }
    try {
        staticForces_ = staticActuatorForces(system_, initialPose_, mounts_, std::vector<double>(mounts_.size(), 0.0),
                                             mobilityNames(urdf_, initialPose_));
    } catch (const std::runtime_error& e) {
        throw InputError(spec_.sourceFile + ": " + e.what());
    }
    checkStaticForces();
    // setRestState's pressure force P1 A1 - P2 A2 is 0 by construction (P1 A1 = P2 A2), so the
    // static forces above balance gravity alone.
}

void MechanismSystem::checkStaticForces() const {
    // At rest (P1 + P2 = Ps + Pr, each within [Pr, Ps]) a cylinder pushes at most Ps A1 - Pr A2 and
    // pulls at most Ps A2 - Pr A1. A pose that needs more cannot be held: the pins nearly in line
    // with the joint (a moment arm near zero) ask for a force without bound.
    for (std::size_t i = 0; i < spec_.actuators.size(); ++i) {
        const MechanismActuatorSpec& a = spec_.actuators[i];
        const ActuatorParameters& p = a.plant.actuator;
        const double Ps = p.supplyPressure_Pa, Pr = p.returnPressure_Pa, A1 = p.area1_m2(), A2 = p.area2_m2();
        const double push = Ps * A1 - Pr * A2, pull = Ps * A2 - Pr * A1, F = staticForces_[i];
        if (F <= push && F >= -pull) continue;
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "would need %.4g N to hold the initial pose at rest, beyond what its cylinder gives at Ps "
                      "(%.4g to %.4g N): its length hardly changes with the coordinates it holds there (a moment "
                      "arm near zero), or the load is too heavy for it",
                      F, -pull, push);
        throw InputError(a.where + ": actuator '" + a.name + "' " + buf);
    }
}

void MechanismSystem::makeLoadModel() {
    // The model-based controllers' model of the mechanism: its load at the sampled pose and their
    // design masses, without the payload they do not know.
    bool modelBased = false;
    for (const MechanismActuatorSpec& a : spec_.actuators) modelBased = modelBased || !a.controller.composition.isPI();
    designMasses_ = effectiveMasses_;
    // Without gravity and payload the load p(q) and the payload's regressor are zero at every pose:
    // nothing to find the pose for at each sample.
    const bool loaded = spec_.gravity.normSqr() > 0 || spec_.payload || spec_.payloadWeighing;
    if (modelBased && loaded) {
        std::vector<std::pair<Station, Station>> stations;
        std::vector<double> mids;
        for (const MechanismActuatorSpec& a : spec_.actuators) {
            stations.emplace_back(a.barrel, a.rod);
            mids.push_back(a.midLength_m);
        }
        // Where the controllers expect a payload: where they weigh one, else the plant's.
        std::optional<Station> payloadPoint;
        if (spec_.payloadWeighing) payloadPoint = spec_.payloadWeighing->point;
        else if (spec_.payload) payloadPoint = spec_.payload->point;
        loadModel_ = std::make_unique<MechanismLoadModel>(*spec_.urdf, spec_.gravity, stations, mids, payloadPoint);
        designMasses_ = loadModel_->effectiveMasses_kg(initialPose_.getQ());
        if (spec_.payloadWeighing) {
            weigher_ = std::make_unique<PayloadWeigher>(spec_.payloadWeighing->parameters, int(spec_.actuators.size()),
                                                        spec_.actuators.front().controller.samplePeriod_s);
            weighDesignMasses();
        }
    }
}

// The transducers at rest at the static start read the static forces: the rest weighing the first
// sample will make, made before the controllers are, so that their design masses carry the
// payload's share of the inertia.
void MechanismSystem::weighDesignMasses() {
    bool any = false;
    for (const MechanismActuatorSpec& a : spec_.actuators) any = any || a.designMassExponent > 0;
    if (!any || spec_.payloadWeighing->parameters.frozen) return;
    PayloadWeigher atRest(spec_.payloadWeighing->parameters, int(spec_.actuators.size()),
                          spec_.actuators.front().controller.samplePeriod_s);
    atRest.update(staticForces_, loadModel_->at(initialPose_.getQ()),
                  std::vector<ReferenceSample>(spec_.actuators.size()));
    const std::vector<double> r = loadModel_->payloadInertiaRatios(atRest.estimate_kg());
    for (std::size_t i = 0; i < designMasses_.size(); ++i)
        designMasses_[i] *= std::pow(r[i], -spec_.actuators[i].designMassExponent);
}

void MechanismSystem::addControllers(const std::vector<std::shared_ptr<SampleSink>>& sinks,
                                     const ControllerMaker& maker) {
    for (std::size_t i = 0; i < spec_.actuators.size(); ++i) {
        const MechanismActuatorSpec& a = spec_.actuators[i];
        if (!std::isfinite(designMasses_[i]) && !a.controller.composition.isPI() && a.designMass_kg == 0)
            throw InputError(a.where + ": <actuator name='" + a.name +
                             "'>: the mechanism cannot move along this actuator at the initial pose, so it has no "
                             "effective mass for a design model: give design_mass=");
        const HydraulicDesignModel model = designModel(i);
        std::unique_ptr<Controller> made;
        if (maker) made = maker(i, a.name, a.controller, model);
        controllers_.push_back(made ? std::shared_ptr<Controller>(std::move(made))
                                    : std::shared_ptr<Controller>(makeController(a.controller, model)));
        sensors_.push_back(std::make_shared<Sensor>(a.sensor, spec_.simulation.seed + i));
        std::shared_ptr<const ReferenceTrajectory> reference = strokeReferences_[i];
        if (!reference)
            reference = std::make_shared<const StrokeReference>(map_, motion_, a.barrel, a.rod, a.midLength_m);
        handlers_.push_back(std::make_unique<ControllerEventHandler>(
            system_, actuators_[i], reference, controllers_[i], sensors_[i], a.controller.samplePeriod_s, sinks[i]));
    }
    system_.addEventHandler(new Sampler(spec_.actuators.front().controller.samplePeriod_s, handlers_, loadModel_.get(),
                                        weigher_.get(), ledger_.get(), onSample_));
}

void MechanismSystem::makeJointColumns() {
    for (const UrdfJoint& j : urdf_.joints()) {
        if (j.type == UrdfJointType::Floating)
            for (const char* axis : {"x", "y", "z", "roll", "pitch", "yaw"})
                jointColumns_.push_back(j.name + "." + axis);
        else if (j.type == UrdfJointType::Planar)
            for (const char* c : {"x", "y", "angle"}) jointColumns_.push_back(j.name + "." + c);
        else if (j.type != UrdfJointType::Fixed) jointColumns_.push_back(j.name + ".q");
    }
}

double MechanismSystem::designMass_kg(std::size_t i) const {
    const double given = spec_.actuators.at(i).designMass_kg;
    return given > 0 ? given : designMasses_.at(i);
}

HydraulicDesignModel MechanismSystem::designModel(std::size_t i) const {
    const MechanismActuatorSpec& a = spec_.actuators.at(i);
    return a.controller.composition.isPI() ? HydraulicDesignModel()
                                           : HydraulicDesignModel(a.designPlant.actuator, designMass_kg(i));
}

State MechanismSystem::makeInitialState() {
    system_.realizeTopology();
    State s = system_.getDefaultState();
    system_.realizeModel(s);
    s.updQ() = initialPose_.getQ();
    s.updU() = 0;
    // A slider's velocity error is controlled against 1 mm/s, as the bench's is, rather than
    // Simbody's default 1 m/s, far above a cylinder's speeds.
    Vector& weights = s.updUWeights(matter_.getMySubsystemIndex());
    for (const UrdfJoint& j : urdf_.joints())
        if (j.type == UrdfJointType::Prismatic && !j.locked)
            weights[urdf_.firstUIndex(s, j.name)] = 1.0 / kSliderVelocityScale_m_per_s;
    for (std::size_t i = 0; i < actuators_.size(); ++i) actuators_[i].setStaticState(s, staticForces_[i]);
    for (auto& c : controllers_) c->reset();
    for (auto& sensor : sensors_) sensor->reset();
    if (loadModel_) loadModel_->reset(s.getQ());
    if (weigher_) weigher_->reset();
    if (ledger_) ledger_->reset();
    return s;
}

void MechanismSystem::jointValues(const State& s, double* out) const { urdf_.getCoordinates(s, out); }

Vec3 MechanismSystem::linkOrigin(const State& s, const std::string& link) const {
    return urdf_.body(link).getBodyOriginLocation(s);
}

Vec3 MechanismSystem::stationInGround(const State& s, const Station& station) const {
    return urdf_.body(station.link).findStationLocationInGround(s, station.point);
}

} // namespace hydrosim
