// Plain compactness (the paper's "Compactness"): the number of segments of
// each DOF's description, and their mean.
//
// A quantitative or qualitative track has as many segments as kinetemes in
// its word (its atoms); a constant track has none (0) and is left out of
// the mean, as the analyzer leaves it without atoms.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "grammar/checked.hpp"

namespace hal::measures {

struct DofCompactness {
    std::string joint, channel;
    std::size_t segments = 0;  // 0: a constant track
};

struct Compactness {
    std::vector<DofCompactness> dofs;  // in track order
    double mean = 0;                   // segments per non-constant track; NaN when there is none
    std::size_t total = 0;             // segments over all tracks
};

Compactness compactness(const checked::Action& action);

}  // namespace hal::measures
