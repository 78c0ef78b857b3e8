// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/MechanismOutputs.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hydrosim {

using SimTK::Vec3;

void MechanismTimeseriesWriter::begin(const MechanismSystem&, const std::vector<std::string>& columns) {
    std::string header;
    for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
    begun_ = csv_.begin(header + "\n", columns.size());
}

bool MechanismTimeseriesWriter::row(const MechanismSystem&, const SimTK::State&, const double* values) {
    return begun_ && csv_.row(values);
}

namespace {

std::array<double, 3> point(const Vec3& v) { return {v[0], v[1], v[2]}; }

using LinkDrawing = MechanismFrameRecorder::LinkDrawing;

Vec3 closestOnPolyline(const std::vector<Vec3>& line, const Vec3& p) {
    Vec3 best = line.front();
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec3 a = line[i], d = line[i + 1] - a;
        const double dd = SimTK::dot(d, d);
        const double u = dd > 0 ? std::clamp(SimTK::dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
        const Vec3 c = a + u * d;
        if ((c - p).norm() < (best - p).norm()) best = c;
    }
    return best;
}

std::vector<LinkDrawing> drawingsOf(const MechanismSystem& m) {
    const UrdfMechanism& urdf = m.urdf();
    std::vector<LinkDrawing> out;
    for (const UrdfLink& l : urdf.links()) {
        if (l.parentJoint.empty() && urdf.rootIsGround()) continue; // Ground: drawn as its points
        LinkDrawing d;
        d.link = l.name;
        d.line.push_back(Vec3(0));
        bool leaf = true;
        for (const UrdfJoint& j : urdf.joints())
            if (j.parentLink == l.name) {
                d.line.push_back(j.X_PJ.p());
                leaf = false;
            }
        const Vec3 com = l.massProperties.getMassCenter();
        if (leaf && com.norm() > 1e-9) d.line.push_back(2.0 * com);
        std::vector<Vec3> pins;
        for (const MechanismActuatorSpec& a : m.spec().actuators)
            for (const Station* s : {&a.barrel, &a.rod})
                if (s->link == l.name) pins.push_back(s->point);
        // A loop closure's points, so that the picture shows the loop closed.
        for (const LoopClosure& c : urdf.loopClosures()) {
            if (c.link1 == l.name) pins.push_back(c.frame1.p());
            if (c.link2 == l.name) pins.push_back(c.frame2.p());
        }
        if (d.line.size() == 1 && pins.size() >= 3) {
            std::sort(pins.begin(), pins.end(),
                      [](const Vec3& a, const Vec3& b) { return std::atan2(a[1], a[0]) < std::atan2(b[1], b[0]); });
            d.plate = pins;
            d.plate.push_back(pins.front());
        } else {
            for (const Vec3& p : pins) d.brackets.push_back({closestOnPolyline(d.line, p), p});
        }
        out.push_back(std::move(d));
    }
    return out;
}

} // namespace

void MechanismFrameRecorder::begin(const MechanismSystem& m, const std::vector<std::string>&) {
    const double interval = m.spec().simulation.outputInterval_s;
    every_ = std::max(1L, std::lround(1.0 / (fps_ * interval)));
    count_ = 0;
    frames_.clear();
    drawings_ = drawingsOf(m);
    pressureRange_Pa_ = 0;
    for (const MechanismActuatorSpec& a : m.spec().actuators)
        pressureRange_Pa_ = std::max(pressureRange_Pa_, a.plant.actuator.supplyPressure_Pa);
}

