// metrics/motion_diff.hpp: skeletons matched by name (the first difference
// named), clips aligned by column, resampled between rates, and two motions
// compared with known answers.
#include "metrics/motion_diff.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/forward_kinematics.hpp"

namespace hal::metrics {
namespace {

using C = runtime::ChannelType;

runtime::Joint joint(std::string name, int parent, Eigen::Vector3d offset, std::vector<C> channels,
                     std::string order = "ZXY") {
    runtime::Joint j;
    j.name = std::move(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    j.rotation_order = *runtime::RotationOrder::from_name(order);
    return j;
}

// hips (Xposition Yposition Zposition Zrotation Xrotation Yrotation) with two
// children: knee 10 units down-left (Xrotation), elbow 10 up (Zrotation
// Xrotation), each with a tip.
runtime::Skeleton skeleton() {
    runtime::Skeleton s;
    s.joints = {joint("hips", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation}),
                joint("knee", 0, {0, -10, 0}, {C::Xrotation}), joint("elbow", 0, {0, 10, 0}, {C::Zrotation, C::Xrotation})};
    s.joints[1].end_site = Eigen::Vector3d(0, -10, 0);
    s.joints[2].end_site = Eigen::Vector3d(0, 10, 0);
    return s;
}

// The same skeleton with the children in the other order and the hips'
// position channels after its rotations.
runtime::Skeleton reordered() {
    runtime::Skeleton s;
    s.joints = {joint("hips", -1, {0, 0, 0}, {C::Zrotation, C::Xrotation, C::Yrotation, C::Xposition, C::Yposition, C::Zposition}),
                joint("elbow", 0, {0, 10, 0}, {C::Zrotation, C::Xrotation}), joint("knee", 0, {0, -10, 0}, {C::Xrotation})};
    s.joints[1].end_site = Eigen::Vector3d(0, 10, 0);
    s.joints[2].end_site = Eigen::Vector3d(0, -10, 0);
    return s;
}

// `frames` frames of skeleton()'s 9 channels at `frame_time`: channel c at
// time t is c + slope · t (a line per channel: linear interpolation is exact).
runtime::Clip lines(std::size_t frames, double frame_time, double slope = 1) {
    runtime::Clip clip;
    clip.frame_time = frame_time;
    clip.frames = frames;
    clip.channels = 9;
    for (std::size_t f = 0; f < frames; ++f)
        for (std::size_t c = 0; c < 9; ++c)
            clip.values.push_back(static_cast<double>(c) + slope * static_cast<double>(f) * frame_time);
    return clip;
}

TEST(MotionDiff, MatchesJointsAndChannelsByName) {
    SkeletonMatch m = match_skeletons(skeleton(), reordered());
    ASSERT_EQ(m.mismatch, "");
    // a's columns: hips X Y Z pos, Z X Y rot, knee X, elbow Z X; b's: hips Z X Y rot (0-2), X Y Z pos (3-5),
    // elbow Z X (6, 7), knee X (8)
    EXPECT_EQ(m.columns, (std::vector<std::size_t>{3, 4, 5, 0, 1, 2, 8, 6, 7}));
    EXPECT_EQ(m.offsets_differ, 0u);

    runtime::Clip b;
    b.frame_time = 0.01;
    b.frames = 2;
    b.channels = 9;
    b.values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13, 14, 15, 16, 17, 18};
    runtime::Clip aligned = align_columns(b, m);
    EXPECT_EQ(aligned.frames, 2u);
    EXPECT_EQ(aligned.frame_time, 0.01);
    EXPECT_EQ(aligned.values, (std::vector<double>{3, 4, 5, 0, 1, 2, 8, 6, 7, 13, 14, 15, 10, 11, 12, 18, 16, 17}));
}

TEST(MotionDiff, NamesTheFirstDifference) {
    const runtime::Skeleton a = skeleton();
    auto mismatch = [&a](const runtime::Skeleton& b) { return match_skeletons(a, b).mismatch; };

    runtime::Skeleton renamed = a;
    renamed.joints[1].name = "shin";
    EXPECT_EQ(mismatch(renamed), "joint 'knee' of a is not in b");
    EXPECT_EQ(match_skeletons(a, renamed, "'x.bvh'", "'y.bvh'").mismatch, "joint 'knee' of 'x.bvh' is not in 'y.bvh'");

    runtime::Skeleton extra = a;
    extra.joints.push_back(joint("head", 2, {0, 5, 0}, {C::Xrotation}));
    EXPECT_EQ(mismatch(extra), "joint 'head' of b is not in a");

    runtime::Skeleton moved = a;
    moved.joints[1].parent = 2;
    EXPECT_EQ(mismatch(moved), "joint 'knee' is a child of 'hips' in a, of 'elbow' in b");
    runtime::Skeleton rooted = a;
    rooted.joints[1].parent = -1;
    EXPECT_EQ(mismatch(rooted), "joint 'knee' is a child of 'hips' in a, the root in b");

    runtime::Skeleton fewer = a;
    fewer.joints[2].channels = {C::Zrotation};
    EXPECT_EQ(mismatch(fewer), "joint 'elbow' has channel Xrotation in a, not in b");
    runtime::Skeleton more = a;
    more.joints[1].channels = {C::Xrotation, C::Yrotation};
    EXPECT_EQ(mismatch(more), "joint 'knee' has channel Yrotation in b, not in a");

    runtime::Skeleton turned = a;
    turned.joints[2].channels = {C::Xrotation, C::Zrotation};
    turned.joints[2].rotation_order = *runtime::RotationOrder::from_name("XZY");
    EXPECT_EQ(mismatch(turned), "joint 'elbow' turns in ZX order in a, XZ in b: its angles are not comparable");
    // an order that differs only where the joint has no channel is the same order
    runtime::Skeleton same_turns = a;
    same_turns.joints[2].rotation_order = *runtime::RotationOrder::from_name("ZYX");
    EXPECT_EQ(mismatch(same_turns), "");

    runtime::Skeleton axes = a;
    axes.joints[1].pre = runtime::axis_rotation(runtime::Axis::Y, 30);
    EXPECT_EQ(mismatch(axes), "joint 'knee' turns about other axes (ASF axis) in b than in a: its angles are not comparable");
}

TEST(MotionDiff, OffsetsThatDifferAreReportedNotFatal) {
    const runtime::Skeleton a = skeleton();
    runtime::Skeleton b = a;
    b.joints[1].offset = Eigen::Vector3d(0, -12, 0);
    b.joints[2].offset = Eigen::Vector3d(0, 10, 1);
    b.joints[0].offset = Eigen::Vector3d(5, 5, 5);  // replaced by the hips' position channels: not a bone
    SkeletonMatch m = match_skeletons(a, b);
    EXPECT_EQ(m.mismatch, "");
    EXPECT_EQ(m.offsets_differ, 2u);
    EXPECT_EQ(m.first_offset, "knee");
    EXPECT_EQ(m.max_offset, 2);
    // within 1e-6 of the skeleton's size (40 units here): the same bone
    b = a;
    b.joints[1].offset = Eigen::Vector3d(0, -10 - 3e-5, 0);
    EXPECT_EQ(runtime::skeleton_height(a), 40);
    EXPECT_EQ(match_skeletons(a, b).offsets_differ, 0u);
    b.joints[1].offset = Eigen::Vector3d(0, -10 - 5e-5, 0);
    EXPECT_EQ(match_skeletons(a, b).offsets_differ, 1u);
}

TEST(MotionDiff, SameRate) {
    EXPECT_TRUE(same_rate(1.0 / 120, 0.0083333));    // CMU's rounded frame time
    EXPECT_TRUE(same_rate(1.0 / 120, 0.008333333));
    EXPECT_FALSE(same_rate(1.0 / 120, 0.00833));     // 4e-4 apart
    EXPECT_FALSE(same_rate(1.0 / 120, 1.0 / 100));
}

TEST(MotionDiff, ResamplesLinearlyAtTheLowerRatesFrameTimes) {
    const runtime::Skeleton s = skeleton();
    // lines are kept exactly: 11 frames at 100 fps (0.1 s) taken at 40 fps
    // are the instants 0, 0.025, 0.05, 0.075, 0.1
    runtime::Clip r = resample(s, lines(11, 0.01, 4), 0.025);
    EXPECT_EQ(r.frame_time, 0.025);
    ASSERT_EQ(r.frames, 5u);
    for (std::size_t k = 0; k < 5; ++k)
        for (std::size_t c = 0; c < 9; ++c)
            EXPECT_NEAR(r.at(k, c), static_cast<double>(c) + 4 * 0.025 * static_cast<double>(k), 1e-12) << k << " " << c;
    // the span decides the frames: 10 frames at 100 fps (0.09 s) give 0, 0.025, 0.05, 0.075
    EXPECT_EQ(resample(s, lines(10, 0.01), 0.025).frames, 4u);
    // an instant on a source frame takes its values exactly: every other frame
    runtime::Clip source = lines(7, 0.01, 3.7);
    runtime::Clip half = resample(s, source, 0.02);
    ASSERT_EQ(half.frames, 4u);
    for (std::size_t k = 0; k < 4; ++k)
        for (std::size_t c = 0; c < 9; ++c) EXPECT_EQ(half.at(k, c), source.at(2 * k, c));
    // one frame stays one frame
    EXPECT_EQ(resample(s, lines(1, 0.01), 0.5).frames, 1u);
}

TEST(MotionDiff, ResamplesRotationsOnTheirUnwrappedCurves) {
    // knee.Xrotation and hips.Xposition both 177, 179, -179 at 100 fps; at
    // 1.5 frames the rotation is halfway from 179° to 181° (-179° unwrapped),
    // the position halfway from 179 to -179
    runtime::Clip clip = lines(3, 0.01);
    for (std::size_t c : {0, 6}) {
        clip.at(0, c) = 177;
        clip.at(1, c) = 179;
        clip.at(2, c) = -179;
    }
    runtime::Clip r = resample(skeleton(), clip, 0.015);
    ASSERT_EQ(r.frames, 2u);  // 0 and 0.015 s (0.03 s is past the last frame, 0.02 s)
    EXPECT_EQ(r.at(0, 6), 177);
    EXPECT_DOUBLE_EQ(r.at(1, 6), 180);
    EXPECT_DOUBLE_EQ(r.at(1, 0), 0);
}

TEST(MotionDiff, IdenticalMotionsDiffToZero) {
    runtime::Motion a{skeleton(), lines(50, 0.01, 30)};
    MotionDiff d = diff_motions(a, a);
    EXPECT_EQ(d.error.frames, 50u);
    EXPECT_EQ(d.error.mean_angle, 0);
    EXPECT_EQ(d.error.max_angle, 0);
    EXPECT_EQ(d.error.max_position, 0);
    EXPECT_EQ(d.resampled, MotionDiff::Resampled::none);
    // the same motion in another joint and channel order
    SkeletonMatch m = match_skeletons(reordered(), skeleton());
    runtime::Motion b{reordered(), align_columns(a.clip, m)};
    d = diff_motions(a, b);
    EXPECT_EQ(d.error.max_angle, 0);
    EXPECT_EQ(d.error.max_position, 0);
    ASSERT_EQ(d.error.dofs.size(), 9u);
    EXPECT_EQ(d.error.dofs[6].track, "knee.Xrotation");
}

TEST(MotionDiff, ConstantShiftOnOneDof) {
    runtime::Motion a{skeleton(), lines(20, 0.01, 30)};
    runtime::Motion b = a;
    for (std::size_t f = 0; f < 20; ++f) b.clip.at(f, 8) += 1;  // elbow.Xrotation, 1° more
    MotionDiff d = diff_motions(a, b);
    ASSERT_EQ(d.error.dofs.size(), 9u);
    for (std::size_t c = 0; c < 9; ++c) {
        EXPECT_NEAR(d.error.dofs[c].mean, c == 8 ? 1 : 0, 1e-12) << c;
        EXPECT_NEAR(d.error.dofs[c].max, c == 8 ? 1 : 0, 1e-12) << c;
    }
    EXPECT_NEAR(d.error.mean_angle, 1.0 / 6, 1e-12);  // 6 rotation DOFs
    EXPECT_NEAR(d.error.max_angle, 1, 1e-12);
    // the elbow's rotation moves its tip only, not a joint
    EXPECT_NEAR(d.error.max_position, 0, 1e-12);
}

TEST(MotionDiff, AnglesDifferModuloWholeTurns) {
    runtime::Motion a{skeleton(), lines(4, 0.01)};
    runtime::Motion b = a;
    b.clip.at(0, 6) += 360;      // the same pose
    b.clip.at(1, 6) += 359;      // 1° less
    b.clip.at(2, 6) -= 720 - 2;  // 2° more
    b.clip.at(3, 6) += 180;      // half a turn: the largest difference there is
    MotionDiff d = diff_motions(a, b);
    EXPECT_NEAR(d.error.dofs[6].max, 180, 1e-12);
    EXPECT_NEAR(d.error.dofs[6].mean, (0 + 1 + 2 + 180) / 4.0, 1e-12);
}

TEST(MotionDiff, HigherRateResampledAndCommonSpan) {
    runtime::Motion a{skeleton(), lines(21, 0.01, 5)};   // 0.2 s at 100 fps
    runtime::Motion b{skeleton(), lines(6, 0.025, 5)};   // 0.125 s at 40 fps: the same lines
    MotionDiff d = diff_motions(a, b);
    EXPECT_EQ(d.resampled, MotionDiff::Resampled::a);
    EXPECT_EQ(d.frame_time, 0.025);
    EXPECT_EQ(d.frames_a, 9u);  // 0 .. 0.2 s at 40 fps
    EXPECT_EQ(d.frames_b, 6u);
    EXPECT_EQ(d.error.frames, 6u);
    EXPECT_NEAR(d.error.max_angle, 0, 1e-12);
    EXPECT_NEAR(d.error.max_position, 0, 1e-12);
    d = diff_motions(b, a);
    EXPECT_EQ(d.resampled, MotionDiff::Resampled::b);
    EXPECT_EQ(d.frames_a, 6u);
    EXPECT_EQ(d.frames_b, 9u);
    // a line against another slope: |Δ| = 1 × t at each compared instant
    runtime::Motion steeper{skeleton(), lines(6, 0.025, 6)};
    d = diff_motions(a, steeper);
    EXPECT_NEAR(d.error.dofs[3].max, 0.125, 1e-12);
    EXPECT_NEAR(d.error.dofs[3].mean, 0.025 * (0 + 1 + 2 + 3 + 4 + 5) / 6, 1e-12);
}

TEST(MotionDiff, DofsNotComparedTakeAsValues) {
    runtime::Motion a{skeleton(), lines(5, 0.01)};
    runtime::Motion b = a;
    for (std::size_t f = 0; f < 5; ++f) {
        b.clip.at(f, 0) += 3;  // hips.Xposition: moves every joint
        b.clip.at(f, 6) += 2;  // knee.Xrotation
    }
    std::string error;
    std::vector<analyzer::Dof> knee = *analyzer::select_dofs(a.skeleton, "knee", error);
    MotionDiff d = diff_motions(a, b, knee);
    ASSERT_EQ(d.error.dofs.size(), 1u);
    EXPECT_EQ(d.error.dofs[0].track, "knee.Xrotation");
    EXPECT_NEAR(d.error.max_angle, 2, 1e-12);
    EXPECT_EQ(d.error.max_position, 0);  // the hips' move is not compared
    d = diff_motions(a, b);
    EXPECT_NEAR(d.error.max_position, 3, 1e-12);
}

}  // namespace
}  // namespace hal::metrics
