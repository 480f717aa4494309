// A skeleton: joints in parent-before-child order, each with its rest offset
// and the channels that animate it. One model serves BVH and ASF:
//
//   local rotation = pre · R(rotation channels, rotation_order) · preᵀ
//   local position = offset, with any position channel replacing its axis
//   world(joint)   = world(parent) · local
//
// BVH joints have pre = I and rotation_order from their CHANNELS line. An ASF
// bone becomes a joint at the bone's start: pre = C (the bone's `axis`), its
// offset is the parent bone's length · direction, and its own tip is an
// end site (offset length · direction) — the Acclaim convention
// world = world(parent) · C·M·C⁻¹.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/rotation.hpp"

namespace hal::runtime {

enum class ChannelType { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

inline bool is_rotation(ChannelType t) { return t >= ChannelType::Xrotation; }
inline Axis axis_of(ChannelType t) { return static_cast<Axis>(static_cast<int>(t) % 3); }
std::string_view bvh_name(ChannelType t);   // "Xrotation"
std::string_view asf_name(ChannelType t);   // "rx"
std::optional<ChannelType> channel_from_bvh_name(std::string_view name);
std::optional<ChannelType> channel_from_asf_name(std::string_view name);  // any case

// What an ASF file says about a bone, kept so an AMC can be written back.
struct AsfBone {
    int id = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // unit vector, global rest frame
    double length = 0;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();       // degrees, in axis_order
    std::string axis_order = "XYZ";                       // as written
    std::vector<ChannelType> dof;                         // as written (order of AMC values)
    std::vector<std::pair<double, double>> limits;        // one per dof; ±inf allowed
};

struct Joint {
    std::string name;
    int parent = -1;  // index into Skeleton::joints; -1 for the root
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<ChannelType> channels;  // in the order the clip stores them
    RotationOrder rotation_order;       // how the rotation channels compose
    Eigen::Matrix3d pre = Eigen::Matrix3d::Identity();
    std::optional<Eigen::Vector3d> end_site;  // offset of a leaf's tip
    std::optional<AsfBone> asf;
};

struct Skeleton {
    enum class Source { bvh, asf };
    Source source = Source::bvh;
    std::vector<Joint> joints;
    // ASF: metres per length unit (CMU: 0.0254 / 0.45); 0 when unknown (BVH).
    double metres_per_unit = 0;
    // ASF :root order and axis, kept for writing AMC.
    std::string asf_root_order, asf_root_axis;

    int find(std::string_view name) const;  // -1 when absent
    std::size_t channel_count() const;
    // Index in a frame of the first channel of each joint.
    std::vector<std::size_t> channel_offsets() const;
    // A channel's name as this skeleton's format writes it: "rx" (ASF) or "Xrotation" (BVH).
    std::string_view channel_name(ChannelType t) const {
        return source == Source::asf ? asf_name(t) : bvh_name(t);
    }
};

}  // namespace hal::runtime