bool MechanismFrameRecorder::row(const MechanismSystem& m, const SimTK::State& s, const double* values) {
    if (count_++ % every_ != 0) return true;
    PictureFrame f;
    f.t_s = values[0];
    auto inGround = [&](const std::string& link, const Vec3& p) { return point(m.stationInGround(s, {link, p})); };
    for (const LinkDrawing& d : drawings_) {
        PictureLink line{d.link, {}};
        for (const Vec3& p : d.line) line.points_m.push_back(inGround(d.link, p));
        if (d.line.size() > 1) f.links.push_back(std::move(line));
        for (const auto& [a, b] : d.brackets) f.links.push_back({d.link, {inGround(d.link, a), inGround(d.link, b)}});
        if (!d.plate.empty()) {
            PictureLink plate{d.link, {}};
            for (const Vec3& p : d.plate) plate.points_m.push_back(inGround(d.link, p));
            f.links.push_back(std::move(plate));
        }
    }
    const UrdfMechanism& urdf = m.urdf();
    for (const UrdfJoint& j : urdf.joints())
        if (j.parentLink == urdf.rootLink() && urdf.rootIsGround() && j.type != UrdfJointType::Floating)
            f.groundPoints_m.push_back(point(j.X_PJ.p()));
    for (std::size_t i = 0; i < m.actuatorCount(); ++i) {
        const MechanismActuatorSpec& a = m.spec().actuators[i];
        for (const Station* st : {&a.barrel, &a.rod})
            if (st->link == urdf.rootLink() && urdf.rootIsGround()) f.groundPoints_m.push_back(point(st->point));
        const ActuatorParameters& p = a.plant.actuator;
        const double P1 = values[1 + 7 * i + 4], P2 = values[1 + 7 * i + 5];
        // The barrel holds the retracted length; the rod shows what is out.
        const double barrel = std::max(a.midLength_m - p.halfStroke_m(), 0.5 * a.midLength_m);
        f.cylinders.push_back({a.name, inGround(a.barrel.link, a.barrel.point), inGround(a.rod.link, a.rod.point),
                               barrel, (P1 * p.area1_m2() - P2 * p.area2_m2()) / p.area1_m2()});
    }
    if (frames_.empty()) {
        auto inPlane = [](const std::array<double, 3>& q) { return std::abs(q[2]) < 1e-9; };
        for (const PictureLink& l : f.links)
            for (const auto& q : l.points_m) planar_ = planar_ && inPlane(q);
        for (const PictureCylinder& c : f.cylinders) planar_ = planar_ && inPlane(c.barrel_m) && inPlane(c.rod_m);
    }
    frames_.push_back(std::move(f));
    return true;
}

namespace {

// Up to 4 frames farthest from the first (the largest displacement of any point drawn), at least
// an eighth of the run apart, in time order: the still then shows the range of motion, which
// evenly spaced frames of a periodic motion may miss.
std::vector<std::size_t> farthestFrames(const std::vector<PictureFrame>& frames) {
    auto distance = [&](const PictureFrame& f) {
        const PictureFrame& f0 = frames.front();
        double d = 0;
        auto add = [&](const std::array<double, 3>& a, const std::array<double, 3>& b) {
            const double x = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
            if (std::isfinite(x)) d = std::max(d, x);
        };
        for (std::size_t i = 0; i < f.links.size() && i < f0.links.size(); ++i)
            for (std::size_t k = 0; k < f.links[i].points_m.size() && k < f0.links[i].points_m.size(); ++k)
                add(f.links[i].points_m[k], f0.links[i].points_m[k]);
        for (std::size_t i = 0; i < f.cylinders.size() && i < f0.cylinders.size(); ++i)
            add(f.cylinders[i].rod_m, f0.cylinders[i].rod_m);
        return d;
    };
    std::vector<std::pair<double, std::size_t>> byDistance;
    for (std::size_t i = 1; i < frames.size(); ++i) byDistance.push_back({distance(frames[i]), i});
    std::stable_sort(byDistance.begin(), byDistance.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    const std::size_t apart = std::max<std::size_t>(1, frames.size() / 8);
    std::vector<std::size_t> picked;
    for (const auto& entry : byDistance) {
        const double d = entry.first;
        const std::size_t i = entry.second; // a variable, not a binding: C++17 lambdas cannot capture those
        if (picked.size() == 4 || !(d > 0)) break;
        if (std::all_of(picked.begin(), picked.end(), [&](std::size_t p) { return (p > i ? p - i : i - p) >= apart; }))
            picked.push_back(i);
    }
    std::sort(picked.begin(), picked.end());
    return picked;
}

} // namespace

MechanismPictureSpec MechanismFrameRecorder::pictureSpec(const std::string& title) const {
    MechanismPictureSpec spec;
    spec.title = title;
    spec.planar = planar_;
    // The largest load pressure drawn, up to a whole MPa, so that the colours spread over what the
    // run does (a loaded cylinder seldom nears its supply pressure); at most the supply.
    double peak = 0;
    for (const PictureFrame& f : frames_)
        for (const PictureCylinder& c : f.cylinders)
            if (std::isfinite(c.loadPressure_Pa)) peak = std::max(peak, std::abs(c.loadPressure_Pa));
    peak = std::max(1e6, std::ceil(peak / 1e6) * 1e6);
    spec.pressureRange_Pa = pressureRange_Pa_ > 0 ? std::min(peak, pressureRange_Pa_) : peak;
    spec.framesPerSecond = frames_.size() > 1 ? 1.0 / (frames_[1].t_s - frames_[0].t_s) : fps_;
    spec.faintFrames = farthestFrames(frames_);
    return spec;
}

namespace {

nlohmann::ordered_json indexesJson(const TrackingIndexes& m) {
    nlohmann::ordered_json j;
    addIndexes(j, m);
    return j;
}

// Where the circuit's pump work went (physics/CircuitEnergy.h), pressures from the tank.
nlohmann::ordered_json energyJson(const CircuitEnergy& e, const MechanismSpec& s) {
    using A = CircuitEnergy::Actuator;
    nlohmann::ordered_json j;
    j["pump_work_J"] = e.pumpWork_J;
    j["rod_work_J"] = e.total(&A::rodWork_J);
    j["valve_loss_J"] = e.total(&A::valveLoss_J);
    j["relief_loss_J"] = e.reliefLoss_J;
    j["leakage_loss_J"] = e.total(&A::leakageLoss_J);
    j["stored_change_J"] = e.storedChange_J();
    j["node_stored_change_J"] = e.nodeStored_J;
    j["accumulator_stored_change_J"] = e.accumulatorStored_J;
    j["residual_J"] = e.residual_J();
    j["residual_fraction_of_pump_work"] = e.pumpWork_J != 0 ? e.residual_J() / e.pumpWork_J : 0.0;
    nlohmann::ordered_json actuators = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < e.actuators.size(); ++k) {
        const A& a = e.actuators[k];
        actuators[s.actuators[s.circuit->feeds[k]].name] = {{"rod_work_J", a.rodWork_J},
                                                            {"valve_loss_J", a.valveLoss_J},
                                                            {"leakage_loss_J", a.leakageLoss_J},
                                                            {"stored_change_J", a.chamberStored_J}};
    }
    j["actuators"] = actuators;
    return j;
}

std::string energyTable(const CircuitEnergy& e, const MechanismSpec& s) {
    using A = CircuitEnergy::Actuator;
    char buf[256];
    std::string out = "  energy [kJ]   pump work   rod work  valve loss  relief loss  leakage loss  stored change\n";
    for (std::size_t k = 0; k < e.actuators.size(); ++k) {
        const A& a = e.actuators[k];
        std::snprintf(buf, sizeof buf, "  %-13s %9s %10.4f %11.4f %12s %13.4f %14.4f\n",
                      s.actuators[s.circuit->feeds[k]].name.c_str(), "", a.rodWork_J * 1e-3, a.valveLoss_J * 1e-3, "",
                      a.leakageLoss_J * 1e-3, a.chamberStored_J * 1e-3);
        out += buf;
    }
    std::snprintf(buf, sizeof buf, "  %-13s %9.4f %10.4f %11.4f %12.4f %13.4f %14.4f   (node %.4f, accumulator %.4f)\n",
                  "circuit", e.pumpWork_J * 1e-3, e.total(&A::rodWork_J) * 1e-3, e.total(&A::valveLoss_J) * 1e-3,
                  e.reliefLoss_J * 1e-3, e.total(&A::leakageLoss_J) * 1e-3, e.storedChange_J() * 1e-3,
                  e.nodeStored_J * 1e-3, e.accumulatorStored_J * 1e-3);
    out += buf;
    std::snprintf(buf, sizeof buf, "  %-13s %.4g J, %.2g %% of the pump work\n", "residual", e.residual_J(),
                  e.pumpWork_J != 0 ? 100 * e.residual_J() / e.pumpWork_J : 0.0);
    return out + buf;
}

} // namespace

