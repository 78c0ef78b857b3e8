// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/MechanismFrameRecorder.h>

#include <hydrosim/run/OutputColumns.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hydrosim {

using SimTK::Vec3;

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

void MechanismFrameRecorder::begin(const MechanismSystem& m, const std::vector<std::string>& columns, double, double) {
    pressureColumns_.clear();
    for (std::size_t i = 0; i < m.actuatorCount(); ++i)
        pressureColumns_.push_back({columnOf(columns, actuatorColumn(m.spec(), i, "P1")),
                                    columnOf(columns, actuatorColumn(m.spec(), i, "P2"))});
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
        const double P1 = values[pressureColumns_[i].first], P2 = values[pressureColumns_[i].second];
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

} // namespace hydrosim
