#include "cli/mirror_rules.hpp"

#include "compose/skeleton_facts.hpp"

namespace hal::cli {

compose::SkeletonFacts skeleton_facts(const runtime::Skeleton* skeleton, const checked::Script* script,
                                      const SourceFile* file, bool with_skeleton, Diagnostics& diagnostics) {
    (void)file;
    return compose::skeleton_facts(skeleton, script, with_skeleton, diagnostics);
}

}  // namespace hal::cli
