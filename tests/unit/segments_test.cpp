// Segmentation (analyzer/segments.hpp) and finite differences
// (analyzer/derivatives.hpp) on curves whose raw events are known exactly.
//
// Most curves here are built from their differences: x[0] = 0, the first
// difference d[0], and the second differences c[k] (k = 1..n-2), so that
// d[k] = d[k-1] + c[k] and x[k+1] = x[k] + d[k]. With every number a small
// multiple of 1/8 the arithmetic is exact, and segment() sees exactly the d
// and c written here. Positions of acceleration events are then
// k + c[k] / (c[k] - c[k+1]) (segments.hpp), and the threshold (in frames)
// compares with the distances between events.
#include "analyzer/segments.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "analyzer/derivatives.hpp"
#include "analyzer/lowpass.hpp"

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;

// "B[0,19] G[19,22] B[22,40]": kinetemes and frames, for exact comparisons.
std::string describe(const std::vector<Segment>& segments) {
    std::string s;
    for (const Segment& g : segments) {
        if (!s.empty()) s += ' ';
        s += to_char(g.kineteme);
        s += '[' + std::to_string(g.begin) + ',' + std::to_string(g.end) + ']';
    }
    return s;
}

// The length rule alone (the swing rules off): runs shorter than `artifact`
// frames (or milliseconds) are artifacts.
SegmentOptions frames(double artifact, double min_displacement = 0) {
    SegmentOptions o;
    o.artifact = artifact;
    o.unit = SegmentOptions::Unit::frames;
    o.min_displacement = min_displacement;
    o.min_swing = 0;
    o.min_speed_swing = 0;
    return o;
}

SegmentOptions milliseconds(double artifact, double min_displacement = 0) {
    SegmentOptions o = frames(artifact, min_displacement);
    o.unit = SegmentOptions::Unit::milliseconds;
    return o;
}

// The swing rules alone (no length threshold).
SegmentOptions swings(double min_swing, double min_speed_swing) {
    SegmentOptions o = frames(0);
    o.min_swing = min_swing;
    o.min_speed_swing = min_speed_swing;
    return o;
}

// The curve of n samples with x[0] = 0, first difference d0 and second
// differences c(k), k = 1..n-2 (see the top of the file).
template <class F>
std::vector<double> from_differences(std::size_t n, double d0, F c) {
    std::vector<double> x(n, 0.0);
    double d = d0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (k > 0) d += c(k);
        x[k + 1] = x[k] + d;
    }
    return x;
}

// ---- single events -----------------------------------------------------------

// x = -(k - 10)^2: d[k] = 19 - 2k changes sign between d[9] = 1 and d[10] = -1,
// so the maximum is a velocity event on frame 10, the vertex. Concave: G, R.
TEST(Segment, ParabolaMaximumAtTheVertexFrame) {
    std::vector<double> x(21);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = -std::pow(static_cast<double>(k) - 10, 2);
    EXPECT_EQ(describe(segment(x, 120)), "G[0,10] R[10,20]");
}

// x = (k - 8)^2: d[k] = 2k - 15, negative up to d[7] = -1, then d[8] = 1: a
// minimum on frame 8. Convex: Y, B.
TEST(Segment, ParabolaMinimumAtTheVertexFrame) {
    std::vector<double> x(21);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::pow(static_cast<double>(k) - 8, 2);
    EXPECT_EQ(describe(segment(x, 120)), "Y[0,8] B[8,20]");
}

// For a vertex v between frames, -(k - v)^2 has d[k] = 2v - 2k - 1 > 0 for
// k < v - 1/2: the border is the frame nearest the vertex.
TEST(Segment, ParabolaBorderIsTheFrameNearestTheVertex) {
    for (double v : {8.125, 8.375, 9.625, 10.25, 10.875, 12.375}) {
        std::vector<double> x(21);
        for (std::size_t k = 0; k < x.size(); ++k) x[k] = -std::pow(static_cast<double>(k) - v, 2);
        auto vertex = static_cast<std::size_t>(std::lround(v));
        EXPECT_EQ(describe(segment(x, 120)),
                  "G[0," + std::to_string(vertex) + "] R[" + std::to_string(vertex) + ",20]") << v;
    }
}

// x = (k - 7.5)^2: d[7] = 0 exactly (x[7] = x[8]). A zero takes the sign
// before it (falling), so velocity turns positive only with d[8] = 2: the
// border is frame 8.
TEST(Segment, ZeroVelocityTakesTheSignBeforeIt) {
    std::vector<double> x(21);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::pow(static_cast<double>(k) - 7.5, 2);
    EXPECT_EQ(describe(segment(x, 120)), "Y[0,8] B[8,20]");
}

// x = (k - p)^3 + 50 k rises everywhere (x' = 3 (k - p)^2 + 50) and its
// second difference is exactly 6 (k - p): the inflection is at p, which the
// linear interpolation of c finds exactly, and the border goes to the nearer
// frame. Concave before p, convex after: G, B. Negated: Y, R. (The length
// rule only: with the speed rule on, the shorter side's partial acceleration
// run may change the speed by less than half the peak and go.)
TEST(Segment, CubicInflectionAtTheNearestFrame) {
    for (double p : {9.625, 10.25, 10.75, 11.125}) {
        std::vector<double> x(21), minus(21);
        for (std::size_t k = 0; k < x.size(); ++k) {
            double t = static_cast<double>(k);
            x[k] = std::pow(t - p, 3) + 50 * t;
            minus[k] = -x[k];
        }
        std::string f = std::to_string(std::lround(p));
        EXPECT_EQ(describe(segment(x, 120, frames(6))), "G[0," + f + "] B[" + f + ",20]") << p;
        EXPECT_EQ(describe(segment(minus, 120, frames(6))), "Y[0," + f + "] R[" + f + ",20]") << p;
    }
}

