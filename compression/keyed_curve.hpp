// A curve kept as keys: values at some frames, the frames between them
// interpolated. What the compression baselines store (piecewise_linear.hpp,
// uniform_keys.hpp) and give back.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace hal::compression {

enum class Interpolation { linear, cubic };

struct KeyedCurve {
    std::vector<std::size_t> frames;  // increasing; the first is 0, the last the curve's last frame
    std::vector<double> values;       // one per key
};

// The curve at every frame 0 .. frames - 1 (contract: keys as above, at
// least one, the last at frames - 1). Linear: straight between keys.
// Cubic: a cubic Hermite between neighbouring keys with Catmull–Rom
// tangents (the slope between the keys on either side, divided by their
// frame distance, so unequal spacings are handled; the end keys use the
// one-sided slope): C¹, through every key.
std::vector<double> interpolate(const KeyedCurve& keys, std::size_t frames, Interpolation how);

}  // namespace hal::compression
