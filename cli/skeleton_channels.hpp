// The skeleton a script declares: read whole (for composition's rest values
// and mirror images), or as its joints and channels (for checking a script's
// tracks against it).
#pragma once

#include <optional>
#include <string>

#include "grammar/skeleton_check.hpp"
#include "runtime/skeleton.hpp"

namespace hal::cli {

// Reads a skeleton file (BVH or ASF); on failure returns nullopt with `why`
// saying what is wrong.
std::optional<runtime::Skeleton> load_skeleton(const std::string& path, std::string& why);

// A skeleton's joints and their channels, in its own naming.
SkeletonChannels channels_of(const runtime::Skeleton& skeleton);

// Reads `path`; on failure returns nullopt with `why` saying what is wrong.
std::optional<SkeletonChannels> load_skeleton_channels(const std::string& path, std::string& why);

}  // namespace hal::cli
