// The representative functions (measures/representative.hpp): curvature of
// a projected trajectory and the projected joint angle, against values
// derived from the definitions.
//
// Central differences of a point turning on a circle of radius ρ at ω rad/s,
// sampled every h seconds, are exact rotations of the analytic ones with
// scaled magnitudes: the velocity has magnitude ρ·ω1, ω1 = sin(ωh)/h, and
// the acceleration ρ·ω2², ω2² = (2 − 2cos ωh)/h², so the discrete planar
// curvature is ω2² / (ρ ω1²) = 1 / (ρ cos²(ωh/2)), and the discrete
// spatio-temporal curvature with c = ρ ω1 (the mean image speed) is
// ρ ω2² / (ρ² ω1² + c²) = 1 / (2ρ cos²(ωh/2)).
#include "measures/representative.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hal::measures {
namespace {

constexpr double pi = std::numbers::pi;

// A point on a circle of radius R in the horizontal plane y = 0 around the
// origin (Y up), `turns` turns per second, sampled at `rate` for `seconds`.
Trajectory circle(double R, double turns, double rate, double seconds) {
    Trajectory t;
    for (std::size_t k = 0; k <= static_cast<std::size_t>(std::lround(seconds * rate)); ++k) {
        double a = 2 * pi * turns * static_cast<double>(k) / rate;
        t.push_back({R * std::cos(a), 0, R * std::sin(a)});
    }
    return t;
}

CurvatureOptions unfiltered(CurvatureKind kind) {
    CurvatureOptions o;
    o.kind = kind;
    o.lowpass = std::nullopt;
    return o;
}

TEST(Representative, CircleSeenFromAboveHasConstantCurvature) {
    const double R = 0.8, H = 5, f = 1000, rate = 120, turns = 0.5;
    // straight above the centre, looking down; image up = X, right = Z
    Camera above = look_at({0, H, 0}, {0, 0, 0}, Eigen::Vector3d::UnitX(), f);
    Trajectory t = circle(R, turns, rate, 4);
    const double rho = f * R / H;  // the image is a circle of this radius
    const double half = std::cos(2 * pi * turns / rate / 2);
    const double planar = 1 / (rho * half * half), spatio_temporal = 1 / (2 * rho * half * half);

    ViewFunction p = external_function(above, t, rate, unfiltered(CurvatureKind::planar));
    ViewFunction s = external_function(above, t, rate, unfiltered(CurvatureKind::spatio_temporal));
    ASSERT_EQ(p.values.size(), t.size());
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
        // x = ρ sin, y = ρ cos: clockwise in the image, so the signed curvature is negative
        EXPECT_NEAR(p.values[k], -planar, 1e-9 * planar) << k;
        EXPECT_NEAR(s.values[k], spatio_temporal, 1e-9 * spatio_temporal) << k;
        EXPECT_FALSE(p.degenerate[k]);
        EXPECT_FALSE(s.degenerate[k]);
    }
}

TEST(Representative, CircleSeenEdgeOnFromARingAtHeightZeroIsALine) {
    // the cameras lie in the circle's plane: every image point has y = 0, the
    // image is a segment traversed back and forth, the planar curvature is 0
    // wherever it is defined, and its stops (the point moving along the view
    // ray) are degenerate: two per turn
    const double R = 0.5, rate = 120, turns = 1;
    Trajectory t = circle(R, turns, rate, 3);  // 3 turns
    CameraRingOptions o;
    o.count = 8;
    o.focal_length = 1000;
    CameraRing ring = camera_ring(std::span<const Trajectory>(&t, 1), o);
    EXPECT_NEAR(ring.target.norm(), 0, 1e-12);
    EXPECT_NEAR(ring.radius, 3 * 2 * R, 1e-12);
    for (const Camera& c : ring.cameras) {
        for (const auto& image : project(c, t)) {
            ASSERT_TRUE(image);
            EXPECT_NEAR(image->y(), 0, 1e-9);
        }
        ViewFunction p = external_function(c, t, rate, unfiltered(CurvatureKind::planar));
        std::size_t runs = 0;
        for (std::size_t k = 0; k < t.size(); ++k) {
            if (!p.degenerate[k]) {
                EXPECT_NEAR(p.values[k], 0, 1e-9) << k;
            }
            if (p.degenerate[k] && (k == 0 || !p.degenerate[k - 1])) ++runs;
        }
        // 6 stops in 3 turns; a stop at an end of the clip may be split off, so 6 or 7 runs
        EXPECT_GE(runs, 6u);
        EXPECT_LE(runs, 7u);
    }
}

