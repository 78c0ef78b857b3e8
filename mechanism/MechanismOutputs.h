// SPDX-License-Identifier: Apache-2.0
#pragma once
// The files a mechanism run leaves in its output folder (an OutputSet's staging folder, so they
// appear together or not at all):
//   timeseries.csv   one row per output interval: t, then per actuator <a>.s, <a>.s_ref, <a>.e
//                    [m], <a>.u [V], <a>.P1, <a>.P2 [Pa], <a>.Ff [N], then the joints (<j>.q [rad
//                    or m]; a floating joint's <j>.x, .y, .z [m], .roll, .pitch, .yaw [rad]);
//                    streamed as the run goes (MechanismTimeseriesWriter)
//   summary.json     per actuator: Me_mm, mu_mm, sigma_mm, u_max_V, saturated_fraction, the
//                    effective and design masses, static force and mid-stroke length; the worst
//                    of each index; the run's statistics
//   animation.gif    the motion at 25 frames per second of simulated time, and pose.png, the
//                    initial pose over later ones (report/MechanismPictures), from the frames a
//                    MechanismFrameRecorder takes as the run goes
#include <hydrosim/report/CsvWriter.h>
#include <hydrosim/report/MechanismPictures.h>
#include <hydrosim/run/MechanismSimulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

class MechanismTimeseriesWriter : public MechanismObserver {
public:
    // Creates (or truncates) file; throws OutputError if it cannot.
    explicit MechanismTimeseriesWriter(std::filesystem::path file) : csv_(std::move(file)) {}
    void begin(const MechanismSystem& m, const std::vector<std::string>& columns) override;
    bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) override;
    void close() { csv_.close(); }
    std::string error() const { return csv_.error(); }

private:
    CsvWriter csv_;
    bool begun_ = false;
};

// Takes a PictureFrame every 1/framesPerSecond of simulated time (the nearest whole number of
// output intervals): each link a polyline through its frame origin, its children's joints and,
// for a link with no child, the far end of a bar through its centre of mass; a bracket from that
// line to each actuator pin on the link (a link with three or more pins and no line, such as a
// platform, is drawn as the polygon of its pins); cylinders coloured by (P1 A1 - P2 A2)/A1.
class MechanismFrameRecorder : public MechanismObserver {
public:
    explicit MechanismFrameRecorder(double framesPerSecond = 25) : fps_(framesPerSecond) {}
    void begin(const MechanismSystem& m, const std::vector<std::string>& columns) override;
    bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) override;

    const std::vector<PictureFrame>& frames() const { return frames_; }
    // The pictures' settings for this mechanism: planar when every point drawn at the first
    // frame lies in Ground's x-y plane; the colour range the largest load pressure drawn, up to a
    // whole MPa (at most the largest supply pressure).
    MechanismPictureSpec pictureSpec(const std::string& title) const;

    // What a link is drawn as, in its own frame [m]: found once, at begin().
    struct LinkDrawing {
        std::string link;
        std::vector<SimTK::Vec3> line; // origin, children's joints, far end
        std::vector<std::pair<SimTK::Vec3, SimTK::Vec3>> brackets; // from the line to a pin
        std::vector<SimTK::Vec3> plate; // pins of a link without a line, by angle
    };

private:
    double fps_;
    long every_ = 1, count_ = 0;
    std::vector<LinkDrawing> drawings_;
    bool planar_ = true;
    double pressureRange_Pa_ = 0;
    std::vector<PictureFrame> frames_;
};

nlohmann::ordered_json mechanismSummaryJson(const MechanismRunResult& r);
// A readable table for the terminal (mm, V, kg, N).
std::string mechanismSummaryTable(const MechanismRunResult& r);
void writeMechanismSummary(const std::filesystem::path& dir, const MechanismRunResult& r);

} // namespace hydrosim
