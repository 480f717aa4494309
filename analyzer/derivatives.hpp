// Velocity and acceleration of a sampled curve, per frame, by finite
// differences: velocity (x[k+1] - x[k-1]) / 2 and acceleration
// x[k+1] - 2 x[k] + x[k-1], scaled by the rate (units/s and units/s²). The
// end frames take one-sided differences: velocity x[1] - x[0] and
// x[n-1] - x[n-2], acceleration that of their neighbour.
//
// These are for looking at and measuring; the segmentation (segments.hpp)
// reads the signs of the same differences in the form that keeps the
// transition rules exact.
#pragma once

#include <span>
#include <vector>

namespace hal::analyzer {

struct Derivatives {
    std::vector<double> velocity;      // units per second
    std::vector<double> acceleration;  // units per second²
};

// Contract: rate > 0. Curves of fewer than 3 samples have zero acceleration;
// a single sample has zero velocity.
Derivatives derivatives(std::span<const double> curve, double rate);

}  // namespace hal::analyzer
