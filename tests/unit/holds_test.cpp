// Holds (notation 2) in the analyzer: analyzer/segments.hpp ("Holds",
// "Values"), analyzer/track_builder.hpp, analyzer/analyze.hpp (HoldOptions).
//
// Curves with known rest periods, segmented directly (exact borders and
// counts), through the filter and through analyze() (borders within a frame
// of the analytic threshold crossing); the transition rules on random curves
// with rests and on every corpus clip; and the fixpoint with holds: a script
// with holds, compiled, analysed again, gives its holds back within a frame.
//
// Raised cosines x = A (1 - cos(pi k / T)) / 2 over T frames move with speed
// A pi / (2 T) sin(pi k / T) × rate, so their first and last intervals are
// the slowest: A (1 - cos(pi / T)) / 2 × rate; with A = 30, T = 60 at 120 Hz
// that is 2.467 deg/s, and the second interval's 7.39 deg/s. At a hold speed
// of 2 deg/s a rest of such moves is therefore a hold exactly from the last
// frame of one move to the first frame of the next; at 3 deg/s each hold
// reaches one interval into each move.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "analyzer/lowpass.hpp"
#include "analyzer/segments.hpp"
#include "analyzer/track_builder.hpp"
#include "compiler/compile.hpp"
#include "compiler/roundtrip.hpp"
#include "corpus/corpus.hpp"
#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/script_writer.hpp"
#include "grammar/skeleton_check.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::analyzer {
namespace {

namespace fs = std::filesystem;
constexpr double pi = 3.14159265358979323846;
constexpr double rate = 120;

std::string describe(const std::vector<Segment>& segments) {
    std::string s;
    for (const Segment& g : segments) {
        if (!s.empty()) s += ' ';
        s += to_char(g.kineteme);
        s += '[' + std::to_string(g.begin) + ',' + std::to_string(g.end) + ']';
    }
    return s;
}

std::string word(const std::vector<Segment>& segments) {
    std::string w;
    for (const Segment& g : segments) w += to_char(g.kineteme);
    return w;
}

// The length rule (6 frames at 120 Hz) and holds below `speed`, the swing
// rules off unless asked.
SegmentOptions holds(double speed, double min_swing = 0, double min_speed_swing = 0) {
    SegmentOptions o;
    o.min_swing = min_swing;
    o.min_speed_swing = min_speed_swing;
    o.min_displacement = min_segment_displacement(3);
    o.hold_speed = speed;
    return o;
}

// A curve of pieces: rests and raised cosines, each a number of frames.
struct Curve {
    std::vector<double> x{0.0};
    Curve& rest(std::size_t frames) {
        x.insert(x.end(), frames, x.back());
        return *this;
    }
    Curve& move(double amplitude, std::size_t frames) {
        double from = x.back();
        for (std::size_t k = 1; k <= frames; ++k)
            x.push_back(from + amplitude * (1 - std::cos(pi * static_cast<double>(k) / static_cast<double>(frames))) / 2);
        return *this;
    }
    Curve& drift(double per_frame, std::size_t frames) {
        for (std::size_t k = 0; k < frames; ++k) x.push_back(x.back() + per_frame);
        return *this;
    }
};

// What every segmentation with holds must be (segments.hpp): segments tile
// the curve; every border is an allowed transition; every hold lasts at
// least the threshold, keeps a value within the curve's range over it; every
// other atom moves at least min_displacement in its direction between its
// border values (a hold's value where it touches one).
void expect_valid(const std::vector<Segment>& s, std::span<const double> x, const SegmentOptions& o, const std::string& what) {
    ASSERT_FALSE(s.empty()) << what;
    EXPECT_EQ(s.front().begin, 0u) << what;
    EXPECT_EQ(s.back().end, x.size() - 1) << what;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Segment& g = s[i];
        EXPECT_LT(g.begin, g.end) << what << " segment " << i;
        if (i > 0) {
            EXPECT_EQ(s[i - 1].end, g.begin) << what << " segment " << i;
            EXPECT_EQ(classify(s[i - 1].kineteme, g.kineteme), Transition::allowed)
                << what << ": " << to_char(s[i - 1].kineteme) << " -> " << to_char(g.kineteme) << " at frame " << g.begin;
        }
        if (g.kineteme == Kineteme::H) {
            EXPECT_GE(static_cast<double>(g.end - g.begin), std::max(1.0, o.artifact_frames(rate))) << what << " hold " << i;
            auto [lo, hi] = std::minmax_element(x.begin() + static_cast<std::ptrdiff_t>(g.begin),
                                                x.begin() + static_cast<std::ptrdiff_t>(g.end) + 1);
            double rounding = 1e-9 * std::max(1.0, std::abs(*hi));  // of the mean, and of the clamp's margin
            EXPECT_GE(g.value, *lo - rounding) << what << " hold " << i;
            EXPECT_LE(g.value, *hi + rounding) << what << " hold " << i;
            continue;
        }
        double from = i > 0 && s[i - 1].kineteme == Kineteme::H ? s[i - 1].value : x[g.begin];
        double to = i + 1 < s.size() && s[i + 1].kineteme == Kineteme::H ? s[i + 1].value : x[g.end];
        double moved = velocity_sign(g.kineteme) * (to - from);
        EXPECT_GT(moved, 0) << what << " segment " << i << " " << to_char(g.kineteme);
        EXPECT_GE(moved, o.min_displacement) << what << " segment " << i << " " << to_char(g.kineteme);
    }
}

