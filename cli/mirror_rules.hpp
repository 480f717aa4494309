// What composition needs from the script's skeleton (compose::SkeletonFacts):
// each DOF's rest value, and its mirror image from the skeleton's geometry
// (runtime/mirror.hpp) with the script's 'pair' lines overriding pairing by
// name. A thin caller of compose/skeleton_facts.hpp, where the rules live
// (so that tests and benchmarks use the same ones).
#pragma once

#include "compose/expand.hpp"
#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/checked.hpp"
#include "runtime/skeleton.hpp"

namespace hal::cli {

// `skeleton`: the script's, or nullptr (none declared, unreadable, or not
// read: `with_skeleton` false). Problems with the script's 'pair' lines go to
// `diagnostics` (E098, at the pair).
compose::SkeletonFacts skeleton_facts(const runtime::Skeleton* skeleton, const checked::Script* script,
                                      const SourceFile* file, bool with_skeleton, Diagnostics& diagnostics);

}  // namespace hal::cli
