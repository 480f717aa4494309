#include "runtime/rotation.hpp"

#include <gtest/gtest.h>

#include <random>

namespace hal::runtime {
namespace {

TEST(Rotation, OrderNames) {
    EXPECT_EQ(RotationOrder::from_name("ZXY")->name(), "ZXY");
    EXPECT_EQ(RotationOrder::from_name("xyz")->name(), "XYZ");
    EXPECT_FALSE(RotationOrder::from_name("XXY"));
    EXPECT_FALSE(RotationOrder::from_name("XY"));
    EXPECT_FALSE(RotationOrder::from_name("XYW"));
    EXPECT_EQ(all_rotation_orders().size(), 6u);
}

// Right-handed axis rotations: +90 degrees about Z takes X to Y.
TEST(Rotation, AxisRotationsAreRightHanded) {
    Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    EXPECT_TRUE((axis_rotation(Axis::Z, 90) * x).isApprox(y, 1e-15));
    EXPECT_TRUE((axis_rotation(Axis::X, 90) * y).isApprox(z, 1e-15));
    EXPECT_TRUE((axis_rotation(Axis::Y, 90) * z).isApprox(x, 1e-15));
}

// The product is in the listed order: {Z, X, Y} is Rz·Rx·Ry (BVH
// "Zrotation Xrotation Yrotation"), so Ry acts first on a vector.
TEST(Rotation, ProductFollowsTheListedOrder) {
    RotationOrder zxy = *RotationOrder::from_name("ZXY");
    Eigen::Matrix3d expected = axis_rotation(Axis::Z, 10) * axis_rotation(Axis::X, 20) * axis_rotation(Axis::Y, 30);
    EXPECT_TRUE(rotation_matrix(zxy, {10, 20, 30}).isApprox(expected, 1e-15));
    // Y first: Rz(90)·Rx(0)·Ry(90) takes Z to X (by Ry), then X to Y (by Rz)
    EXPECT_TRUE((rotation_matrix(zxy, {90, 0, 90}) * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
}

// euler_angles inverts rotation_matrix for every order, away from and at
// the gimbal-lock singularity.
TEST(Rotation, EulerAnglesInvertRotationMatrixForAllOrders) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> outer(-179.9, 179.9), middle(-89.9, 89.9);
    for (const RotationOrder& order : all_rotation_orders()) {
        for (int i = 0; i < 2000; ++i) {
            Eigen::Vector3d a(outer(rng), middle(rng), outer(rng));
            Eigen::Vector3d back = euler_angles(order, rotation_matrix(order, a));
            EXPECT_LT((back - a).cwiseAbs().maxCoeff(), 1e-8) << order.name() << " " << a.transpose();
        }
        for (double b : {90.0, -90.0}) {
            Eigen::Matrix3d r = rotation_matrix(order, {25, b, -40});
            Eigen::Vector3d back = euler_angles(order, r);
            EXPECT_EQ(back[0], 0) << order.name();
            EXPECT_TRUE(rotation_matrix(order, back).isApprox(r, 1e-12)) << order.name() << " " << b;
        }
    }
}

}  // namespace
}  // namespace hal::runtime
