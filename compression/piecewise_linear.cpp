#include "compression/piecewise_linear.hpp"

#include <cmath>

namespace hal::compression {
namespace {

// Mean |line(s→e) − x| over s..e.
double average_error(std::span<const double> x, std::size_t s, std::size_t e) {
    const double span = static_cast<double>(e - s);
    double sum = 0;
    for (std::size_t f = s; f <= e; ++f) {
        double line = x[s] + (x[e] - x[s]) * static_cast<double>(f - s) / span;
        sum += std::abs(line - x[f]);
    }
    return sum / static_cast<double>(e - s + 1);
}

}  // namespace

KeyedCurve simplify_online(std::span<const double> values, double threshold) {
    KeyedCurve keys;
    const std::size_t n = values.size();
    std::size_t start = 0;
    keys.frames.push_back(0);
    keys.values.push_back(values[0]);
    for (std::size_t end = start + 2; end < n; ++end) {
        if (average_error(values, start, end) > threshold) {
            start = end - 1;
            keys.frames.push_back(start);
            keys.values.push_back(values[start]);
        }
    }
    if (n > 1) {
        keys.frames.push_back(n - 1);
        keys.values.push_back(values[n - 1]);
    }
    return keys;
}

std::size_t piecewise_linear_bytes(std::span<const KeyedCurve> dofs) {
    std::size_t bytes = 16;
    for (const KeyedCurve& k : dofs) bytes += 4 + 6 * k.frames.size();
    return bytes;
}

}  // namespace hal::compression
