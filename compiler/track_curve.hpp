// A track as a function of time: one quartic polynomial per atom, the
// synthesis's output (paper_synthesis.hpp, smooth_synthesis.hpp) and what
// the sampler reads (compile.hpp).
//
// Piece k covers t in [start, start + duration] (seconds from the action's
// start) with x(t) = c[0] + c[1] τ + c[2] τ² + c[3] τ³ + c[4] τ⁴, τ = t - start.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace hal::compiler {

struct Piece {
    double start = 0;     // seconds
    double duration = 0;  // seconds, > 0
    std::array<double, 5> c{};

    // The k-th derivative (0 to 4) at local time tau.
    double derivative(int k, double tau) const;
    double value(double tau) const { return derivative(0, tau); }
};

struct TrackCurve {
    std::vector<Piece> pieces;  // in time order, each starting where the previous ends
    double constant = 0;        // the value when there are no pieces (a constant track)

    double duration() const;
    // The k-th derivative at time t, clamped to [0, duration()]; at a border
    // the later piece's.
    double derivative(int k, double t) const;
    double value(double t) const { return derivative(0, t); }
};

// What a synthesis had to give up, atom by atom (e.g. a sign condition it
// relaxed because no quartic meets them all), for diagnostics and tests.
struct SynthesisNote {
    std::size_t atom;   // index in the track's atoms
    std::string what;   // short, lower case: "no quartic keeps the acceleration sign: relaxed"
};

}  // namespace hal::compiler
