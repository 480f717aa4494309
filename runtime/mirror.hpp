// Mirroring a motion: the same movement with left and right exchanged, as a
// rule per channel derived from the skeleton's geometry (no hand-written
// table). Every DOF (joint j, channel c) goes to one DOF of j's partner j':
//
//   value'(j', c') = sign · value(j, c) + shift      sign = ±1
//
// and the shift is non-zero only for a root translation across a plane that
// does not pass through 0. The rule is exact per channel, so the notation's
// `mirror` modifier can swap kinetemes (B↔R, G↔Y) wherever the sign is −1.
//
// Partners, by name (case-insensitive), trying in this order:
//   "left" ↔ "right" anywhere in the name  LeftArm, mixamorig:LeftArm, leftEye
//   a last "_l"/"_r" or ".l"/".r"           UpperLeg_L, hand.l
//   a first "l"/"r" (after a last ':')      lfemur (CMU ASF), LThumb, lCollar
// The letter case of the name is kept ("Left" → "Right", "_L" → "_R"). A
// candidate counts only when the other name is a joint (exactly, else
// ignoring case) not yet paired: "lowerback" has no "rowerback", so it has no
// partner. A joint without a partner (root, spine, head) is its own partner
// and is reflected in place. Explicit pairs (left, right) come first and
// override names for the joints they name; (x, x) keeps x in place. Errors:
// "unknown joint 'x' in mirror pairs", "joint 'x' is paired twice".
// Partners must keep the tree: the partner of j's parent is the parent of j'.
//
// The rest pose: every rotation channel 0, every position channel at its
// joint's offset (BVH position channels replace the offset, so a Bandai
// joint rests where its OFFSET says). In this model every joint's rest world
// rotation is the identity (local = pre · I · preᵀ), so the rest frames of j
// and j' are both the world's axes: one reflection serves every joint.
//
// The sagittal plane: over the pairs, n = normalize(mean(x_left − x_right))
// of the rest world positions, through the mean of the pairs' midpoints:
// n·x = offset. When n is within mirror_snap_degrees of a coordinate axis it
// is snapped onto it (snapped_degrees says how far it was). The reflection is
// x → M x + 2·offset·n with M = I − 2 n nᵀ.
//
// Rotations: with C = Joint::pre (I for BVH, the bone's axis for ASF) and R
// the channels' rotation, the mirrored local rotation of j' must be
//   C' R' C'ᵀ = M (C R Cᵀ) M,   i.e.   R' = P R Pᵀ,   P = C'ᵀ M C.
// When P is a signed permutation (P e_a = σ_a e_π(a)), conjugating one Euler
// factor gives P R_a(θ) Pᵀ = R_π(a)(det(P) σ_a θ): rotation channel a of j
// becomes rotation channel π(a) of j' with sign det(P)·σ_a, and j' must
// compose its rotations in the permuted order (compared over the axes that
// have channels). P is taken as the nearest signed permutation when the
// rotation between them is at most mirror_axis_tolerance_degrees (recorded
// per joint as axis_degrees); beyond that the skeleton cannot be mirrored
// channel by channel: an error naming the joint and the angle.
//
// Translations: t' = M t in the parent's frame (the world's, for a root),
// plus 2·offset·n for a root. A position channel on axis a goes to the
// position channel on axis π(a) of j' with sign M(π(a), a), shift
// 2·offset·n(π(a)) on a root. That needs M to be a signed permutation (n on
// an axis); when it is not, a joint with position channels is an error.
//
// Asymmetry: a skeleton is symmetric when the reflection of its rest pose is
// its rest pose with partners exchanged. `asymmetry` is the largest distance
// between the reflection of a joint's (or end site's) rest position and its
// partner's rest position, relative to the skeleton's size (skeleton_height).
// Its local causes: d_j = t_j' − M t_j over the axes that are not position
// channels of j' (those are mirrored exactly on every frame), t the rest
// offset (for the root, minus the reflection's shift 2·offset·n), and
// likewise e_j for j's end site; `mismatch[j]` = max(|d_j|, |e_j|) / size.
// (An ASF joint's offset is its parent bone: the mismatch of `lfemur` is the
// bone `lhipjoint`.) In motion the rest asymmetry can grow, since the
// mismatches turn with the bones; along a chain they add up at most. On
// every frame, with x' the mirrored clip's positions and W its rotations,
//   |x'_j' − reflect(x_j)| ≤ Σ over j and its ancestors k of (|d_k| + |ΔW_parent(k)|·|t_k|),
//   |ΔW_k| = |W'_k' − M W_k M| ≤ Σ over k and its ancestors of 4·sin(axis_degrees/2),
// and an end site adds |e_j| + |ΔW_j|·|end site|. `asymmetry_bound` is the
// largest right-hand side over joints and end sites, relative to the size
// (infinite when a joint with position channels hangs below a rotation that
// is not mirrored exactly). For a symmetric skeleton with exact axes it is 0:
// the mirrored clip is the reflection of the original up to rounding.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/clip.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::runtime {

