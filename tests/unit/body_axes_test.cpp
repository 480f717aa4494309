// Up, left and forward from a skeleton's rest geometry (runtime/body_axes.hpp):
// the example humanoid, the same turned to Z up and reflected, CMU's and
// HDM05's ASF, a CMU BVH conversion; Bandai's rest pose (not standing) and a
// skeleton without left/right pairs are not decided.
#include "runtime/body_axes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "cli/skeleton_channels.hpp"
#include "lsp/hover.hpp"
#include "tests/unit/corpus.hpp"

namespace hal::runtime {
namespace {

namespace fs = std::filesystem;
using V = Eigen::Vector3d;

Skeleton load(const fs::path& path) {
    std::string why;
    std::optional<Skeleton> s = cli::load_skeleton(path.string(), why);
    EXPECT_TRUE(s) << path << ": " << why;
    return s ? *s : Skeleton{};
}

Skeleton humanoid() { return load(fs::path(HAL_EXAMPLES_DIR) / "skeletons" / "humanoid.bvh"); }

// Every offset and end site mapped by `m` (a rest pose in other axes; BVH joints have pre = I).
Skeleton transformed(Skeleton s, const Eigen::Matrix3d& m) {
    for (Joint& j : s.joints) {
        j.offset = m * j.offset;
        if (j.end_site) j.end_site = m * *j.end_site;
    }
    return s;
}

void expect_axes(const std::optional<BodyAxes>& axes, V up, V left, V forward) {
    ASSERT_TRUE(axes);
    EXPECT_EQ(axes->up, up);
    EXPECT_EQ(axes->left, left);
    EXPECT_EQ(axes->forward, forward);
}

TEST(BodyAxes, HumanoidIsYUpXLeftZForward) {
    // LeftHip at +9 X, the spine up +Y, the toes 12 + 6 ahead along +Z
    std::optional<BodyAxes> axes = body_axes(humanoid());
    expect_axes(axes, V::UnitY(), V::UnitX(), V::UnitZ());
    EXPECT_EQ(axes->midline, 0);
}

TEST(BodyAxes, FollowTheGeometryNotAConvention) {
    Eigen::Matrix3d z_up;  // y -> z, z -> -y: stood up along Z, facing -Y
    z_up << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    expect_axes(body_axes(transformed(humanoid(), z_up)), V::UnitZ(), V::UnitX(), -V::UnitY());
    Eigen::Matrix3d reflected = Eigen::Vector3d(-1, 1, 1).asDiagonal();  // the left side at -X
    expect_axes(body_axes(transformed(humanoid(), reflected)), V::UnitY(), -V::UnitX(), V::UnitZ());
    Eigen::Matrix3d lying;  // y -> x, x -> -y: up along +X, the left side at -Y
    lying << 0, 1, 0, -1, 0, 0, 0, 0, 1;
    expect_axes(body_axes(transformed(humanoid(), lying)), V::UnitX(), -V::UnitY(), V::UnitZ());
}

TEST(BodyAxes, UndecidedWithoutPairsOrAStandingPose) {
    Skeleton s = humanoid();
    Skeleton spine;  // Hips, Spine, Chest, Neck, Head: no left and right
    for (std::size_t j = 0; j < 5; ++j) spine.joints.push_back(s.joints[j]);
    spine.joints.back().end_site = V(0, 18, 0);
    EXPECT_FALSE(body_axes(spine));
    Eigen::Matrix3d flat;  // squashed to as deep as it is tall: no clear up
    flat << 1, 0, 0, 0, 0.3, 0, 0, 0, 3;
    EXPECT_FALSE(body_axes(transformed(s, flat)));
    Eigen::Matrix3d toes_down;  // depth removed: the toes point nowhere
    toes_down << 1, 0, 0, 0, 1, 0, 0, 0, 0;
    EXPECT_FALSE(body_axes(transformed(s, toes_down)));
}

TEST(BodyAxes, CorpusSkeletons) {
    HAL_REQUIRE_CORPUS();
    const fs::path corpus = test::corpus_dir();
    // CMU's ASF: lhipjoint toward +X, lowerback up +Y, lfoot and ltoes toward +Z
    expect_axes(body_axes(load(corpus / "cmu-amc" / "16" / "16.asf")), V::UnitY(), V::UnitX(), V::UnitZ());
    expect_axes(body_axes(load(corpus / "hdm05" / "bd" / "HDM_bd.asf")), V::UnitY(), V::UnitX(), V::UnitZ());
    expect_axes(body_axes(load(corpus / "cmu-bvh" / "daz-friendly" / "02" / "02_03.bvh")), V::UnitY(), V::UnitX(),
                V::UnitZ());
    // Bandai: every rest offset along its parent's ±X — no standing figure
    EXPECT_FALSE(body_axes(load(corpus / "bandai-namco" / "dataset-1" / "dataset-1_walk_normal_001.bvh")));
}

TEST(BodyAxes, NameTheMotionInTheHover) {
    Skeleton s = humanoid();
    EXPECT_EQ(lsp::limb_motion(s, "LeftHip", "Xrotation"), "a positive value moves LeftKnee toward −Z (backwards) at the rest pose");
    EXPECT_EQ(lsp::limb_motion(s, "LeftHip", "Zrotation"),
              "a positive value moves LeftKnee toward +X (outwards, to the left) at the rest pose");
    EXPECT_EQ(lsp::limb_motion(s, "RightHip", "Zrotation"),
              "a positive value moves RightKnee toward +X (inwards, to the left) at the rest pose");
    // the arm along +X: Zrotation lifts the hand, Yrotation swings it back
    EXPECT_EQ(lsp::limb_motion(s, "LeftShoulder", "Zrotation"),
              "a positive value moves LeftElbow toward +Y (up) at the rest pose");
    EXPECT_EQ(lsp::limb_motion(s, "LeftShoulder", "Yrotation"),
              "a positive value moves LeftElbow toward −Z (backwards) at the rest pose");
    // on the midline: no outwards or inwards
    EXPECT_EQ(lsp::limb_motion(s, "Spine", "Zrotation"), "a positive value moves Chest toward −X (to the right) at the rest pose");
    // a skeleton whose geometry does not tell: the skeleton's axes only
    Eigen::Matrix3d flat;
    flat << 1, 0, 0, 0, 0.3, 0, 0, 0, 3;
    EXPECT_EQ(lsp::limb_motion(transformed(s, flat), "LeftHip", "Xrotation"),
              "a positive value moves LeftKnee toward −Z (at the rest pose, in the skeleton's axes)");
}

TEST(BodyAxes, NameTheMotionOnCmu) {
    HAL_REQUIRE_CORPUS();
    // lfemur's axis is X turned 20° about Z, its bone along (sin 20°, −cos 20°, 0):
    // axis × bone = −Z, backwards
    Skeleton s = load(test::corpus_dir() / "cmu-amc" / "16" / "16.asf");
    EXPECT_EQ(lsp::limb_motion(s, "lfemur", "rx"), "a positive value moves ltibia toward −Z (backwards) at the rest pose");
}

}  // namespace
}  // namespace hal::runtime
