// metrics/motion_error.hpp: exact errors of a reconstruction that differs
// from its capture by known amounts.
#include "metrics/motion_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/forward_kinematics.hpp"

namespace hal::metrics {
namespace {

using C = runtime::ChannelType;

// root (Xposition, Zrotation) and an elbow 1 unit along x (Zrotation) with a
// tip; `frames` frames at 100 fps: root.tx = f / 10, root.rz = 0, elbow.rz
// turning 2° a frame from 170°, stored wrapped into (-180, 180].
runtime::Motion capture(std::size_t frames) {
    runtime::Motion m;
    runtime::Joint root;
    root.name = "root";
    root.channels = {C::Xposition, C::Zrotation};
    runtime::Joint elbow;
    elbow.name = "elbow";
    elbow.parent = 0;
    elbow.offset = Eigen::Vector3d(1, 0, 0);
    elbow.channels = {C::Zrotation};
    elbow.end_site = Eigen::Vector3d(1, 0, 0);
    m.skeleton.joints = {root, elbow};
    m.clip.channels = 3;
    m.clip.frames = frames;
    m.clip.frame_time = 0.01;
    for (std::size_t f = 0; f < frames; ++f) {
        double angle = 170 + 2.0 * static_cast<double>(f);
        while (angle > 180) angle -= 360;
        m.clip.values.insert(m.clip.values.end(), {static_cast<double>(f) / 10, 0, angle});
    }
    return m;
}

// The capture's unwrapped curves, with root.tx moved by `shift` on the first
// `shifted` frames and elbow.rz by 0.5°, cut to `frames` frames.
runtime::Clip reconstruction(const runtime::Motion& m, std::size_t frames, std::size_t shifted, double shift) {
    std::vector<analyzer::Curve> curves = analyzer::curves_of(m, analyzer::all_dofs(m.skeleton));
    runtime::Clip r = m.clip;
    r.frames = frames;
    r.values.resize(frames * r.channels);
    for (std::size_t f = 0; f < frames; ++f) {
        r.at(f, 0) = curves[0].values[f] + (f < shifted ? shift : 0);
        r.at(f, 1) = curves[1].values[f];
        r.at(f, 2) = curves[2].values[f] + 0.5;
    }
    return r;
}

TEST(MotionError, KnownDifferences) {
    runtime::Motion m = capture(100);
    std::vector<analyzer::Curve> curves = analyzer::curves_of(m, analyzer::all_dofs(m.skeleton));
    ASSERT_DOUBLE_EQ(curves[2].values[99], 170 + 198);  // unwrapped: whole turns added
    MotionError e = motion_error(m, curves, reconstruction(m, 100, 50, 0.25));
    EXPECT_EQ(e.frames, 100u);
    ASSERT_EQ(e.dofs.size(), 3u);
    EXPECT_EQ(e.dofs[0].track, "root.Xposition");
    EXPECT_EQ(e.dofs[0].kind, checked::ChannelKind::translation);
    EXPECT_NEAR(e.dofs[0].mean, 0.125, 1e-12);
    EXPECT_NEAR(e.dofs[0].max, 0.25, 1e-12);
    EXPECT_EQ(e.dofs[1].mean, 0);
    EXPECT_EQ(e.dofs[2].track, "elbow.Zrotation");
    EXPECT_NEAR(e.dofs[2].mean, 0.5, 1e-12);  // against the unwrapped curve, not the stored ±180° values
    EXPECT_NEAR(e.dofs[2].max, 0.5, 1e-12);
    EXPECT_NEAR(e.mean_angle, 0.25, 1e-12);  // two rotation DOFs: 0 and 0.5
    EXPECT_NEAR(e.max_angle, 0.5, 1e-12);
    // joint positions: the root and the elbow both move with root.tx (the
    // elbow's own rotation moves only its tip, not a joint)
    EXPECT_NEAR(e.mean_position, 0.125, 1e-12);
    EXPECT_NEAR(e.max_position, 0.25, 1e-12);
    EXPECT_NEAR(e.p99_position, 0.25, 1e-12);
    EXPECT_EQ(e.height, runtime::skeleton_height(m.skeleton));
}

// The 99th percentile: the smallest distance with at least 99% of the 200
// joint-frames at or below it.
TEST(MotionError, NinetyNinthPercentile) {
    runtime::Motion m = capture(100);
    std::vector<analyzer::Curve> curves = analyzer::curves_of(m, analyzer::all_dofs(m.skeleton));
    MotionError two = motion_error(m, curves, reconstruction(m, 100, 1, 2.0));  // 2 of 200 at 2
    EXPECT_EQ(two.p99_position, 0);
    EXPECT_NEAR(two.max_position, 2, 1e-12);
    EXPECT_NEAR(two.mean_position, 4.0 / 200, 1e-12);
    MotionError six = motion_error(m, curves, reconstruction(m, 100, 3, 2.0));  // 6 of 200 at 2
    EXPECT_NEAR(six.p99_position, 2, 1e-12);
}

TEST(MotionError, ComparesTheCommonFrames) {
    runtime::Motion m = capture(100);
    std::vector<analyzer::Curve> curves = analyzer::curves_of(m, analyzer::all_dofs(m.skeleton));
    MotionError e = motion_error(m, curves, reconstruction(m, 80, 40, 1.0));
    EXPECT_EQ(e.frames, 80u);
    EXPECT_NEAR(e.dofs[0].mean, 0.5, 1e-12);
    EXPECT_NEAR(e.mean_position, 0.5, 1e-12);
    // only the DOFs given are compared; positions always over every joint
    MotionError one = motion_error(m, std::span(curves).subspan(2, 1), reconstruction(m, 100, 100, 1.0));
    ASSERT_EQ(one.dofs.size(), 1u);
    EXPECT_NEAR(one.mean_angle, 0.5, 1e-12);
    EXPECT_NEAR(one.mean_position, 1, 1e-12);
}

}  // namespace
}  // namespace hal::metrics
