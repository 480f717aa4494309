// A smoother synthesis than the paper's: one quartic per atom again, but all
// of a track's quartics chosen together, minimizing the track's total jerk
// Σ ∫ x'''² dt under the paper's border and sign conditions and continuity
// across the borders. The paper's per-atom fit (paper_synthesis.hpp) leaves
// the velocity jumping at inflections; this one keeps it continuous (C¹) and
// the acceleration too (C²) wherever quartics allow it, and says where not.
//
// Per atom (duration T, displacement D, start value s), with u = τ/T and
// x = s + D q(u), the unknowns are q's five coefficients a_0..a_4:
//   own equalities  q(0) = 0, q(1) = 1 (so the values are exact and continuous);
//                   q'(end) = 0 at an extremum border (G|R, Y|B),
//                   q''(end) = 0 at an inflection border (B|G, G|B, R|Y, Y|R),
//                   q'(end) = q''(end) = 0 at a hold's border (a rest end:
//                   G|H, Y|H, H|B, H|R);
//   couplings       across an inflection the velocity D/T q'(1) = D'/T' q'(0)
//                   (C¹; C² holds already: both accelerations are 0), across
//                   an extremum the acceleration D/T² q''(1) = D'/T'² q''(0)
//                   (C²; C¹ holds already: both velocities are 0); none
//                   across a hold's border (C² holds already: both sides
//                   are at rest);
//   sign conditions q' > 0 and σ q'' > 0 on the open interval (0, 1), σ = +1
//                   for B and R (speeding up), -1 for G and Y — that is, x'
//                   and x'' keep the kineteme's signs inside the atom;
//   objective       Σ D²/T⁵ ∫ q'''² du  (= Σ ∫ x'''² dt).
// A hold (H, displacement exactly 0) is not in the problem: its piece is the
// constant c = {s, 0, 0, 0, 0}, and since nothing couples across its borders
// it splits the track into independent stretches (each solved as if the
// track started or ended with that hold). Its neighbours are the paper's
// rest rows (paper_synthesis.hpp): a B or R starts from rest after it, a G or
// Y comes to rest before it.
// A track's ends have no neighbour. By default they get the paper fit's
// (paper_synthesis.hpp): the only neighbour possible, or the extremum where
// there are two — a track starts from rest before a first B or R and comes
// to rest after a last G or Y, and has an inflection at its other ends. With
// free_ends, no condition at all (natural ends, as a natural spline's): less
// jerk and fewer relaxations, but the minimum-jerk end atom is then nearly
// straight (its speed changes by little more than the margin allows), and
// the curves lie further from the captures they were analysed from (mean
// error over the CMU corpus's rotation DOFs 1.20° against 1.17°; the paper
// fit: 1.16°). A hold at a track end needs nothing there, in either case.
//
// Signs on the whole interval. Where a border forces q' or q'' to 0, divide
// that zero out: Q = σ q''/u (inflection at the start), q'/(1-u) (extremum at
// the end), and so on; at a rest end q' has a double root (q' = q'' = 0
// there), so it is divided twice: q'/u² and σ q''/u after a hold, q'/(1-u)²
// and σ q''/(1-u) before one. Q is a polynomial of degree ≤ 3, linear in the
// a_i, and Q ≥ margin on [0, 1] means the sign holds strictly inside, the
// forced zeros have exactly those multiplicities (simple, or double for q'
// at a rest end), and at the other borders the value keeps its sign. The
// condition is imposed on Q's Bernstein coefficients at degree
// sign_points - 1: they are linear in the a_i, they sit at the control points
// u = i / (sign_points - 1), and Q lies in their convex hull, so
// "every control coefficient ≥ margin" implies Q ≥ margin on all of [0, 1]
// with no sampling gap (a sufficient condition, slightly conservative; more
// points make it tighter). A final exact check (Q's minimum on [0, 1] from
// its critical points) guards against rounding.
//
// Margin. In normalized units: 1 is the atom's mean velocity |D|/T for Q of
// q', and |D|/T² for Q of q''. Any margin > 0 makes the signs strict; a
// larger one keeps them clear of rounding and visible in sampled curves, but
// it shrinks the feasible set and it is where the minimum-jerk fit puts atoms
// whose optimum is the straight line (the infimum of a B between two Gs). At
// most 0.5: then a fixed quartic of every kind still fits (the fallback).
// Default 0.1: on the CMU corpus's analysed tracks, margins from 0.01 to 0.3
// move the share of couplings given up only from 21% to 25% (inflections)
// and 14% to 19% (extrema), and the distance to the captures by < 0.01°.
//
// Solving. The own equalities are eliminated per atom (a = a_p + N z, N an
// orthonormal null-space basis: 1 column, or 2 at a free end and 3 for a
// lone atom with free ends; next to a hold 1 with a free end at the other
// side, else none at all: five equalities leave the unique rest quartic,
// 2u³ - u⁴ from rest to an inflection, 2u - 2u³ + u⁴ from an inflection to
// rest, which meets its signs at every margin allowed: q'/u² ≥ 2,
// σq''/(u(1-u)) = 12); what is left is a strictly convex QP in the z's,
// solved by the dual active-set method of active_set_qp.hpp. Its Hessian is
// block diagonal, D²/T⁵ · 2NᵀGN with G the closed-form jerk Gram matrix
// (∫(6a₃ + 24a₄u)² = 36a₃² + 144a₃a₄ + 192a₄²), plus 1e-8 of the acceleration
// Gram matrix so that a lone atom with free ends, whose zero-jerk parabolas
// form a family, has one answer: the least acceleration. Everything about an atom but T and
// D depends only on whether it speeds up and on its two ends (free,
// extremum, inflection or rest): 2 × 4 × 4 = 32 slots, of which 16 are
// possible ends (an atom that speeds up never ends at an extremum or at
// rest, one that slows down never starts at one), built once per thread and
// options.
//
// Infeasibility, and the relaxation order. Quartics are tight: an atom
// between an extremum and an inflection can only reach its inflection with a
// velocity in [4/3, 2) × its mean velocity, so two such neighbours (the B and
// G of Y B G R) whose mean velocities differ by more than 3/2 cannot share
// one; one between two inflections has v₀ + v₁ = 2|D|/T, whatever the
// quartic; one between a rest end and an inflection reaches its inflection
// at exactly 2 × its mean velocity, so H B G H is C¹ at its inflection only
// when the two mean velocities agree, and otherwise gives that coupling up
// (a note on the G: an inflection border, never a hold's). With C²
// everywhere a whole track has only 1 degree of freedom left (5 per atom,
// minus 2 values, 2 border zeros and 1 coupling per border; 3 with free
// ends). A rest end takes one more than a track end's condition: a stretch
// from a hold to a track end has 0 left (1 with a free end), and one
// between two holds -1, so there every coupling can be kept only by
// coincidence (H B G H with equal mean velocities), and in general the
// relaxation below gives one up. At each border but a hold's exactly one
// continuity is not automatic (C¹ at an inflection, C² at an extremum), so
// relaxing a border
// means giving up that one coupling; the values, the border zeros and the
// signs are never relaxed (every atom alone is feasible: fallback_shape
// below meets its conditions with margin 0.5), and a hold's border has
// nothing to relax.
//   1. all C¹ couplings (inflections) first, greedily in time order: along
//      each stretch of atoms, the couplings are kept up to the first one
//      that leaves no solution; that one is dropped, and the walk starts
//      again after it;
//   2. then (continuity 2) the C² couplings (extrema), the same way, on top
//      of the C¹ couplings kept: C² is given up before C¹, and never makes
//      a C¹ coupling go.
// Each dropped coupling pushes a SynthesisNote on the later atom of its
// border, ending "(C1 relaxed)" or "(C2 relaxed)". Feasibility is decided
// exactly without solving: every inner atom has one free parameter (or none,
// next to a hold) and a coupling ties two neighbours linearly, so the values
// a coupling may take, given all the atoms before it, form an interval
// carried along the chain (at a track end, the atom's polygon of allowed z;
// between two atoms with nothing free, the coupling holds when their sides
// agree to 1e-12 of the larger mean velocity, and is given up otherwise).
// Then every block of coupled atoms is solved once; its cost grows as the
// cube of its length (0.1 ms for 50 fully coupled atoms).
//
// Numbers: nothing returned is NaN or infinite. Atoms whose coefficients
// D/T^i leave the double range get the paper's straight line (or constant)
// with a note, and are coupled to nothing; an atom whose solution fails the
// final check (rounding) gets a fixed quartic of its kind, with a note.
#pragma once

