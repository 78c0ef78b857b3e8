// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a mechanism's pictures draw, taken as the run goes (a RunObserver): animation.gif, the
// motion at 25 frames per second of simulated time, and pose.png, the initial pose over later ones
// (report/MechanismPictures draws both from these frames).
#include <hydrosim/report/MechanismPictures.h>
#include <hydrosim/run/MechanismSimulation.h>

#include <string>
#include <vector>

namespace hydrosim {

// Takes a PictureFrame every 1/framesPerSecond of simulated time (the nearest whole number of
// output intervals): each link a polyline through its frame origin, its children's joints and,
// for a link with no child, the far end of a bar through its centre of mass; a bracket from that
// line to each actuator pin on the link (a link with three or more pins and no line, such as a
// platform, is drawn as the polygon of its pins); cylinders coloured by (P1 A1 - P2 A2)/A1.
class MechanismFrameRecorder : public RunObserver {
public:
    explicit MechanismFrameRecorder(double framesPerSecond = 25) : fps_(framesPerSecond) {}
    void begin(const MechanismSystem& m, const std::vector<std::string>& columns, double firstRow_s,
               double lastRow_s) override;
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
    std::vector<std::pair<std::size_t, std::size_t>> pressureColumns_; // each actuator's P1, P2 in the rows
    bool planar_ = true;
    double pressureRange_Pa_ = 0;
    std::vector<PictureFrame> frames_;
};

} // namespace hydrosim