// ---- exact borders on exact curves -------------------------------------------------

// rest 40, up 30 in 60 frames, rest 60, down 30 in 60 frames, rest 40 (frames
// 0..260). The raised cosines' inflections lie half-way, between frames 69
// and 70 (189 and 190): their borders are one of the two.
Curve three_rests() { return Curve{{10.0}}.rest(40).move(30, 60).rest(60).move(-30, 60).rest(40); }

TEST(Holds, RestsAreHoldsFromTheLastFrameOfOneMoveToTheFirstOfTheNext) {
    std::vector<double> x = three_rests().x;
    std::vector<Segment> s = segment(x, rate, holds(2));
    ASSERT_EQ(word(s), "HBGHRYH");
    EXPECT_EQ(s[0].begin, 0u);
    EXPECT_EQ(s[0].end, 40u);
    EXPECT_EQ(s[3].begin, 100u);
    EXPECT_EQ(s[3].end, 160u);
    EXPECT_EQ(s[6].begin, 220u);
    EXPECT_EQ(s[6].end, 260u);
    EXPECT_NEAR(static_cast<double>(s[1].end), 69.5, 0.5);  // the inflections
    EXPECT_NEAR(static_cast<double>(s[4].end), 189.5, 0.5);
    // a constant rest keeps its value exactly
    EXPECT_EQ(s[0].value, 10.0);
    EXPECT_EQ(s[3].value, 40.0);
    EXPECT_EQ(s[6].value, 10.0);
    expect_valid(s, x, holds(2), "2 deg/s");
    // no holds: the moves alone (each rest is the tail of its neighbours' run)
    EXPECT_EQ(word(segment(x, rate, holds(0))).find('H'), std::string::npos);
}

TEST(Holds, AHigherThresholdReachesOneIntervalIntoEachMove) {
    std::vector<double> x = three_rests().x;
    std::vector<Segment> s = segment(x, rate, holds(3));  // 2.467 < 3 < 7.39 deg/s
    ASSERT_EQ(word(s), "HBGHRYH");
    EXPECT_EQ(describe({s[0], s[3], s[6]}), "H[0,41] H[99,161] H[219,260]");
    expect_valid(s, x, holds(3), "3 deg/s");
    // the drift of one interval goes to the neighbours: each hold keeps the
    // mean of its frames
    auto mean = [&](std::size_t a, std::size_t b) {
        double sum = 0;
        for (std::size_t k = a; k <= b; ++k) sum += x[k];
        return sum / static_cast<double>(b - a + 1);
    };
    EXPECT_DOUBLE_EQ(s[0].value, mean(0, 41));
    EXPECT_DOUBLE_EQ(s[3].value, mean(99, 161));
    EXPECT_DOUBLE_EQ(s[6].value, mean(219, 260));
}

// A pause of k constant intervals between two moves up: a hold when k is at
// least the 6-frame threshold, else the moves' run goes on through it.
TEST(Holds, APauseShorterThanTheMinimumAtomIsNoHold) {
    for (std::size_t pause : {1u, 3u, 5u, 6u, 7u, 12u}) {
        std::vector<double> x = Curve{}.move(30, 60).rest(pause).move(30, 60).x;
        std::vector<Segment> s = segment(x, rate, holds(2));
        if (pause >= 6) {
            EXPECT_EQ(word(s), "BGHBG") << pause;
            ASSERT_EQ(s.size(), 5u);
            EXPECT_EQ(s[2].begin, 60u) << pause;
            EXPECT_EQ(s[2].end, 60 + pause) << pause;
        } else {
            EXPECT_EQ(word(s).find('H'), std::string::npos) << pause << ": " << describe(s);
        }
        expect_valid(s, x, holds(2), "pause " + std::to_string(pause));
    }
    // the threshold in milliseconds at another rate: 50 ms at 60 Hz is 3 frames
    std::vector<double> x = Curve{}.move(30, 30).rest(3).move(30, 30).x;
    EXPECT_EQ(word(segment(x, 60, holds(4))), "BGHBG");
    x = Curve{}.move(30, 30).rest(2).move(30, 30).x;
    EXPECT_EQ(word(segment(x, 60, holds(4))).find('H'), std::string::npos);
}

// Every context a hold can have: reached from G or Y, left by B or R.
TEST(Holds, EveryContextOfAHold) {
    struct Case {
        double first, second;
        const char* word;
    };
    for (const Case& c : {Case{30, -20, "BGHRY"}, Case{30, 20, "BGHBG"}, Case{-30, 20, "RYHBG"}, Case{-30, -20, "RYHRY"}}) {
        std::vector<double> x = Curve{}.move(c.first, 60).rest(30).move(c.second, 60).x;
        std::vector<Segment> s = segment(x, rate, holds(2));
        EXPECT_EQ(word(s), c.word) << c.first << " " << c.second;
        expect_valid(s, x, holds(2), c.word);
    }
}

