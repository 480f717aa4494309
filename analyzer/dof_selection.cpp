// The `--dof` selection: groups, joints, JOINT.CHANNEL items.
//
// Which joints are the legs is decided by topology and bone lengths, never by
// names, and never by the rest pose's orientation: CMU and HDM05 ASF rest in a
// T-pose whose arm span (30.4 units for cmu-amc/16) exceeds the height (27.8),
// so "the axis of largest extent" is not the vertical there, and Bandai BVH
// rest poses lie along X with the left leg along +X, beside the spine, and the
// right one along -X. The rule:
//
//   pelvis     = the first joint from the root that does not have exactly one
//                child (a placeholder root such as Bandai's joint_Root, whose
//                only child Hips carries the motion, is walked through);
//   upper body = the pelvis's child subtree with the most joints (spine, neck,
//                head, arms, hands; the first one on a tie);
//   legs       = every other child subtree of the pelvis that reaches, along
//                its bones from the pelvis (offset and end-site lengths),
//                farther than 25% of runtime::skeleton_height — a leg is about
//                half of it, so short stubs (props, markers) are not legs;
//   lower-body = the joints from the root down to the pelvis, and the legs;
//   upper-body = every other joint.
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "analyzer/curves.hpp"
#include "diagnostics/closest_name.hpp"
#include "runtime/body_axes.hpp"
#include "runtime/forward_kinematics.hpp"
#include "runtime/mirror.hpp"

