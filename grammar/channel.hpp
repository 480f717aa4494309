// What a channel name means without a skeleton: BVH names (Xrotation,
// Yposition, ...; any letter case) and ASF names (rx ry rz, tx ty tz, l).
#pragma once

#include <optional>
#include <string_view>

#include "grammar/checked.hpp"

namespace hal {

std::optional<checked::ChannelKind> channel_kind(std::string_view channel);

}  // namespace hal
