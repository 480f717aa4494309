#include "runtime/mirror.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <tuple>

#include "diagnostics/source_file.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::runtime {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double degrees_per_radian = 180.0 / pi;

char to_lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }
bool is_upper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = to_lower(c);
    return out;
}

// `word` ("left"/"right") in the case of `like`: all upper, capitalized or lower.
std::string in_case_of(std::string_view word, std::string_view like) {
    std::string out(word);
    bool all_upper = std::all_of(like.begin(), like.end(), [](char c) { return is_upper(c); });
    for (std::size_t i = 0; i < out.size(); ++i)
        if (all_upper || (i == 0 && is_upper(like[0])))
            out[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[i])));
    return out;
}

char swap_side(char c) {
    switch (c) {
        case 'l': return 'r';
        case 'r': return 'l';
        case 'L': return 'R';
        case 'R': return 'L';
        default: return c;
    }
}

struct Candidate {
    std::string partner;  // the other side's name
    bool left;            // whether the name itself is the left one
};

// The names that would be `name`'s partner, by the rules of the header, in order.
std::vector<Candidate> candidates(std::string_view name) {
    std::vector<Candidate> out;
    std::string low = lower(name);
    for (auto [from, to, left] : {std::tuple{"left", "right", true}, std::tuple{"right", "left", false}}) {
        std::string_view f = from;
        for (std::size_t at = low.find(f); at != std::string::npos; at = low.find(f, at + 1))
            out.push_back({std::string(name.substr(0, at)) + in_case_of(to, name.substr(at, f.size())) +
                               std::string(name.substr(at + f.size())),
                           left});
    }
    std::size_t n = name.size();
    if (n >= 3 && (name[n - 2] == '_' || name[n - 2] == '.') && (low[n - 1] == 'l' || low[n - 1] == 'r')) {
        std::string partner(name);
        partner[n - 1] = swap_side(name[n - 1]);
        out.push_back({partner, low[n - 1] == 'l'});
    }
    std::size_t colon = name.rfind(':');
    std::size_t base = colon == std::string_view::npos ? 0 : colon + 1;
    if (n >= base + 2 && (low[base] == 'l' || low[base] == 'r')) {
        std::string partner(name);
        partner[base] = swap_side(name[base]);
        out.push_back({partner, low[base] == 'l'});
    }
    return out;
}

// A joint by name: exactly, else ignoring case; -1 when absent.
int find_joint(const Skeleton& skeleton, std::string_view name) {
    int exact = skeleton.find(name);
    if (exact >= 0) return exact;
    for (std::size_t i = 0; i < skeleton.joints.size(); ++i)
        if (equals_ignoring_case(skeleton.joints[i].name, name)) return static_cast<int>(i);
    return -1;
}

bool has_channel(const Joint& joint, ChannelType t) {
    return std::find(joint.channels.begin(), joint.channels.end(), t) != joint.channels.end();
}

int channel_index(const Joint& joint, ChannelType t) {
    auto it = std::find(joint.channels.begin(), joint.channels.end(), t);
    return it == joint.channels.end() ? -1 : static_cast<int>(it - joint.channels.begin());
}

ChannelType rotation_channel(int axis) { return static_cast<ChannelType>(3 + axis); }
ChannelType position_channel(int axis) { return static_cast<ChannelType>(axis); }

// The signed permutation nearest to an orthogonal P: perm[a] is the row of
// column a's entry, `signed_perm` the matrix; `degrees` the angle of the
// rotation between them (180 when their determinants differ).
struct SignedPermutation {
    std::array<int, 3> perm{0, 1, 2};
    Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
    double degrees = 0;
};