nlohmann::ordered_json mechanismSummaryJson(const MechanismRunResult& r) {
    const MechanismSpec& s = r.spec;
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["scenario_file"] = s.sourceFile;
    j["urdf_file"] = s.urdf->fileName();
    j["index_window_s"] = {r.worst.windowStart_s, r.worst.windowEnd_s};
    nlohmann::ordered_json actuators = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < r.actuators.size(); ++i) {
        const ActuatorRunResult& a = r.actuators[i];
        nlohmann::ordered_json x;
        x["controller"] = s.actuators[i].controller.name();
        x["Ts_s"] = s.actuators[i].controller.samplePeriod_s;
        x.update(indexesJson(a.indexes));
        x["u_max_run_V"] = a.uMaxRun_V;
        x["effective_mass_kg"] = a.effectiveMass_kg;
        x["design_mass_kg"] = a.designMass_kg;
        x["static_force_N"] = a.staticForce_N;
        x["mid_length_m"] = a.midLength_m;
        if (a.payloadEstimate_kg) x["payload_estimate_kg"] = *a.payloadEstimate_kg;
        if (a.minChamberPressureAbsolute_Pa) x["chamber_pressure_min_absolute_Pa"] = *a.minChamberPressureAbsolute_Pa;
        actuators[a.name] = x;
    }
    j["actuators"] = actuators;
    // The payload the plant carries (which the controllers do not know), beside their estimates.
    if (s.payload) j["payload"] = {{"link", s.payload->point.link}, {"mass_kg", s.payload->mass_kg}};
    // What <mechanism balance_inertia="true"> changed in the URDF, so that no repair goes unseen.
    for (const UrdfInertiaBalance& b : s.inertiaBalanced) {
        const SimTK::Vec3& p = b.principalMoments_kg_m2;
        j["inertia_balanced"].push_back({{"link", b.link},
                                         {"where", b.where},
                                         {"principal_moments_kg_m2", {p[0], p[1], p[2]}},
                                         {"balanced_kg_m2", b.balanced_kg_m2}});
    }
    if (r.energy) j["energy"] = energyJson(*r.energy, s);
    j["worst"] = indexesJson(r.worst);
    j["integrator"] = toString(s.simulation.integrator);
    j["accuracy"] = s.simulation.accuracy;
    j.update(runStatisticsJson(r.simTime_s, r.stats));
    return j;
}

