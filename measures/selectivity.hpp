// Selectivity (the paper's "Selectivity", Figs. 9-11): how different the
// descriptions of different actions, or of manners of one action, are
// (docs/reproducibility_selectivity.md).
//
// Qualitative: two descriptions of one DOF compared by word — equal or not,
// and the edit distance over kinetemes (Levenshtein: insertions, deletions
// and substitutions of one kineteme, each costing 1).
//
// Alignment of the atoms of two descriptions of one DOF: a longest common
// subsequence of their words (pairs of atoms with the same kineteme, in
// order); of all such, the one whose paired atoms are closest in phase — an
// atom's phase is its middle's time from the description's start over the
// description's duration, and the sum of |phase a − phase b| over the pairs
// is least; remaining ties are broken from the start: pair the two current
// atoms if that stays optimal, else pass over the first description's atom,
// else the second's. Equal words are aligned atom by atom (the only longest common
// subsequence is the whole word with itself). Atoms left out of the
// subsequence have no partner and are not compared.
//
// Quantitative: per aligned pair, the relative difference of durations
// (seconds) and of displacements: for magnitudes a and b,
//
//     d(a, b) = |a − b| / min(|a|, |b|) × 100 %   (that is max/min − 1)
//
// — symmetric, 0 for equal quantities, exactly 10% for one 1.1 times the
// other (the paper's text does not give its formula). Aligned atoms share
// a kineteme, so their displacements share a sign, and the analyzer makes
// every duration and displacement nonzero. The dissimilarity vector of two
// performances is the list of these over the aligned pairs of all DOFs
// compared, in DOF order, and its medians (the middle value, or the mean of
// the two middle values) are the paper's summary figures.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/checked.hpp"
#include "measures/gait_cycle.hpp"

namespace hal::measures {

std::size_t edit_distance(std::string_view a, std::string_view b);

struct AlignedPair {
    std::size_t a, b;  // atom indices
};
std::vector<AlignedPair> align(std::span<const checked::Atom> a, std::span<const checked::Atom> b);

// d(a, b) above, in %. Contract: a and b nonzero.
double relative_difference(double a, double b);

// The middle value of `values` (the mean of the two middle ones for an even
// count); NaN when empty.
double median(std::vector<double> values);

struct SegmentDissimilarity {
    std::string dof;
    std::size_t a, b;  // atom indices in each description
    Kineteme kineteme;
    double time = 0;          // % (durations in seconds)
    double displacement = 0;  // %
};

struct Dissimilarity {
    std::vector<SegmentDissimilarity> segments;  // the dissimilarity vector, DOF by DOF
    double median_time = 0, median_displacement = 0;  // %; NaN when no pair is aligned
    std::size_t unaligned = 0;                   // atoms of either description without a partner
};

// Over the DOFs named in `dofs` (every DOF of `a` when empty) that both
// performances describe.
Dissimilarity dissimilarity(const PerformanceDescription& a, const PerformanceDescription& b,
                            std::span<const std::string> dofs = {});

struct PairComparison {
    std::size_t a = 0, b = 0;             // performance indices, a < b
    std::vector<std::size_t> distance;    // edit distance per DOF of the table
    std::size_t equal_words = 0;          // DOFs whose words are equal
    Dissimilarity quantitative;
};

struct SelectivityTable {
    std::vector<std::string> performances;
    std::vector<std::string> dofs;
    std::vector<std::vector<std::string>> words;  // [performance][dof]; "" when absent or constant
    std::vector<std::vector<std::size_t>> atoms;  // [performance][dof]: the description's length
    std::vector<PairComparison> pairs;            // every pair, (0,1), (0,2), ..., (1,2), ...
};

// Compares every pair of `performances` over `dofs`. What a `hal measure
// selectivity` command prints, after gait_cycle.hpp's describe.
SelectivityTable selectivity_table(std::span<const PerformanceDescription> performances, std::span<const std::string> dofs);

// Markdown: the words per performance and DOF, then one line per pair
// (words equal, edit distances, aligned segments, the two medians).
std::string format_markdown(const SelectivityTable& table);

}  // namespace hal::measures
