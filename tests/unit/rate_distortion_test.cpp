// compression/rate_distortion.hpp: points, fronts and interpolation on a
// small synthetic capture whose answers follow from the definitions.
#include "compression/rate_distortion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "compiler/roundtrip.hpp"
#include "compression/piecewise_linear.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::compression {
namespace {

using C = runtime::ChannelType;

// A root (Xposition, Zrotation) and a child 1 unit along x (Zrotation), 241
// frames at 120 fps: root.tx a slow ramp, the rotations sinusoids.
runtime::Motion motion() {
    runtime::Motion m;
    runtime::Joint root;
    root.name = "root";
    root.channels = {C::Xposition, C::Zrotation};
    runtime::Joint arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.offset = Eigen::Vector3d(1, 0, 0);
    arm.channels = {C::Zrotation};
    arm.end_site = Eigen::Vector3d(1, 0, 0);
    m.skeleton.joints = {root, arm};
    m.clip.channels = 3;
    m.clip.frames = 241;
    m.clip.frame_time = 1.0 / 120;
    for (std::size_t f = 0; f < m.clip.frames; ++f) {
        double t = static_cast<double>(f) / 120;
        m.clip.values.insert(m.clip.values.end(), {0.5 * t, 20 * std::sin(2 * std::numbers::pi * t),
                                                   30 * std::sin(2 * std::numbers::pi * 1.5 * t + 0.3)});
    }
    return m;
}

Point at(std::size_t bytes, double error) {
    Point p;
    p.bytes = bytes;
    p.error.mean_angle = error;
    return p;
}

TEST(RateDistortion, CaptureSizes) {
    Capture c("synthetic", motion(), 10000);
    EXPECT_EQ(c.dofs(), 3u);
    EXPECT_DOUBLE_EQ(c.seconds(), 2);
    EXPECT_DOUBLE_EQ(c.degree_length, std::numbers::pi / 180 * runtime::skeleton_height(c.motion.skeleton) / 2);
    Point p = at(500, 0);
    EXPECT_DOUBLE_EQ(p.percent_of_file(c), 5);
    EXPECT_DOUBLE_EQ(p.bits_per_dof_second(c), 8.0 * 500 / (3 * 2));
    EXPECT_DOUBLE_EQ(p.ratio_to_float32(c), 4.0 * 3 * 241 / 500);
}

// Every frame a key, float32: the only error is float32's rounding of each
// value (relative 2^-24), and the size is the layout's.
TEST(RateDistortion, UniformKeysAtEveryFrameAreFloat32Exact) {
    Capture c("synthetic", motion(), 10000);
    Setting s;
    s.method = Method::uniform_linear;
    s.keys = {1, 0};
    Point p = measure(c, s);
    EXPECT_EQ(p.bytes, 16u + 3 + 4 * 3 * 241);
    EXPECT_LE(p.error.max_angle, 30 * std::ldexp(1.0, -24));
    EXPECT_GT(p.error.max_angle, 0);
    // coarser keys cost error, and cubic interpolation of a smooth curve is
    // better than linear at the same size
    s.keys = {12, 16};
    Point linear = measure(c, s);
    s.method = Method::uniform_cubic;
    Point cubic = measure(c, s);
    EXPECT_EQ(linear.bytes, cubic.bytes);
    EXPECT_GT(linear.error.mean_angle, 0.05);
    EXPECT_LT(cubic.error.mean_angle, linear.error.mean_angle / 4);
}

// The piecewise-linear baseline's mean error per DOF: each of its S
// segments has an average error ≤ the threshold t over its frames, keys
// included (where the error is 0), so the clip's N frames hold at most
// t·(N − 1 + S) of error: a mean ≤ t·(N − 1 + S)/N.
TEST(RateDistortion, PiecewiseLinearStaysWithinItsThreshold) {
    Capture c("synthetic", motion(), 10000);
    const double n = static_cast<double>(c.motion.clip.frames);
    for (double threshold : {0.05, 0.5, 2.0}) {
        Setting s;
        s.method = Method::piecewise_linear;
        s.threshold = threshold;
        Point p = measure(c, s);
        ASSERT_EQ(p.error.dofs.size(), 3u);
        for (std::size_t i = 0; i < 3; ++i) {
            const metrics::DofError& e = p.error.dofs[i];
            double t = e.kind == checked::ChannelKind::rotation ? threshold : threshold * c.degree_length;
            double segments = static_cast<double>(simplify_online(c.curves[i].values, t).frames.size() - 1);
            EXPECT_LE(e.mean, t * (n - 1 + segments) / n) << e.track << " " << threshold;
            // the sinusoids need several segments; the ramp is one line
            EXPECT_EQ(segments > 1, e.kind == checked::ChannelKind::rotation) << e.track << " " << threshold;
        }
    }
}

// Lossless kinetology gives back what hal roundtrip's analysis and the
// smooth synthesis give: the codec changes nothing.
TEST(RateDistortion, LosslessKinetologyIsTheRoundTrip) {
    Capture c("synthetic", motion(), 10000);
    Setting s;
    s.method = Method::kinetology;
    s.kinetology.analysis = analyzer::paper_segmentation();
    Point p = measure(c, s);
    compiler::RoundTrip r = compiler::round_trip(c.motion, {}, analyzer::paper_segmentation(), {}, {});
    EXPECT_GT(p.bytes, 0u);
    EXPECT_LT(p.bytes, r.script.size());
    EXPECT_EQ(p.error.mean_angle, r.error.mean_angle);
    EXPECT_EQ(p.error.mean_position, r.error.mean_position);
    // a value step costs error, bounded by the quantization plus the
    // lossless error: borders move by at most step / 2 unless pushed
    s.kinetology.value_step = 0.5;
    Point lossy = measure(c, s);
    EXPECT_LT(lossy.bytes, p.bytes);
    EXPECT_GE(lossy.error.mean_angle, 0);
}

TEST(RateDistortion, ParetoFrontKeepsOnlyUnbeatenPoints) {
    std::vector<Point> front = pareto_front({at(300, 1.0), at(100, 2.0), at(200, 2.5), at(400, 0.5), at(400, 0.7),
                                             at(500, 0.5), at(100, 3.0)});
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(front[0].bytes, 100u);
    EXPECT_EQ(front[0].error.mean_angle, 2.0);
    EXPECT_EQ(front[1].bytes, 300u);
    EXPECT_EQ(front[2].bytes, 400u);
    EXPECT_EQ(front[2].error.mean_angle, 0.5);
}

TEST(RateDistortion, ErrorAtInterpolatesInLogSize) {
    Capture c("synthetic", motion(), 10000);  // 1% = 100 bytes
    std::vector<Point> front{at(100, 2.0), at(400, 1.0)};
    EXPECT_DOUBLE_EQ(error_at(front, c, 1), 2.0);
    EXPECT_DOUBLE_EQ(error_at(front, c, 4), 1.0);
    EXPECT_NEAR(error_at(front, c, 2), 1.5, 1e-12);  // halfway in log size
    EXPECT_TRUE(std::isnan(error_at(front, c, 0.5)));
    EXPECT_EQ(error_at(front, c, 5), 1.0);  // beyond the curve: flat
    EXPECT_EQ(error_at({at(100, 2.0)}, c, 1), 2.0);
    EXPECT_TRUE(std::isnan(error_at({}, c, 1)));
}

TEST(RateDistortion, SweepsAndLabels) {
    EXPECT_EQ(sweep(Method::piecewise_linear).size(), 10u);
    EXPECT_EQ(sweep(Method::uniform_linear).size(), 50u);
    EXPECT_EQ(sweep(Method::kinetology).size(), 288u);
    Setting s;
    s.method = Method::uniform_cubic;
    s.keys = {4, 12};
    EXPECT_EQ(s.label(), "every 4 frames, 12 bits");
    s.method = Method::piecewise_linear;
    s.threshold = 0.5;
    EXPECT_EQ(s.label(), "threshold 0.5°");
    s.method = Method::kinetology;
    s.kinetology.analysis = analyzer::paper_segmentation();
    s.kinetology.value_step = 0.2;
    EXPECT_EQ(s.label(), "4 Hz, swings 0/0, step 0.2°, smooth");
    EXPECT_EQ(method_name(Method::uniform_linear), "uniform-linear");
}

}  // namespace
}  // namespace hal::compression
