// to_bvh_profile: any motion → the BVH writer's profile, keeping its forward
// kinematics (see bvh.hpp).
#include <fmt/format.h>

#include <cmath>
#include <set>

#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"
#include "runtime/huge_pages.hpp"

namespace hal::runtime {
namespace {

// [A-Za-z0-9_] only, unique: other characters become '_', repeats get a
// numeric suffix.
std::vector<std::string> plain_unique_names(const Skeleton& skeleton) {
    std::vector<std::string> names;
    std::set<std::string> used;
    for (const Joint& joint : skeleton.joints) {
        std::string name;
        for (char c : joint.name)
            name += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
        if (name.empty()) name = "joint";
        std::string candidate = name;
        for (int n = 2; used.count(candidate); ++n) candidate = fmt::format("{}_{}", name, n);
        used.insert(candidate);
        names.push_back(candidate);
    }
    return names;
}

// `angle` plus the multiple of 360 that brings it closest to `previous`.
double nearest_turn(double angle, double previous) {
    return angle - 360.0 * std::round((angle - previous) / 360.0);
}

bool has_three_rotations(const Joint& joint) {
    int n = 0;
    for (ChannelType c : joint.channels) n += is_rotation(c);
    return n == 3;
}

// Whether channel `c` keeps its first frame's value (within `tolerance`).
bool constant_channel(const Clip& clip, std::size_t c, double tolerance) {
    for (std::size_t f = 1; f < clip.frames; ++f)
        if (std::abs(clip.at(f, c) - clip.at(0, c)) > tolerance) return false;
    return true;
}

// A root with a single child and no end site, whose child has moving
// position channels, is a placeholder (Bandai's joint_Root, on the floor
// under the hips): the child becomes the root, with its world transform, so
// that its moving position can be written as the BVH root's. The placeholder
// is dropped with its own trajectory. Returns nullopt when the root is not
// such a placeholder.
std::optional<Motion> without_placeholder_root(const Motion& motion, double tolerance) {
    const Skeleton& in = motion.skeleton;
    if (in.joints.size() < 2 || in.joints[0].end_site) return std::nullopt;
    int children = 0;
    for (const Joint& j : in.joints) children += j.parent == 0;
    if (children != 1 || in.joints[1].parent != 0) return std::nullopt;
    const std::size_t first = in.joints[0].channels.size();
    bool child_moves = false;
    for (std::size_t c = 0; c < in.joints[1].channels.size(); ++c)
        child_moves |= !is_rotation(in.joints[1].channels[c]) && !constant_channel(motion.clip, first + c, tolerance);
    if (!child_moves) return std::nullopt;

    Motion out;
    out.skeleton = in;
    out.skeleton.joints.erase(out.skeleton.joints.begin());
    for (Joint& j : out.skeleton.joints) j.parent -= 1;
    Joint& root = out.skeleton.joints[0];
    root.parent = -1;
    root.pre = Eigen::Matrix3d::Identity();
    if (!has_three_rotations(in.joints[1])) root.rotation_order = *RotationOrder::from_name("ZXY");
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
    for (Axis a : root.rotation_order.axes)
        root.channels.push_back(static_cast<ChannelType>(static_cast<int>(ChannelType::Xrotation) + static_cast<int>(a)));

    const std::size_t dropped = in.joints[0].channels.size();
    const std::size_t child_channels = in.joints[1].channels.size();
    out.clip = motion.clip;
    out.clip.channels = out.skeleton.channel_count();
    out.clip.values.clear();
    ForwardKinematics fk(in);
    Pose pose;
    for (std::size_t f = 0; f < motion.clip.frames; ++f) {
        const double* frame = motion.clip.frame(f);
        fk.pose(frame, pose);
        for (int a = 0; a < 3; ++a) out.clip.values.push_back(pose.joints[1][a]);
        Eigen::Vector3d angles = euler_angles(root.rotation_order, pose.rotations[1]);
        for (int a = 0; a < 3; ++a) {
            double previous = f ? out.clip.values[(f - 1) * out.clip.channels + 3 + a] : angles[a];
            out.clip.values.push_back(nearest_turn(angles[a], previous));
        }
        out.clip.values.insert(out.clip.values.end(), frame + dropped + child_channels,
                               frame + motion.clip.channels);
    }
    return out;
}

}  // namespace

std::optional<Motion> to_bvh_profile(const Motion& original, std::string& problem) {
    const double tolerance = 1e-6 * std::max(1.0, skeleton_height(original.skeleton));
    std::optional<Motion> collapsed = without_placeholder_root(original, tolerance);
    const Motion& motion = collapsed ? *collapsed : original;
    const Skeleton& in = motion.skeleton;
    const Clip& clip = motion.clip;
    const std::vector<std::size_t> in_offsets = in.channel_offsets();
    std::vector<std::string> names = plain_unique_names(in);

    Motion out;
    out.skeleton.source = Skeleton::Source::bvh;
    out.skeleton.metres_per_unit = in.metres_per_unit;
    for (std::size_t j = 0; j < in.joints.size(); ++j) {
        const Joint& src = in.joints[j];
        Joint joint;
        joint.name = names[j];
        joint.parent = src.parent;
        joint.offset = src.offset;
        joint.end_site = src.end_site;
        // keep the joint's own order when its rotations can be kept as they are
        bool keep = src.pre.isIdentity(0) && has_three_rotations(src);
        joint.rotation_order = keep || has_three_rotations(src) ? src.rotation_order
                                                                : *RotationOrder::from_name("ZXY");
        if (src.parent < 0) {
            joint.offset = Eigen::Vector3d::Zero();
            joint.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
        } else {
            // position channels of other joints must be constant: fold them into the offset
            for (std::size_t c = 0; c < src.channels.size(); ++c) {
                if (is_rotation(src.channels[c])) continue;
                if (!constant_channel(clip, in_offsets[j] + c, tolerance)) {
                    problem = fmt::format("joint '{}' has a moving {} channel, which BVH can carry "
                                          "only on the root", src.name, bvh_name(src.channels[c]));
                    return std::nullopt;
                }
                joint.offset[static_cast<int>(axis_of(src.channels[c]))] =
                    clip.frames ? clip.at(0, in_offsets[j] + c) : src.offset[static_cast<int>(axis_of(src.channels[c]))];
            }
        }
        for (Axis a : joint.rotation_order.axes)
            joint.channels.push_back(static_cast<ChannelType>(static_cast<int>(ChannelType::Xrotation) +
                                                              static_cast<int>(a)));
        out.skeleton.joints.push_back(std::move(joint));
    }

    out.clip.frame_time = clip.frame_time;
    out.clip.frames = clip.frames;
    out.clip.channels = out.skeleton.channel_count();
    reserve_large(out.clip.values, out.clip.frames * out.clip.channels);
    out.clip.values.assign(out.clip.frames * out.clip.channels, 0.0);
    const std::vector<std::size_t> out_offsets = out.skeleton.channel_offsets();
    std::vector<char> kept(in.joints.size());
    for (std::size_t j = 0; j < in.joints.size(); ++j)
        kept[j] = in.joints[j].pre.isIdentity(0) && has_three_rotations(in.joints[j]);
    // frame by frame (each frame's values are together in memory), joint by joint
    for (std::size_t f = 0; f < clip.frames; ++f) {
        for (std::size_t j = 0; j < in.joints.size(); ++j) {
            const Joint& src = in.joints[j];
            const Joint& dst = out.skeleton.joints[j];
            const bool keep = kept[j];
            const std::size_t first_rotation = src.parent < 0 ? 3 : 0;
            const double* values = clip.frame(f) + in_offsets[j];
            double* target = out.clip.frame(f) + out_offsets[j];
            Eigen::Vector3d translation = src.offset, angles = Eigen::Vector3d::Zero();
            for (std::size_t c = 0; c < src.channels.size(); ++c) {
                int axis = static_cast<int>(axis_of(src.channels[c]));
                if (is_rotation(src.channels[c])) angles[axis] = values[c];
                else translation[axis] = values[c];
            }
            if (src.parent < 0)
                for (int a = 0; a < 3; ++a) target[a] = translation[a];
            Eigen::Vector3d ordered;
            for (int i = 0; i < 3; ++i) ordered[i] = angles[static_cast<int>(src.rotation_order.axes[i])];
            if (!keep) {
                Eigen::Matrix3d local = src.pre * rotation_matrix(src.rotation_order, ordered) * src.pre.transpose();
                ordered = euler_angles(dst.rotation_order, local);
                if (f > 0)  // keep each angle continuous from frame to frame
                    for (int i = 0; i < 3; ++i)
                        ordered[i] = nearest_turn(ordered[i], out.clip.frame(f - 1)[out_offsets[j] + first_rotation + i]);
            }
            for (int i = 0; i < 3; ++i) target[first_rotation + i] = ordered[i];
        }
    }
    return out;
}

}  // namespace hal::runtime