// The clip may start and end with a hold; a move shorter than the threshold
// at an end (cut by it) joins the hold.
TEST(Holds, AtTheClipsEnds) {
    std::vector<double> x = Curve{}.rest(20).move(30, 60).rest(20).x;
    EXPECT_EQ(describe(segment(x, rate, holds(2))).substr(0, 7), "H[0,20]");
    EXPECT_EQ(word(segment(x, rate, holds(2))), "HBGH");
    // 3 frames of movement, then a rest: the first hold starts at frame 0
    std::vector<double> y = Curve{}.drift(0.05, 3).rest(20).move(30, 60).x;
    std::vector<Segment> s = segment(y, rate, holds(2));
    EXPECT_EQ(word(s), "HBG");
    EXPECT_EQ(s[0].begin, 0u);
    EXPECT_EQ(s[0].end, 23u);
    expect_valid(s, y, holds(2), "short move at the start");
}

// A curve slower than the threshold throughout (range 0.8 in 2 s) is one hold.
TEST(Holds, ACurveAtRestThroughoutIsOneHold) {
    std::vector<double> x = Curve{}.drift(0.8 / 240, 240).x;
    std::vector<Segment> s = segment(x, rate, holds(2));  // 0.4 deg/s
    ASSERT_EQ(describe(s), "H[0,240]");
    EXPECT_NEAR(s[0].value, 0.4, 1e-12);
    EXPECT_EQ(word(segment(x, rate, holds(0))).find('H'), std::string::npos);
}

// A drift inside a hold goes to its neighbours: the hold keeps the mean of its
// frames, the atom before ends there and the one after starts there
// (track_builder.hpp), every other border keeps the curve's value.
TEST(Holds, TheDriftGoesToTheNeighbours) {
    Curve c;
    c.move(30, 60).drift(0.01, 60).move(-30, 60);  // 1.2 deg/s for 0.5 s: +0.6 inside the hold
    std::vector<Segment> s = segment(c.x, rate, holds(2));
    ASSERT_EQ(word(s), "BGHRY");
    const Segment& h = s[2];
    EXPECT_EQ(h.begin, 60u);
    EXPECT_EQ(h.end, 120u);
    EXPECT_NEAR(h.value, 30.3, 1e-9);  // the mean of 30, 30.01, ..., 30.6
    Dof dof{"LeftKnee", runtime::ChannelType::Xrotation, "Xrotation", checked::ChannelKind::rotation, 0};
    checked::Track t = quantitative_track(dof, c.x, s, 3);
    ASSERT_EQ(t.atoms.size(), 5u);
    EXPECT_EQ(t.initial, 0);
    EXPECT_EQ(t.atoms[2].kineteme, Kineteme::H);
    EXPECT_EQ(t.atoms[2].displacement, 0);
    EXPECT_EQ(t.atoms[2].frames, 60);
    double g_end = std::round(30.3 * 1000) / 1000;
    EXPECT_NEAR(t.atoms[0].displacement + t.atoms[1].displacement, g_end, 1e-9);   // the G ends at the hold's value
    EXPECT_NEAR(g_end + t.atoms[3].displacement + t.atoms[4].displacement, 0.6, 1e-9);  // the end: 30.6 - 30
    EXPECT_NEAR(t.atoms[0].displacement, std::round(c.x[s[0].end] * 1000) / 1000, 1e-9);  // a border away from the hold
}

// G H B where the curve drifts back inside the hold by more than its two
// neighbours rise: no value fits, and the hold goes. Up 20 (the G rises from
// 10 at the inflection to 20), down D inside the hold, up 20 (the B rises
// from 20 - D to 30 - D at its inflection): v must be >= 10 + m and
// <= 30 - D - m, impossible for D = 35 (1.75 deg/s for 20 s), possible for
// D = 15 (1.25 deg/s for 12 s).
TEST(Holds, AHoldNoValueFitsGoes) {
    std::vector<double> x = Curve{}.move(20, 30).drift(-1.75 / rate, 2400).move(20, 30).x;
    std::vector<Segment> with = segment(x, rate, holds(2)), without = segment(x, rate, holds(0));
    EXPECT_EQ(word(with).find('H'), std::string::npos) << describe(with);
    EXPECT_EQ(describe(with), describe(without));
    std::vector<double> y = Curve{}.move(20, 30).drift(-1.25 / rate, 1440).move(20, 30).x;
    std::vector<Segment> s = segment(y, rate, holds(2));
    EXPECT_EQ(word(s), "BGHBG");
    expect_valid(s, y, holds(2), "drift down 15");
    EXPECT_GE(s[2].value, 10 + min_segment_displacement(3));
    EXPECT_LE(s[2].value, 15 - min_segment_displacement(3));
}

