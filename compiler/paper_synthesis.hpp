// The paper's synthesis ("Reconstructivity", Table 1): one quartic per atom,
// fitted to that atom alone from its duration, displacement and the kinds of
// its two neighbours.
//
// Per atom, x(τ) = Σ c_i τ^i on [0, T] (T = frames / rate) must meet
//   x(0) = start value, x(T) = start value + displacement,
//   at each border: x' = 0 where the velocity sign changes (an extremum, G|R
//   and Y|B), x'' = 0 where the acceleration sign changes (an inflection,
//   B|G, G|B, R|Y, Y|R), both x' = 0 and x'' = 0 at the border of a hold
//   (rest: G|H, Y|H, H|B, H|R),
// and keep the kineteme's velocity and acceleration signs on the open
// interval (0, T), with the non-zero border derivatives of that sign too.
// A hold (H, displacement exactly 0) is its value, constant: c = {s, 0, 0, 0, 0}.
// Table 1 (its OCR is damaged; this is what the mathematics gives), with the
// four rows next to a hold (notation 2) below the line:
//
//   prev cur next | start x'  x''  | end x'  x''  | interior x'  x''
//    Y    B   G   |       0    +   |       +    0 |           +    +
//    G    B   G   |       +    0   |       +    0 |           +    +
//    B    G   R   |       +    0   |       0    - |           +    -
//    B    G   B   |       +    0   |       +    0 |           +    -
//    G    R   Y   |       0    -   |       -    0 |           -    -
//    Y    R   Y   |       -    0   |       -    0 |           -    -
//    R    Y   B   |       -    0   |       0    + |           -    +
//    R    Y   R   |       -    0   |       -    0 |           -    +
//   ------------------------------------------------------------------
//    H    B   G   |       0    0   |       +    0 |           +    +
//    B    G   H   |       +    0   |       0    0 |           +    -
//    H    R   Y   |       0    0   |       -    0 |           -    -
//    R    Y   H   |       -    0   |       0    0 |           -    +
//
// A track end has no neighbour there; the missing border gets a condition
// from the atom's own kind. A B is always followed by a G and an R by a Y, a
// G always preceded by a B and a Y by an R: a last B or R, or a first G or Y,
// gets that border's inflection. Where two neighbours are possible (before a
// first B or R, after a last G or Y) it is the extremum: the track starts
// from rest or comes to rest (for a cyclic word such as B G R Y that is the
// wrap-around border). So every atom, first, last or alone, is one of the
// eight rows above the line: four equalities, one free parameter; or, next
// to a hold (a hold comes after a G or Y and before a B or R, never the
// other way round, grammar/kineteme.hpp), one of the four below it: five
// equalities, nothing free. A hold at a track end needs nothing there.
//
// Normalized form. With u = τ/T and x = s + D p(u), the conditions on p are
// p(0) = 0, p(1) = 1, p' > 0, and p'' of sign σ = (velocity sign ×
// acceleration sign): convex for B and R, concave for G and Y; the border
// zeros are the same. Jerk is ∫ x'''² dτ = D²/T⁵ ∫ p'''² du. So the problem,
// its feasible set and its optimum do not depend on T or D at all. The
// concave rows are the convex ones reflected (p(u) = 1 - q(1 - u)), which
// leaves three problems, all with p(0) = 0, p(1) = 1, p''(1) = 0, convex:
//
//   extremum-inflection (Y B G, B G R, G R Y, R Y B): p'(0) = 0 and
//     p'' = (1 - u)(α + (12 - 4α) u). Feasible exactly for α ∈ (0, 4]
//     (α = p''(0) > 0; α + β ≥ 0 keeps p'' > 0 inside); p' > 0 follows.
//     ∫ p'''² = 48 - 32α + 19α²/3, least at α = 48/19 ≈ 2.53, inside.
//   inflection-inflection (G B G, B G B, Y R Y, R Y R): p''(0) = 0 and
//     p'' = c u(1 - u), p' = 1 - c/12 + c(u²/2 - u³/3). Feasible exactly for
//     c ∈ (0, 12) (c > 0: convex; c < 12: p'(0) > 0). ∫ p'''² = c²/3, whose
//     infimum is the straight line c = 0, the open edge: not a B at all.
//   rest-inflection (H B G, H R Y, and reflected B G H, R Y H): p'(0) = 0 and
//     p''(0) = 0 too, so p = 2u³ - u⁴, unique: p' = 2u²(3 - 2u) > 0 and
//     p'' = 12u(1 - u) > 0 inside; ∫ p'''² = 48. Reflected: p = 2u - 2u³ + u⁴.
//
// Infeasibility cannot happen: both intervals are non-empty, the
// rest-inflection shape meets its signs, and being scale-free they hold for
// every positive T and every displacement of the right sign (a B between
// two Gs with a displacement tiny against its duration is the same problem
// as any other G B G). No sign condition is ever relaxed. The only
// relaxation is numerical (below).
//
// Margin (it has nothing to choose in the rest-inflection rows). Jerk
// minimization pushes the inflection-inflection atoms to the
// straight line, an open edge. So the parameter is kept at least `margin` ×
// (its interval's width) inside each edge, and minimizes jerk there. The
// default, 7/19 ≈ 0.368, is the largest margin that leaves the
// extremum-inflection rows at their true optimum (4 - 4·7/19 = 48/19): the
// margin acts only where jerk minimization runs off the feasible set, and as
// far in as it can without costing the other rows anything. There c = 12·m:
// the velocity goes from 1 - m = 12/19 to 1 + m = 26/19 of the atom's mean
// velocity D/T, and ∫ p'''² = 48 m² ≈ 6.51 instead of the infimum 0 (an
// extremum-inflection atom costs 7.58 at its optimum). Smaller margins give
// straighter atoms (0.1: velocity ±10%, jerk 0.48); the largest, 0.5, takes
// every interval's middle (jerk 12, and 9.33 in the extremum-inflection rows,
// +23%). Round trip: the analyzer cancels acceleration runs that change the
// speed by less than 60% of the DOF's peak speed (docs/analyzer.md); such a
// bump's swing is 2m/(1+m), 54% at 7/19, so compile -> analyze loses the B of
// a G B G unless the margin is near 0.5 (measured through the analyzer's
// default filter and segmentation, on 452 random equal-speed G B G B ...
// words of 3 to 10 atoms of 30-120 frames at 120 fps: 0.5 recovered all,
// 0.45 294, 7/19 4). Compile with margin 0.5 where that round trip matters.
//
// Continuity. Values are continuous at every border (both pieces hit the
// running sum). At a hold's borders (G|H, Y|H, H|B, H|R) the velocity and
// the acceleration are 0 on both sides: C², always. At extremum borders
// (G|R, Y|B) the velocity is 0 on both sides: C¹; the acceleration keeps
// its sign but generally jumps. At
// inflection borders the acceleration is 0 on both sides, but the velocity
// generally jumps (the paper's known weakness): the left atom ends at
// k₁·D₁/T₁, the right starts at k₂·D₂/T₂, with k = 1 ± margin
// (inflection-inflection), 2 - α/6 = 30/19 at the default margin
// (extremum-inflection) or 2 (rest-inflection). Equal mean velocities and
// equal k make it continuous (G B G B ... of equal speed is C¹, and so is
// H B G H with D_B/T_B = D_G/T_G).
//
// Numbers. c_i = D a_i / T^i; for extreme durations (e.g. 1e-80 s with a
// displacement of 1e9) these leave the double range. Then the piece is the
// straight line from start to end value (border and acceleration conditions
// relaxed), or, when even D/T is out of range, the constant start value (the
// value jumps to the end value at the border); each pushes a SynthesisNote.
// A hold's piece is never out of range. Nothing returned is NaN or infinite.
#pragma once

