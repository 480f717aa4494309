// Segments: the pieces of a curve in one state, with artifacts removed and
// borders on frames, such that the word obeys the transition rules.
//
// Signs. d[k] = x[k+1] - x[k] is the velocity over the interval (k, k+1) and
// c[k] = d[k] - d[k-1] the acceleration at frame k (a zero takes the sign
// before it, or after it at the start). Velocity changes sign at frame k when
// d[k-1] and d[k] differ in sign; acceleration changes sign inside the
// interval (k, k+1) when c[k] and c[k+1] do, at the point where the line
// through them crosses zero. The two kinds of event never coincide, and at a
// velocity event the acceleration is c[k] = d[k] - d[k-1], whose sign is the
// direction the velocity crosses in: so the raw word obeys every transition
// rule by construction (no double flip, no reversal against acceleration).
//
// Artifacts. A *run* is a stretch of constant velocity sign (between two
// velocity events, or an end and one) or of constant acceleration sign that
// holds no velocity event. A run is an artifact when it is shorter than the
// threshold (the paper's rule), or when it barely moves: a velocity run whose
// displacement is below `min_swing` of the curve's range (a small back and
// forth), an acceleration run that changes the velocity by less than
// `min_speed_swing` of the curve's peak speed (a faint bump of speed inside
// one rise or fall). The swing of a run is the range of the curve (velocity
// runs) or of its differences d (acceleration runs) over it, so a run that
// absorbed cancelled ones still counts what they did. A run cut by an end of
// the clip shows only part of its swing and is judged by its length alone.
// Each run scores the smaller of length / threshold and swing / least swing;
// runs scoring below 1 are cancelled, lowest first:
// their bounding events are removed, and the neighbours, now in one state,
// merge. Cancelling a run keeps the word valid:
//   - removing two successive velocity events leaves every other velocity
//     event with the acceleration it had;
//   - removing two acceleration events with no velocity event between them
//     changes the acceleration sign only where no velocity event needs it.
// A short segment between two *different* states (e.g. the G of B G R) is
// bounded by an inflection and an extremum; removing it alone would leave a
// forbidden pair (B R), so it is kept, and it goes only when a short run
// around it is cancelled (B G R Y B with a short velocity dip loses the dip,
// R Y, and then the short G between two B). docs/analyzer.md shows cases.
//
// Borders. Velocity events sit on their frame; acceleration events go to the
// nearer free frame of their interval. Every segment lasts at least one frame
// and its displacement is at least `min_displacement` in the direction of its
// kineteme; a segment that cannot meet that (possible where a cancelled run
// left a dip) is repaired: the acceleration run it is or touches is
// cancelled, or else its one inflection moves to a frame where both sides
// move far enough, or else the velocity run around it is cancelled.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "grammar/kineteme.hpp"

namespace hal::analyzer {

struct SegmentOptions {
    enum class Unit { milliseconds, frames };
    double artifact = 50;            // runs shorter than this are artifacts
    Unit unit = Unit::milliseconds;
    double min_displacement = 0;     // every segment moves at least this far (curve units)
    double min_swing = 0.05;         // velocity runs moving less than this fraction of the range are artifacts
    double min_speed_swing = 0.6;    // acceleration runs changing the speed by less than this fraction
                                     // of the peak speed are artifacts (0 turns either test off)

    double artifact_frames(double rate) const { return unit == Unit::frames ? artifact : artifact * rate / 1000; }
};

// One atom-to-be: frames [begin, end] of the curve, end > begin; a segment
// begins where the previous one ends; the first begins at 0, the last ends at
// the curve's last frame.
struct Segment {
    Kineteme kineteme;
    std::size_t begin, end;
};

// The segments of a curve sampled at `rate`. Returns no segment when the
// curve has fewer than 2 samples or cannot move `min_displacement` in one
// segment (the caller makes it a constant track). Contract: rate > 0.
std::vector<Segment> segment(std::span<const double> curve, double rate, const SegmentOptions& options = {});

// The state of every frame: frame k is in the segment with begin <= k < end
// (the last frame in the last segment). Two-state: +1 rising (B, G), -1
// falling (R, Y).
std::vector<Kineteme> frame_states(std::span<const Segment> segments, std::size_t frames);
std::vector<int> frame_velocity_signs(std::span<const Segment> segments, std::size_t frames);

}  // namespace hal::analyzer
