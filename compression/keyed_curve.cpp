#include "compression/keyed_curve.hpp"

namespace hal::compression {
namespace {

// The tangent at key k, in value per frame.
double tangent(const KeyedCurve& keys, std::size_t k) {
    const std::size_t n = keys.frames.size();
    std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    if (a == b) return 0;
    return (keys.values[b] - keys.values[a]) / static_cast<double>(keys.frames[b] - keys.frames[a]);
}

}  // namespace

std::vector<double> interpolate(const KeyedCurve& keys, std::size_t frames, Interpolation how) {
    std::vector<double> out(frames, keys.values.front());
    for (std::size_t k = 0; k + 1 < keys.frames.size(); ++k) {
        const std::size_t f0 = keys.frames[k], f1 = keys.frames[k + 1];
        const double v0 = keys.values[k], v1 = keys.values[k + 1];
        const double span = static_cast<double>(f1 - f0);
        const double m0 = how == Interpolation::cubic ? tangent(keys, k) * span : 0;
        const double m1 = how == Interpolation::cubic ? tangent(keys, k + 1) * span : 0;
        for (std::size_t f = f0; f < f1; ++f) {
            double u = static_cast<double>(f - f0) / span;
            if (how == Interpolation::linear) {
                out[f] = v0 + (v1 - v0) * u;
            } else {
                double u2 = u * u, u3 = u2 * u;
                out[f] = (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * m1;
            }
        }
    }
    out[keys.frames.back()] = keys.values.back();
    return out;
}

}  // namespace hal::compression
