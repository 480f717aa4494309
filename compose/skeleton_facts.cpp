#include "compose/skeleton_facts.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <vector>

#include "runtime/mirror.hpp"

namespace hal::compose {
namespace {

// E098 for 'pair' lines naming joints the skeleton lacks, or a joint twice.
bool pairs_valid(const runtime::Skeleton& skeleton, const checked::Script& script, Diagnostics& diagnostics) {
    bool ok = true;
    std::map<std::string, Span> paired;
    for (const checked::Pair& pair : script.pairs) {
        std::vector<std::pair<std::string, Span>> names{{pair.left, pair.left_span}};
        if (pair.right != pair.left) names.emplace_back(pair.right, pair.right_span);
        for (const auto& [name, span] : names) {
            if (skeleton.find(name) < 0) {
                diagnostics.error("E098", span,
                                  fmt::format("unknown joint '{}' in skeleton '{}'", name, script.skeleton));
                ok = false;
                continue;
            }
            auto [it, fresh] = paired.emplace(name, span);
            if (fresh) continue;
            diagnostics.error("E098", span, fmt::format("joint '{}' is paired twice", name))
                .notes.push_back({"first paired here", it->second});
            ok = false;
        }
    }
    return ok;
}

}  // namespace

std::optional<std::pair<int, std::size_t>> skeleton_dof(const runtime::Skeleton& skeleton,
                                                        const checked::Track& track) {
    int j = skeleton.find(track.joint);
    if (j < 0) return std::nullopt;
    std::optional<runtime::ChannelType> type = runtime::channel_from_bvh_name(track.channel);
    if (!type) type = runtime::channel_from_asf_name(track.channel);
    if (!type) return std::nullopt;
    const runtime::Joint& joint = skeleton.joints[static_cast<std::size_t>(j)];
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
        if (joint.channels[c] == *type) return std::pair{j, c};
    return std::nullopt;
}

SkeletonFacts skeleton_facts(const runtime::Skeleton* skeleton, const checked::Script* script, bool with_skeleton,
                             Diagnostics& diagnostics) {
    SkeletonFacts facts;
    if (!skeleton) {
        if (with_skeleton)
            facts.no_mirror = script && script->skeleton.empty()
                                  ? "the script declares no skeleton (a 'skeleton' line): mirroring needs one"
                                  : "the script's skeleton cannot be read";
        return facts;
    }
    auto shared = std::make_shared<runtime::Skeleton>(*skeleton);
    facts.rest = [shared](const checked::Track& track) -> std::optional<double> {
        auto dof = skeleton_dof(*shared, track);
        if (!dof) return std::nullopt;
        const runtime::Joint& joint = shared->joints[static_cast<std::size_t>(dof->first)];
        runtime::ChannelType type = joint.channels[dof->second];
        if (runtime::is_rotation(type)) return 0.0;
        return joint.offset[static_cast<int>(runtime::axis_of(type))];
    };
    if (script && !pairs_valid(*skeleton, *script, diagnostics)) {
        facts.no_mirror = "the script's 'pair' lines have problems";
        return facts;
    }
    std::vector<std::pair<std::string, std::string>> pairs;
    if (script)
        for (const checked::Pair& p : script->pairs) pairs.emplace_back(p.left, p.right);
    std::string error;
    std::optional<runtime::MirrorMap> map = runtime::mirror_map(*skeleton, pairs, error);
    if (!map) {
        facts.no_mirror = fmt::format("on skeleton '{}': {}", script ? script->skeleton : std::string(), error);
        return facts;
    }
    // The reflection is across the plane through the origin parallel to the
    // body's sagittal plane (no shift): mirroring twice is then exactly the
    // identity. Across the sagittal plane itself a mirrored root would be
    // moved sideways by 2·offset, a constant (docs/notation.md).
    auto rules = std::make_shared<runtime::MirrorMap>(std::move(*map));
    facts.mirror = [shared, rules](const checked::Track& track, std::string& why) -> std::optional<MirrorRule> {
        auto dof = skeleton_dof(*shared, track);
        if (!dof) {
            why = "it is not a channel of the skeleton";
            return std::nullopt;
        }
        const runtime::MirrorChannel& c = rules->channels[static_cast<std::size_t>(dof->first)][dof->second];
        const runtime::Joint& image = shared->joints[static_cast<std::size_t>(c.joint)];
        return MirrorRule{image.name, std::string(shared->channel_name(image.channels[c.channel])), c.sign, 0};
    };
    return facts;
}

}  // namespace hal::compose
