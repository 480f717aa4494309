#include "grammar/channel.hpp"

#include "diagnostics/source_file.hpp"

namespace hal {

std::optional<checked::ChannelKind> channel_kind(std::string_view c) {
    using checked::ChannelKind;
    if (c == "rx" || c == "ry" || c == "rz") return ChannelKind::rotation;
    if (c == "tx" || c == "ty" || c == "tz" || c == "l") return ChannelKind::translation;
    if (c.size() == 9 && std::string_view("XYZxyz").find(c[0]) != std::string_view::npos) {
        if (equals_ignoring_case(c.substr(1), "rotation")) return ChannelKind::rotation;
        if (equals_ignoring_case(c.substr(1), "position")) return ChannelKind::translation;
    }
    return std::nullopt;
}

}  // namespace hal
