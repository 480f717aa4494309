#include "grammar/channel.hpp"

#include <cctype>

namespace hal {
namespace {

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

}  // namespace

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
