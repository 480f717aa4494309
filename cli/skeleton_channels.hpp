// The joints and channels of a skeleton file (BVH or ASF), for checking a
// script's tracks against the skeleton it declares.
#pragma once

#include <optional>
#include <string>

#include "grammar/skeleton_check.hpp"

namespace hal::cli {

// Reads `path`; on failure returns nullopt with `why` saying what is wrong.
std::optional<SkeletonChannels> load_skeleton_channels(const std::string& path, std::string& why);

}  // namespace hal::cli
