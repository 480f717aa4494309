// A periodic capture's flat script rewritten as one cycle and its repetition
// (hal analyze --cycles, docs/analyzer.md "Cycles"): the inverse, as far as
// the words allow, of what expansion does with `repeat`.
//
// Given a flat action (the analyzer's: quantitative and constant tracks,
// holds allowed) and the cycle boundaries e_0 < e_1 < ... < e_n (frames from
// the action's start, e.g. the gait events of measures/gait_cycle.hpp), every
// track is cut at the boundaries into a lead-in [0, e_0), n cycles
// [e_i, e_i+1) and a tail [e_n, end). An atom cut by a boundary is split in
// two of its kineteme, its displacement shared in proportion to time (as
// compose::rotate does). Before cutting, each DOF's borders of one kind (the
// kinetemes on both sides, e.g. Y|B: the kind next to the most boundaries)
// are moved onto the boundaries, by at most `align` of the mean cycle and
// never across another border (the two atoms' durations change, nothing
// else), so that a DOF turning a few frames before the boundary in one cycle
// and a few after in the next reads the same word in both rather than two
// words that differ by a sliver.
//
// A DOF is a *candidate* when
//   - its most common cycle word W (ties: the earliest) is the word of at
//     least two cycles;
//   - W can loop: it has both a rising and a falling atom (or holds only),
//     and its last kineteme may precede its first (or is the same: merged);
//   - it does not travel: over the cycles with word W, the median of
//     |end − start| is at most `travel` × the median of the cycle's
//     half-swing (Σ|displacement| / 2) — a root translation that walks on,
//     or a heading that keeps turning, is not made to close a loop.
// A cycle in which a cyclic DOF's word is not its W *differs*: it is written
// out whole (every cyclic DOF), so one odd DOF costs a written-out cycle.
// The set of written-out cycles is the one that makes a size estimate least
// (atoms, one more per track line, three per action): for a given set, the
// candidates whose word is W in every other cycle and that are smaller as a
// cycle than flat are cyclic (when none is smaller, the one that costs
// least); every set but all is tried up to 12 cycles, beyond that the set
// grows from none by the cycles one candidate differs in, the candidate that
// saves most each time, while the saving grows. The other DOFs (and the
// constant ones) stay as they are: flat tracks of the main action, its own
// layer over the whole clip.
//
// The representative cycle, per cyclic DOF: the atoms of W, each with the
// mean (or median, `representative`) duration and displacement over the
// cycles with that word; the durations scaled to one common length, the
// regular cycles' mean rounded to a whole frame, and written in whole frames
// (largest remainder, each at least one); the displacements adjusted so that
// the loop closes, keeping every sign (below). Its start value is the mean
// (median) of the DOF's values at the boundaries of the regular cycles.
//
// Values at the joins: at a boundary next to a regular cycle every cyclic
// DOF is at the representative's start value; at a boundary between two
// written-out parts, at the capture's own value. The lead-in keeps the
// capture's first value, the tail ends at the capture's last. Each written
// part's displacements are adjusted to go from its start value to its end
// value. All values are in steps of 10^-decimals (the analyzer writes 3
// decimals), so that every join is exact. The kinetemes that meet at a join
// are the capture's own, so every join is legal.
//
// Adjusting displacements to a sum D, keeping signs: with rises P and
// falls −N (P, N ≥ 0), the rises are scaled by (1 + t) and the falls by
// (1 − t), t = (D − (P − N)) / (P + N), |t| at most 0.9 (past that the
// shrinking side keeps a tenth and the other takes the rest); each side's
// total is shared over its atoms in proportion to their sizes, in whole
// steps, each at least one. A part with rises only (or falls only) can
// reach only sums of its sign; there the lead-in's first value moves
// instead, the tail's last value stays where the atoms take it, and a
// written-out cycle that cannot join makes its DOF flat.
//
// The main action plays, in one layer: `lead_in`, then each run of K
// consecutive regular cycles, each lasting within `tempo` of the run's mean,
// as `cycle repeat K` (with `duration S` when the run's true length S differs
// from K × the representative's, so that every later part starts on its own
// frame), each differing cycle i as its own action `cycle_i` (numbered from
// 1), then `tail`; and it has the flat tracks. Expanded, it lasts exactly the
// action's duration. The parts are named lead_in, cycle, cycle_I and tail,
// prefixed with the main action's name and '_' when the main action has one
// of those names.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grammar/checked.hpp"

namespace hal::compose {

// How the representative cycle's atoms are made from the cycles with its
// word: each atom's mean duration and displacement (so each border lies at
// its mean time and value), or each one's median.
enum class Representative { mean, median };

struct CycleOptions {
    int decimals = 3;     // values in steps of 10^-decimals (the analyzer's TrackOptions::decimals)
    double align = 0.1;   // a border moves onto a boundary by at most this fraction of the mean cycle
    double travel = 0.25; // a DOF moving on by more than this fraction of its half-swing per cycle travels
    double tempo = 0.03;  // consecutive regular cycles lasting within this fraction of their mean make one run
    Representative representative = Representative::mean;
};

// Why a DOF is or is not cyclic.
enum class CycleDofKind {
    cyclic,
    constant,       // a constant track
    no_repeat,      // no word is the word of two cycles
    cannot_loop,    // W cannot follow itself, or cannot close keeping its signs
    travels,        // it moves on from cycle to cycle
    not_smaller,    // a candidate left flat: smaller so, or its word differs in a cycle not written out
    cannot_join,    // a written-out cycle cannot start and end where its neighbours need it
};

struct CycleDof {
    std::string dof;          // "joint.channel"
    CycleDofKind kind = CycleDofKind::no_repeat;
    std::string word;         // its most common cycle word W ("" for a constant)
    std::size_t matching = 0; // cycles with that word
    std::vector<std::string> words;  // each cycle's word (none for a constant)
};

struct CycleScript {
    checked::Script script;             // version 2: the main action first, then lead_in, cycle, cycle_I..., tail
    std::size_t cycles = 0;             // n
    std::vector<std::size_t> differing; // the cycles written out (0-based; their action is cycle_<i + 1>)
    std::size_t regular = 0;            // cycles played as the representative
    double cycle_frames = 0;            // the representative's length
    std::vector<CycleDof> dofs;         // every track, in the action's order
    std::size_t cyclic_dofs() const;
};

// The cycles script of `flat`'s first action. `boundaries`: frames from the
// action's start, increasing, each within [0, its duration]; at least 3 (two
// cycles). nullopt with `why` when there are fewer than two cycles, the
// boundaries are out of order or range, or no DOF is a candidate. Contract:
// `flat` is a checked flat script whose first action has at least one
// quantitative track and no qualitative one, its rate > 0.
std::optional<CycleScript> cycle_script(const checked::Script& flat, std::span<const double> boundaries,
                                        const CycleOptions& options, std::string& why);

}  // namespace hal::compose