// Between two holds a faint movement is an artifact, judged as a velocity run:
// shorter than the threshold, or moving less than min_swing of the range, it
// joins the two holds into one.
TEST(Holds, AFaintMoveBetweenTwoHoldsJoinsThem) {
    // a twitch of 4 frames (faster than the threshold) between two rests
    std::vector<double> x = Curve{}.move(30, 60).rest(30).move(0.2, 4).rest(30).x;
    EXPECT_EQ(word(segment(x, rate, holds(2))), "BGH");
    // 12 frames moving 0.5 (5% of the range is 1.5): a stroke with the swing rule, kept without
    std::vector<double> y = Curve{}.move(30, 60).rest(30).move(0.5, 12).rest(30).x;
    EXPECT_EQ(word(segment(y, rate, holds(2, 0.05))), "BGH");
    std::vector<Segment> kept = segment(y, rate, holds(2));
    EXPECT_EQ(word(kept), "BGHBGH");
    expect_valid(kept, y, holds(2), "12-frame move kept");
}

// Next to a hold, an end velocity run is judged whole and cancelled with its
// accelerations: ... R Y B G H with a faint B G (a small rise before the rest)
// becomes R Y H, never R Y B H or R Y G H.
TEST(Holds, AFaintEndRunNextToAHoldGoesWithItsAccelerations) {
    std::vector<double> x = Curve{}.move(-20, 40).move(0.2, 8).rest(30).x;
    std::vector<Segment> faint = segment(x, rate, holds(2, 0.05));
    EXPECT_EQ(word(faint), "RYH");
    expect_valid(faint, x, holds(2, 0.05), "swing rule");
    std::vector<Segment> kept = segment(x, rate, holds(2));
    EXPECT_EQ(word(kept), "RYBGH");
    expect_valid(kept, x, holds(2), "length rule");
}

// A short deceleration into a hold is kept, as the short G of B G R is: a
// rise that speeds up to 1 per frame and stops within 2 frames.
TEST(Holds, AShortDecelerationIntoAHoldIsKept) {
    std::vector<double> x{0};
    for (int k = 1; k <= 40; ++k) x.push_back(x.back() + 0.025 * k);  // speeding up to 1 per frame
    x.push_back(x.back() + 0.5);
    x.push_back(x.back() + 0.1);
    x.insert(x.end(), 30, x.back());
    std::vector<Segment> s = segment(x, rate, holds(2));
    ASSERT_EQ(word(s), "BGH");
    EXPECT_EQ(describe({s[1]}), "G[39,42]");  // c[39] = 0.025, c[40] = -0.5: the event at 39.05
    expect_valid(s, x, holds(2), "short G");
}

// ---- random curves: the rules hold whatever the curve ------------------------------

TEST(HoldsProperty, RandomMovesAndRests) {
    std::mt19937 rng(20240612);
    std::uniform_real_distribution<double> amplitude(-40, 40), unit(0, 1);
    std::uniform_int_distribution<int> move_frames(3, 90), rest_frames(1, 80), pieces(2, 9);
    std::normal_distribution<double> noise(0, 1);
    std::size_t curves = 0, holds_seen = 0;
    for (int trial = 0; trial < 400; ++trial) {
        Curve c;
        int n = pieces(rng);
        for (int p = 0; p < n; ++p) {
            if (unit(rng) < 0.5) c.rest(static_cast<std::size_t>(rest_frames(rng)));
            else if (unit(rng) < 0.2) c.drift(amplitude(rng) / 4000, static_cast<std::size_t>(rest_frames(rng)));  // slow
            else c.move(amplitude(rng) * (unit(rng) < 0.3 ? 0.02 : 1), static_cast<std::size_t>(move_frames(rng)));
        }
        if (c.x.size() < 3) continue;
        double sigma = trial % 3 == 0 ? 0 : trial % 3 == 1 ? 0.002 : 0.02;  // degrees
        for (double& v : c.x) v += sigma * noise(rng);
        std::vector<double> x = trial % 2 ? lowpass(c.x, rate, {}) : c.x;
        double speed = std::vector<double>{0.5, 1, 2, 5, 10}[static_cast<std::size_t>(trial) % 5];
        SegmentOptions o = trial % 4 < 2 ? holds(speed) : holds(speed, 0.05, 0.6);
        if (trial % 7 == 0) o.artifact = 0;
        std::vector<Segment> s = segment(x, rate, o);
        if (s.empty()) continue;  // moves less than min_displacement
        ++curves;
        holds_seen += static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](const Segment& g) { return g.kineteme == Kineteme::H; }));
        expect_valid(s, x, o, "trial " + std::to_string(trial) + " " + describe(s));
        if (::testing::Test::HasFailure()) return;
    }
    std::printf("%zu random curves, %zu holds\n", curves, holds_seen);
    EXPECT_GT(curves, 300u);
    EXPECT_GT(holds_seen, 300u);
}

// ---- through the filter and analyze() ------------------------------------------------

// Minimum-jerk moves (x = A (10u^3 - 15u^4 + 6u^5)) of 1 s and more are slow
// enough for the 4 Hz filter: it moves no hold border by more than a frame
// from where the exact samples have it (measured when this was written: at
// most 1 frame at 1, 2 and 5 deg/s; a 0.5 s move rings in the filter by up to
// 3 deg/s, and its rests' borders move by up to 20 frames at 1 deg/s). The
// exact samples' borders are where their interval speeds cross the threshold
// (as the raised cosines above show exactly).
double min_jerk(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10 - 15 * u + 6 * u * u);
}