// A zero second difference takes the sign before it: (k - 10)^3 + 50 k has
// c[10] = 0, counted negative, and c[11] = 6; the event's position is the
// middle of (10, 11) and the border its nearer frame, 10.
TEST(Segment, ZeroAccelerationOnAFrame) {
    std::vector<double> x(21);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::pow(static_cast<double>(k) - 10, 3) + 50.0 * static_cast<double>(k);
    EXPECT_EQ(describe(segment(x, 120, frames(6))), "G[0,10] B[10,20]");
}

// ---- degenerate curves ---------------------------------------------------------

// A line has one segment over the whole curve, in the line's direction.
// (Exact slopes: the second differences are exactly 0.)
TEST(Segment, LinearCurvesAreOneSegment) {
    for (double slope : {0.5, -0.25, 3.0, -7.0}) {
        std::vector<double> x(50);
        for (std::size_t k = 0; k < x.size(); ++k) x[k] = 2 + slope * static_cast<double>(k);
        std::vector<Segment> s = segment(x, 120);
        ASSERT_EQ(s.size(), 1u) << slope;
        EXPECT_EQ(s[0].begin, 0u);
        EXPECT_EQ(s[0].end, 49u);
        EXPECT_EQ(velocity_sign(s[0].kineteme), slope > 0 ? +1 : -1) << slope;
        // a line that moves less than min_displacement: no segment
        EXPECT_TRUE(segment(x, 120, milliseconds(50, std::abs(slope) * 49 + 0.125)).empty()) << slope;
        EXPECT_EQ(segment(x, 120, milliseconds(50, std::abs(slope) * 49)).size(), 1u) << slope;
    }
}

// A constant curve cannot move in one segment: no segment (the caller makes
// it a constant track); likewise fewer than 2 samples.
TEST(Segment, ConstantAndTooShortCurvesHaveNoSegment) {
    EXPECT_TRUE(segment(std::vector<double>(40, 3.25), 120).empty());
    EXPECT_TRUE(segment(std::vector<double>(3, -1.0), 120).empty());
    EXPECT_TRUE(segment(std::vector<double>(2, 0.0), 120).empty());
    EXPECT_TRUE(segment(std::vector<double>{5.0}, 120).empty());
    EXPECT_TRUE(segment(std::vector<double>{}, 120).empty());
}

TEST(Segment, TwoSamples) {
    EXPECT_EQ(describe(segment(std::vector<double>{0, 1}, 120)), "B[0,1]");
    std::vector<Segment> down = segment(std::vector<double>{1, 0}, 120);
    ASSERT_EQ(down.size(), 1u);
    EXPECT_EQ(velocity_sign(down[0].kineteme), -1);
    EXPECT_EQ(down[0].begin, 0u);
    EXPECT_EQ(down[0].end, 1u);
    EXPECT_TRUE(segment(std::vector<double>{0, 1}, 120, milliseconds(50, 1.5)).empty());
}

// Three samples: one second difference, so no acceleration event; a
// velocity event only on frame 1.
TEST(Segment, ThreeSamples) {
    EXPECT_EQ(describe(segment(std::vector<double>{0, 1, 3}, 120)), "B[0,2]");  // c = +1
    EXPECT_EQ(describe(segment(std::vector<double>{0, 2, 3}, 120)), "G[0,2]");  // c = -1
    EXPECT_EQ(describe(segment(std::vector<double>{3, 1, 0}, 120)), "Y[0,2]");
    EXPECT_EQ(describe(segment(std::vector<double>{3, 2, 0}, 120)), "R[0,2]");
    // 0 1 0: a maximum on frame 1. Kept with no threshold; with the default
    // (6 frames at 120 Hz) the 1-frame first run is cancelled, and what is
    // left moves 0: no segment.
    EXPECT_EQ(describe(segment(std::vector<double>{0, 1, 0}, 120, frames(0))), "G[0,1] R[1,2]");
    EXPECT_EQ(describe(segment(std::vector<double>{0, 1, 0}, 120, frames(0.5))), "G[0,1] R[1,2]");
    EXPECT_TRUE(segment(std::vector<double>{0, 1, 0}, 120).empty());
    EXPECT_EQ(describe(segment(std::vector<double>{2, 0, 1}, 120, frames(0))), "Y[0,1] B[1,2]");
    // 0 1 0.5 with the 1-frame run cancelled: one segment, the way the curve
    // goes (up 0.5).
    std::vector<Segment> s = segment(std::vector<double>{0, 1, 0.5}, 120);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(velocity_sign(s[0].kineteme), +1);
    EXPECT_EQ(describe(s).substr(1), "[0,2]");
}

// ---- artifacts -------------------------------------------------------------------
// frames() and milliseconds() test the length rule alone, swings() the swing
// rules alone; segment(x, 120) uses the defaults (50 ms = 6 frames at 120 Hz,
// and the default swing rules: the cases are built so that their outcome
// holds for any min_swing up to 0.35 and min_speed_swing below 0.9).