std::string mechanismSummaryTable(const MechanismRunResult& r) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "  scenario      %s (%zu actuator%s), indexes over t = %.3f .. %.3f s\n",
                  r.spec.name.c_str(), r.actuators.size(), r.actuators.size() == 1 ? "" : "s", r.worst.windowStart_s,
                  r.worst.windowEnd_s);
    std::string out = buf;
    out +=
        "  actuator      controller   Me [mm]   mu [mm]  sigma [mm]  |u|max [V]  sat. [%]  m_eff [kg]  F_static [N]\n";
    auto line = [&](const std::string& name, const char* controller, const TrackingIndexes& m, double meff, double F) {
        std::snprintf(buf, sizeof buf, "  %-13s %-10s %9.4f %9.4f %11.4f %11.3f %9.2f %11.4g %13.5g\n", name.c_str(),
                      controller, m.Me_m * 1e3, m.mu_m * 1e3, m.sigma_m * 1e3, m.uMax_V, 100 * m.saturatedFraction,
                      meff, F);
        out += buf;
    };
    for (std::size_t i = 0; i < r.actuators.size(); ++i) {
        const ActuatorRunResult& a = r.actuators[i];
        line(a.name, r.spec.actuators[i].controller.name().c_str(), a.indexes, a.effectiveMass_kg, a.staticForce_N);
    }
    std::snprintf(buf, sizeof buf, "  %-13s %-10s %9.4f %9.4f %11.4f %11.3f %9.2f\n", "worst", "", r.worst.Me_m * 1e3,
                  r.worst.mu_m * 1e3, r.worst.sigma_m * 1e3, r.worst.uMax_V, 100 * r.worst.saturatedFraction);
    out += buf;
    std::string estimates;
    for (const ActuatorRunResult& a : r.actuators)
        if (a.payloadEstimate_kg) {
            std::snprintf(buf, sizeof buf, "%s %s %.3f kg", estimates.empty() ? "" : ",", a.name.c_str(),
                          *a.payloadEstimate_kg);
            estimates += buf;
        }
    for (const ActuatorRunResult& a : r.actuators)
        if (a.minChamberPressureAbsolute_Pa) {
            std::snprintf(buf, sizeof buf, "  %-13s lowest chamber pressure %.4g kPa absolute (entrained air)\n",
                          a.name.c_str(), *a.minChamberPressureAbsolute_Pa * 1e-3);
            out += buf;
        }
    if (r.spec.payload || !estimates.empty()) {
        if (r.spec.payload)
            std::snprintf(buf, sizeof buf, "  payload       %.3f kg on %s", r.spec.payload->mass_kg,
                          r.spec.payload->point.link.c_str());
        else std::snprintf(buf, sizeof buf, "  payload       none");
        out += buf;
        out += estimates.empty() ? "\n" : "; estimated at the end by" + estimates + "\n";
    }
    if (r.energy) out += energyTable(*r.energy, r.spec);
    for (const UrdfInertiaBalance& b : r.spec.inertiaBalanced) {
        const SimTK::Vec3& p = b.principalMoments_kg_m2;
        std::snprintf(buf, sizeof buf,
                      "  inertia       link '%s' balanced (balance_inertia): principal moments %.4g, %.4g, %.4g kg "
                      "m^2 -> %.4g each\n",
                      b.link.c_str(), p[0], p[1], p[2], b.balanced_kg_m2);
        out += buf;
    }
    std::snprintf(buf, sizeof buf,
                  "  integrator    %s, accuracy %g: %lld steps, %lld realizations\n"
                  "  time          %.2f s simulated in %.2f s wall (%.1fx real time)\n",
                  toString(r.spec.simulation.integrator), r.spec.simulation.accuracy, r.stats.steps,
                  r.stats.realizations, r.simTime_s, r.stats.wallTime_s,
                  r.simTime_s / std::max(r.stats.wallTime_s, 1e-9));
    return out + buf;
}

void writeMechanismSummary(const std::filesystem::path& dir, const MechanismRunResult& r) {
    writeTextFile(dir / "summary.json", jsonFileText(mechanismSummaryJson(r)));
}

} // namespace hydrosim