#include <vector>

#include "compiler/atom_shape.hpp"
#include "compiler/track_curve.hpp"
#include "grammar/checked.hpp"

namespace hal::compiler {

struct PaperOptions {
    // How far inside its feasible interval the free parameter stays, as a
    // fraction of the interval's width, in (0, 0.5]. See above for the choice.
    double margin = paper_margin;
};

// The paper's curve of a quantitative track at `rate` frames per second:
// piece k starts at (frames of atoms before k) / rate, lasts frames_k / rate,
// starts at initial + displacements before k and ends at that plus its own.
// A constant track gives a curve with no pieces and `constant = initial`.
// Contract: rate finite and > 0; the track quantitative with at least one
// atom (or constant), as the checker produces it: frames finite and > 0,
// displacements finite, non-zero and of the kineteme's velocity sign (a
// hold's exactly 0), every transition allowed (classify, grammar/kineteme.hpp;
// a track may be a lone H, start or end with one), the initial value
// finite; every duration in seconds and every value a finite, normal
// double. Otherwise, and for a margin
// outside (0, 0.5], throws std::invalid_argument naming the atom. Notes (when
// given) receive what was relaxed, atom by atom: nothing, except for
// durations and displacements whose coefficients leave the double range.
TrackCurve paper_curve(const checked::Track& track, double rate, const PaperOptions& options = {},
                       std::vector<SynthesisNote>* notes = nullptr);

}  // namespace hal::compiler
