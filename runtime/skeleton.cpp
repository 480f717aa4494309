#include "runtime/skeleton.hpp"

#include <array>

#include "diagnostics/source_file.hpp"

namespace hal::runtime {
namespace {

constexpr std::array<std::string_view, 6> bvh_names = {"Xposition", "Yposition", "Zposition",
                                                       "Xrotation", "Yrotation", "Zrotation"};
constexpr std::array<std::string_view, 6> asf_names = {"tx", "ty", "tz", "rx", "ry", "rz"};

}  // namespace

std::string_view bvh_name(ChannelType t) { return bvh_names[static_cast<int>(t)]; }
std::string_view asf_name(ChannelType t) { return asf_names[static_cast<int>(t)]; }

std::optional<ChannelType> channel_from_bvh_name(std::string_view name) {
    for (int i = 0; i < 6; ++i)
        if (equals_ignoring_case(name, bvh_names[i])) return static_cast<ChannelType>(i);
    return std::nullopt;
}

std::optional<ChannelType> channel_from_asf_name(std::string_view name) {
    for (int i = 0; i < 6; ++i)
        if (equals_ignoring_case(name, asf_names[i])) return static_cast<ChannelType>(i);
    return std::nullopt;
}

int Skeleton::find(std::string_view name) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name) return static_cast<int>(i);
    return -1;
}

std::size_t Skeleton::channel_count() const {
    std::size_t n = 0;
    for (const Joint& j : joints) n += j.channels.size();
    return n;
}

std::vector<std::size_t> Skeleton::channel_offsets() const {
    std::vector<std::size_t> offsets;
    std::size_t n = 0;
    for (const Joint& j : joints) {
        offsets.push_back(n);
        n += j.channels.size();
    }
    return offsets;
}

}  // namespace hal::runtime
