#include "compiler/track_curve.hpp"

#include <algorithm>

namespace hal::compiler {

double Piece::derivative(int k, double tau) const {
    // d^k/dτ^k of Σ c_i τ^i = Σ_{i>=k} c_i i!/(i-k)! τ^(i-k), by Horner
    double result = 0;
    for (int i = 4; i >= k; --i) {
        double factor = 1;
        for (int j = 0; j < k; ++j) factor *= i - j;
        result = result * tau + c[static_cast<std::size_t>(i)] * factor;
    }
    return result;
}

double TrackCurve::duration() const {
    return pieces.empty() ? 0 : pieces.back().start + pieces.back().duration;
}

double TrackCurve::derivative(int k, double t) const {
    if (pieces.empty()) return k == 0 ? constant : 0;
    t = std::clamp(t, 0.0, duration());
    auto it = std::upper_bound(pieces.begin(), pieces.end(), t, [](double time, const Piece& p) { return time < p.start; });
    const Piece& p = it == pieces.begin() ? pieces.front() : *(it - 1);
    return p.derivative(k, t - p.start);
}

}  // namespace hal::compiler
