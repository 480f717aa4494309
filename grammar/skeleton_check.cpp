#include "grammar/skeleton_check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "diagnostics/closest_name.hpp"
#include "grammar/channel.hpp"

namespace hal {
namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : " ") + n;
    return out;
}

}  // namespace

const ast::SkeletonLine* skeleton_line(const ast::Script& script) {
    for (const ast::Item& item : script.items)
        if (auto* s = std::get_if<ast::SkeletonLine>(&item)) return s;
    return nullptr;
}

void check_tracks_against(const ast::Script& script, const SourceFile& file, const SkeletonChannels& skeleton,
                          Diagnostics& diagnostics, const std::string& skeleton_name) {
    std::vector<std::string> joint_names;
    for (const auto& [name, channels] : skeleton) joint_names.push_back(name);
    const ast::SkeletonLine* declared = skeleton_line(script);
    std::string path = !skeleton_name.empty() ? skeleton_name : declared ? ast::unquote(declared->path) : std::string();
    for (const ast::Item& item : script.items) {
        auto* action = std::get_if<ast::Action>(&item);
        if (!action) continue;
        for (const ast::ActionItem& entry : action->items) {
            auto* track = std::get_if<ast::Track>(&entry);
            if (!track) continue;
            const ast::TrackName& name = track->head.name;
            std::string joint = name.joint.front() == '"' ? ast::unquote(name.joint) : std::string(name.joint);
            auto found = skeleton.find(joint);
            if (found == skeleton.end()) {
                Diagnostic& d = diagnostics.error("E034", file.span_of(name.joint),
                                                  fmt::format("unknown joint '{}' in skeleton '{}'", joint, path));
                if (auto guess = closest_name(joint, joint_names))
                    d.notes.push_back({fmt::format("did you mean '{}'?", *guess), std::nullopt});
                continue;
            }
            if (!channel_kind(name.channel)) continue;  // not a channel at all: the checker's E032 says so
            const std::vector<std::string>& channels = found->second;
            auto same = [&](const std::string& c) { return equals_ignoring_case(c, name.channel); };
            if (std::none_of(channels.begin(), channels.end(), same))
                diagnostics
                    .error("E035", file.span_of(name.channel),
                           fmt::format("joint '{}' has no channel '{}'", joint, name.channel))
                    .notes.push_back({channels.empty() ? fmt::format("'{}' has no channels in '{}'", joint, path)
                                                       : fmt::format("its channels: {}", joined(channels)),
                                      std::nullopt});
        }
    }
}

void skeleton_unusable(const ast::SkeletonLine& line, const SourceFile& file, const std::string& why,
                       Diagnostics& diagnostics) {
    diagnostics.error("E036", file.span_of(line.path),
                      fmt::format("cannot use skeleton '{}': {}", ast::unquote(line.path), why));
}

}  // namespace hal