// Largest angle (degrees) between the measured plane normal and a coordinate
// axis for which the normal is snapped onto the axis. Measured on the corpus
// (tests/unit/mirror_test.cpp): the CMU ASF skeletons 0.05°–0.97°, HDM05
// 1.03°–1.80°, the CMU BVH conversions 0° (Daz-friendly) and 0.74°
// (amc2bvh), all snapped onto X; Bandai's rest pose (every bone along its
// parent's ±X, not a standing posture) measures 6.25°–6.26° and is not
// snapped, so mirroring it fails at its root's axes.
inline constexpr double mirror_snap_degrees = 5.0;
// Largest rotation (degrees) between P = C'ᵀ M C and the nearest signed
// permutation for which a joint's rotation channels are still mirrored
// channel by channel (the difference then counts in asymmetry_bound). Every
// corpus ASF axis mirrors exactly (to 1e-12°).
inline constexpr double mirror_axis_tolerance_degrees = 1.0;

// Where one DOF goes: value'(joint, channel) = sign · value + shift.
struct MirrorChannel {
    int joint = -1;           // the partner joint
    std::size_t channel = 0;  // index in the partner's `channels`
    double sign = 1;          // +1 or -1
    double shift = 0;         // non-zero only on a root's position channels
};

struct MirrorMap {
    std::vector<int> partner;                          // per joint; j itself when it has none
    std::vector<std::vector<MirrorChannel>> channels;  // per joint, per its channel
    Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit, from right to left
    double offset = 0;                                 // the plane: normal · x = offset
    double snapped_degrees = 0;   // angle between the measured normal and `normal` (0 when not snapped)
    double asymmetry = 0;         // rest pose, relative to the size (see above)
    double asymmetry_bound = 0;   // any frame, relative to the size (see above)
    std::vector<double> mismatch;      // per joint, relative to the size
    std::vector<double> axis_degrees;  // per joint: P from its signed permutation (0 without rotation channels)
    double size = 0;                   // skeleton_height(skeleton)

    // The reflection of a world position.
    Eigen::Vector3d reflect(const Eigen::Vector3d& x) const {
        return x - 2 * (normal.dot(x) - offset) * normal;
    }
};

// The channel values of the rest pose: rotations 0, positions at the joint's offset.
std::vector<double> rest_frame(const Skeleton& skeleton);
// The joints' and end sites' world positions at the rest pose (rest_frame by forward kinematics).
Pose rest_pose(const Skeleton& skeleton);

// The mirror rule of `skeleton`, with `explicit_pairs` (left, right joint
// names) overriding the pairs found by name. On failure returns nullopt and
// sets `error` to one of (angles printed with 3 significant digits):
//   unknown joint 'x' in mirror pairs
//   joint 'x' is paired twice
//   the root 'x' cannot be paired with 'y'
//   'a' mirrors to 'b', but its parent 'p' does not mirror to 'q'
//   no left and right joints to mirror
//   left and right joints coincide in the rest pose: no plane to mirror across
//   'a' has 3 channels but its mirror 'b' has 2
//   cannot mirror 'a' channel by channel: its mirrored axes are 12.5 degrees from
//       those of 'b' | its own [ (the plane is 6.25 degrees off the axes)]
//   'a' rotates in order ZYX, which mirrors to XZY, but 'b' rotates in order ZYX
//   cannot mirror 'a': its Yrotation mirrors to Yrotation, which 'b' does not have
//   cannot mirror the position channels of 'a': the plane is 20 degrees off a coordinate plane
std::optional<MirrorMap> mirror_map(const Skeleton& skeleton,
                                    const std::vector<std::pair<std::string, std::string>>& explicit_pairs,
                                    std::string& error);

// `clip` with every frame mirrored by `map` (contract: map = mirror_map(skeleton),
// clip.channels == skeleton.channel_count()). Angles only change sign, so the
// result needs no unwrapping; mirrored(mirrored(c)) == c exactly on every
// channel without shift, and within rounding of (|value| + |shift|) on a
// shifted one.
Clip mirrored(const Skeleton& skeleton, const Clip& clip, const MirrorMap& map);

}  // namespace hal::runtime