// (1) B G B: second differences +1/8, but -1/4 on frames 20..22. The
// acceleration events are at 19 + 1/8 / 3/8 = 19.333 and 22 + 1/4 / 3/8 =
// 22.667 (borders 19 and 23): a run of 3.333 frames with no velocity event.
// It changes the velocity from d[19] = 3.375 to d[22] = 2.625, by 0.75 =
// 0.158 of the peak speed d[39] = 4.75.
std::vector<double> short_bend() {
    return from_differences(41, 1, [](std::size_t k) { return k >= 20 && k <= 22 ? -0.25 : 0.125; });
}

TEST(SegmentArtifacts, ShortAccelerationRunInsideARiseIsCancelled) {
    auto x = short_bend();
    EXPECT_EQ(describe(segment(x, 120, frames(0))), "B[0,19] G[19,23] B[23,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(3.3))), "B[0,19] G[19,23] B[23,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(3.4))), "B[0,40]");
    EXPECT_EQ(describe(segment(x, 120)), "B[0,40]");
}

TEST(SegmentArtifacts, AccelerationRunWithASmallSpeedChangeIsCancelled) {
    auto x = short_bend();
    EXPECT_EQ(describe(segment(x, 120, swings(0, 0.15))), "B[0,19] G[19,23] B[23,40]");  // 0.75 / 0.7125
    EXPECT_EQ(describe(segment(x, 120, swings(0, 0.16))), "B[0,40]");                    // 0.75 / 0.76
    // either rule suffices: the score is the smaller of the two
    SegmentOptions both = swings(0, 0.15);
    both.artifact = 3.4;
    EXPECT_EQ(describe(segment(x, 120, both)), "B[0,40]");
    both.artifact = 3.3;
    EXPECT_EQ(describe(segment(x, 120, both)), "B[0,19] G[19,23] B[23,40]");
    // a partial run at the start: concave until 2.75 (see below), changing
    // the velocity from d[0] = 1 to d[2] = 0.5, 0.098 of the peak d[39] =
    // 5.125. Cut by the clip's start, it shows only part of its swing, so the
    // swing rule leaves it; its length (2.75 frames) decides
    auto bend = from_differences(41, 1, [](std::size_t k) { return k == 1 ? -0.125 : k == 2 ? -0.375 : 0.125; });
    EXPECT_EQ(describe(segment(bend, 120, swings(0, 0.09))), "G[0,3] B[3,40]");
    EXPECT_EQ(describe(segment(bend, 120, swings(0, 0.5))), "G[0,3] B[3,40]");
    SegmentOptions by_length = swings(0, 0.5);
    by_length.artifact = 2.7;
    EXPECT_EQ(describe(segment(bend, 120, by_length)), "G[0,3] B[3,40]");
    by_length.artifact = 2.8;
    EXPECT_EQ(describe(segment(bend, 120, by_length)), "B[0,40]");
}

// (2) B G R with a G of under one frame: d[0] = 1/8, c = +1/8 to frame 21,
// c[22] = -3, then -1/8. The acceleration event is at 21 + 1/8 / (1/8 + 3) =
// 21.04, the maximum on frame 22 (d[21] = 2.75, d[22] = -0.25). The G is
// bounded by an inflection and an extremum, so it is no run and is kept;
// placed on frames it lasts one frame.
TEST(SegmentArtifacts, ShortSegmentBetweenDifferentStatesIsKept) {
    auto x = from_differences(41, 0.125, [](std::size_t k) { return k <= 21 ? 0.125 : k == 22 ? -3.0 : -0.125; });
    EXPECT_EQ(describe(segment(x, 120)), "B[0,21] G[21,22] R[22,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(15))), "B[0,21] G[21,22] R[22,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(0))), "B[0,21] G[21,22] R[22,40]");
    EXPECT_EQ(describe(segment(x, 120, swings(0.3, 0.9))), "B[0,21] G[21,22] R[22,40]");
}

// (3) A short velocity dip inside a rise: d[19] = 3.375, c[20] = c[21] = -2,
// c[22] = 1/2, c[23] = 2, else +1/8. Velocity events on frames 21 and 23,
// acceleration events at 19 + 1/8 / (17/8) = 19.059 (frame 19) and
// 21 + 2 / 2.5 = 21.8 (frame 22): B G R Y B. The velocity run is 2 frames;
// once it is gone, the acceleration run between 19.059 and 21.8 (2.741
// frames) holds no velocity event and goes at thresholds above that.
std::vector<double> dip() {
    return from_differences(41, 1, [](std::size_t k) {
        switch (k) {
            case 20: case 21: return -2.0;
            case 22: return 0.5;
            case 23: return 2.0;
            default: return 0.125;
        }
    });
}

TEST(SegmentArtifacts, ShortVelocityDipIsCancelledAsAWhole) {
    auto x = dip();
    EXPECT_EQ(describe(segment(x, 120, frames(0))), "B[0,19] G[19,21] R[21,22] Y[22,23] B[23,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(2))), "B[0,19] G[19,21] R[21,22] Y[22,23] B[23,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(2.05))), "B[0,19] G[19,22] B[22,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(2.7))), "B[0,19] G[19,22] B[22,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(2.8))), "B[0,40]");
    EXPECT_EQ(describe(segment(x, 120)), "B[0,40]");
    // by its swing: the dip moves |d[21] + d[22]| = 0.75 of a range of
    // x[40] = 93.25, 0.0080
    ASSERT_EQ(x[40], 93.25);
    EXPECT_EQ(describe(segment(x, 120, swings(0.007, 0))), "B[0,19] G[19,21] R[21,22] Y[22,23] B[23,40]");
    EXPECT_EQ(describe(segment(x, 120, swings(0.009, 0))), "B[0,19] G[19,22] B[22,40]");
}