SignedPermutation nearest_signed_permutation(const Eigen::Matrix3d& p) {
    static const std::array<std::array<int, 3>, 6> perms = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    SignedPermutation best;
    double best_score = -1;
    for (const auto& perm : perms) {
        double score = 0;
        for (int a = 0; a < 3; ++a) score += std::abs(p(perm[a], a));
        if (score > best_score) {
            best_score = score;
            best.perm = perm;
        }
    }
    best.matrix.setZero();
    for (int a = 0; a < 3; ++a) best.matrix(best.perm[a], a) = p(best.perm[a], a) < 0 ? -1.0 : 1.0;
    Eigen::Matrix3d q = best.matrix.transpose() * p;
    if (q.determinant() < 0) {
        best.degrees = 180;
    } else {  // the angle of the rotation q, from its cosine and sine (accurate near 0)
        Eigen::Vector3d axis(q(2, 1) - q(1, 2), q(0, 2) - q(2, 0), q(1, 0) - q(0, 1));
        best.degrees = std::atan2(axis.norm() / 2, (q.trace() - 1) / 2) * degrees_per_radian;
    }
    return best;
}

std::string order_name(const std::array<int, 3>& axes) {
    std::string s;
    for (int a : axes) s += "XYZ"[a];
    return s;
}

}  // namespace

std::vector<double> rest_frame(const Skeleton& skeleton) {
    std::vector<double> frame;
    frame.reserve(skeleton.channel_count());
    for (const Joint& joint : skeleton.joints)
        for (ChannelType t : joint.channels)
            frame.push_back(is_rotation(t) ? 0.0 : joint.offset[static_cast<int>(axis_of(t))]);
    return frame;
}

Pose rest_pose(const Skeleton& skeleton) {
    const std::vector<double> rest = rest_frame(skeleton);
    Pose pose;
    ForwardKinematics(skeleton).pose(rest.data(), pose);
    return pose;
}

