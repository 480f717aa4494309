#include "analyzer/derivatives.hpp"

namespace hal::analyzer {

Derivatives derivatives(std::span<const double> x, double rate) {
    const std::size_t n = x.size();
    Derivatives d{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    if (n < 2) return d;
    d.velocity[0] = (x[1] - x[0]) * rate;
    d.velocity[n - 1] = (x[n - 1] - x[n - 2]) * rate;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        d.velocity[k] = (x[k + 1] - x[k - 1]) / 2 * rate;
        d.acceleration[k] = (x[k + 1] - 2 * x[k] + x[k - 1]) * rate * rate;
    }
    if (n >= 3) {
        d.acceleration[0] = d.acceleration[1];
        d.acceleration[n - 1] = d.acceleration[n - 2];
    }
    return d;
}

}  // namespace hal::analyzer