#include <array>
#include <vector>

#include "compiler/track_curve.hpp"
#include "grammar/checked.hpp"

namespace hal::compiler {

struct SmoothOptions {
    // 2: C² where quartics allow it, else C¹; 1: C¹ (the acceleration may
    // jump at extrema); 0: no coupling, every atom alone — the per-atom
    // minimum-jerk fit under the same conditions (a reference).
    int continuity = 2;
    // Bernstein control points per sign condition and atom, in [4, 64].
    int sign_points = 8;
    // Least value of the divided velocity and acceleration (see above), in (0, 0.5].
    double margin = 0.1;
    // The track's ends: the paper's imagined neighbour (false) or no condition.
    bool free_ends = false;
};

// The smooth curve of a quantitative track at `rate` frames per second: piece
// k starts at (frames of atoms before k) / rate, lasts frames_k / rate, starts
// at initial + displacements before k and ends at that plus its own. A
// constant track gives no pieces and `constant = initial`.
// Contract: as paper_curve's — rate finite and > 0; a constant track, or a
// quantitative one with at least one atom as the checker produces them
// (frames finite and > 0, displacements finite, non-zero and of the
// kineteme's velocity sign, a hold's exactly 0, every transition allowed by
// classify (grammar/kineteme.hpp; a lone H, or H first or last, included),
// a finite initial value); options in range. Otherwise throws
// std::invalid_argument, naming the atom.
// Notes (when given) receive every coupling given up and every fallback, by
// atom: the note of a border is on the atom after it.
TrackCurve smooth_curve(const checked::Track& track, double rate, const SmoothOptions& options = {},
                        std::vector<SynthesisNote>* notes = nullptr);

// Σ ∫ x'''² dt over the pieces (exact for quartics).
double total_jerk(const TrackCurve& curve);

// What a border imposes on the end of an atom next to it: nothing (a free
// track end), q' = 0 (extremum), q'' = 0 (inflection), or both (rest: the
// border of a hold).
enum class AtomEnd { free, extremum, inflection, rest };

// The fallback: a fixed normalized quartic (q(0) = 0, q(1) = 1, the border
// zeros, and both divided sign quantities with Bernstein coefficients, hence
// values, ≥ 0.5 on [0, 1]) for an atom of
// kind k between the given ends; from rest 2u³ - u⁴ (to an inflection) or
// u³ (to a free end), and to rest their reflections. Contract: k not a hold,
// ends possible for k (a B or R never ends at an extremum or at rest, a G or
// Y never starts at one).
std::array<double, 5> fallback_shape(Kineteme k, AtomEnd start, AtomEnd end);

}  // namespace hal::compiler