// Shortest first: B G B G B with acceleration events at 19.25, 23.75, 26.25
// and 31.75 (c = -3/8 on frames 20..23 and 27..31, else +1/8): runs of 4.5,
// 2.5 and 5.5 frames. The 2.5 goes first, which leaves one G of 12.5 frames;
// in time order the 4.5 would have gone first, then the 5.5: one B.
TEST(SegmentArtifacts, ShortestRunIsCancelledFirst) {
    auto x = from_differences(41, 1, [](std::size_t k) { return (k >= 20 && k <= 23) || (k >= 27 && k <= 31) ? -0.375 : 0.125; });
    EXPECT_EQ(describe(segment(x, 120, frames(2.4))), "B[0,19] G[19,24] B[24,26] G[26,32] B[32,40]");
    EXPECT_EQ(describe(segment(x, 120, frames(6))), "B[0,19] G[19,32] B[32,40]");
}

// A long back-and-forth that barely moves: d[k] = 2.125 - k/4 down to
// d[10] = -0.375, then d[11] = -0.25, d[12] = 1/8 and up by 1/4 to
// d[20] = 2.125. Velocity events on frames 9 and 12, an acceleration event at
// 10 + 1/4 / 3/8 = 10.667 (frame 11): G R Y B. The velocity run 9..12 moves
// 0.75, 0.0385 of the range 19.5.
TEST(SegmentArtifacts, VelocityRunWithASmallSwingIsCancelled) {
    auto x = from_differences(22, 2.125, [](std::size_t k) { return k <= 10 ? -0.25 : k == 11 ? 0.125 : k == 12 ? 0.375 : 0.25; });
    ASSERT_EQ(x[9], 10.125);
    ASSERT_EQ(x[12], 9.375);
    ASSERT_EQ(x[21], 19.5);
    EXPECT_EQ(describe(segment(x, 120, swings(0.035, 0))), "G[0,9] R[9,11] Y[11,12] B[12,21]");
    EXPECT_EQ(describe(segment(x, 120, swings(0.04, 0))), "G[0,11] B[11,21]");
    // what is left changes the velocity by 2.5 on either side of 10.667, 1.18
    // of the peak speed 2.125: it stays with the speed rule on
    EXPECT_EQ(describe(segment(x, 120, swings(0.04, 0.5))), "G[0,11] B[11,21]");
    EXPECT_EQ(describe(segment(x, 120, swings(0.04, 1.1))), "G[0,11] B[11,21]");
    // both runs left touch an end of the clip: the swing rule leaves them
    EXPECT_EQ(describe(segment(x, 120, swings(0.04, 1.2))), "G[0,11] B[11,21]");
    // the length rule (3 frames) and the swing rule, each and both
    EXPECT_EQ(describe(segment(x, 120, frames(2.9))), "G[0,9] R[9,11] Y[11,12] B[12,21]");
    EXPECT_EQ(describe(segment(x, 120, frames(3.1))), "G[0,11] B[11,21]");
    SegmentOptions both = swings(0.035, 0);
    both.artifact = 2.9;
    EXPECT_EQ(describe(segment(x, 120, both)), "G[0,9] R[9,11] Y[11,12] B[12,21]");
    both.artifact = 3.1;
    EXPECT_EQ(describe(segment(x, 120, both)), "G[0,11] B[11,21]");
    EXPECT_EQ(describe(segment(x, 120)), "G[0,11] B[11,21]");
}

// Cancelling a partial run at an end must not cascade through the curve.
// x(t) = 10t + (8.5 / 6π) sin 6πt rises with three hesitations a second:
// x' = 10 (1 + 0.85 cos 6πt) swings between 1.5 and 18.5 (0.92 of its peak)
// in every acceleration run, inflections at t = k/6 s. Sampled at 120 Hz
// from 20 ms, the inflections k = 1..12 fall on frames 20k - 2.4, borders 18,
// 38, ..., 238; 249 samples end at 2.087 s, half way through the run after
// the inflection at 2 s, where the speed is half way too. That partial run
// changes the speed by |d[247] - d[238]|, 0.46 of the peak: below a
// min_speed_swing of 0.5 it is an artifact and may go. But every other run is
// 20 frames long and changes the speed by 0.92 of the peak: none of them is.
// (Reported: after the partial run goes, the merged run from the previous
// inflection to the end is judged by |d[247] - d[218]|, again 0.46, and so on
// back to the start: segment() returns G[0,248].)
std::vector<double> hesitations(double t0, std::size_t n) {
    const double w = 6 * pi, a = 8.5 / w;
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) {
        double t = t0 + static_cast<double>(k) / 120;
        x[k] = 10 * t + a * std::sin(w * t);
    }
    return x;
}

std::vector<std::size_t> borders_of(const std::vector<Segment>& s) {
    std::vector<std::size_t> b;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) b.push_back(s[i].end);
    return b;
}

