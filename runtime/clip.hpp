// A clip: frames × channels of values, in the channel order of its skeleton
// (joint by joint, each joint's `channels` in order). Rotations are degrees,
// translations the skeleton's length units.
#pragma once

#include <cstddef>
#include <vector>

#include "runtime/skeleton.hpp"

namespace hal::runtime {

struct Clip {
    double frame_time = 1.0 / 120;  // seconds per frame
    std::size_t frames = 0;
    std::size_t channels = 0;
    std::vector<double> values;  // frames * channels, frame-major

    double rate() const { return 1.0 / frame_time; }
    const double* frame(std::size_t f) const { return values.data() + f * channels; }
    double* frame(std::size_t f) { return values.data() + f * channels; }
    double& at(std::size_t f, std::size_t c) { return values[f * channels + c]; }
    double at(std::size_t f, std::size_t c) const { return values[f * channels + c]; }
};

// A skeleton and a clip that animates it (clip.channels == skeleton.channel_count()).
struct Motion {
    Skeleton skeleton;
    Clip clip;
};

}  // namespace hal::runtime