struct Profile {
    // rest, up `a1` in `t1` s, rest, down `a2` in `t2` s, rest: seconds
    double rest0, t1, a1, rest1, t2, a2, rest2;
    double start() const { return rest0; }
    double second() const { return rest0 + t1 + rest1; }
    double end() const { return second() + t2 + rest2; }
    double at(double t) const { return a1 * min_jerk((t - start()) / t1) + a2 * min_jerk((t - second()) / t2); }
    double speed(double t) const {
        auto v = [](double u, double a, double T) { return u <= 0 || u >= 1 ? 0.0 : std::abs(a) / T * 30 * u * u * (1 - u) * (1 - u); };
        return v((t - start()) / t1, a1, t1) + v((t - second()) / t2, a2, t2);
    }
    // the time, in (from, to), where the speed crosses `threshold` (monotone there)
    double crossing(double from, double to, double threshold) const {
        bool rising = speed(from) < speed(to);
        for (int i = 0; i < 200; ++i) {
            double mid = (from + to) / 2;
            ((speed(mid) < threshold) == rising ? from : to) = mid;
        }
        return (from + to) / 2;
    }
    // the analytic hold borders, in frames: where each move starts and stops moving faster than threshold
    std::vector<double> borders(double threshold) const {
        return {rate * crossing(start(), start() + t1 / 2, threshold), rate * crossing(start() + t1 / 2, start() + t1, threshold),
                rate * crossing(second(), second() + t2 / 2, threshold), rate * crossing(second() + t2 / 2, second() + t2, threshold)};
    }
};

TEST(HoldsFiltered, MinimumJerkRestsAreFoundWithinAFrame) {
    for (double seconds : {1.0, 1.5}) {
        Profile p{0.5, seconds, 30, 1.0, seconds, -20, 0.5};
        std::vector<double> x;
        for (long k = 0; k <= std::lround(p.end() * rate); ++k) x.push_back(10 + p.at(static_cast<double>(k) / rate));
        std::vector<double> f = lowpass(x, rate, {});
        for (double speed : {1.0, 2.0, 5.0}) {
            std::string what = std::to_string(seconds) + " s moves, " + std::to_string(speed) + " deg/s";
            std::vector<Segment> exact = segment(x, rate, holds(speed)), s = segment(f, rate, holds(speed));
            ASSERT_EQ(word(exact), "HBGHRYH") << what << ": " << describe(exact);
            ASSERT_EQ(word(s), "HBGHRYH") << what << ": " << describe(s);
            for (std::size_t i : {0u, 3u, 6u}) {
                EXPECT_NEAR(static_cast<double>(s[i].begin), static_cast<double>(exact[i].begin), 1.0) << what << " hold " << i;
                EXPECT_NEAR(static_cast<double>(s[i].end), static_cast<double>(exact[i].end), 1.0) << what << " hold " << i;
            }
            // and the exact samples' borders are within a frame of the analytic speed's crossings
            std::vector<double> truth = p.borders(speed);
            EXPECT_NEAR(static_cast<double>(exact[0].end), truth[0], 1.0) << what;
            EXPECT_NEAR(static_cast<double>(exact[3].begin), truth[1], 1.0) << what;
            EXPECT_NEAR(static_cast<double>(exact[3].end), truth[2], 1.0) << what;
            EXPECT_NEAR(static_cast<double>(exact[6].begin), truth[3], 1.0) << what;
            expect_valid(s, f, holds(speed), what);
        }
    }
}

// A BVH of two joints: Hips (6 channels) and LeftKnee (3), 0.5 m apart.
runtime::Motion two_joints(const std::vector<std::array<double, 9>>& frames) {
    std::ostringstream text;
    text << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
            "\tJOINT LeftKnee\n\t{\n\t\tOFFSET 10 -40 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
            "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 -40 0\n\t\t}\n\t}\n}\nMOTION\n";
    text << "Frames: " << frames.size() << "\nFrame Time: 0.008333333\n";
    text.precision(17);
    for (const auto& f : frames) {
        for (std::size_t c = 0; c < f.size(); ++c) text << (c ? " " : "") << f[c];
        text << "\n";
    }
    Diagnostics d;
    std::optional<runtime::Motion> m = runtime::read_bvh(SourceFile("two_joints.bvh", text.str()), d);
    EXPECT_TRUE(m);
    return m ? *m : runtime::Motion{};
}

std::optional<checked::Script> reread(const checked::Script& script, const runtime::Skeleton& skeleton, std::string& report) {
    std::string text = write_script(script);
    SourceFile file("analysed.hal", text);
    Diagnostics d;
    ast::Script ast = parse(file, d);
    std::optional<checked::Script> checked = check(ast, file, d);
    SkeletonChannels channels;
    for (const runtime::Joint& j : skeleton.joints)
        for (runtime::ChannelType t : j.channels) channels[j.name].emplace_back(skeleton.channel_name(t));
    check_tracks_against(ast, file, channels, d);
    std::ostringstream out;
    for (const Diagnostic& x : d.sorted()) render_text(out, file, x);
    report = out.str();
    if (d.has_errors()) return std::nullopt;
    return checked;
}