TEST(SegmentArtifacts, CancellingAPartialEndRunDoesNotCascade) {
    const std::vector<double> x = hesitations(0.02, 249);
    const std::string interior = "G[0,18] B[18,38] G[38,58] B[58,78] G[78,98] B[98,118] G[118,138] B[138,158] "
                                 "G[158,178] B[178,198] G[198,218] B[218,";
    EXPECT_EQ(describe(segment(x, 120, swings(0, 0))), interior + "238] G[238,248]");  // the raw word
    EXPECT_EQ(describe(segment(x, 120, swings(0, 0.45))), interior + "238] G[238,248]");
    for (double least : {0.5, 0.6}) {
        SegmentOptions o;
        o.min_speed_swing = least;
        std::string got = describe(segment(x, 120, o));
        EXPECT_EQ(got.substr(0, interior.size()), interior) << least << ": " << got;
    }
    std::string got = describe(segment(x, 120));
    EXPECT_EQ(got.substr(0, interior.size()), interior) << "defaults: " << got;
}

// The same at the start: from 1/12 s (half way through a run), 241 samples;
// inflections on frames 20k - 10, k = 1..12. The partial runs [0, 10] and
// [230, 240] may go; the borders 30, 50, ..., 210 between full runs must stay.
TEST(SegmentArtifacts, CancellingAPartialStartRunDoesNotCascade) {
    const std::vector<double> x = hesitations(1.0 / 12, 241);
    EXPECT_EQ(describe(segment(x, 120, swings(0, 0))),
              "G[0,10] B[10,30] G[30,50] B[50,70] G[70,90] B[90,110] G[110,130] B[130,150] G[150,170] B[170,190] "
              "G[190,210] B[210,230] G[230,240]");
    for (double least : {0.5, 0.6}) {
        SegmentOptions o;
        o.min_speed_swing = least;
        std::vector<Segment> s = segment(x, 120, o);
        std::vector<std::size_t> b = borders_of(s);
        std::string missing;
        for (std::size_t f = 30; f <= 210; f += 20)
            if (std::find(b.begin(), b.end(), f) == b.end()) missing += " " + std::to_string(f);
        EXPECT_EQ(missing, "") << "min_speed_swing " << least << ": " << describe(s);
    }
}

// (4) Short runs at the ends are absorbed by their neighbour.
TEST(SegmentArtifacts, ShortRunsAtTheEndsAreAbsorbed) {
    // falling for 2 frames, then rising: d = -3/8, -1/8, +1/8, ... (c = 1/4)
    auto fall = from_differences(41, -0.375, [](std::size_t) { return 0.25; });
    EXPECT_EQ(describe(segment(fall, 120, frames(1))), "Y[0,2] B[2,40]");
    EXPECT_EQ(describe(segment(fall, 120, frames(2.5))), "B[0,40]");
    EXPECT_EQ(describe(segment(fall, 120)), "B[0,40]");
    // concave for 2.75 frames, then convex: c[1] = -1/8, c[2] = -3/8, then
    // +1/8, so the event is at 2 + 3/8 / (1/2) = 2.75, border 3
    auto bend = from_differences(41, 1, [](std::size_t k) { return k == 1 ? -0.125 : k == 2 ? -0.375 : 0.125; });
    EXPECT_EQ(describe(segment(bend, 120, frames(2.7))), "G[0,3] B[3,40]");
    EXPECT_EQ(describe(segment(bend, 120, frames(2.8))), "B[0,40]");
    EXPECT_EQ(describe(segment(bend, 120)), "B[0,40]");
    // rising, then falling for the last 2 frames: d[k] = 9.375 - k/4, zero
    // crossing between d[37] = 1/8 and d[38] = -1/8; the whole moves +180
    auto top = from_differences(41, 9.375, [](std::size_t) { return -0.25; });
    EXPECT_EQ(describe(segment(top, 120, frames(1))), "G[0,38] R[38,40]");
    EXPECT_EQ(describe(segment(top, 120, frames(2.5))), "G[0,40]");
    EXPECT_EQ(describe(segment(top, 120)), "G[0,40]");
}

// Events closer than a frame on both sides: d[9] = -1/4, d[10] = 1/8,
// d[11] = -1/8 puts velocity events on frames 10 and 11 and an acceleration
// event at 10 + 3/8 / (5/8) = 10.6 between them, which has no free frame.
// The 1-frame velocity run goes even with no threshold; Y then R remains,
// the inflection on frame 11.
TEST(SegmentArtifacts, EventsWithoutAFreeFrameCancelTheShortestRun) {
    auto x = from_differences(21, -2.5, [](std::size_t k) { return k <= 9 ? 0.25 : k == 10 ? 0.375 : -0.25; });
    EXPECT_EQ(describe(segment(x, 120, frames(0))), "Y[0,11] R[11,20]");
    EXPECT_EQ(describe(segment(x, 120)), "Y[0,11] R[11,20]");
}

// A segment that does not move min_displacement goes: d[k] = 2.5 - k/4 rises
// to frame 11 (d[10] = 0 counts as rising) by 13.75, then falls by 1.5.
TEST(SegmentArtifacts, SegmentsMoveAtLeastMinDisplacement) {
    auto x = from_differences(15, 2.5, [](std::size_t) { return -0.25; });
    ASSERT_EQ(x[11], 13.75);
    ASSERT_EQ(x[14], 12.25);
    EXPECT_EQ(describe(segment(x, 120, frames(0, 1.5))), "G[0,11] R[11,14]");
    EXPECT_EQ(describe(segment(x, 120, frames(0, 1.625))), "G[0,14]");
    EXPECT_EQ(describe(segment(x, 120, frames(0, 12.25))), "G[0,14]");
    EXPECT_TRUE(segment(x, 120, frames(0, 12.375)).empty());
}

