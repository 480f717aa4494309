#include "cli/skeleton_channels.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"

namespace hal::cli {

std::optional<runtime::Skeleton> load_skeleton(const std::string& path, std::string& why) {
    std::optional<Format> format = format_of(path);
    if (format != Format::bvh && format != Format::asf) {
        why = "a skeleton is a .bvh or .asf file";
        return std::nullopt;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        why = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
        return std::nullopt;
    }
    std::optional<std::string> text = read_file(path, why);
    if (!text) return std::nullopt;
    SourceFile file(path, std::move(*text));
    Diagnostics diagnostics;
    std::optional<runtime::Skeleton> skeleton;
    if (*format == Format::bvh) {
        if (auto motion = runtime::read_bvh(file, diagnostics)) skeleton = std::move(motion->skeleton);
    } else {
        skeleton = runtime::read_asf(file, diagnostics);
    }
    if (!skeleton) {
        why = fmt::format("it has {} problem{} (see 'hal info {}')", diagnostics.size(),
                          diagnostics.size() == 1 ? "" : "s", path);
        return std::nullopt;
    }
    return skeleton;
}

SkeletonChannels channels_of(const runtime::Skeleton& skeleton) {
    SkeletonChannels channels;
    for (const runtime::Joint& joint : skeleton.joints) {
        auto& names = channels[joint.name];
        for (runtime::ChannelType c : joint.channels) names.emplace_back(skeleton.channel_name(c));
    }
    return channels;
}

std::optional<SkeletonChannels> load_skeleton_channels(const std::string& path, std::string& why) {
    std::optional<runtime::Skeleton> skeleton = load_skeleton(path, why);
    if (!skeleton) return std::nullopt;
    return channels_of(*skeleton);
}

}  // namespace hal::cli
