#include "analyzer/glitches.hpp"

#include <algorithm>
#include <cmath>

namespace hal::analyzer {

std::vector<Glitch> repair_glitches(std::vector<double>& x, double threshold) {
    std::vector<Glitch> found;
    for (std::size_t k = 1; k + 1 < x.size(); ++k) {
        const double into = x[k] - x[k - 1], out = x[k + 1] - x[k];
        const double smaller = std::min(std::abs(into), std::abs(out));
        if (!(into * out < 0 && smaller >= threshold && std::abs(x[k + 1] - x[k - 1]) <= smaller / 4)) continue;
        const double mean = (x[k - 1] + x[k + 1]) / 2;
        found.push_back({k, x[k] - mean});
        x[k] = mean;
    }
    return found;
}

}  // namespace hal::analyzer
