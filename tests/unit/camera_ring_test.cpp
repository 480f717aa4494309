// The camera ring (measures/camera_ring.hpp): geometry and projection, with
// values derived from the definitions.
#include "measures/camera_ring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hal::measures {
namespace {

constexpr double pi = std::numbers::pi;

TEST(CameraRing, BoxCentreIsTheTargetAndRadiusDefaultsToThreeExtents) {
    std::vector<Trajectory> t = {{{1, 2, 3}, {-1, 0, 5}}, {{4, 1, 4}}};
    Box box = bounding_box(t);
    EXPECT_EQ(box.lo, Eigen::Vector3d(-1, 0, 3));
    EXPECT_EQ(box.hi, Eigen::Vector3d(4, 2, 5));
    EXPECT_EQ(box.largest_extent(), 5);  // x: 4 - (-1)
    CameraRing ring = camera_ring(t);
    EXPECT_EQ(ring.target, Eigen::Vector3d(1.5, 1, 4));
    EXPECT_EQ(ring.radius, 15);
    EXPECT_EQ(ring.cameras.size(), 8u);
    CameraRingOptions o;
    o.radius = 7;
    EXPECT_EQ(camera_ring(t, o).radius, 7);
}

TEST(CameraRing, CamerasOnTheCircleEvenlySpacedAtTheHeight) {
    const Eigen::Vector3d target(0.5, -2, 3);
    for (double height : {0.0, 2.5, -1.0}) {
        CameraRingOptions o;
        o.count = 12;
        o.radius = 4;
        o.height = height;
        o.start_degrees = 10;
        CameraRing ring = camera_ring(target, 1, o);
        ASSERT_EQ(ring.cameras.size(), 12u);
        for (std::size_t i = 0; i < 12; ++i) {
            Eigen::Vector3d offset = ring.cameras[i].centre - target;
            EXPECT_NEAR(offset.dot(ring.up), height, 1e-12);       // Y up by default
            EXPECT_NEAR(offset.y(), height, 1e-12);
            Eigen::Vector3d horizontal = offset - offset.dot(ring.up) * ring.up;
            EXPECT_NEAR(horizontal.norm(), 4, 1e-12);
            double angle = std::atan2(horizontal.dot(ring.e2), horizontal.dot(ring.e1)) * 180 / pi;
            double expected = 10 + 30.0 * static_cast<double>(i);
            EXPECT_NEAR(std::remainder(angle - expected, 360), 0, 1e-9) << i;
            EXPECT_DOUBLE_EQ(ring.angles_degrees[i], expected);
        }
    }
}

TEST(CameraRing, ZUpIsThePapersCircle) {
    // up = Z: e1 = X, e2 = Y, and camera θ sits at [r cos θ + cx, r sin θ + cy, cz]
    CameraRingOptions o;
    o.count = 4;
    o.radius = 2;
    o.up = Eigen::Vector3d::UnitZ();
    CameraRing ring = camera_ring(Eigen::Vector3d(1, 1, 1), 0, o);
    EXPECT_NEAR((ring.cameras[0].centre - Eigen::Vector3d(3, 1, 1)).norm(), 0, 1e-12);
    EXPECT_NEAR((ring.cameras[1].centre - Eigen::Vector3d(1, 3, 1)).norm(), 0, 1e-12);
    EXPECT_NEAR((ring.cameras[2].centre - Eigen::Vector3d(-1, 1, 1)).norm(), 0, 1e-12);
    EXPECT_NEAR((ring.cameras[3].centre - Eigen::Vector3d(1, -1, 1)).norm(), 0, 1e-12);
}

TEST(CameraRing, TargetProjectsToTheImageCentreAndUpProjectsUpward) {
    const Eigen::Vector3d target(0.3, 0.9, -0.4);
    for (double height : {0.0, 3.0}) {
        CameraRingOptions o;
        o.count = 16;
        o.radius = 6;
        o.height = height;
        o.focal_length = 1000;
        CameraRing ring = camera_ring(target, 1, o);
        for (const Camera& c : ring.cameras) {
            std::optional<Eigen::Vector2d> p = c.project(target);
            ASSERT_TRUE(p);
            EXPECT_NEAR(p->norm(), 0, 1e-9);
            // a point 0.5 above the target: straight up in the image
            std::optional<Eigen::Vector2d> q = c.project(target + 0.5 * Eigen::Vector3d::UnitY());
            ASSERT_TRUE(q);
            EXPECT_NEAR(q->x(), 0, 1e-9);
            EXPECT_GT(q->y(), 0);
            if (height == 0) {
                EXPECT_NEAR(q->y(), 1000 * 0.5 / 6, 1e-9);  // f · 0.5 / depth 6
            }
            EXPECT_NEAR(c.forward.norm(), 1, 1e-12);
            EXPECT_NEAR(c.right.dot(ring.up), 0, 1e-12);  // the image's x axis is horizontal
        }
    }
}

TEST(CameraRing, PinholeProjectionAndPointsBehind) {
    // camera at (0, 0, 10) looking at the origin, Y up: right = X, forward = -Z
    Camera c = look_at({0, 0, 10}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 500);
    EXPECT_NEAR((c.right - Eigen::Vector3d::UnitX()).norm(), 0, 1e-15);
    std::optional<Eigen::Vector2d> p = c.project({1, -2, 5});  // depth 5
    ASSERT_TRUE(p);
    EXPECT_DOUBLE_EQ(p->x(), 500 * 1 / 5.0);
    EXPECT_DOUBLE_EQ(p->y(), 500 * -2 / 5.0);
    EXPECT_EQ(c.depth({1, -2, 5}), 5);
    EXPECT_FALSE(c.project({0, 0, 11}));  // behind
    EXPECT_FALSE(c.project({3, 1, 10}));  // in the camera's plane: depth 0
    auto images = project(c, {{0, 0, 0}, {0, 0, 20}});
    ASSERT_EQ(images.size(), 2u);
    EXPECT_TRUE(images[0]);
    EXPECT_FALSE(images[1]);
}

}  // namespace
}  // namespace hal::measures
