// BVH writer: the one profile Blender, three.js and Assimp all load the same
// way (see bvh.hpp and docs/formats.md), and the check that a skeleton is in it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>
#include <vector>

#include "runtime/bvh.hpp"
#include "runtime/value_text.hpp"

namespace hal::runtime {
namespace {

bool plain_name(std::string_view name) {
    if (name.empty()) return false;
    for (char c : name)
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return true;
}

void append_vector(std::string& out, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        append_value(out, v[i]);
    }
}

bool rotations_in_order(const Joint& j, std::size_t first) {
    for (std::size_t i = 0; i < 3; ++i) {
        ChannelType t = j.channels[first + i];
        if (!is_rotation(t) || axis_of(t) != j.rotation_order.axes[i]) return false;
    }
    return true;
}

std::string quoted(const std::string& name) { return "'" + name + "'"; }

}  // namespace

std::string bvh_profile_problem(const Skeleton& skeleton) {
    if (skeleton.joints.empty()) return "the skeleton has no joints";
    std::unordered_set<std::string_view> names;
    for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
        const Joint& j = skeleton.joints[i];
        if (!plain_name(j.name))
            return fmt::format("joint name {} is not plain: names are [A-Za-z0-9_] only", quoted(j.name));
        if (!names.insert(j.name).second) return fmt::format("joint name {} is used twice", quoted(j.name));
        if (i == 0 && j.parent != -1) return fmt::format("the first joint {} is not the root", quoted(j.name));
        if (i > 0 && (j.parent < 0 || j.parent >= static_cast<int>(i)))
            return j.parent < 0 ? fmt::format("joint {} is a second root", quoted(j.name))
                                : fmt::format("joint {} comes before its parent", quoted(j.name));
        if (!j.pre.isIdentity(1e-12))
            return fmt::format("joint {} has a pre-rotation (ASF axis): fold it into its rotations", quoted(j.name));
        if (!j.offset.allFinite() || (j.end_site && !j.end_site->allFinite()))
            return fmt::format("joint {} has an offset that is not finite", quoted(j.name));
        if (i == 0) {
            if (j.offset != Eigen::Vector3d::Zero())
                return fmt::format("the root {} has offset {} {} {}: the profile's root offset is 0 0 0",
                                   quoted(j.name), j.offset.x(), j.offset.y(), j.offset.z());
            if (j.channels.size() != 6 || j.channels[0] != ChannelType::Xposition ||
                j.channels[1] != ChannelType::Yposition || j.channels[2] != ChannelType::Zposition ||
                !rotations_in_order(j, 3))
                return fmt::format(
                    "the root {} does not have the channels Xposition Yposition Zposition and three rotations "
                    "in its rotation order",
                    quoted(j.name));
        } else {
            bool positions = false;
            for (ChannelType t : j.channels) positions |= !is_rotation(t);
            if (positions) return fmt::format("joint {} has position channels: only the root may", quoted(j.name));
            if (j.channels.size() != 3 || !rotations_in_order(j, 0))
                return fmt::format("joint {} does not have exactly three rotation channels in its rotation order",
                                   quoted(j.name));
        }
    }
    return {};
}

std::string write_bvh(const Motion& motion) {
    TextSink whole;
    whole.text().reserve(4096 + motion.clip.frames * motion.clip.channels * 11);
    write_bvh(motion, whole);
    return std::move(whole.text());
}

void write_bvh(const Motion& motion, TextSink& sink) {
    const Skeleton& skeleton = motion.skeleton;
    const Clip& clip = motion.clip;
    const std::size_t n = skeleton.joints.size();

    // Children in index order; the file lists joints depth first, which is
    // the index order when the skeleton is already depth-first.
    std::vector<std::vector<int>> children(n);
    for (std::size_t i = 1; i < n; ++i) children[skeleton.joints[i].parent].push_back(static_cast<int>(i));
    std::vector<int> order;  // joints in file order
    order.reserve(n);

    std::string& out = sink.text();
    out += "HIERARCHY\n";
    // Depth-first, with an explicit stack: (joint, depth, next child).
    struct Open {
        int joint;
        std::size_t next;
    };
    std::vector<Open> stack;
    auto open_joint = [&](int index) {
        const Joint& j = skeleton.joints[index];
        const std::string indent(stack.size(), '\t');
        out += indent;
        out += index == 0 ? "ROOT " : "JOINT ";
        out += j.name;
        out += '\n';
        out += indent;
        out += "{\n";
        out += indent;
        out += "\tOFFSET";
        append_vector(out, j.offset);
        out += '\n';
        out += indent;
        out += fmt::format("\tCHANNELS {}", j.channels.size());
        for (ChannelType t : j.channels) {
            out += ' ';
            out += bvh_name(t);
        }
        out += '\n';
        order.push_back(index);
        stack.push_back({index, 0});
    };
    if (n > 0) open_joint(0);
    while (!stack.empty()) {
        Open& top = stack.back();
        if (top.next < children[top.joint].size()) {
            open_joint(children[top.joint][top.next++]);
            continue;
        }
        const Joint& j = skeleton.joints[top.joint];
        const std::string indent(stack.size() - 1, '\t');
        if (j.end_site) {
            out += indent;
            out += "\tEnd Site\n";
            out += indent;
            out += "\t{\n";
            out += indent;
            out += "\t\tOFFSET";
            append_vector(out, *j.end_site);
            out += '\n';
            out += indent;
            out += "\t}\n";
        }
        out += indent;
        out += "}\n";
        stack.pop_back();
    }

    out += "MOTION\n";
    out += fmt::format("Frames: {}\n", clip.frames);
    out += fmt::format("Frame Time: {:.9g}\n", clip.frame_time);

    // The clip's column of each value in file order.
    std::vector<std::size_t> columns;
    std::vector<std::size_t> offsets = skeleton.channel_offsets();
    bool identity = true;
    for (int index : order)
        for (std::size_t c = 0; c < skeleton.joints[index].channels.size(); ++c) {
            identity &= offsets[index] + c == columns.size();
            columns.push_back(offsets[index] + c);
        }
    for (std::size_t f = 0; f < clip.frames; ++f) {
        const double* values = clip.frame(f);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (c) out += ' ';
            append_value(out, values[identity ? c : columns[c]]);
        }
        out += '\n';
        sink.maybe_flush();
    }
    sink.flush();
}

}  // namespace hal::runtime