// analyze(): the knee rests, bends, rests, straightens and rests (1 s
// minimum-jerk moves); the hips travel forward 50 units in 1 s, then stand;
// one hips angle drifts 0.8° in 4 s (at rest throughout, but beyond the
// 0.5° constant tolerance). Holds of rotations below the speed in deg/s,
// of translations below speed × 0.005 × the skeleton's height per second.
TEST(AnalyzeHolds, ScriptWithHoldsIsNotation2AndChecks) {
    Profile knee{0.5, 1.0, 40, 1.0, 1.0, -40, 0.5};
    Profile hips{0.25, 1.0, 50, 2.75, 0.0, 0, 0};  // one move, then rest
    std::vector<std::array<double, 9>> frames;
    for (long k = 0; k <= std::lround(knee.end() * rate); ++k) {
        double t = static_cast<double>(k) / rate;
        frames.push_back({0, 90, hips.a1 * min_jerk((t - hips.start()) / hips.t1), 0, 0.2 * t, 0, 0, knee.at(t), 0});
    }
    runtime::Motion motion = two_joints(frames);
    ASSERT_EQ(motion.clip.frames, 481u);
    const double height = runtime::skeleton_height(motion.skeleton);
    for (double speed : {1.0, 2.0, 5.0}) {
        AnalyzeOptions o;
        o.holds.speed = speed;
        Analysis a = analyze(motion, {}, o, {"rest", "", ""});
        std::string what = std::to_string(speed) + " deg/s";
        EXPECT_EQ(a.script.version, 2) << what;
        std::string report;
        std::optional<checked::Script> back = reread(a.script, motion.skeleton, report);
        ASSERT_TRUE(back) << what << "\n" << report;
        const std::vector<checked::Track>& tracks = back->actions.at(0).tracks;
        ASSERT_EQ(tracks.size(), 9u);
        auto find = [&](const std::string& joint, const std::string& channel) -> const checked::Track& {
            return *std::find_if(tracks.begin(), tracks.end(),
                                 [&](const checked::Track& t) { return t.joint == joint && t.channel == channel; });
        };
        // the knee: H B G H R Y H, borders within a frame of the speed's crossings
        const checked::Track& k = find("LeftKnee", "Xrotation");
        std::string w;
        for (Kineteme x : k.word) w += to_char(x);
        ASSERT_EQ(w, "HBGHRYH") << what;
        std::vector<double> at;
        double f = 0;
        for (const checked::Atom& x : k.atoms) at.push_back(f += x.frames);
        std::vector<double> truth = knee.borders(speed);
        EXPECT_NEAR(at[0], truth[0], 1) << what;
        EXPECT_NEAR(at[2], truth[1], 1) << what;
        EXPECT_NEAR(at[3], truth[2], 1) << what;
        EXPECT_NEAR(at[5], truth[3], 1) << what;
        // the hips' travel: H B G H with the translation threshold (its borders
        // within a frame from 2 deg/s up: below, the threshold is under 0.5% of
        // the travel's peak speed, the filter's ringing near the clip's start)
        const checked::Track& z = find("Hips", "Zposition");
        w.clear();
        for (Kineteme x : z.word) w += to_char(x);
        ASSERT_EQ(w, "HBGH") << what;
        Profile travel{hips.start(), hips.t1, hips.a1, 10, 1, 0, 0};
        double threshold = speed * o.holds.height_per_degree * height;
        if (speed >= 2) {
            EXPECT_NEAR(z.atoms[0].frames, rate * travel.crossing(travel.start(), travel.start() + 0.5, threshold), 1) << what;
            EXPECT_NEAR(z.atoms[0].frames + z.atoms[1].frames + z.atoms[2].frames,
                        rate * travel.crossing(travel.start() + 0.5, travel.start() + 1, threshold), 1)
                << what;
        }
        // the drift at 0.2 deg/s: one hold throughout, a constant track at its mean
        const checked::Track& drift = find("Hips", "Xrotation");
        EXPECT_EQ(drift.form, checked::TrackForm::constant) << what;
        EXPECT_NEAR(drift.initial, 0.4, 0.0005) << what;
        EXPECT_EQ(a.counts.holds, 5u) << what;  // 3 knee holds, 2 hips holds
    }
    // holds off: notation 1, no H, the drift quantitative
    Analysis none = analyze(motion, {}, {}, {"rest", "", ""});
    EXPECT_EQ(none.script.version, 1);
    EXPECT_EQ(none.counts.holds, 0u);
    EXPECT_EQ(write_script(none.script).find(" H "), std::string::npos);
    EXPECT_EQ(write_script(none.script).find("holds:"), std::string::npos);
}

// ---- every corpus clip, with holds ---------------------------------------------------

struct CorpusClip {
    fs::path path, skeleton;
};

std::vector<CorpusClip> corpus_clips() {
    std::vector<CorpusClip> clips;
    for (const auto& entry : fs::recursive_directory_iterator(test::corpus_dir())) {
        const fs::path& p = entry.path();
        if (p.extension() == ".bvh") clips.push_back({p, p});
        if (p.extension() == ".amc")
            for (const auto& sibling : fs::directory_iterator(p.parent_path()))
                if (sibling.path().extension() == ".asf") clips.push_back({p, sibling.path()});
    }
    std::sort(clips.begin(), clips.end(), [](const CorpusClip& a, const CorpusClip& b) { return a.path < b.path; });
    return clips;
}