TEST(Representative, StraightLineAtConstantSpeedHasCurvatureZero) {
    const double rate = 120;
    Camera c = look_at({0, 1, 10}, {0, 1, 0}, Eigen::Vector3d::UnitY(), 1000);
    // parallel to the image plane: the image moves uniformly, both curvatures are 0
    Trajectory across, oblique;
    for (int k = 0; k < 240; ++k) {
        double s = k / rate;
        across.push_back({-1 + 0.9 * s, 0.4 + 0.3 * s, 0});
        oblique.push_back({-1 + 0.5 * s, 0.2 + 0.2 * s, -2 + 1.5 * s});  // towards the camera
    }
    for (CurvatureKind kind : {CurvatureKind::planar, CurvatureKind::spatio_temporal}) {
        CurvatureOptions o;  // filtered: a line passes the low-pass unchanged
        o.kind = kind;
        ViewFunction f = external_function(c, across, rate, o);
        for (std::size_t k = 0; k < across.size(); ++k) {
            EXPECT_NEAR(f.values[k], 0, 1e-9) << k;
            EXPECT_FALSE(f.degenerate[k]);
        }
    }
    // in depth, the image is still a line (so planar curvature 0), but not
    // uniform (perspective): the spatio-temporal curvature is not 0
    ViewFunction p = external_function(c, oblique, rate, unfiltered(CurvatureKind::planar));
    ViewFunction s = external_function(c, oblique, rate, unfiltered(CurvatureKind::spatio_temporal));
    double largest = 0;
    for (std::size_t k = 1; k + 1 < oblique.size(); ++k) {
        EXPECT_NEAR(p.values[k], 0, 1e-9) << k;
        largest = std::max(largest, s.values[k]);
    }
    EXPECT_GT(largest, 1e-6);
}

TEST(Representative, CurvatureDoesNotDependOnTheFocalLengthUpToScale) {
    // with the automatic time scale, scaling the image by s scales κ by 1/s
    const double rate = 120;
    Trajectory t;
    for (int k = 0; k < 300; ++k) {
        double s = k / rate;
        t.push_back({std::sin(2 * s), 0.3 * std::cos(3 * s), 0.2 * s});
    }
    Camera a = look_at({0, 0, 8}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 500);
    Camera b = a;
    b.focal_length = 2000;
    ViewFunction fa = external_function(a, t, rate), fb = external_function(b, t, rate);
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(fb.values[k] * 4, fa.values[k], 1e-9 * std::abs(fa.values[k])) << k;
}

TEST(Representative, PointsBehindTheCameraAreDegenerate) {
    const double rate = 60;
    Camera c = look_at({0, 0, 2}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 800);
    Trajectory t;
    for (int k = 0; k < 120; ++k) t.push_back({0.5 * std::sin(k / 10.0), 0, k < 50 ? 0.0 : 3.0});  // from frame 50 behind
    ViewFunction f = external_function(c, t, rate);
    for (std::size_t k = 0; k < t.size(); ++k)
        if (k >= 50) {
            EXPECT_TRUE(f.degenerate[k]) << k;
        }
    EXPECT_FALSE(f.degenerate[10]);
    Trajectory behind(10, Eigen::Vector3d(0, 0, 5));
    ViewFunction g = external_function(c, behind, rate);
    for (std::size_t k = 0; k < behind.size(); ++k) {
        EXPECT_TRUE(g.degenerate[k]);
        EXPECT_TRUE(std::isnan(g.values[k]));
    }
}