std::optional<MirrorMap> mirror_map(const Skeleton& skeleton,
                                    const std::vector<std::pair<std::string, std::string>>& explicit_pairs,
                                    std::string& error) {
    const auto& joints = skeleton.joints;
    const int count = static_cast<int>(joints.size());
    auto fail = [&](std::string message) -> std::optional<MirrorMap> {
        error = std::move(message);
        return std::nullopt;
    };

    // ---- partners: explicit pairs, then names
    std::vector<int> partner(count, -1);
    std::vector<std::pair<int, int>> pairs;  // (left, right), left != right
    for (const auto& [a, b] : explicit_pairs) {
        int i = find_joint(skeleton, a), k = find_joint(skeleton, b);
        if (i < 0) return fail(fmt::format("unknown joint '{}' in mirror pairs", a));
        if (k < 0) return fail(fmt::format("unknown joint '{}' in mirror pairs", b));
        if (partner[i] >= 0) return fail(fmt::format("joint '{}' is paired twice", joints[i].name));
        if (partner[k] >= 0) return fail(fmt::format("joint '{}' is paired twice", joints[k].name));
        partner[i] = k;
        partner[k] = i;
        if (i != k) pairs.emplace_back(i, k);
    }
    for (int i = 0; i < count; ++i) {
        if (partner[i] >= 0) continue;
        for (const Candidate& c : candidates(joints[i].name)) {
            int k = find_joint(skeleton, c.partner);
            if (k < 0 || k == i || partner[k] >= 0) continue;
            partner[i] = k;
            partner[k] = i;
            pairs.emplace_back(c.left ? i : k, c.left ? k : i);
            break;
        }
    }
    for (int i = 0; i < count; ++i)
        if (partner[i] < 0) partner[i] = i;
    for (int j = 0; j < count; ++j) {
        int p = joints[j].parent, q = joints[partner[j]].parent;
        if ((p < 0) != (q < 0))
            return fail(fmt::format("the root '{}' cannot be paired with '{}'", joints[p < 0 ? j : partner[j]].name,
                                    joints[p < 0 ? partner[j] : j].name));
        if (p >= 0 && partner[p] != q)
            return fail(fmt::format("'{}' mirrors to '{}', but its parent '{}' does not mirror to '{}'",
                                    joints[j].name, joints[partner[j]].name, joints[p].name, joints[q].name));
    }
    if (pairs.empty()) return fail("no left and right joints to mirror");

    // ---- the plane, from the rest pose
    MirrorMap map;
    map.partner = partner;
    map.size = skeleton_height(skeleton);
    const double size = map.size > 0 ? map.size : 1.0;
    const Pose pose = rest_pose(skeleton);
    Eigen::Vector3d across = Eigen::Vector3d::Zero(), middle = Eigen::Vector3d::Zero();
    for (auto [l, r] : pairs) {
        across += pose.joints[l] - pose.joints[r];
        middle += (pose.joints[l] + pose.joints[r]) / 2;
    }
    across /= static_cast<double>(pairs.size());
    middle /= static_cast<double>(pairs.size());
    if (across.norm() <= 1e-12 * size) return fail("left and right joints coincide in the rest pose: no plane to mirror across");
    Eigen::Vector3d n = across.normalized();
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    Eigen::Vector3d aside = n;
    aside[axis] = 0;
    const double off_axis = std::atan2(aside.norm(), std::abs(n[axis])) * degrees_per_radian;
    if (off_axis <= mirror_snap_degrees) {
        map.snapped_degrees = off_axis;
        double sign = n[axis] < 0 ? -1.0 : 1.0;
        n.setZero();
        n[axis] = sign;
    }
    map.normal = n;
    map.offset = n.dot(middle);
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - 2 * n * n.transpose();
    const Eigen::Vector3d shift = 2 * map.offset * n;
    const SignedPermutation m_perm = nearest_signed_permutation(m);
    const bool m_is_permutation = m_perm.matrix == m;  // exact after snapping

    // ---- per-channel rules
    map.channels.resize(count);
    map.axis_degrees.assign(count, 0.0);
    for (int j = 0; j < count; ++j) {
        const Joint& joint = joints[j];
        const int k = partner[j];
        const Joint& other = joints[k];
        if (joint.channels.size() != other.channels.size())
            return fail(fmt::format("'{}' has {} channels but its mirror '{}' has {}", joint.name,
                                    joint.channels.size(), other.name, other.channels.size()));
        const Eigen::Matrix3d p = other.pre.transpose() * m * joint.pre;
        const SignedPermutation sp = nearest_signed_permutation(p);
        const double det = sp.matrix.determinant() < 0 ? -1.0 : 1.0;
        bool rotates = std::any_of(joint.channels.begin(), joint.channels.end(), is_rotation);
        if (rotates) {
            map.axis_degrees[j] = sp.degrees;
            if (sp.degrees > mirror_axis_tolerance_degrees) {
                std::string whose = k == j ? "its own" : fmt::format("those of '{}'", other.name);
                std::string plane = m_is_permutation
                                        ? ""
                                        : fmt::format(" (the plane is {:.3g} degrees off the axes)", off_axis);
                return fail(fmt::format("cannot mirror '{}' channel by channel: its mirrored axes are {:.3g} "
                                        "degrees from {}{}",
                                        joint.name, sp.degrees, whose, plane));
            }
            // the rotation order, over the axes with channels, must be the permuted one
            std::array<int, 3> mirrored_order{}, own{};
            std::vector<int> want, have;
            for (int i = 0; i < 3; ++i) {
                int a = static_cast<int>(joint.rotation_order.axes[i]);
                int b = static_cast<int>(other.rotation_order.axes[i]);
                mirrored_order[i] = sp.perm[a];
                own[i] = b;
                if (has_channel(joint, rotation_channel(a))) want.push_back(sp.perm[a]);
                if (has_channel(other, rotation_channel(b))) have.push_back(b);
            }
            if (want.size() == have.size() && want != have)
                return fail(fmt::format("'{}' rotates in order {}, which mirrors to {}, but '{}' rotates in order {}",
                                        joint.name, joint.rotation_order.name(), order_name(mirrored_order),
                                        other.name, order_name(own)));
        }
        for (ChannelType t : joint.channels) {
            const int a = static_cast<int>(axis_of(t));
            MirrorChannel rule;
            rule.joint = k;
            int b;
            if (is_rotation(t)) {
                b = sp.perm[a];
                rule.sign = det * sp.matrix(b, a);
            } else {
                if (!m_is_permutation)
                    return fail(fmt::format("cannot mirror the position channels of '{}': the plane is {:.3g} "
                                            "degrees off a coordinate plane",
                                            joint.name, off_axis));
                b = m_perm.perm[a];
                rule.sign = m(b, a);
                if (joint.parent < 0) rule.shift = shift[b];
            }
            ChannelType target = is_rotation(t) ? rotation_channel(b) : position_channel(b);
            int c = channel_index(other, target);
            if (c < 0)
                return fail(fmt::format("cannot mirror '{}': its {} mirrors to {}, which '{}' does not have",
                                        joint.name, skeleton.channel_name(t), skeleton.channel_name(target),
                                        other.name));
            rule.channel = static_cast<std::size_t>(c);
            map.channels[j].push_back(rule);
        }
    }

    // ---- asymmetry: the reflected rest pose against the partners' rest pose
    double worst = 0;
    {
        std::vector<int> end_site_index(count, -1);
        int e = 0;
        for (int j = 0; j < count; ++j)
            if (joints[j].end_site) end_site_index[j] = e++;
        for (int j = 0; j < count; ++j) {
            worst = std::max(worst, (map.reflect(pose.joints[j]) - pose.joints[partner[j]]).norm());
            if (end_site_index[j] >= 0 && end_site_index[partner[j]] >= 0)
                worst = std::max(worst, (map.reflect(pose.end_sites[end_site_index[j]]) -
                                         pose.end_sites[end_site_index[partner[j]]])
                                            .norm());
        }
    }
    map.asymmetry = worst / size;

    // ---- the local mismatches and the bound along chains
    map.mismatch.assign(count, 0.0);
    std::vector<double> position_bound(count, 0.0), rotation_bound(count, 0.0);
    double bound = 0;
    for (int j = 0; j < count; ++j) {
        const Joint& joint = joints[j];
        const Joint& other = joints[partner[j]];
        Eigen::Vector3d d = other.offset - m * joint.offset;
        if (joint.parent < 0) d -= shift;
        for (ChannelType t : other.channels)
            if (!is_rotation(t)) d[static_cast<int>(axis_of(t))] = 0;  // mirrored exactly on every frame
        map.mismatch[j] = d.norm() / size;
        double parent_position = joint.parent < 0 ? 0 : position_bound[joint.parent];
        double parent_rotation = joint.parent < 0 ? 0 : rotation_bound[joint.parent];
        bool moves = std::any_of(joint.channels.begin(), joint.channels.end(),
                                 [](ChannelType t) { return !is_rotation(t); });
        double carried = parent_rotation == 0 ? 0
                         : moves ? std::numeric_limits<double>::infinity()
                                 : parent_rotation * joint.offset.norm();
        position_bound[j] = parent_position + d.norm() + carried;
        rotation_bound[j] = parent_rotation + 4 * std::sin(map.axis_degrees[j] / degrees_per_radian / 2);
        bound = std::max(bound, position_bound[j]);
        if (joint.end_site && other.end_site) {
            double tip = (*other.end_site - m * *joint.end_site).norm();
            map.mismatch[j] = std::max(map.mismatch[j], tip / size);
            bound = std::max(bound, position_bound[j] + tip + rotation_bound[j] * joint.end_site->norm());
        }
    }
    map.asymmetry_bound = bound / size;
    return map;
}

Clip mirrored(const Skeleton& skeleton, const Clip& clip, const MirrorMap& map) {
    Clip out = clip;
    std::vector<std::size_t> offsets = skeleton.channel_offsets();
    for (std::size_t f = 0; f < clip.frames; ++f) {
        const double* in = clip.frame(f);
        double* to = out.frame(f);
        for (std::size_t j = 0; j < map.channels.size(); ++j)
            for (std::size_t c = 0; c < map.channels[j].size(); ++c) {
                const MirrorChannel& rule = map.channels[j][c];
                double v = rule.sign * in[offsets[j] + c];
                to[offsets[rule.joint] + rule.channel] = rule.shift == 0 ? v : v + rule.shift;
            }
    }
    return out;
}

}  // namespace hal::runtime
