// Reproducibility (the paper's "Reproducibility", Fig. 8): per DOF, over a
// set of performers, the fraction whose final description of one gait
// cycle equals the most common one (docs/reproducibility_selectivity.md).
//
// A performer's description of a DOF is the word of its cycle cut
// (gait_cycle.hpp: the analyzer's atoms of the whole clip, from the DOF's
// own turn nearest the cycle's start to its turn one cycle later, the
// cycle running from one hip flexion maximum to the next). Only the word
// counts (the qualitative description; durations and displacements are
// selectivity's business).
//
// Phase. Every performer's cycle starts at the same event and each DOF at
// its own turn nearest it, so equal descriptions start at the same phase
// and are compared as they are cut (`Phase::as_cut`, the measure). `Phase::any_rotation` also reports how
// many agree up to a rotation (words compared by their first rotation in
// B < G < R < Y order, analyzer::cycle_unit over the whole word): the
// difference between the two is what the cycle's start leaves uncertain.
//
// The measure. With n performers having the DOF and c the largest number
// sharing one description, reproducibility = c / n, in (0, 1] when n > 0.
// Ties (two descriptions both shared by c): the fraction is the same; the
// word reported is the first in B < G < R < Y order (the empty word of a
// constant track first of all), so the result does not depend on the
// performers' order.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "measures/gait_cycle.hpp"

namespace hal::measures {

enum class Phase { as_cut, any_rotation };

struct DofReproducibility {
    std::string word;            // the most common description ("" : constant)
    std::size_t count = 0;       // performers sharing it
    std::size_t performers = 0;  // n
    double fraction = 0;         // count / n (0 when n = 0)
    std::size_t distinct = 0;    // different descriptions
    bool tie = false;            // another description is shared by `count` too
};

// The measure on descriptions given as words (one per performer).
DofReproducibility reproducibility(std::span<const std::string> words, Phase phase = Phase::as_cut);

struct ReproducibilityRow {
    std::string dof;
    DofReproducibility as_cut, any_rotation;
    std::vector<std::string> others;  // performers whose description differs from as_cut.word
    std::size_t partial = 0;          // performers whose cut holds an end atom of the clip
};

struct ReproducibilityTable {
    std::vector<std::string> performers;
    std::vector<ReproducibilityRow> rows;  // the DOFs of the first performer, in its order; the
                                           // performers lacking one are not counted in its n
};

ReproducibilityTable reproducibility_table(std::span<const PerformanceDescription> performances);

// What a `hal measure reproducibility` command prints: describes each
// motion (gait_cycle.hpp's describe) and builds the table. A performance
// that cannot be described is left out and its problem added to `problems`
// ("name: message"). Contract: every `motion` points to a motion.
struct NamedMotion {
    std::string name;
    const runtime::Motion* motion = nullptr;
};
ReproducibilityTable measure_reproducibility(std::span<const NamedMotion> motions, const DescribeOptions& options,
                                             std::vector<std::string>& problems);

// The table as markdown: one line per DOF (dof, most common word, count,
// fraction, the same up to rotation, and the performers that differ).
std::string format_markdown(const ReproducibilityTable& table);

}  // namespace hal::measures
