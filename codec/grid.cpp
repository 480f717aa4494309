#include "codec/grid.hpp"

#include <cmath>
#include <cstdlib>

namespace hal::codec {

double power_of_ten(int n) {
    static constexpr double powers[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    return powers[n];
}

double Grid::value(std::int64_t q) const {
    if (decimals >= 0 && (q == 0 || std::llabs(q) <= max_steps / units))
        return static_cast<double>(q * units) / power_of_ten(decimals);
    return static_cast<double>(q) * step;
}

std::optional<std::int64_t> Grid::nearest(double v) const {
    double scaled = decimals >= 0 ? v * power_of_ten(decimals) / static_cast<double>(units) : v / step;
    if (!std::isfinite(scaled) || std::fabs(scaled) > static_cast<double>(max_steps)) return std::nullopt;
    return std::llround(scaled);
}

std::optional<std::int64_t> Grid::exact(double v) const {
    std::optional<std::int64_t> q = nearest(v);
    if (q && value(*q) == v) return q;
    return std::nullopt;
}

Grid decimal_grid(int decimals) { return Grid{1 / power_of_ten(decimals), decimals, 1}; }

Grid grid_for_step(double step) {
    for (int d = 0; d <= max_decimals; ++d) {
        double scaled = step * power_of_ten(d);
        if (scaled > static_cast<double>(max_steps)) break;
        long long units = std::llround(scaled);
        if (units >= 1 && static_cast<double>(units) / power_of_ten(d) == step) return Grid{step, d, units};
    }
    return Grid{step, -1, 1};
}

}  // namespace hal::codec
