// Segments -> a track of the script: each atom's duration (frames) and
// displacement (end minus start on the filtered curve), and the initial
// value. Values on the borders are rounded to `decimals` places first and
// displacements are differences of the rounded values, so a track's initial
// value plus its displacements is its rounded end value exactly (in units of
// the last decimal place), and no error accumulates along the track. A hold
// (H) has displacement 0: its value (Segment::value) is the border value on
// both its sides, so the atom before it ends there and the one after it
// starts there (segments.hpp, "Values").
#pragma once

#include <span>

#include "analyzer/curves.hpp"
#include "analyzer/segments.hpp"
#include "grammar/checked.hpp"

namespace hal::analyzer {

struct TrackOptions {
    double rotation_tolerance = 0.5;        // degrees: a rotation whose range is at most this is constant
    double translation_tolerance = 0.0025;  // fraction of the skeleton's height, for translations
    int decimals = 3;                       // places kept of every value
};

// The grid step of `decimals` places, and the smallest displacement a segment
// needs so that its rounded displacement is nonzero with its sign.
double value_step(int decimals);
double min_segment_displacement(int decimals);

// A constant track at the mean of `filtered`, rounded.
checked::Track constant_track(const Dof& dof, std::span<const double> filtered, int decimals);

// A quantitative track from `segments` of `filtered`. Contract: segments as
// segment() returns them for `filtered` with min_displacement at least
// min_segment_displacement(decimals), and not empty.
checked::Track quantitative_track(const Dof& dof, std::span<const double> filtered, std::span<const Segment> segments,
                                  int decimals);

}  // namespace hal::analyzer