namespace hal::analyzer {
namespace {

constexpr std::array<DofGroup, 5> groups = {{
    {"all", "every degree of freedom"},
    {"rotations", "the rotation channels only"},
    {"lower-body", "the root, the pelvis and the legs (decided from the skeleton's shape, not its names)"},
    {"upper-body", "every joint not in lower-body: spine, neck, head, arms"},
    {"hip-flexion", "the left hip's flexion, one DOF (from the shape: CMU lfemur.rx, daz BVH lThigh.Xrotation)"},
}};

using Children = std::vector<std::vector<int>>;

Children children_of(const runtime::Skeleton& skeleton) {
    Children children(skeleton.joints.size());
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
        if (int p = skeleton.joints[j].parent; p >= 0) children[p].push_back(static_cast<int>(j));
    return children;
}

std::size_t subtree_size(const Children& children, int j) {
    std::size_t n = 1;
    for (int c : children[j]) n += subtree_size(children, c);
    return n;
}

// The longest bone path from joint j's parent through j to a tip of its subtree.
double reach(const runtime::Skeleton& skeleton, const Children& children, int j) {
    const runtime::Joint& joint = skeleton.joints[j];
    double beyond = joint.end_site ? joint.end_site->norm() : 0.0;
    for (int c : children[j]) beyond = std::max(beyond, reach(skeleton, children, c));
    return joint.offset.norm() + beyond;
}

void mark_subtree(const Children& children, int j, std::vector<bool>& marked) {
    marked[j] = true;
    for (int c : children[j]) mark_subtree(children, c, marked);
}

// The pelvis and the first joint of each leg (the rule at the top of the file).
struct Legs {
    int pelvis = -1;
    std::vector<int> roots;
};

Legs legs(const runtime::Skeleton& skeleton, const Children& children) {
    Legs out;
    if (skeleton.joints.empty()) return out;
    int pelvis = 0;
    while (children[pelvis].size() == 1) pelvis = children[pelvis].front();
    out.pelvis = pelvis;
    const std::vector<int>& parts = children[pelvis];
    if (parts.empty()) return out;
    auto upper = std::max_element(parts.begin(), parts.end(), [&](int a, int b) {
        return subtree_size(children, a) < subtree_size(children, b);
    });
    double leg_reach = 0.25 * runtime::skeleton_height(skeleton);
    for (auto part = parts.begin(); part != parts.end(); ++part)
        if (part != upper && reach(skeleton, children, *part) > leg_reach) out.roots.push_back(*part);
    return out;
}

// Per joint: whether it is in the lower body (the rule at the top of the file).
std::vector<bool> lower_body(const runtime::Skeleton& skeleton) {
    std::vector<bool> lower(skeleton.joints.size(), false);
    if (skeleton.joints.empty()) return lower;
    Children children = children_of(skeleton);
    const Legs found = legs(skeleton, children);
    for (int j = found.pelvis; j >= 0; j = skeleton.joints[j].parent) lower[j] = true;  // the root down to the pelvis
    for (int root : found.roots) mark_subtree(children, root, lower);
    return lower;
}

}  // namespace

std::vector<LegJoints> leg_joints(const runtime::Skeleton& skeleton) {
    const Children children = children_of(skeleton);
    std::vector<LegJoints> out;
    for (int root : legs(skeleton, children).roots) {
        std::vector<int> chain{root};  // down the child that reaches farthest
        while (!children[chain.back()].empty()) {
            const std::vector<int>& next = children[chain.back()];
            chain.push_back(*std::max_element(next.begin(), next.end(), [&](int a, int b) {
                return reach(skeleton, children, a) < reach(skeleton, children, b);
            }));
        }
        auto bone = [&](std::size_t i) {  // the bone from chain[i] to the next joint (or its end site)
            if (i + 1 < chain.size()) return skeleton.joints[chain[i + 1]].offset.norm();
            const auto& tip = skeleton.joints[chain[i]].end_site;
            return tip ? tip->norm() : 0.0;
        };
        // thigh and shin: the two consecutive bones longest together, with a joint below them
        std::size_t best = chain.size();
        for (std::size_t i = 0; i + 2 < chain.size(); ++i)
            if (best == chain.size() || bone(i) + bone(i + 1) > bone(best) + bone(best + 1)) best = i;
        if (best < chain.size()) out.push_back({chain[best], chain[best + 1], chain[best + 2]});
    }
    return out;
}

std::string hip_flexion_dof(const runtime::Skeleton& skeleton, std::string& error) {
    error.clear();
    const std::vector<LegJoints> legs = leg_joints(skeleton);
    if (legs.empty()) {
        error = "no legs found from the skeleton's shape";
        return "";
    }
    const runtime::Pose rest = runtime::rest_pose(skeleton);
    auto at = [&](const LegJoints& leg) { return rest.joints[static_cast<std::size_t>(leg.hip)]; };
    const std::optional<runtime::BodyAxes> body = runtime::body_axes(skeleton);
    const LegJoints* leg = &legs.front();
    Eigen::Vector3d lateral;
    if (body) {
        lateral = body->left;
        for (const LegJoints& l : legs)
            if (body->left.dot(at(l)) > body->left.dot(at(*leg))) leg = &l;
    } else if (legs.size() >= 2 && (at(legs[0]) - at(legs[1])).norm() > 0) {
        lateral = (at(legs[0]) - at(legs[1])).normalized();
    } else {
        error = "the body's left-right axis is not found from the skeleton";
        return "";
    }
    const runtime::Joint& hip = skeleton.joints[static_cast<std::size_t>(leg->hip)];
    std::optional<runtime::ChannelType> best;
    double best_alignment = -1;
    for (runtime::ChannelType type : hip.channels) {
        if (!runtime::is_rotation(type)) continue;
        const Eigen::Vector3d axis = hip.pre * Eigen::Vector3d::Unit(static_cast<int>(runtime::axis_of(type)));
        const double alignment = std::abs(axis.dot(lateral));  // at the rest pose a joint's frame is pre's
        if (alignment > best_alignment) best = type, best_alignment = alignment;
    }
    if (!best) {
        error = fmt::format("hip '{}' has no rotation channel", hip.name);
        return "";
    }
    return fmt::format("{}.{}", hip.name, skeleton.channel_name(*best));
}

namespace {

std::string_view trimmed(std::string_view s) {
    auto blank = [](char c) { return c == ' ' || c == '\t'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

std::string unknown_joint(const runtime::Skeleton& skeleton, std::string_view name, bool with_groups) {
    std::vector<std::string> candidates;
    for (const runtime::Joint& j : skeleton.joints) candidates.push_back(j.name);
    if (with_groups)
        for (const DofGroup& g : groups) candidates.emplace_back(g.name);
    if (auto guess = closest_name(name, candidates))
        return fmt::format("unknown joint '{}' (did you mean '{}'?)", name, *guess);
    return fmt::format("unknown joint '{}'", name);
}

// What the items of one selection mark.
struct Selection {
    const runtime::Skeleton& skeleton;
    std::vector<Dof> dofs;      // all_dofs: dofs[i].column == i
    std::vector<int> joint_of;  // per column, the joint's index
    std::vector<bool> chosen;   // per column
};

// Marks the DOFs one item selects; false and `error` when it names none.
bool select_item(Selection& s, std::string_view item, std::string& error) {
    auto choose = [&](auto&& wanted) {
        for (const Dof& d : s.dofs)
            if (wanted(d)) s.chosen[d.column] = true;
        return true;
    };
    auto of_joint = [&](int j) { return [&s, j](const Dof& d) { return s.joint_of[d.column] == j; }; };
    if (item == "all") return choose([](const Dof&) { return true; });
    if (item == "rotations") return choose([](const Dof& d) { return d.kind == checked::ChannelKind::rotation; });
    if (item == "hip-flexion") {
        std::string dof = hip_flexion_dof(s.skeleton, error);
        if (dof.empty()) error = "hip-flexion: " + error;
        return !dof.empty() && select_item(s, dof, error);
    }
    if (item == "lower-body" || item == "upper-body") {
        std::vector<bool> lower = lower_body(s.skeleton);
        bool want = item == "lower-body";
        return choose([&](const Dof& d) { return lower[s.joint_of[d.column]] == want; });
    }
    std::string_view joint_name = item, channel_name;
    bool with_channel = false;
    int j = s.skeleton.find(item);
    std::size_t dot = item.rfind('.');
    if (j < 0 && dot != std::string_view::npos) {
        joint_name = item.substr(0, dot);
        channel_name = item.substr(dot + 1);
        with_channel = true;
        j = s.skeleton.find(joint_name);
    }
    if (j < 0) {
        error = unknown_joint(s.skeleton, joint_name, !with_channel);
        return false;
    }
    const runtime::Joint& joint = s.skeleton.joints[j];
    if (joint.channels.empty()) {
        error = fmt::format("joint '{}' has no channels", joint.name);
        return false;
    }
    if (!with_channel) return choose(of_joint(j));
    auto type = runtime::channel_from_bvh_name(channel_name);
    if (!type) type = runtime::channel_from_asf_name(channel_name);
    if (!type || std::find(joint.channels.begin(), joint.channels.end(), *type) == joint.channels.end()) {
        std::string names;
        for (runtime::ChannelType t : joint.channels)
            names += fmt::format("{}{}", names.empty() ? "" : ", ", s.skeleton.channel_name(t));
        error = fmt::format("joint '{}' has no channel '{}' (it has {})", joint.name, channel_name, names);
        return false;
    }
    return choose([&](const Dof& d) { return of_joint(j)(d) && d.channel == *type; });
}

}  // namespace

std::span<const DofGroup> dof_groups() { return groups; }

std::optional<std::vector<Dof>> select_dofs(const runtime::Skeleton& skeleton, std::string_view selection,
                                            std::string& error) {
    if (trimmed(selection).empty()) {
        error = "empty dof selection";
        return std::nullopt;
    }
    Selection s{skeleton, all_dofs(skeleton), {}, {}};
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
        s.joint_of.insert(s.joint_of.end(), skeleton.joints[j].channels.size(), static_cast<int>(j));
    s.chosen.assign(s.dofs.size(), false);
    for (std::string_view rest = selection;;) {
        std::size_t comma = rest.find(',');
        std::string_view item = trimmed(rest.substr(0, comma));
        if (item.empty()) {
            error = fmt::format("empty item in dof selection '{}'", selection);
            return std::nullopt;
        }
        if (!select_item(s, item, error)) return std::nullopt;
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    std::vector<Dof> result;
    for (const Dof& d : s.dofs)
        if (s.chosen[d.column]) result.push_back(d);
    return result;
}

}  // namespace hal::analyzer

namespace hal::analyzer {

std::optional<Dof> one_dof(const runtime::Skeleton& skeleton, std::string_view selection, std::string& error) {
    std::optional<std::vector<Dof>> dofs = select_dofs(skeleton, selection, error);
    if (!dofs) return std::nullopt;
    if (dofs->size() != 1) {
        error = fmt::format("'{}' selects {} DOFs, not one", selection, dofs->size());
        return std::nullopt;
    }
    return dofs->front();
}

}  // namespace hal::analyzer
