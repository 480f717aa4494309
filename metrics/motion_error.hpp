// How far a reconstructed clip is from the capture it stands for: the error
// metrics of the round trip and of the compression benchmark
// (docs/error_metrics.md).
//
//   per DOF     mean and max over frames of |reconstructed − captured|:
//               degrees for rotations, against the capture's unwrapped
//               curves (analyzer::curves_of), length units for translations;
//   angles      mean and max over every rotation DOF compared and every frame;
//   positions   every joint's position by forward kinematics, every frame:
//               mean, max and 99th percentile of the distance, in length
//               units, with the skeleton's size (runtime::skeleton_height)
//               for percentages.
//
// Frames compared: the first min(capture, reconstruction) of both.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "analyzer/curves.hpp"
#include "runtime/clip.hpp"

namespace hal::metrics {

struct DofError {
    std::string track;  // "lfemur.rx"
    checked::ChannelKind kind = checked::ChannelKind::rotation;
    double mean = 0, max = 0;
};

struct MotionError {
    std::vector<DofError> dofs;                   // in the order of the curves given
    double mean_angle = 0, max_angle = 0;         // degrees
    double mean_position = 0, max_position = 0;   // length units
    double p99_position = 0;                      // length units: 99% of joint-frames are at most this far
    double height = 0;                            // the skeleton's size, length units
    std::size_t frames = 0;                       // frames compared
};

// Contract: `reconstructed` is a clip of capture.skeleton's channels
// (rotations in degrees, unwrapped or not: FK does not mind whole turns, the
// per-DOF errors are against the unwrapped curves, so an unwrapped
// reconstruction is what they expect); `curves` are curves_of(capture, ...)
// for the DOFs to compare; both clips have at least 1 frame.
MotionError motion_error(const runtime::Motion& capture, std::span<const analyzer::Curve> curves,
                         const runtime::Clip& reconstructed);

}  // namespace hal::metrics