std::optional<runtime::Motion> load(const CorpusClip& clip) {
    Diagnostics d;
    if (clip.path.extension() == ".bvh") return runtime::read_bvh(SourceFile(clip.path.string(), test::read_text(clip.path)), d);
    std::optional<runtime::Skeleton> skeleton =
        runtime::read_asf(SourceFile(clip.skeleton.string(), test::read_text(clip.skeleton)), d);
    if (!skeleton) return std::nullopt;
    std::optional<runtime::Clip> c = runtime::read_amc(SourceFile(clip.path.string(), test::read_text(clip.path)), *skeleton, d);
    if (!c) return std::nullopt;
    return runtime::Motion{*skeleton, *c};
}

// Every track of every clip, analysed with holds (hal analyze's default speed,
// and 10 deg/s for many more; hal analyze's artifact rules and hal
// roundtrip's), passes the checker after write_script -> parse -> check, and
// the skeleton check; a script is version 2 exactly when it has a hold.
TEST(AnalyzeCorpusHolds, EveryClipWithHoldsChecks) {
    HAL_REQUIRE_CORPUS();
    std::vector<CorpusClip> clips = corpus_clips();
    ASSERT_EQ(clips.size(), 131u);
    AnalyzeOptions analyze_default, analyze_ten, roundtrip_default = analyzer::paper_segmentation();
    analyze_default.holds.speed = default_hold_speed;
    analyze_ten.holds.speed = 10;
    roundtrip_default.holds.speed = default_hold_speed;
    const std::pair<const char*, const AnalyzeOptions*> settings[] = {
        {"hal analyze's", &analyze_default}, {"10 deg/s", &analyze_ten}, {"hal roundtrip's", &roundtrip_default}};
    for (const auto& [name, options] : settings) {
        std::size_t hold_count = 0, with = 0, tracks = 0;
        for (const CorpusClip& clip : clips) {
            SCOPED_TRACE(clip.path.string() + ", " + name);
            std::optional<runtime::Motion> motion = load(clip);
            ASSERT_TRUE(motion);
            Analysis a = analyze(*motion, {}, *options, {"clip", clip.path.filename().string(), ""});
            std::string report;
            std::optional<checked::Script> back = reread(a.script, motion->skeleton, report);
            ASSERT_TRUE(back) << report;
            EXPECT_EQ(back->version, a.counts.holds > 0 ? 2 : 1);
            std::size_t here = 0;
            for (const checked::Track& t : back->actions.at(0).tracks) {
                ++tracks;
                for (const checked::Atom& atom : t.atoms) here += atom.kineteme == Kineteme::H;
                if (t.form == checked::TrackForm::quantitative) {
                    EXPECT_EQ(t.total_frames(), static_cast<double>(motion->clip.frames - 1)) << t.joint << "." << t.channel;
                }
            }
            EXPECT_EQ(here, a.counts.holds);
            hold_count += here;
            with += here > 0;
        }
        std::printf("%s: %zu clips (%zu with holds), %zu tracks, %zu holds\n", name, clips.size(), with, tracks, hold_count);
        EXPECT_GT(hold_count, 1000u) << name;
    }
}

std::string track_word(const checked::Track& t) {
    std::string w;
    for (Kineteme k : t.word) w += to_char(k);
    return w;
}

// ---- the fixpoint with holds -----------------------------------------------------
// As tests/unit/fixpoint_test.cpp, for scripts with holds: the analyzer's
// script of a walk (holds on), compiled with either synthesis at the script's
// rate, analysed again with the fixpoint's analysis (the filter above
// Nyquist, 1-frame artifacts, no swing rules, tolerances 0, 6 decimals) and
// holds below 1e-6 deg/s: a compiled hold is exactly constant, and its
// neighbours leave it with velocity and acceleration 0 (compiler/: x = s +
// D(2u^3 - u^4) after it, the reflection before), so their first interval
// moves about 2|D| / T^3 (T in frames) × rate: above 1e-6 deg/s for all but
// long and faint atoms, which come back a frame off (measured when this was
// written: no hold border moves at hal analyze's 1 deg/s nor with hal
// roundtrip's analysis at 5 deg/s; at 2 deg/s one of 7157). Every track must
// come back with its word (holds included) and every border, hold borders
// among them, within 1 frame (other borders move as fixpoint_test.cpp
// explains); constants constant. The test prints its counts.

AnalyzeOptions fixpoint_with_holds(double script_rate) {
    AnalyzeOptions o;
    o.lowpass.cutoff_hz = script_rate;
    o.segments.artifact = 1;
    o.segments.unit = SegmentOptions::Unit::frames;
    o.segments.min_swing = 0;
    o.segments.min_speed_swing = 0;
    o.track.rotation_tolerance = 0;
    o.track.translation_tolerance = 0;
    o.track.decimals = 6;
    o.holds.speed = 1e-6;
    return o;
}

