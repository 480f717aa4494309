// Two motions of one skeleton, compared (hal diff, docs/error_metrics.md
// "hal diff"): the skeletons matched joint by joint and channel by channel by
// name, the clips brought to one rate and one column order, and the errors
// of the second against the first measured with motion_error, as hal
// roundtrip measures a reconstruction against its capture.
//
//   skeletons   the same joints (names), parents, channel sets, rotation
//               orders and ASF axes; joint and channel order may differ.
//               Offsets may differ: both motions are then posed on a's
//               bones (an offset says what the bones are, not how they move).
//   rates       frame times within 1e-5 of each other (relative) are one
//               rate: files write them rounded (CMU's .0083333 for 1/120 s).
//               Otherwise the higher-rate clip is resampled at the lower
//               rate's frame times: linear between its two frames around
//               each instant, on its rotations' unwrapped curves.
//   lengths     the common span: the first min(frames) frames of both, at
//               the common rate.
//   turns       b's rotations are moved by whole turns, frame by frame, to
//               within 180° of a's unwrapped curve: the per-channel error is
//               the difference modulo whole turns (at most 180°), and the
//               poses do not change.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analyzer/curves.hpp"
#include "metrics/motion_error.hpp"
#include "runtime/clip.hpp"

namespace hal::metrics {

// How skeleton b stands to skeleton a.
struct SkeletonMatch {
    // Empty when the motions are comparable; else a short lower-case message
    // naming the first joint (in a's order, then b's joints a lacks) or
    // channel that differs: "joint 'LeftKnee' of a is not in b".
    std::string mismatch;
    // For each column of a clip of a, the column of b's clip with the same
    // joint and channel (when comparable).
    std::vector<std::size_t> columns;
    // Joints whose offsets differ by more than 1e-6 of a's size
    // (runtime::skeleton_height), how many, the first in a's order, and the
    // largest distance between a joint's two offsets (length units).
    std::size_t offsets_differ = 0;
    std::string first_offset;
    double max_offset = 0;
};

// `a_name` and `b_name` stand for the skeletons in the messages ("a", "b",
// or quoted file names).
SkeletonMatch match_skeletons(const runtime::Skeleton& a, const runtime::Skeleton& b, std::string_view a_name = "a",
                              std::string_view b_name = "b");

// b's clip with its columns in a's order (contract: match.mismatch is empty
// and `clip` is a clip of b).
runtime::Clip align_columns(const runtime::Clip& clip, const SkeletonMatch& match);

// Whether two frame times are one rate: within 1e-5 of each other, relative.
bool same_rate(double frame_time_a, double frame_time_b);

// `clip` (of `skeleton`) at `frame_time`: frame k at k · frame_time seconds,
// for every k with that instant within the clip's span, (frames - 1) ·
// clip.frame_time, to a billionth of a source frame. Each value is linear
// between the two source frames around its instant, rotations on their
// unwrapped curves (runtime::unwrap_rotations); an instant within a
// billionth of a frame of a source frame takes that frame's values exactly.
// Contract: clip has at least 1 frame and frame_time >= clip.frame_time.
runtime::Clip resample(const runtime::Skeleton& skeleton, const runtime::Clip& clip, double frame_time);

struct MotionDiff {
    MotionError error;              // b against a, over the common span
    double frame_time = 0;          // the common rate's, seconds
    std::size_t frames_a = 0;       // each clip's frames at the common rate
    std::size_t frames_b = 0;
    enum class Resampled { none, a, b } resampled = Resampled::none;
};

// b against a (contract: match_skeletons(a.skeleton, b.skeleton) has no
// mismatch; both clips have at least 1 frame): b's columns in a's order,
// the higher-rate clip resampled at the lower rate when the rates differ,
// the common span, b's turns brought to a's curves, then motion_error on
// `dofs` (DOFs of a; empty: all). DOFs not in `dofs` take a's values in b,
// so they add nothing to the position errors either.
MotionDiff diff_motions(const runtime::Motion& a, const runtime::Motion& b, std::span<const analyzer::Dof> dofs = {});

}  // namespace hal::metrics
