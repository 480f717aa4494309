#include "runtime/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "runtime/bvh.hpp"

namespace hal::runtime {
namespace {

Joint joint(std::string name, int parent, Eigen::Vector3d offset, std::vector<ChannelType> channels,
            const char* order = "ZXY") {
    Joint j;
    j.name = std::move(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    j.rotation_order = *RotationOrder::from_name(order);
    return j;
}

using C = ChannelType;

// root at (1, 2, 3) turned +90° about Z; a child 1 unit along X bent +90°
// about Z again, with a tip 1 unit along X.
TEST(ForwardKinematics, ChainWithKnownAnswer) {
    Motion m;
    m.skeleton.joints.push_back(joint("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition, C::Zrotation}));
    m.skeleton.joints.push_back(joint("elbow", 0, {1, 0, 0}, {C::Zrotation}));
    m.skeleton.joints[1].end_site = Eigen::Vector3d(1, 0, 0);
    m.clip.channels = 5;
    m.clip.frames = 1;
    m.clip.values = {1, 2, 3, 90, 90};
    Pose p = poses(m)[0];
    EXPECT_TRUE(p.joints[0].isApprox(Eigen::Vector3d(1, 2, 3), 1e-12));
    EXPECT_TRUE(p.joints[1].isApprox(Eigen::Vector3d(1, 3, 3), 1e-12));
    ASSERT_EQ(p.end_sites.size(), 1u);
    EXPECT_TRUE(p.end_sites[0].isApprox(Eigen::Vector3d(0, 3, 3), 1e-12));
}

// Position channels replace the offset (the reading that fits real files).
TEST(ForwardKinematics, PositionChannelsReplaceTheOffset) {
    Motion m;
    m.skeleton.joints.push_back(joint("root", -1, {0, 0, 0}, {}));
    m.skeleton.joints.push_back(joint("spine", 0, {15, 0, 0}, {C::Xposition, C::Zrotation}));
    m.clip.channels = 2;
    m.clip.frames = 1;
    m.clip.values = {15, 0};
    EXPECT_TRUE(poses(m)[0].joints[1].isApprox(Eigen::Vector3d(15, 0, 0), 1e-12));
}

// An Acclaim bone: local = C·M·C⁻¹ with C the bone's axis.
TEST(ForwardKinematics, PreRotationConjugatesTheChannels) {
    Motion m;
    m.skeleton.joints.push_back(joint("root", -1, {0, 0, 0}, {}));
    Joint bone = joint("femur", 0, {0, 0, 0}, {C::Xrotation}, "ZYX");
    bone.pre = axis_rotation(Axis::Z, 90);  // its local x axis is the world's y axis
    bone.end_site = Eigen::Vector3d(1, 0, 0);
    m.skeleton.joints.push_back(bone);
    m.clip.channels = 1;
    m.clip.frames = 1;
    m.clip.values = {90};  // about the bone's x, i.e. the world's y: x goes to -z
    EXPECT_TRUE(poses(m)[0].end_sites[0].isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(ForwardKinematics, HeightIsTheLargestExtentOfTheRestPose) {
    Skeleton s;
    s.joints.push_back(joint("root", -1, {0, 90, 0}, {}));
    s.joints.push_back(joint("head", 0, {0, 80, 5}, {}));
    s.joints.push_back(joint("foot", 0, {10, -88, 0}, {}));
    s.joints[1].end_site = Eigen::Vector3d(0, 5, 0);
    EXPECT_DOUBLE_EQ(skeleton_height(s), (90 + 80 + 5) - 2);  // along Y
    s.joints.push_back(joint("hand", 0, {-200, 0, 0}, {}));
    EXPECT_DOUBLE_EQ(skeleton_height(s), 10 + 200);  // along X
}

TEST(ForwardKinematics, RestExtentIsTheBoxOfTheRestPose) {
    Skeleton s;
    EXPECT_EQ(rest_extent(s), Eigen::Vector3d::Zero());
    s.joints.push_back(joint("root", -1, {0, 90, 0}, {}));
    s.joints.push_back(joint("head", 0, {0, 80, 5}, {}));
    s.joints.push_back(joint("foot", 0, {10, -88, 0}, {}));
    s.joints.push_back(joint("hand", 0, {-200, 0, 0}, {}));
    s.joints[1].end_site = Eigen::Vector3d(0, 5, 0);
    EXPECT_EQ(rest_extent(s), Eigen::Vector3d(10 + 200, (90 + 80 + 5) - 2, 5));  // a T-pose: span 210, height 173
    EXPECT_DOUBLE_EQ(skeleton_height(s), 210);
}

// to_bvh_profile keeps every joint and end site where it was, whatever the
// input: pre-rotations, one or two rotation channels, any order, constant
// position channels on a non-root joint.
TEST(BvhProfile, KeepsForwardKinematics) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-170, 170), length(-20, 20);
    Motion m;
    m.skeleton.joints.push_back(joint("root", -1, {1, 2, 3}, {C::Yrotation, C::Xposition, C::Zposition, C::Xrotation}, "YXZ"));
    Joint a = joint("a b", 0, {0, 10, 0}, {C::Xrotation}, "ZYX");
    a.pre = rotation_matrix(*RotationOrder::from_name("ZYX"), {20, -30, 40});
    Joint b = joint("a b", 1, {5, 0, 1}, {C::Zrotation, C::Yposition, C::Xrotation}, "XZY");
    b.end_site = Eigen::Vector3d(0, -3, 0);
    Joint c = joint("c", 0, {0, -4, 2}, {C::Yrotation, C::Xrotation, C::Zrotation}, "YXZ");
    c.end_site = Eigen::Vector3d(1, 1, 1);
    m.skeleton.joints = {m.skeleton.joints[0], a, b, c};
    m.clip.channels = m.skeleton.channel_count();
    m.clip.frames = 50;
    for (std::size_t f = 0; f < m.clip.frames; ++f)
        for (std::size_t k = 0; k < m.clip.channels; ++k)
            m.clip.values.push_back(k == 6 ? 7.5 : (k == 1 || k == 2) ? length(rng) : angle(rng));

    std::string problem;
    std::optional<Motion> out = to_bvh_profile(m, problem);
    ASSERT_TRUE(out) << problem;
    EXPECT_EQ(bvh_profile_problem(out->skeleton), "");
    EXPECT_EQ(out->skeleton.joints[1].name, "a_b");
    EXPECT_EQ(out->skeleton.joints[2].name, "a_b_2");
    std::vector<Pose> before = poses(m), after = poses(*out);
    for (std::size_t f = 0; f < m.clip.frames; ++f) {
        for (std::size_t j = 0; j < before[f].joints.size(); ++j)
            EXPECT_LT((before[f].joints[j] - after[f].joints[j]).norm(), 1e-9) << f << " " << j;
        for (std::size_t e = 0; e < before[f].end_sites.size(); ++e)
            EXPECT_LT((before[f].end_sites[e] - after[f].end_sites[e]).norm(), 1e-9) << f << " " << e;
    }
}

TEST(BvhProfile, RefusesMovingPositionsBelowTheRoot) {
    Motion m;
    m.skeleton.joints.push_back(joint("root", -1, {0, 0, 0}, {}));
    m.skeleton.joints.push_back(joint("arm", 0, {1, 0, 0}, {C::Xposition}));
    m.skeleton.joints.push_back(joint("leg", 0, {0, -1, 0}, {}));
    m.clip.channels = 1;
    m.clip.frames = 2;
    m.clip.values = {1, 2};
    std::string problem;
    EXPECT_FALSE(to_bvh_profile(m, problem));
    EXPECT_EQ(problem, "joint 'arm' has a moving Xposition channel, which BVH can carry only on the root");
}

// A placeholder root (one child, which moves) gives way to its child; every
// other joint keeps its place.
TEST(BvhProfile, DropsAPlaceholderRootAboveAMovingChild) {
    Motion m;
    m.skeleton.joints.push_back(joint("joint_Root", -1, {0, 0, 0}, {C::Zposition, C::Yrotation}));
    m.skeleton.joints.push_back(joint("Hips", 0, {0, 90, 0}, {C::Xposition, C::Yposition, C::Zposition, C::Zrotation}));
    m.skeleton.joints.push_back(joint("Spine", 1, {0, 10, 0}, {C::Xrotation}));
    m.skeleton.joints[2].end_site = Eigen::Vector3d(0, 5, 0);
    m.clip.channels = 7;
    m.clip.frames = 3;
    m.clip.values = {0, 0, 1, 90, 0, 0, 0,  10, 30, 2, 91, 1, 20, 15,  20, 60, 3, 90, 2, 40, 30};
    std::string problem;
    std::optional<Motion> out = to_bvh_profile(m, problem);
    ASSERT_TRUE(out) << problem;
    ASSERT_EQ(out->skeleton.joints.size(), 2u);
    EXPECT_EQ(out->skeleton.joints[0].name, "Hips");
    EXPECT_EQ(bvh_profile_problem(out->skeleton), "");
    std::vector<Pose> before = poses(m), after = poses(*out);
    for (std::size_t f = 0; f < 3; ++f) {
        EXPECT_LT((before[f].joints[1] - after[f].joints[0]).norm(), 1e-9) << f;
        EXPECT_LT((before[f].joints[2] - after[f].joints[1]).norm(), 1e-9) << f;
        EXPECT_LT((before[f].end_sites[0] - after[f].end_sites[0]).norm(), 1e-9) << f;
    }
}

}  // namespace
}  // namespace hal::runtime