struct FixpointTally {
    std::size_t quantitative = 0, words_equal = 0, borders_within = 0, constant = 0, constant_kept = 0;
    std::size_t holds = 0, hold_borders = 0, hold_borders_moved = 0;
    double worst = 0;
    std::vector<std::string> differences;
};

void fixpoint(const runtime::Motion& capture, const AnalyzeOptions& source, compiler::Method method, const std::string& name,
              FixpointTally& tally) {
    Analysis a = analyze(capture, {}, source, {});
    const checked::Script& script = a.script;
    const checked::Action& action = script.actions.at(0);
    compiler::CompileOptions options;
    options.method = method;
    runtime::Motion compiled = compiler::compile_action(script, action, capture.skeleton, options);
    Analysis back = analyze(compiled, {}, fixpoint_with_holds(script.rate), {});
    const std::vector<checked::Track>& got = back.script.actions.at(0).tracks;
    ASSERT_EQ(got.size(), action.tracks.size()) << name;
    for (std::size_t i = 0; i < got.size(); ++i) {
        const checked::Track &want = action.tracks[i], &have = got[i];
        std::string where = name + " " + want.joint + "." + want.channel;
        if (want.form == checked::TrackForm::constant) {
            ++tally.constant;
            if (have.form == checked::TrackForm::constant && std::abs(have.initial - want.initial) <= 5e-7) ++tally.constant_kept;
            else tally.differences.push_back(where + ": a constant came back otherwise");
            continue;
        }
        ++tally.quantitative;
        std::string w = track_word(want), h = track_word(have);
        tally.holds += static_cast<std::size_t>(std::count(w.begin(), w.end(), 'H'));
        if (have.form != checked::TrackForm::quantitative || w != h) {
            tally.differences.push_back(where + ": word " + w + " came back as " + h);
            continue;
        }
        ++tally.words_equal;
        double at_want = 0, at_have = 0, worst = 0;
        for (std::size_t k = 0; k + 1 < want.atoms.size(); ++k) {
            at_want += want.atoms[k].frames;
            at_have += have.atoms[k].frames;
            double off = std::abs(at_want - at_have);
            worst = std::max(worst, off);
            if (is_hold(want.atoms[k].kineteme) || is_hold(want.atoms[k + 1].kineteme)) {
                ++tally.hold_borders;
                tally.hold_borders_moved += off > 0;
            }
        }
        tally.worst = std::max(tally.worst, worst);
        if (worst <= 1) ++tally.borders_within;
        else tally.differences.push_back(where + ": a border moved by " + std::to_string(worst) + " frames");
    }
}

void expect_fixpoint(const FixpointTally& t, const std::string& what) {
    std::cout << what << ": " << t.quantitative << " quantitative tracks with " << t.holds << " holds, " << t.words_equal
              << " words equal, " << t.borders_within << " with every border within 1 frame (worst " << t.worst
              << "); hold borders moved: " << t.hold_borders_moved << " of " << t.hold_borders << "; " << t.constant_kept
              << " of " << t.constant << " constant tracks constant\n";
    std::string differences;
    for (const std::string& d : t.differences) differences += "  " + d + "\n";
    EXPECT_EQ(t.words_equal, t.quantitative) << what << "\n" << differences;
    EXPECT_EQ(t.borders_within, t.quantitative) << what << "\n" << differences;
    EXPECT_EQ(t.constant_kept, t.constant) << what << "\n" << differences;
    EXPECT_GT(t.holds, 500u) << what;
}

void walks_fixpoint(const AnalyzeOptions& source, compiler::Method method, const std::string& what) {
    FixpointTally tally;
    for (const char* trial : corpus::walks()) {
        std::optional<runtime::Motion> m = corpus::load_cmu_trial(trial);
        ASSERT_TRUE(m) << trial;
        fixpoint(*m, source, method, trial, tally);
    }
    expect_fixpoint(tally, what + ", " + std::string(compiler::method_name(method)));
}

AnalyzeOptions analyze_with_holds() {
    AnalyzeOptions o;
    o.holds.speed = default_hold_speed;
    return o;
}

AnalyzeOptions roundtrip_with_holds(double speed) {
    AnalyzeOptions o = analyzer::paper_segmentation();
    o.holds.speed = speed;
    return o;
}

TEST(FixpointHolds, CorpusWalksSmooth) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(analyze_with_holds(), compiler::Method::smooth, "20 CMU walks, hal analyze's analysis");
}

TEST(FixpointHolds, CorpusWalksPaper) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(analyze_with_holds(), compiler::Method::paper, "20 CMU walks, hal analyze's analysis");
}

// hal roundtrip's analysis with holds below 5 deg/s: more holds, and more
// short atoms between them
TEST(FixpointHolds, CorpusWalksRoundtripAnalysisSmooth) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(roundtrip_with_holds(5), compiler::Method::smooth, "20 CMU walks, hal roundtrip's analysis, holds < 5 deg/s");
}

TEST(FixpointHolds, CorpusWalksRoundtripAnalysisPaper) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(roundtrip_with_holds(5), compiler::Method::paper, "20 CMU walks, hal roundtrip's analysis, holds < 5 deg/s");
}

}  // namespace
}  // namespace hal::analyzer
