// Expansion: a checked program (program.hpp) -> the flat checked script the
// compiler takes. An action's value is a part (part.hpp): its played parts,
// each its action's value (or a transition's bridges, or a hold) with its
// modifiers applied left to right, sequenced per layer; the layers and its
// own tracks played at once. Durations become frames at the main script's
// rate. A flat action expands to itself, unchanged.
//
// Every problem is a diagnostic at the place it was written (docs/
// diagnostics.md, E070 and E079–E099): joins and loops at the later part or
// the modifier, with notes at the earlier part and the definition. An action
// with a problem has no value, and the actions that play it report nothing
// more about it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "compose/part.hpp"
#include "compose/program.hpp"
#include "diagnostics/diagnostic.hpp"
#include "grammar/checked.hpp"

namespace hal::compose {

// What composition needs to know about the skeleton.
struct SkeletonFacts {
    // The rest value of a DOF (nullptr, or nullopt: unknown; then a DOF's
    // first value stands for the time before it).
    RestValue rest;
    // The mirror image of a DOF; nullptr when there is no skeleton to mirror
    // on: then `mirror` is E098 with `no_mirror` as the reason, or, when that
    // is empty (the skeleton is not being used: hal check --no-skeleton), the
    // actions that mirror are not expanded and say nothing.
    MirrorRules mirror;
    std::string no_mirror;
};

// The most atoms an expansion may hold (E079 beyond).
inline constexpr std::size_t max_expanded_atoms = 50'000'000;

// The flat script of one action of the main script (`name`; empty: the
// first), or nullopt when it has problems (reported). The script's header is
// the main script's; its version is 2 when the result has holds or a stated
// duration, else 1.
std::optional<checked::Script> expand(const Program& program, std::string_view name, const SkeletonFacts& facts,
                                      Diagnostics& diagnostics);

// Resolves every name and expands every action of the main script, reporting
// every problem once (hal check).
void check_composition(const Program& program, const SkeletonFacts& facts, Diagnostics& diagnostics);

}  // namespace hal::compose
