#include "runtime/unwrap.hpp"

#include <gtest/gtest.h>

#include "runtime/forward_kinematics.hpp"

namespace hal::runtime {
namespace {

Motion spinning_joint() {
    Motion m;
    Joint root;
    root.name = "root";
    root.channels = {ChannelType::Xposition, ChannelType::Zrotation};
    root.end_site = Eigen::Vector3d(1, 0, 0);
    m.skeleton.joints.push_back(root);
    m.clip.channels = 2;
    // a steady turn of +50° per frame, written wrapped into (-180, 180]
    const double z[] = {170, -140, -90, -40, 10, 60, 110, 160, -150};
    m.clip.frames = std::size(z);
    for (double v : z) {
        m.clip.values.push_back(v);  // a translation channel: never unwrapped
        m.clip.values.push_back(v);
    }
    return m;
}

TEST(Unwrap, RemovesTurnJumpsFromRotationsOnly) {
    Motion m = spinning_joint();
    Motion original = m;
    unwrap_rotations(m.skeleton, m.clip);
    for (std::size_t f = 0; f < m.clip.frames; ++f) {
        EXPECT_DOUBLE_EQ(m.clip.at(f, 1), 170 + 50.0 * f) << f;
        EXPECT_EQ(m.clip.at(f, 0), original.clip.at(f, 0));
    }
}

TEST(Unwrap, KeepsEveryPose) {
    Motion m = spinning_joint();
    std::vector<Pose> before = poses(m);
    unwrap_rotations(m.skeleton, m.clip);
    std::vector<Pose> after = poses(m);
    for (std::size_t f = 0; f < m.clip.frames; ++f)
        EXPECT_TRUE(before[f].end_sites[0].isApprox(after[f].end_sites[0], 1e-12)) << f;
}

}  // namespace
}  // namespace hal::runtime