// (5) The threshold in milliseconds is the threshold in frames times
// rate / 1000.
TEST(SegmentArtifacts, MillisecondsAndFramesAgree) {
    EXPECT_EQ(SegmentOptions{}.artifact_frames(120), 6);
    EXPECT_EQ(milliseconds(25).artifact_frames(200), 5);
    EXPECT_EQ(frames(2.5).artifact_frames(200), 2.5);
    EXPECT_EQ(frames(2.5).artifact_frames(30), 2.5);

    // the dip of (3) at 200 Hz: 10 ms = 2 frames, 12.5 ms = 2.5, 14 ms = 2.8
    auto x = dip();
    for (double ms : {10.0, 12.5, 14.0}) {
        EXPECT_EQ(describe(segment(x, 200, milliseconds(ms))), describe(segment(x, 200, frames(ms / 5)))) << ms;
        EXPECT_EQ(describe(segment(x, 200, milliseconds(ms))), describe(segment(x, 120, frames(ms / 5)))) << ms;
    }
    EXPECT_EQ(describe(segment(x, 200, milliseconds(12.5))), "B[0,19] G[19,22] B[22,40]");
    EXPECT_EQ(describe(segment(x, 200, milliseconds(14))), "B[0,40]");
    // 12.5 ms at 100 Hz is 1.25 frames: nothing goes
    EXPECT_EQ(describe(segment(x, 100, milliseconds(12.5))), "B[0,19] G[19,21] R[21,22] Y[22,23] B[23,40]");

    // random curves, default swing rules: 50 ms at 120 Hz is 6 frames, and
    // so is 25 ms at 240 Hz
    std::mt19937 rng(20240611);
    std::normal_distribution<double> noise(0, 0.05);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> y(300);
        for (std::size_t k = 0; k < y.size(); ++k)
            y[k] = 10 * std::sin(2 * pi * 1.3 * static_cast<double>(k) / 120 + trial) + noise(rng);
        SegmentOptions ms, f;
        ms.artifact = 50;
        f.artifact = 6;
        f.unit = SegmentOptions::Unit::frames;
        EXPECT_EQ(describe(segment(y, 120, ms)), describe(segment(y, 120, f))) << trial;
        ms.artifact = 25;
        EXPECT_EQ(describe(segment(y, 240, ms)), describe(segment(y, 120, f))) << trial;
    }
}

// ---- (6) properties on random curves ------------------------------------------

// What every output of segment() obeys: allowed transitions, segments tiling
// [0, n-1], each lasting at least a frame and moving at least
// min_displacement (and more than 0) in its kineteme's direction. No segment
// only when the whole curve does not move min_displacement.
void check_properties(const std::vector<double>& x, const std::vector<Segment>& s, double min_displacement,
                      const std::string& what) {
    const std::size_t n = x.size();
    if (s.empty()) {
        double whole = std::abs(x[n - 1] - x[0]);
        EXPECT_TRUE(n < 2 || whole == 0 || whole < min_displacement) << what << " moves " << whole;
        return;
    }
    EXPECT_EQ(s.front().begin, 0u) << what;
    EXPECT_EQ(s.back().end, n - 1) << what;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_GT(s[i].end, s[i].begin) << what << " segment " << i;
        if (i > 0) {
            EXPECT_EQ(s[i].begin, s[i - 1].end) << what << " segment " << i;
            EXPECT_EQ(classify(s[i - 1].kineteme, s[i].kineteme), Transition::allowed)
                << what << " " << to_char(s[i - 1].kineteme) << to_char(s[i].kineteme) << " at " << s[i].begin;
        }
        if (s[i].end >= n || s[i].begin >= n) return;
        double moved = velocity_sign(s[i].kineteme) * (x[s[i].end] - x[s[i].begin]);
        EXPECT_GT(moved, 0) << what << " segment " << i << " " << describe(s);
        EXPECT_GE(moved, min_displacement) << what << " segment " << i;
    }
}

