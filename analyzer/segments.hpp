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
// Fidelity. The two swing rules judge a run by how little it moves, not by
// what removing it costs: on a DOF with a large range (a root's heading that
// turns through 720°) 5% of the range is a 36° turn. So they can be bounded
// (`max_mean_error`, `max_error`, in curve units): the duration rule goes
// first, unconditionally (the paper's rule); then a run the swing rules call
// an artifact is cancelled only if the reconstruction stays within the
// bound, greedily by least cost — the reconstruction error added per atom
// saved — until no candidate fits. The reconstruction is the paper's (each
// segment its atom's quartic from the curve's value at its first frame to
// its value at its last, atom_shape.hpp), measured on the finished
// segmentation (borders placed, repairs done) of the stretch being
// segmented, against the curve given (the filtered one). Bound: the mean
// absolute error over the stretch's frames at most `max_mean_error` (or at
// most what it was before any swing rule, when that is already more), and no
// frame whose error grows may exceed `max_error`. Without a bound (both
// infinite) every swing artifact goes, least score first, mixed with the
// duration rule, as the swing rules were first written (the words preset).
//
// Borders. Velocity events sit on their frame; acceleration events go to the
// nearer free frame of their interval. Every segment lasts at least one frame
// and its displacement is at least `min_displacement` in the direction of its
// kineteme; a segment that cannot meet that (possible where a cancelled run
// left a dip) is repaired: the acceleration run it is or touches is
// cancelled, or else its one inflection moves to a frame where both sides
// move far enough, or else the velocity run around it is cancelled.
//
// Holds (notation 2; `hold_speed` > 0). A *hold* is a maximal run of
// intervals whose speed |d[k]| × rate is below `hold_speed`, lasting at least
// the artifact threshold (and at least one frame): frames a..b become one H
// segment. Holds come first, found on the curve as given; the moving
// stretches between them and the clip's ends are then segmented one by one
// by the rules above, with the swing thresholds of the whole curve (its
// range and peak speed), and no run spans a hold. Holds first, because (1) a
// hold is a measured fact of the curve and lasts at least the threshold, so
// no artifact rule could cancel it; (2) inside a rest the velocity and
// acceleration signs are noise, and cancelling their runs first merges them
// into the atoms around the rest, which moves those atoms' borders into it
// and can leave any state at its borders (a dip cancelled next to a rest can
// leave G on both sides, and H->G is forbidden); (3) a swing measured across
// a rest would count its drift. The artifact rules then apply to what lies
// between holds as to any run: a stretch between two holds is a velocity run
// (it starts and ends at rest); shorter than the artifact threshold, or
// moving less than the least swing, it is an artifact, and it and the two
// holds become one hold. A stretch between a hold and an end of the clip is
// cut by the end and judged by its length alone; short, it joins its hold.
//
// The transition rules hold by construction. At a hold's first frame a the
// speed falls below the threshold, |d[a]| < hold_speed / rate <= |d[a-1]|,
// so c[a] = d[a] - d[a-1] has the sign of -d[a-1], whatever the sign of
// d[a]: the curve decelerates into the hold, and the stretch before it ends
// in G (d[a-1] > 0) or Y. At its last frame b the speed rises, |d[b-1]| <
// |d[b]|, so c[b] has the sign of d[b]: the stretch after it starts in B or
// R. A stretch is segmented with exactly these end accelerations (c at its
// end frames uses the hold's difference), so its raw word starts speeding
// up and ends slowing down, and every cancellation keeps that:
//   - cancelling a pair of events inside leaves both end states as they were;
//   - an acceleration run at an end next to a hold is never cancelled: that
//     flips only the acceleration of the end state, and G or Y becomes B or
//     R, B or R becomes G or Y (B [G] H keeps its short G, as B [G] R does);
//   - a velocity run at an end next to a hold is complete, not cut: it is
//     judged by its length and its swing, and cancelled together with the
//     acceleration events between it and the hold. Before a hold, the state
//     just before its velocity event then lasts into the hold, and that state
//     slows down (a velocity reaches 0 decelerating): ... R Y B G H loses its
//     faint B G and becomes R Y H. After a hold, the state just after the
//     event reaches back to the hold, and it speeds up (at a velocity event
//     the acceleration has the new velocity's sign);
//   - repairs cancel at a hold's side only so, and the one-segment fallback
//     speeds up after a hold and slows down before one.
// What cannot be done drops a hold (its frames join the stretches around it,
// and the curve is segmented again): a stretch between two holds whose only
// segmentation that moves far enough is one segment, which cannot both speed
// up and slow down, drops the shorter of the two; a hold no value fits
// (below) goes. At the clip's ends nothing is needed: a track may start or
// end with H. A curve that is one hold from start to end is that one H
// segment (analyze() makes it a constant track at the same value).
//
// Values. A hold keeps one value v (Segment::value): the mean of the curve
// over its frames, clamped so that its neighbours keep their signs and move
// at least `min_displacement` m: with x[p] where the atom before it begins
// and x[q] where the atom after it ends, G before needs v >= x[p] + m, Y
// before v <= x[p] - m, B after v <= x[q] - m, R after v >= x[q] + m. So the
// curve's drift inside the hold, x[b] - x[a], goes to its two neighbours:
// the atom before ends at v instead of x[a], the one after starts at v
// instead of x[b], and every other border keeps the curve's value. v lies
// within the curve's range over the hold (both neighbours move at least m
// to or from x[a] and x[b]). Only G H B and Y H R can leave no value (the
// curve drifts back inside the hold by more than its neighbours move: it
// really turns there); that hold goes.
#pragma once

#include <cstddef>
#include <limits>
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
    double hold_speed = 0;           // curve units per second: slower than this for at least `artifact`
                                     // is a hold (0: no holds)
    // The fidelity bound of the swing rules ("Fidelity" above), in curve
    // units; infinite: none.
    double max_mean_error = std::numeric_limits<double>::infinity();
    double max_error = std::numeric_limits<double>::infinity();

    double artifact_frames(double rate) const { return unit == Unit::frames ? artifact : artifact * rate / 1000; }
};

// One atom-to-be: frames [begin, end] of the curve, end > begin; a segment
// begins where the previous one ends; the first begins at 0, the last ends at
// the curve's last frame.
struct Segment {
    Kineteme kineteme;
    std::size_t begin, end;
    double value = 0;  // a hold (H): the value it keeps (see "Values" above); 0 otherwise
};

// The segments of a curve sampled at `rate`. Returns no segment when the
// curve has fewer than 2 samples or cannot move `min_displacement` in one
// segment (the caller makes it a constant track). With holds, every H lies
// between a G or Y and a B or R, or at an end. Contract: rate > 0.
std::vector<Segment> segment(std::span<const double> curve, double rate, const SegmentOptions& options = {});

// The state of every frame: frame k is in the segment with begin <= k < end
// (the last frame in the last segment). Two-state: +1 rising (B, G), -1
// falling (R, Y), 0 in a hold.
std::vector<Kineteme> frame_states(std::span<const Segment> segments, std::size_t frames);
std::vector<int> frame_velocity_signs(std::span<const Segment> segments, std::size_t frames);

}  // namespace hal::analyzer
