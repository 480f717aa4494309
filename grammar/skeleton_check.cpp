#include "grammar/skeleton_check.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hal {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t up = row[j];
            bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The closest of `names` to `name`, if it is close enough to be a typo.
std::optional<std::string> closest(std::string_view name, const std::vector<std::string>& names) {
    std::optional<std::string> best;
    std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const std::string& candidate : names) {
        std::size_t d = edit_distance(name, candidate);
        if (d < best_distance) best = candidate, best_distance = d;
    }
    return best;
}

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
                          Diagnostics& diagnostics) {
    std::vector<std::string> joint_names;
    for (const auto& [name, channels] : skeleton) joint_names.push_back(name);
    const ast::SkeletonLine* declared = skeleton_line(script);
    std::string path = declared ? ast::unquote(declared->path) : std::string();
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
                if (auto guess = closest(joint, joint_names))
                    d.notes.push_back({fmt::format("did you mean '{}'?", *guess), std::nullopt});
                continue;
            }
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