TEST(SegmentProperty, RandomSmoothCurvesWithNoise) {
    std::mt19937 rng(7331);
    std::uniform_real_distribution<double> unit(0, 1);
    std::normal_distribution<double> gauss(0, 1);
    const double rates[] = {30, 60, 100, 120, 240};
    int empty = 0, segments = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        double rate = rates[rng() % 5];
        std::size_t n = trial % 10 == 0 ? 2 + rng() % 8 : 20 + rng() % 600;
        int components = 1 + static_cast<int>(rng() % 4);
        std::vector<double> amplitude(components), frequency(components), phase(components);
        for (int j = 0; j < components; ++j) {
            amplitude[j] = 30 * std::pow(unit(rng), 2);
            frequency[j] = 0.1 + 4.9 * unit(rng);
            phase[j] = 2 * pi * unit(rng);
        }
        double sigma = trial % 4 == 0 ? 0 : 0.3 * std::pow(unit(rng), 2);
        double drift = trial % 3 == 0 ? 5 * gauss(rng) : 0;
        std::vector<double> x(n);
        for (std::size_t k = 0; k < n; ++k) {
            double t = static_cast<double>(k) / rate;
            double v = drift * t + sigma * gauss(rng);
            for (int j = 0; j < components; ++j) v += amplitude[j] * std::sin(2 * pi * frequency[j] * t + phase[j]);
            x[k] = v;
        }
        if (trial % 5 == 1) x = lowpass(x, rate, {2 + 8 * unit(rng), 0.25});
        if (trial % 7 == 2)  // quantized, as files with 2 decimals: plateaus, zero differences
            for (double& v : x) v = std::round(v * 100) / 100;
        SegmentOptions o;
        o.unit = rng() % 2 ? SegmentOptions::Unit::frames : SegmentOptions::Unit::milliseconds;
        o.artifact = o.unit == SegmentOptions::Unit::frames ? 20 * unit(rng) : 200 * unit(rng);
        if (trial % 9 == 0) o.artifact = 0;
        o.min_displacement = trial % 6 == 0 ? 0 : 2 * std::pow(unit(rng), 3);
        switch (trial % 4) {  // the swing rules: defaults, off, random
            case 0: break;
            case 1: o.min_swing = o.min_speed_swing = 0; break;
            default: o.min_swing = 0.2 * unit(rng), o.min_speed_swing = unit(rng); break;
        }
        std::vector<Segment> s = segment(x, rate, o);
        std::string what = "trial " + std::to_string(trial) + " (n " + std::to_string(n) + ", rate " +
                           std::to_string(rate) + ", artifact " + std::to_string(o.artifact) +
                           (o.unit == SegmentOptions::Unit::frames ? "f" : "ms") + ", min " +
                           std::to_string(o.min_displacement) + ", swings " + std::to_string(o.min_swing) + " " +
                           std::to_string(o.min_speed_swing) + ")";
        check_properties(x, s, o.min_displacement, what);
        if (s.empty()) ++empty;
        segments += static_cast<int>(s.size());
        if (HasFailure()) break;  // one counterexample is enough to read
    }
    // the sample is not degenerate: most curves have several segments
    EXPECT_LT(empty, 200);
    EXPECT_GT(segments, 10000);
}

// With no threshold, on smooth curves whose events are each in their own
// interval and far apart, segment() returns the raw events of the header:
// velocity events on frame k where d[k-1] and d[k] differ in sign,
// acceleration events at the interpolated zero of c, on the nearer frame.
TEST(SegmentProperty, NoThresholdGivesTheRawEvents) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> unit(0, 1);
    int checked = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const double rate = 120;
        const std::size_t n = 200 + rng() % 300;
        double a1 = 5 + 20 * unit(rng), a2 = 5 * unit(rng), f1 = 0.3 + 1.5 * unit(rng), f2 = 1 + 2 * unit(rng);
        double p1 = 2 * pi * unit(rng), p2 = 2 * pi * unit(rng);
        std::vector<double> x(n);
        for (std::size_t k = 0; k < n; ++k) {
            double t = static_cast<double>(k) / rate;
            x[k] = a1 * std::sin(2 * pi * f1 * t + p1) + a2 * std::sin(2 * pi * f2 * t + p2);
        }
        // the reference, straight from the header
        std::vector<double> d(n - 1), c(n - 1, 0);
        for (std::size_t k = 0; k + 1 < n; ++k) d[k] = x[k + 1] - x[k];
        for (std::size_t k = 1; k + 1 < n; ++k) c[k] = d[k] - d[k - 1];
        bool zero = false;
        for (double v : d) zero = zero || v == 0;
        for (std::size_t k = 1; k < c.size(); ++k) zero = zero || c[k] == 0;
        if (zero) continue;
        int v = d[0] > 0 ? 1 : -1, a = c[1] > 0 ? 1 : -1;
        auto state = [&] { return v > 0 ? (a > 0 ? 'B' : 'G') : (a > 0 ? 'Y' : 'R'); };
        std::vector<std::size_t> borders;
        std::string word(1, state());
        for (std::size_t k = 1; k + 1 < n; ++k) {
            if ((d[k - 1] > 0) != (d[k] > 0)) {
                borders.push_back(k);
                v = -v;
                word += state();
            }
            if (k + 2 < n && (c[k] > 0) != (c[k + 1] > 0)) {
                double position = static_cast<double>(k) + c[k] / (c[k] - c[k + 1]);
                borders.push_back(position - static_cast<double>(k) <= 0.5 ? k : k + 1);
                a = -a;
                word += state();
            }
        }
        bool separated = true;  // borders at least 3 frames apart and from the ends
        std::size_t last = 0;
        for (std::size_t b : borders) {
            separated = separated && b >= last + 3;
            last = b;
        }
        separated = separated && (borders.empty() || borders.back() + 3 <= n - 1);
        if (!separated) continue;
        ++checked;
        std::string expected;
        std::size_t begin = 0;
        for (std::size_t i = 0; i <= borders.size(); ++i) {
            std::size_t end = i < borders.size() ? borders[i] : n - 1;
            if (!expected.empty()) expected += ' ';
            expected += word[i] + ("[" + std::to_string(begin) + "," + std::to_string(end) + "]");
            begin = end;
        }
        EXPECT_EQ(describe(segment(x, rate, frames(0))), expected) << trial;
    }
    EXPECT_GT(checked, 200);
}

// ---- per-frame states ---------------------------------------------------------------

