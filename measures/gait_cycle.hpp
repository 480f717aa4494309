// One gait cycle of a walk, found automatically, and the part of a track's
// description that belongs to it (docs/reproducibility_selectivity.md).
//
// The cycle's length. The period of the curve is analyzer::cycle_seconds
// (analyzer/cyclic_word.hpp): the lag of the first strong peak, between
// 0.6 s and 2.5 s, of the curve's autocorrelation, mean removed. On hip
// flexion-extension that is one stride (the curve is close to one sine per
// stride; the knee turns twice per stride, so the hip is the reference).
//
// The cycle's start: a heel-strike proxy, the hip's flexion maximum. The
// curve is filtered with the analyzer's low-pass (the same options as the
// analysis, so that the event frame is the velocity event, the atom
// border, of the hip's own track — unless a small stroke next to the
// extremum is cancelled as an artifact and leaves the other of two close
// extrema). An *event* is a frame k, not an end
// of the clip, where the filtered curve is a strict local extremum of the
// chosen kind (x[k-1] < x[k] >= x[k+1] for a maximum) and the extremum over
// the frames within half a period of k (the window is cut by the clip's
// ends). The hip flexes most at the end of the swing, just before the heel
// strikes, and the event comes from the hip curve itself, which also gives
// the period, so no second DOF or marker is needed (the knee, a closer
// proxy of the strike, turns twice per stride).
// Flexion's sign depends on the skeleton: CMU ASF (lfemur.rx) and its BVH
// conversions flex towards negative angles, so their flexion maximum is a
// *minimum* of the curve (`CycleEvent::minimum`); OpenSim's hip_flexion_l
// flexes positive (`CycleEvent::maximum`).
//
// The cycle returned is [begin, end): two successive events, begin the one
// and end the next, lasting within 25% (`tolerance`) of the period — a
// longer or shorter stretch holds a pause, a turn or a missed event — and
// of those the pair whose middle is nearest the clip's middle (ties: the
// earlier), as far as can be from both ends, where the filter's edges are
// least sure and walkers start and stop.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analyzer/analyze.hpp"
#include "analyzer/lowpass.hpp"
#include "grammar/checked.hpp"
#include "runtime/clip.hpp"

namespace hal::measures {

enum class CycleEvent { maximum, minimum };  // of the filtered curve

struct GaitCycleOptions {
    CycleEvent event = CycleEvent::minimum;  // CMU's hip flexion maximum (lfemur.rx is negative in flexion)
    analyzer::LowpassOptions lowpass;        // the analyzer's default
    double shortest = 0.6, longest = 2.5;    // seconds: the lags cycle_seconds searches
    double tolerance = 0.25;                 // a cycle lasts within this fraction of the period
};

struct GaitCycle {
    std::size_t begin = 0, end = 0;   // frames [begin, end)
    double period_frames = 0;         // the autocorrelation period (cycle_seconds × rate)
    std::vector<std::size_t> events;  // every event of the curve, in order (begin and end among them)

    std::size_t frames() const { return end - begin; }
};

// The cycle of `curve` sampled at `rate` (Hz). nullopt when cycle_seconds
// finds no period or no two successive events last within the tolerance of
// it. Contract: rate > 0.
std::optional<GaitCycle> find_gait_cycle(std::span<const double> curve, double rate, const GaitCycleOptions& options = {});

// The same on one DOF of a motion, named as `hal analyze --dof` names it
// ("lfemur.rx", "lThigh.Xrotation"). nullopt, with `error` set, when the
// name does not select exactly one DOF; nullopt with an empty `error` when
// no cycle is found.
std::optional<GaitCycle> find_gait_cycle(const runtime::Motion& motion, std::string_view dof,
                                         const GaitCycleOptions& options, std::string& error);
// The same on a DOF already selected (analyzer::one_dof): nullopt when no cycle is found.
std::optional<GaitCycle> find_gait_cycle(const runtime::Motion& motion, const analyzer::Dof& dof,
                                         const GaitCycleOptions& options);

// The part of a track's description that belongs to a cycle [begin, end):
// whole atoms, with their own durations and displacements, in order. Two
// rules (a constant track has no atom under either):
//
//   - `CutRule::own_extrema` (the default): the track is cut at its own
//     velocity events (extrema: borders between atoms of opposite velocity
//     sign): from the one nearest to `begin` (ties: the earlier), e, to the
//     one nearest to e + (end − begin), one cycle later; the cut is the
//     atoms between those two borders. A DOF is thus entered at the
//     turning point it makes nearest the heel strike — the hip at the very
//     event (the same frame), the knee at its extension near full
//     extension — so every performer's word of a DOF starts at the same
//     phase, with a B or an R (what follows a minimum or a maximum), even
//     though the joints do not turn at the same instant as the hip and the
//     lag differs between performers. When the track has fewer than two
//     velocity events, or the two nearest coincide, the `middle` rule
//     decides.
//   - `CutRule::middle`: the atoms whose middle (an atom of frames [a, b]
//     has middle (a + b) / 2, frames counted from the clip's first) lies in
//     [begin, end). Each atom belongs to at most one of successive cycles,
//     and a track that repeats once per cycle gives exactly one period of
//     its word, but its first letter is whichever atom's middle follows the
//     hip's event: where a joint turns close to that event, performers
//     differ by a rotation of the word.
enum class CutRule { own_extrema, middle };

struct CycleCut {
    std::vector<checked::Atom> atoms;
    std::size_t begin = 0, end = 0;  // the frames the atoms span, [begin, end] (0, 0 when none)
    bool partial = false;            // it holds the track's first or last atom, cut by the clip's end

    std::string word() const;  // the kinetemes as letters, "BGRY"
};
CycleCut cycle_cut(const checked::Track& track, std::size_t begin, std::size_t end, CutRule rule = CutRule::own_extrema);

// A performance's final description, DOF by DOF: the analyzer's output
// (analyzer::analyze: filter, segments, artifacts cancelled) on the whole
// clip, cut to one gait cycle — or the whole clip, for an action that has
// no cycle (a jump).
struct DescribeOptions {
    analyzer::AnalyzeOptions analysis;    // the analyzer's defaults
    std::string dofs = "all";             // a --dof selection (analyzer::select_dofs)
    std::string cycle_dof = "hip-flexion";  // the curve giving the cycle (--dof); empty: no cycle, the whole clip
    GaitCycleOptions cycle;               // its event (CMU hips flex negative: minimum) and lags; its
                                          // lowpass is replaced by analysis.lowpass
    CutRule cut = CutRule::own_extrema;
};

struct PerformanceDescription {
    std::string name;
    double rate = 0;                 // frames per second
    std::optional<GaitCycle> cycle;  // nullopt: the whole clip
    std::vector<std::string> dofs;   // JOINT.CHANNEL as the skeleton writes it: "ltibia.rx", "hip_flexion_r.Xrotation"
    std::vector<CycleCut> cuts;      // one per DOF, in the same order (whole clip: every atom, partial)

    int find(std::string_view dof) const;  // -1 when absent
};

// nullopt with `error` set when a selection is wrong or no cycle is found.
std::optional<PerformanceDescription> describe(const runtime::Motion& motion, std::string name,
                                               const DescribeOptions& options, std::string& error);

}  // namespace hal::measures
