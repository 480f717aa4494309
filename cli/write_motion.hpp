// Writing motion for the commands: BVH (the writer's profile, by
// runtime::to_bvh_profile) or AMC, whole or not at all.
#pragma once

#include <string>

#include "cli/load_motion.hpp"
#include "runtime/clip.hpp"

namespace hal::cli {

// Writes `motion` to `path` in `format` (bvh or amc; amc needs an ASF
// skeleton). Problems go to standard error, naming `source` when the motion
// cannot be put in the BVH profile. An AMC's header names `asf`, the
// skeleton's file, as seen from the output's folder (path_reference), when it
// is given. Returns the exit status.
int write_motion(const std::string& path, Format format, const runtime::Motion& motion, const std::string& source,
                 const std::string& asf = {});
// The same, reporting to `problems` (naming `path`).
int write_motion(const std::string& path, Format format, const runtime::Motion& motion, const std::string& source,
                 const std::string& asf, Problems& problems);

}  // namespace hal::cli