TEST(SegmentFrameStates, StatesAndVelocitySignsOfAKnownSegmentation) {
    using K = Kineteme;
    const std::vector<Segment> s = {{K::G, 0, 3}, {K::R, 3, 5}, {K::Y, 5, 8}, {K::B, 8, 10}};
    EXPECT_EQ(frame_states(s, 11),
              (std::vector<K>{K::G, K::G, K::G, K::R, K::R, K::Y, K::Y, K::Y, K::B, K::B, K::B}));
    EXPECT_EQ(frame_velocity_signs(s, 11), (std::vector<int>{1, 1, 1, -1, -1, -1, -1, -1, 1, 1, 1}));
    EXPECT_TRUE(frame_states(s, 0).empty());
    EXPECT_TRUE(frame_velocity_signs(s, 0).empty());
    const std::vector<Segment> one = {{K::R, 0, 1}};
    EXPECT_EQ(frame_states(one, 2), (std::vector<K>{K::R, K::R}));
    EXPECT_EQ(frame_velocity_signs(one, 2), (std::vector<int>{-1, -1}));
}

// On segment()'s output: every frame's state is its segment's, and the
// velocity sign changes exactly at velocity borders (G R, Y B).
TEST(SegmentFrameStates, AgreeWithSegment) {
    std::vector<double> x(361);
    for (std::size_t k = 0; k < x.size(); ++k) {
        double t = static_cast<double>(k) / 120;
        x[k] = 12 * (std::sin(2 * pi * t) + 0.3 * std::sin(3 * pi * t + 0.5));
    }
    std::vector<Segment> s = segment(x, 120);
    ASSERT_EQ(s.size(), 12u);  // G R Y B three times (synthetic_truth_test.cpp)
    std::vector<Kineteme> states = frame_states(s, x.size());
    std::vector<int> signs = frame_velocity_signs(s, x.size());
    ASSERT_EQ(states.size(), x.size());
    for (const Segment& g : s)
        for (std::size_t f = g.begin; f < g.end; ++f) {
            EXPECT_EQ(states[f], g.kineteme) << f;
            EXPECT_EQ(signs[f], velocity_sign(g.kineteme)) << f;
        }
    EXPECT_EQ(states.back(), s.back().kineteme);
    std::size_t flips = 0, velocity_borders = 0;
    for (std::size_t f = 1; f < x.size(); ++f) flips += signs[f] != signs[f - 1];
    for (std::size_t i = 1; i < s.size(); ++i)
        velocity_borders += velocity_sign(s[i].kineteme) != velocity_sign(s[i - 1].kineteme);
    EXPECT_EQ(flips, velocity_borders);
}

// ---- derivatives ------------------------------------------------------------------

// x[k] = 3 + 2k + k^2/2 at rate r is x(t) = 3 + 2rt + (rt)^2/2: x' = r(2 + k),
// x'' = r^2. Central differences are exact on a quadratic; the ends take
// one-sided differences: x[1] - x[0] = 2.5, x[n-1] - x[n-2] = n + 0.5.
TEST(Derivatives, ExactOnAQuadratic) {
    const double rate = 120;
    const std::size_t n = 12;
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) {
        double t = static_cast<double>(k);
        x[k] = 3 + 2 * t + t * t / 2;
    }
    Derivatives d = derivatives(x, rate);
    ASSERT_EQ(d.velocity.size(), n);
    ASSERT_EQ(d.acceleration.size(), n);
    EXPECT_EQ(d.velocity[0], 2.5 * rate);
    EXPECT_EQ(d.velocity[n - 1], (static_cast<double>(n) + 0.5) * rate);
    for (std::size_t k = 1; k + 1 < n; ++k) EXPECT_EQ(d.velocity[k], (2 + static_cast<double>(k)) * rate) << k;
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(d.acceleration[k], rate * rate) << k;
}

// A parabola at 100 Hz: x[k] = -(k - 4)^2. Inside, x' = -200 (k - 4) per
// second exactly; the ends are one-sided (x[1] - x[0] = 7, x[7] - x[6] = -5);
// x'' = -2 per frame^2 = -20000 per second^2 everywhere.
TEST(Derivatives, FallingParabolaAt100Hz) {
    std::vector<double> x = {-16, -9, -4, -1, 0, -1, -4, -9};
    Derivatives d = derivatives(x, 100);
    EXPECT_EQ(d.velocity, (std::vector<double>{700, 600, 400, 200, 0, -200, -400, -500}));
    EXPECT_EQ(d.acceleration, std::vector<double>(8, -20000));
}

TEST(Derivatives, ShortCurves) {
    Derivatives none = derivatives(std::vector<double>{}, 120);
    EXPECT_TRUE(none.velocity.empty());
    EXPECT_TRUE(none.acceleration.empty());
    Derivatives one = derivatives(std::vector<double>{4}, 120);
    EXPECT_EQ(one.velocity, std::vector<double>{0});
    EXPECT_EQ(one.acceleration, std::vector<double>{0});
    Derivatives two = derivatives(std::vector<double>{1, 1.5}, 120);
    EXPECT_EQ(two.velocity, (std::vector<double>{60, 60}));
    EXPECT_EQ(two.acceleration, (std::vector<double>{0, 0}));
    Derivatives three = derivatives(std::vector<double>{0, 1, 3}, 10);
    EXPECT_EQ(three.velocity, (std::vector<double>{10, 15, 20}));
    EXPECT_EQ(three.acceleration, (std::vector<double>{100, 100, 100}));
}

}  // namespace
}  // namespace hal::analyzer
