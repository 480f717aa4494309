// The paper's normalized atom shapes (paper_synthesis.hpp derives them): an
// atom of kineteme k that starts at value s and moves D over T is
// x(τ) = s + D q(τ / T), q a quartic with q(0) = 0, q(1) = 1, fixed by k and
// by what its two borders impose. Its own library: the compiler builds
// curves from it, and the analyzer measures how far its words can follow a
// capture (segments.hpp, "Fidelity").
#pragma once

#include <array>

#include "grammar/kineteme.hpp"

namespace hal::compiler {

using Poly = std::array<double, 5>;  // Σ a_i u^i, u ∈ [0, 1]

// What a border imposes on the atom: x' = 0, x'' = 0, or both (rest: the
// border of a hold, H).
enum class Border { extremum, inflection, rest };

Border border_between(Kineteme from, Kineteme to);

// A missing neighbour (a track's end): the only one possible, or the
// extremum when there are two (before B or R, after G or Y).
Border start_border(Kineteme k);
Border end_border(Kineteme k);

// The normalized shape of an atom of kind k (not a hold) between the given
// borders, its free parameter kept `margin` inside its feasible interval.
// Contract: margin in (0, 0.5]; a B or R never ends at an extremum or at
// rest, a G or Y never starts at one (the transition rules).
Poly atom_shape(Kineteme k, Border start, Border end, double margin);

// The paper synthesis's default margin: the largest that leaves the
// extremum-inflection shapes at their minimum-jerk optimum
// (paper_synthesis.hpp, "Margin").
inline constexpr double paper_margin = 7.0 / 19;

// q(u) by Horner's rule.
inline double shape_value(const Poly& q, double u) { return (((q[4] * u + q[3]) * u + q[2]) * u + q[1]) * u + q[0]; }

}  // namespace hal::compiler
