// States per viewpoint and instant, the view-invariance measure and
// compactness per viewpoint: what a compactness/view-invariance (CVI) graph
// shows (the paper's Fig. 4: time across, viewpoints down, one colour per
// state, the measure above, compactness beside).
//
// States. Each viewpoint's function (representative.hpp) is treated as the
// analyzer treats a joint-angle curve: degenerate frames (and any frame
// whose value is not finite, which counts as degenerate) are first bridged
// linearly between the nearest non-degenerate ones (held beyond the first
// and last), so that an ill-defined value does not make an extremum; then
// the curve is low-passed (analyzer/lowpass.hpp; `lowpass = nullopt`: not
// filtered) and segmented (analyzer/segments.hpp: sign changes, artifacts
// cancelled, borders on frames). The state of frame k is the state of its
// final segment (analyzer::frame_states): four-state B, G, R, Y; two-state
// the sign of velocity, rising (B, G) or falling (R, Y).
//
// A view with no state at a frame: the frame is degenerate in that view, or
// the view has no segments at all: fewer than 2 frames, every frame
// degenerate, a constant — the filtered curve's range is at most
// `constant_relative` × its largest magnitude (rounding, not movement: the
// representative functions have no natural unit, so the test is relative;
// the analyzer's absolute `--constant-below` plays this part for joint
// angles) — or a curve that cannot move `min_displacement` in one segment.
//
// View-invariance at instant t: among the views with a state at t (m of
// them), the fraction in the most frequent state, max_s v_s(t) (the paper's
// measure, over the non-degenerate views). With k states it lies in
// [1/k, 1] (pigeonhole) and is a multiple of 1/m; it is NaN when m = 0. The
// mean is over the instants with m > 0.
//
// The same, with every view counted (`invariance_all_views`): at instant t,
// the fraction of ALL the ring's views in the most frequent state, a view
// without a state at t counting as disagreeing with every other (so it lies
// in [0, 1], a multiple of 1/views, and equals the measure above where every
// view has a state). The paper's words are "the fraction of the state s
// among all viewpoints in our circular configuration", and it says that
// degenerate viewpoints "degrade" the measure: its degenerate views have a
// state (whatever the formula gives) and are in the count. This reading keeps
// them in the count without trusting their state, a lower bound of the
// paper's measure; the one above leaves them out, an upper bound where the
// degenerate states would disagree. The mean is over every instant (NaN only
// when there are no views or no frames).
//
// Compactness of a view: its number of segments in the system — four-state:
// the analyzer's segments; two-state: runs of one velocity sign (successive
// segments of one sign merged). Degenerate frames count like the others: the
// bridged curve is segmented whole. A view without segments has compactness
// 0 and is left out of the mean.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "analyzer/lowpass.hpp"
#include "analyzer/segments.hpp"
#include "measures/representative.hpp"

namespace hal::measures {

enum class StateSystem { two = 2, four = 4 };

inline constexpr std::int8_t no_state = -1;

struct ViewInvarianceOptions {
    std::optional<analyzer::LowpassOptions> lowpass = analyzer::LowpassOptions{};  // the analyzer's default
    analyzer::SegmentOptions segments;                                              // idem
    double constant_relative = 1e-9;  // range at most this × max |value|: a constant view
};

// One view's segmentation. `segments` are over the whole clip (empty: no
// segments); `counted[k]`: the frame has a state (not degenerate, and there
// are segments).
struct ViewSegmentation {
    std::vector<analyzer::Segment> segments;
    std::vector<bool> counted;
};

// The segmentation of each view's function, sampled at `rate` Hz.
// Contract: rate > 0; every function has the same number of frames.
std::vector<ViewSegmentation> segment_views(std::span<const ViewFunction> views, double rate,
                                            const ViewInvarianceOptions& options = {});

// Everything a CVI graph draws, for one state system.
struct Cvi {
    StateSystem system = StateSystem::four;
    std::size_t views = 0, frames = 0;
    // views × frames, view-major (state(v, k) = states[v * frames + k]):
    // four-state 0..3 = B, G, R, Y (the order of hal::Kineteme); two-state
    // 0 = rising (+velocity), 1 = falling; no_state where the view has none.
    std::vector<std::int8_t> states;
    std::vector<double> invariance;         // per frame; NaN where no view has a state
    std::vector<std::size_t> counted;       // per frame: views with a state
    double mean_invariance = 0;             // NaN when no frame has a view
    std::vector<double> invariance_all_views;  // per frame, every view counted (no state: disagreeing)
    double mean_invariance_all_views = 0;      // NaN when there are no views or no frames
    std::vector<std::size_t> compactness;   // per view: segments (0: none)
    double mean_compactness = 0;            // over views with segments; NaN when none

    std::int8_t state(std::size_t view, std::size_t frame) const { return states[view * frames + frame]; }
};

// The CVI of segmented views in one system.
Cvi cvi(std::span<const ViewSegmentation> views, StateSystem system);

// segment_views then cvi.
Cvi cvi(std::span<const ViewFunction> views, double rate, StateSystem system, const ViewInvarianceOptions& options = {});

// The measure of a given state matrix (views × frames, view-major, states
// 0..k-1 or no_state; other values are not counted): fills invariance, counted, mean_invariance,
// invariance_all_views and mean_invariance_all_views of `cvi` from its states. Exposed for tests and for callers that make their
// own states.
void measure_invariance(Cvi& cvi);

}  // namespace hal::measures
