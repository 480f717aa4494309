// What composition needs from the script's skeleton (SkeletonFacts,
// expand.hpp): each DOF's rest value, and its mirror image from the
// skeleton's geometry (runtime/mirror.hpp) with the script's 'pair' lines
// overriding pairing by name. The one bridge between the runtime's skeletons
// and the composition stage (which reads no files): hal check, compile and
// expand (cli/mirror_rules.hpp), the tests and the benchmarks all use it.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "compose/expand.hpp"
#include "diagnostics/diagnostic.hpp"
#include "grammar/checked.hpp"
#include "runtime/skeleton.hpp"

namespace hal::compose {

// `skeleton`: the script's, or nullptr (none declared, unreadable, or not
// read: `with_skeleton` false). Problems with the script's 'pair' lines go to
// `diagnostics` (E098, at the pair). The mirror reflects across the plane
// through the origin parallel to the body's sagittal plane: each channel's
// sign from the skeleton's geometry and no shift, so that mirroring twice is
// exactly the identity.
SkeletonFacts skeleton_facts(const runtime::Skeleton* skeleton, const checked::Script* script, bool with_skeleton,
                             Diagnostics& diagnostics);

// The joint and the index in its `channels` that a track drives, when the
// skeleton has them (a BVH or an ASF channel name, any case).
std::optional<std::pair<int, std::size_t>> skeleton_dof(const runtime::Skeleton& skeleton, const checked::Track& track);

}  // namespace hal::compose