// An elbow in the plane z = z0: the joint at j, the proximal point along +X,
// the distal point at `degrees` from it.
Limb elbow(const Eigen::Vector3d& j, double degrees, int frames = 1) {
    Limb l;
    double a = degrees * pi / 180;
    for (int k = 0; k < frames; ++k) {
        l.joint.push_back(j);
        l.proximal.push_back(j + Eigen::Vector3d(0.7, 0, 0));
        l.distal.push_back(j + 1.3 * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    }
    return l;
}

TEST(Representative, PlanarElbowSeenFaceOnGivesThe3DAngle) {
    // the elbow's plane is parallel to the image plane: perspective is a
    // uniform scaling there, angles are kept exactly (off-centre too)
    Camera c = look_at({0, 0, 10}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 1000);
    for (double degrees : {20.0, 45.0, 90.0, 135.0, 170.0}) {
        ViewFunction f = internal_function(c, elbow({0.6, -0.4, 1}, degrees));
        EXPECT_NEAR(f.values[0], degrees, 1e-9);
        EXPECT_FALSE(f.degenerate[0]);
        // the mirror view (from behind) sees the same interior angle
        Camera back = look_at({0, 0, -10}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 1000);
        EXPECT_NEAR(internal_function(back, elbow({0.6, -0.4, 1}, degrees)).values[0], degrees, 1e-9);
        // the signed angle flips sign between them
        AngleOptions s;
        s.kind = AngleKind::signed_unwrapped;
        EXPECT_NEAR(internal_function(c, elbow({0.6, -0.4, 1}, degrees), s).values[0], degrees, 1e-9);
        EXPECT_NEAR(internal_function(back, elbow({0.6, -0.4, 1}, degrees), s).values[0], -degrees, 1e-9);
    }
}

TEST(Representative, SignedAngleIsUnwrapped) {
    // the distal axis turns through 180°: the signed angle goes on past 180
    Camera c = look_at({0, 0, 10}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 1000);
    Limb l;
    for (int k = 0; k <= 40; ++k) {
        double a = (150 + k) * pi / 180;  // 150° .. 190°
        l.joint.push_back({0, 0, 0});
        l.proximal.push_back({1, 0, 0});
        l.distal.push_back({std::cos(a), std::sin(a), 0});
    }
    AngleOptions s;
    s.kind = AngleKind::signed_unwrapped;
    ViewFunction f = internal_function(c, l, s);
    for (int k = 0; k <= 40; ++k) EXPECT_NEAR(f.values[k], 150 + k, 1e-9) << k;
    // the interior angle folds at 180° instead, and is degenerate within δ of it
    AngleOptions i;
    i.collinear_degrees = 2.5;  // between whole degrees, so that rounding cannot decide
    ViewFunction g = internal_function(c, l, i);
    EXPECT_NEAR(g.values[40], 170, 1e-9);
    for (int k = 0; k <= 40; ++k) EXPECT_EQ(g.degenerate[k], std::abs(150 + k - 180) < 2.5) << k;
}

TEST(Representative, LimbAlignedWithTheViewRayIsDegenerate) {
    // camera on +Z looking at the origin; the proximal axis leans β from the
    // view ray towards +X: foreshortening ratio (f sinβ / (10 − cosβ)) / (f / 10)
    Camera c = look_at({0, 0, 10}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 1000);
    auto limb = [](double beta_degrees) {
        double b = beta_degrees * pi / 180;
        Limb l;
        l.joint = {{0, 0, 0}};
        l.proximal = {{std::sin(b), 0, std::cos(b)}};
        l.distal = {{0, -1, 0}};
        return l;
    };
    auto ratio = [](double beta_degrees) {
        double b = beta_degrees * pi / 180;
        return 10 * std::sin(b) / (10 - std::cos(b));
    };
    EXPECT_LT(ratio(3), 0.1);
    EXPECT_GT(ratio(10), 0.1);
    EXPECT_TRUE(internal_function(c, limb(0)).degenerate[0]);  // projects to a point
    EXPECT_TRUE(internal_function(c, limb(3)).degenerate[0]);
    EXPECT_FALSE(internal_function(c, limb(10)).degenerate[0]);

    // on a ring of 4 at height 0 around the origin, a thigh along e1 points at
    // cameras 0 and 2 (degenerate there), square on to cameras 1 and 3
    CameraRingOptions o;
    o.count = 4;
    o.radius = 5;
    CameraRing ring = camera_ring(Eigen::Vector3d::Zero(), 1, o);
    Limb thigh;
    thigh.joint = {{0, 0, 0}};
    thigh.proximal = {ring.e1};
    thigh.distal = {{0, -1, 0}};
    std::vector<bool> degenerate;
    for (const Camera& cam : ring.cameras) degenerate.push_back(internal_function(cam, thigh).degenerate[0]);
    EXPECT_EQ(degenerate, (std::vector<bool>{true, false, true, false}));
    EXPECT_NEAR(internal_function(ring.cameras[1], thigh).values[0], 90, 1e-9);
}

TEST(Representative, CollinearAxesAreDegenerate) {
    Camera c = look_at({0, 0, 10}, {0, 0, 0}, Eigen::Vector3d::UnitY(), 1000);
    EXPECT_TRUE(internal_function(c, elbow({0, 0, 0}, 180)).degenerate[0]);
    EXPECT_TRUE(internal_function(c, elbow({0, 0, 0}, 179)).degenerate[0]);
    EXPECT_TRUE(internal_function(c, elbow({0, 0, 0}, 1)).degenerate[0]);
    EXPECT_FALSE(internal_function(c, elbow({0, 0, 0}, 177)).degenerate[0]);
    AngleOptions o;
    o.collinear_degrees = 0.5;
    EXPECT_FALSE(internal_function(c, elbow({0, 0, 0}, 179), o).degenerate[0]);
}

}  // namespace
}  // namespace hal::measures
