#include "compression/uniform_keys.hpp"

#include <algorithm>
#include <cmath>

namespace hal::compression {

KeyedCurve uniform_keys(std::span<const double> values, const UniformKeys& options) {
    KeyedCurve keys;
    const std::size_t n = values.size();
    for (std::size_t f = 0; f < n; f += options.spacing) keys.frames.push_back(f);
    if (keys.frames.back() != n - 1) keys.frames.push_back(n - 1);
    for (std::size_t f : keys.frames) keys.values.push_back(values[f]);
    if (options.bits == 0) {
        for (double& v : keys.values) v = static_cast<double>(static_cast<float>(v));
        return keys;
    }
    // lo and hi travel as float32; the step follows from them
    auto [lo_it, hi_it] = std::minmax_element(keys.values.begin(), keys.values.end());
    const double lo = static_cast<float>(*lo_it), hi = static_cast<float>(*hi_it);
    const double levels = std::ldexp(1.0, options.bits) - 1;
    const double step = hi > lo ? (hi - lo) / levels : 0;
    for (double& v : keys.values) {
        double q = step > 0 ? std::clamp(std::round((v - lo) / step), 0.0, levels) : 0;
        v = lo + q * step;
    }
    return keys;
}

std::size_t uniform_key_count(std::size_t frames, std::size_t spacing) {
    return frames <= 1 ? frames : (frames - 1 + spacing - 1) / spacing + 1;
}

std::size_t uniform_keys_bytes(std::size_t dofs, std::size_t frames, const UniformKeys& options) {
    const std::size_t values = dofs * uniform_key_count(frames, options.spacing);
    if (options.bits == 0) return 16 + 3 + 4 * values;
    return 16 + 3 + 8 * dofs + (values * static_cast<std::size_t>(options.bits) + 7) / 8;
}

}  // namespace hal::compression
