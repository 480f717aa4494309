// compression/: the baselines' keys, reconstructions and sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "compression/piecewise_linear.hpp"
#include "compression/uniform_keys.hpp"

namespace hal::compression {
namespace {

std::vector<double> sampled(std::size_t n, double (*f)(double)) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = f(static_cast<double>(i));
    return x;
}

double mean_abs_line_error(const std::vector<double>& x, std::size_t s, std::size_t e) {
    double sum = 0;
    for (std::size_t f = s; f <= e; ++f)
        sum += std::abs(x[s] + (x[e] - x[s]) * static_cast<double>(f - s) / static_cast<double>(e - s) - x[f]);
    return sum / static_cast<double>(e - s + 1);
}

TEST(KeyedCurve, LinearIsExactOnLinesAndThroughKeys) {
    KeyedCurve k{{0, 3, 10}, {1, 4, -3}};
    std::vector<double> x = interpolate(k, 11, Interpolation::linear);
    EXPECT_EQ(x[0], 1);
    EXPECT_EQ(x[3], 4);
    EXPECT_EQ(x[10], -3);
    EXPECT_DOUBLE_EQ(x[1], 2);
    EXPECT_DOUBLE_EQ(x[5], 2);  // 4 − 7·2/7
}

// Catmull–Rom tangents are exact for a quadratic, so between interior keys
// the cubic Hermite gives the quadratic back.
TEST(KeyedCurve, CubicReproducesAQuadraticBetweenInteriorKeys) {
    std::vector<double> q = sampled(41, [](double f) { return 0.5 * f * f - 3 * f + 2; });
    KeyedCurve k;
    for (std::size_t f = 0; f <= 40; f += 4) {
        k.frames.push_back(f);
        k.values.push_back(q[f]);
    }
    std::vector<double> x = interpolate(k, 41, Interpolation::cubic);
    for (std::size_t f = 4; f <= 36; ++f) EXPECT_NEAR(x[f], q[f], 1e-9) << f;
    for (std::size_t f : k.frames) EXPECT_EQ(x[f], q[f]);
    // unequal spacing: tangents are slopes per frame, so a line (every slope
    // equal) comes back exactly, ends included
    KeyedCurve u{{0, 2, 7, 8}, {1, 2, 4.5, 5}};
    std::vector<double> y = interpolate(u, 9, Interpolation::cubic);
    for (std::size_t f = 0; f <= 8; ++f) EXPECT_NEAR(y[f], 1 + 0.5 * static_cast<double>(f), 1e-12) << f;
}

TEST(PiecewiseLinear, ALineNeedsTwoKeysAVThree) {
    std::vector<double> line = sampled(100, [](double f) { return 3 - 0.25 * f; });
    KeyedCurve k = simplify_online(line, 0);
    EXPECT_EQ(k.frames, (std::vector<std::size_t>{0, 99}));
    std::vector<double> v = sampled(100, [](double f) { return std::abs(f - 50); });
    KeyedCurve kv = simplify_online(v, 0);
    EXPECT_EQ(kv.frames, (std::vector<std::size_t>{0, 50, 99}));
    EXPECT_EQ(kv.values, (std::vector<double>{50, 0, 49}));
    EXPECT_EQ(simplify_online(std::vector<double>{7}, 1).frames, (std::vector<std::size_t>{0}));
    EXPECT_EQ(simplify_online(std::vector<double>{7, 8}, 1).frames, (std::vector<std::size_t>{0, 1}));
}

// The V again with a threshold: the segment from 0 grows past the corner
// while its average error stays ≤ the threshold. One frame past the corner
// (e = 51) the line from (0, 50) to (51, 1) is off by 2f/51 at f ≤ 50: the
// average over the 52 frames is 50/52 ≈ 0.96, so a threshold below that
// keys the corner and one above lets the segment grow on; the first e that
// fails is found by the definition itself.
TEST(PiecewiseLinear, SegmentsGrowUntilTheirAverageErrorPassesTheThreshold) {
    std::vector<double> v = sampled(100, [](double f) { return std::abs(f - 50); });
    for (double threshold : {0.1, 0.5, 2.0}) {
        std::size_t first = 2;
        while (first < 100 && mean_abs_line_error(v, 0, first) <= threshold) ++first;
        KeyedCurve k = simplify_online(v, threshold);
        ASSERT_GE(k.frames.size(), 2u);
        EXPECT_EQ(k.frames[1], first - 1) << threshold;
        if (threshold < 50.0 / 52) {
            EXPECT_EQ(k.frames[1], 50u) << threshold;
        } else {
            EXPECT_GT(k.frames[1], 50u) << threshold;
        }
    }
}

// Every segment the online rule keeps has an average error ≤ the
// threshold (it was accepted one frame before it failed), and the keys hold
// the curve's own values; a prefix of the curve gives a prefix of the keys.
TEST(PiecewiseLinear, EverySegmentWithinTheThresholdOnRandomCurves) {
    std::mt19937 rng(20261213);
    std::normal_distribution<double> step(0, 1);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<double> x(2 + rng() % 300);
        double v = 0, dv = 0;
        for (double& s : x) s = v += dv += 0.1 * step(rng);
        double threshold = std::ldexp(1.0, static_cast<int>(rng() % 8) - 4);
        KeyedCurve k = simplify_online(x, threshold);
        ASSERT_EQ(k.frames.front(), 0u);
        ASSERT_EQ(k.frames.back(), x.size() - 1);
        for (std::size_t i = 0; i < k.frames.size(); ++i) EXPECT_EQ(k.values[i], x[k.frames[i]]);
        for (std::size_t i = 0; i + 1 < k.frames.size(); ++i) {
            ASSERT_LT(k.frames[i], k.frames[i + 1]);
            if (k.frames[i + 1] - k.frames[i] >= 2) {
                EXPECT_LE(mean_abs_line_error(x, k.frames[i], k.frames[i + 1]), threshold);
            }
        }
        std::size_t cut = k.frames[k.frames.size() / 2];
        if (cut == 0) continue;
        KeyedCurve p = simplify_online(std::span(x).first(cut + 1), threshold);
        for (std::size_t i = 0; i + 1 < p.frames.size(); ++i) EXPECT_EQ(p.frames[i], k.frames[i]) << trial;
    }
}

