// Motion -> curves: one curve per degree of freedom (DOF), in the channel's
// unit — degrees for rotations (unwrapped: no ±360° jumps), the skeleton's
// length unit for translations — and the selection of DOFs (`--dof`).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/checked.hpp"
#include "runtime/clip.hpp"

namespace hal::analyzer {

// One DOF of a skeleton: a channel of a joint.
struct Dof {
    std::string joint;            // the joint's (BVH) or bone's (ASF) name
    runtime::ChannelType channel;
    std::string channel_name;     // as the skeleton's format writes it: "rx" (ASF), "Xrotation" (BVH)
    checked::ChannelKind kind;    // rotation | translation
    std::size_t column;           // index of the channel in a clip frame

    std::string name() const { return joint + "." + channel_name; }  // "lfemur.rx", as --dof names it
};

struct Curve {
    Dof dof;
    std::vector<double> values;  // one per frame
};

// Every DOF of the skeleton, in clip column order.
std::vector<Dof> all_dofs(const runtime::Skeleton& skeleton);

// The named groups a selection may use, with a one-line description each,
// in the order `hal analyze --help` lists them.
struct DofGroup {
    std::string_view name;
    std::string_view description;
};
std::span<const DofGroup> dof_groups();

// Parses a selection: comma-separated items, each a group name ("all",
// "rotations", "lower-body", "upper-body"), a joint name (all its channels)
// or JOINT.CHANNEL ("rfemur.rx", "Hips.Xposition"; channel names in any
// letter case, BVH or ASF spelling); blanks around items are ignored. Group
// names are exact and win over a joint of the same name. "lower-body" is the
// root down to the pelvis and the legs, found from the topology and bone
// lengths, not names nor the rest pose's orientation (rule in
// dof_selection.cpp); "upper-body" every other joint. The result is in clip
// column order, each DOF once (a group may select none). On an empty item,
// an unknown joint or channel, or a joint without channels, returns nullopt
// and sets `error` to a short lower-case message naming it (with a close
// joint or group name when there is one).
std::optional<std::vector<Dof>> select_dofs(const runtime::Skeleton& skeleton, std::string_view selection,
                                            std::string& error);

// Each leg's hip, knee and ankle (joint indices), legs in skeleton order,
// found as lower-body finds the legs (from the shape, not names): down each
// leg, the hip and the knee start the two consecutive bones that are longest
// together (thigh and shin), the ankle is the joint below them. CMU's ASF
// gives lfemur, ltibia, lfoot (lhipjoint's short bone is walked past), the
// daz BVH lThigh, lShin, lFoot. A leg of fewer than three joints has none.
struct LegJoints {
    int hip = -1, knee = -1, ankle = -1;
};
std::vector<LegJoints> leg_joints(const runtime::Skeleton& skeleton);

// The hip flexion that marks a gait cycle when none is named, as --dof names
// it ("lfemur.rx"): of the left leg's hip (leg_joints; the left one by
// runtime::body_axes, else the first leg), the rotation channel whose axis at
// the rest pose is nearest the body's left–right axis (body_axes' left, else
// the line between the two hips). CMU's ASF gives lfemur.rx, its daz BVHs
// lThigh.Xrotation. Empty, with `error` set, when the skeleton has no legs
// ("no legs found from the skeleton's shape"), a single leg and no body
// axes, or a hip without rotation channels. The --dof group `hip-flexion`.
std::string hip_flexion_dof(const runtime::Skeleton& skeleton, std::string& error);

// The one DOF a selection names (lfemur.rx for "hip-flexion" or "LFEMUR.RX"
// on CMU's ASF). nullopt, with `error` set, when it names none or several
// ("'lfemur' selects 3 DOFs, not one").
std::optional<Dof> one_dof(const runtime::Skeleton& skeleton, std::string_view selection, std::string& error);

// The curves of `dofs` over the clip, in the order given: rotations unwrapped
// frame to frame (runtime::unwrap_rotations: each value moved by whole turns
// to be within 180° of the previous frame's), translations as stored.
// Contract: `dofs` are DOFs of motion.skeleton (from all_dofs or select_dofs).
std::vector<Curve> curves_of(const runtime::Motion& motion, std::span<const Dof> dofs);

}  // namespace hal::analyzer