TEST(PiecewiseLinear, Bytes) {
    std::vector<KeyedCurve> dofs{{{0, 99}, {1, 2}}, {{0, 50, 99}, {0, 1, 2}}};
    EXPECT_EQ(piecewise_linear_bytes(dofs), 16u + (4 + 12) + (4 + 18));
}

TEST(UniformKeys, FramesAndTheLastFrame) {
    std::vector<double> x = sampled(10, [](double f) { return f; });
    EXPECT_EQ(uniform_keys(x, {4, 0}).frames, (std::vector<std::size_t>{0, 4, 8, 9}));
    EXPECT_EQ(uniform_keys(x, {3, 0}).frames, (std::vector<std::size_t>{0, 3, 6, 9}));
    EXPECT_EQ(uniform_keys(x, {1, 0}).frames.size(), 10u);
    EXPECT_EQ(uniform_key_count(10, 4), 4u);
    EXPECT_EQ(uniform_key_count(10, 3), 4u);
    EXPECT_EQ(uniform_key_count(9, 4), 3u);
    EXPECT_EQ(uniform_key_count(1, 4), 1u);
}

// Each key is off by at most step / 2, step = (hi − lo) / (2^bits − 1), and
// lo and hi themselves (float32) are kept to float32's rounding.
TEST(UniformKeys, QuantizationWithinHalfAStep) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> value(-170, 170);
    std::vector<double> x(500);
    for (double& v : x) v = value(rng);
    for (int bits : {1, 4, 8, 12, 16, 24}) {
        KeyedCurve k = uniform_keys(x, {3, bits});
        double lo = *std::min_element(k.values.begin(), k.values.end()), hi = lo;
        double klo = 1e300, khi = -1e300;
        for (std::size_t f : k.frames) {
            klo = std::min(klo, x[f]);
            khi = std::max(khi, x[f]);
        }
        hi = *std::max_element(k.values.begin(), k.values.end());
        double step = (khi - klo) / (std::ldexp(1.0, bits) - 1);
        for (std::size_t i = 0; i < k.frames.size(); ++i)
            EXPECT_LE(std::abs(k.values[i] - x[k.frames[i]]), step / 2 + 1e-5) << bits;
        EXPECT_NEAR(lo, klo, 1e-5);
        EXPECT_NEAR(hi, khi, 1e-5);
    }
    KeyedCurve f32 = uniform_keys(x, {5, 0});
    for (std::size_t i = 0; i < f32.frames.size(); ++i)
        EXPECT_EQ(f32.values[i], static_cast<double>(static_cast<float>(x[f32.frames[i]])));
    std::vector<double> flat(20, 12.5);
    for (double v : uniform_keys(flat, {4, 8}).values) EXPECT_EQ(v, 12.5);
}

TEST(UniformKeys, Bytes) {
    // 62 DOFs, 471 frames, every 4th frame: 119 keys each
    EXPECT_EQ(uniform_keys_bytes(62, 471, {4, 12}), 16u + 3 + 8 * 62 + (62 * 119 * 12 + 7) / 8);
    EXPECT_EQ(uniform_keys_bytes(62, 471, {4, 0}), 16u + 3 + 4 * 62 * 119);
    EXPECT_EQ(uniform_keys_bytes(1, 10, {4, 3}), 16u + 3 + 8 + 2);  // 4 keys × 3 bits = 12 bits
}

}  // namespace
}  // namespace hal::compression
