// Segments -> tracks (analyzer/track_builder.hpp): durations, words, the
// initial value and displacements rounded so that they add up exactly, and
// constant tracks at the rounded mean.
#include "analyzer/track_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "analyzer/lowpass.hpp"
#include "analyzer/segments.hpp"

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;

Dof hip() { return Dof{"LeftHip", runtime::ChannelType::Xrotation, "Xrotation", checked::ChannelKind::rotation, 7}; }
Dof root_y() { return Dof{"Hips", runtime::ChannelType::Yposition, "Yposition", checked::ChannelKind::translation, 1}; }

// A value in whole units of the last kept decimal place.
long long units(double value, int decimals) { return std::llround(value * std::pow(10.0, decimals)); }

TEST(TrackBuilder, ValueStep) {
    EXPECT_EQ(value_step(0), 1);
    EXPECT_DOUBLE_EQ(value_step(1), 0.1);
    EXPECT_DOUBLE_EQ(value_step(3), 0.001);
    EXPECT_DOUBLE_EQ(value_step(6), 1e-6);
}

// Rounding moves each end by at most half a step, so any displacement of at
// least one step keeps a rounded displacement of at least one step with its
// sign; the analyzer asks 1.5 steps (track_builder.cpp).
TEST(TrackBuilder, MinSegmentDisplacementKeepsARoundedDisplacementWithItsSign) {
    for (int decimals : {0, 1, 3, 6}) {
        double need = min_segment_displacement(decimals);
        EXPECT_DOUBLE_EQ(need, 1.5 * value_step(decimals)) << decimals;
        EXPECT_GE(need, value_step(decimals)) << decimals;
        std::mt19937 rng(1000 + decimals);
        std::uniform_real_distribution<double> start(-200, 200), extra(0, 3);
        for (int i = 0; i < 20000; ++i) {
            double a = start(rng);
            double moved = need * (1 + (i % 2 ? 0 : extra(rng)));  // exactly `need` half the time
            EXPECT_GE(units(a + moved, decimals) - units(a, decimals), 1) << decimals << " " << a;
            EXPECT_LE(units(a - moved, decimals) - units(a, decimals), -1) << decimals << " " << a;
        }
    }
}

// A hand-computed track with one decimal: values 0.04 1.26 2.0 1.449 0.3 are
// 0, 13, 20, 14, 3 tenths.
TEST(TrackBuilder, QuantitativeTrackByHand) {
    const std::vector<double> filtered = {0.04, 1.26, 2.0, 1.449, 0.3};
    const std::vector<Segment> segments = {{Kineteme::G, 0, 2}, {Kineteme::R, 2, 4}};
    checked::Track t = quantitative_track(hip(), filtered, segments, 1);
    EXPECT_EQ(t.joint, "LeftHip");
    EXPECT_EQ(t.channel, "Xrotation");
    EXPECT_EQ(t.kind, checked::ChannelKind::rotation);
    EXPECT_EQ(t.form, checked::TrackForm::quantitative);
    EXPECT_EQ(t.initial, 0.0);
    ASSERT_EQ(t.atoms.size(), 2u);
    EXPECT_EQ(t.atoms[0].kineteme, Kineteme::G);
    EXPECT_EQ(t.atoms[0].frames, 2);
    EXPECT_DOUBLE_EQ(t.atoms[0].displacement, 2.0);
    EXPECT_EQ(t.atoms[1].kineteme, Kineteme::R);
    EXPECT_EQ(t.atoms[1].frames, 2);
    EXPECT_DOUBLE_EQ(t.atoms[1].displacement, -1.7);
    EXPECT_EQ(t.word, (std::vector<Kineteme>{Kineteme::G, Kineteme::R}));
    EXPECT_EQ(t.total_frames(), 4);

    // no decimals: 0, 1, 2, 1, 0
    checked::Track whole = quantitative_track(root_y(), filtered, segments, 0);
    EXPECT_EQ(whole.kind, checked::ChannelKind::translation);
    EXPECT_EQ(whole.channel, "Yposition");
    EXPECT_EQ(whole.initial, 0.0);
    EXPECT_EQ(whole.atoms[0].displacement, 2.0);
    EXPECT_EQ(whole.atoms[1].displacement, -2.0);
}

// On segment()'s output for random filtered curves (min_displacement as the
// contract asks): one atom per segment with its kineteme and length, the
// initial value filtered[0] rounded, each displacement the difference of the
// rounded border values, nonzero with the kineteme's sign, and all of them
// adding up exactly to the rounded end value.
TEST(TrackBuilder, DisplacementsAddUpExactly) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> unit(0, 1);
    std::normal_distribution<double> gauss(0, 1);
    int tracks = 0;
    for (int decimals : {0, 3, 6}) {
        const double step = value_step(decimals);
        for (int trial = 0; trial < 150; ++trial) {
            const double rate = 120;
            const std::size_t n = 60 + rng() % 500;
            double offset = 400 * (unit(rng) - 0.5), amplitude = 1 + 60 * unit(rng);
            double f1 = 0.2 + 2 * unit(rng), f2 = 0.5 + 3 * unit(rng), p1 = 2 * pi * unit(rng), p2 = 2 * pi * unit(rng);
            std::vector<double> raw(n);
            for (std::size_t k = 0; k < n; ++k) {
                double t = static_cast<double>(k) / rate;
                raw[k] = offset + amplitude * (std::sin(2 * pi * f1 * t + p1) + 0.4 * std::sin(2 * pi * f2 * t + p2)) +
                         0.05 * gauss(rng);
            }
            std::vector<double> filtered = lowpass(raw, rate);
            SegmentOptions o;
            o.min_displacement = min_segment_displacement(decimals);
            std::vector<Segment> segments = segment(filtered, rate, o);
            if (segments.empty()) continue;
            ++tracks;
            checked::Track t = quantitative_track(hip(), filtered, segments, decimals);
            const std::string what = std::to_string(decimals) + " decimals, trial " + std::to_string(trial);
            ASSERT_EQ(t.atoms.size(), segments.size()) << what;
            ASSERT_EQ(t.word.size(), segments.size()) << what;
            EXPECT_EQ(t.form, checked::TrackForm::quantitative);
            EXPECT_EQ(t.total_frames(), static_cast<double>(n - 1)) << what;
            EXPECT_EQ(units(t.initial, decimals), units(filtered[0], decimals)) << what;
            EXPECT_LE(std::abs(t.initial - filtered[0]), step / 2 * (1 + 1e-9) + 1e-12) << what;
            long long sum = units(t.initial, decimals);
            for (std::size_t i = 0; i < segments.size(); ++i) {
                const checked::Atom& a = t.atoms[i];
                EXPECT_EQ(a.kineteme, segments[i].kineteme) << what << " atom " << i;
                EXPECT_EQ(t.word[i], segments[i].kineteme) << what << " atom " << i;
                EXPECT_EQ(a.frames, static_cast<double>(segments[i].end - segments[i].begin)) << what << " atom " << i;
                long long moved = units(a.displacement, decimals);
                EXPECT_EQ(moved, units(filtered[segments[i].end], decimals) - units(filtered[segments[i].begin], decimals))
                    << what << " atom " << i;
                EXPECT_GE(moved * velocity_sign(a.kineteme), 1) << what << " atom " << i;
                EXPECT_GT(a.displacement * velocity_sign(a.kineteme), 0) << what << " atom " << i;
                // the value is on the grid: nothing but rounding error off it
                EXPECT_NEAR(a.displacement, static_cast<double>(moved) * step, 1e-9 * std::max(1.0, std::abs(a.displacement)))
                    << what << " atom " << i;
                sum += moved;
            }
            EXPECT_EQ(sum, units(filtered[n - 1], decimals)) << what;
            if (HasFailure()) return;
        }
    }
    EXPECT_GT(tracks, 400);
}

TEST(TrackBuilder, ConstantTrackIsTheRoundedMean) {
    checked::Track t = constant_track(hip(), std::vector<double>{1.0, 2.0, 4.0}, 3);  // mean 7/3
    EXPECT_EQ(t.form, checked::TrackForm::constant);
    EXPECT_EQ(t.joint, "LeftHip");
    EXPECT_EQ(t.channel, "Xrotation");
    EXPECT_EQ(t.kind, checked::ChannelKind::rotation);
    EXPECT_TRUE(t.atoms.empty());
    EXPECT_TRUE(t.word.empty());
    EXPECT_DOUBLE_EQ(t.initial, 2.333);
    EXPECT_EQ(constant_track(hip(), std::vector<double>{1.0, 2.0, 4.0}, 0).initial, 2.0);
    // mean 11.7375
    const std::vector<double> v = {10.5, 11.25, 12.0, 13.2};
    EXPECT_DOUBLE_EQ(constant_track(root_y(), v, 2).initial, 11.74);
    EXPECT_DOUBLE_EQ(constant_track(root_y(), v, 1).initial, 11.7);
    EXPECT_EQ(constant_track(root_y(), v, 0).initial, 12.0);
    EXPECT_EQ(constant_track(root_y(), v, 0).kind, checked::ChannelKind::translation);
    // negative, and the mean of a noisy plateau
    EXPECT_DOUBLE_EQ(constant_track(hip(), std::vector<double>{-3.1, -3.3, -3.2}, 1).initial, -3.2);
    std::mt19937 rng(5);
    std::normal_distribution<double> gauss(-41.7, 0.1);
    std::vector<double> plateau(500);
    for (double& x : plateau) x = gauss(rng);
    double mean = 0;
    for (double x : plateau) mean += x;
    mean /= static_cast<double>(plateau.size());
    for (int decimals : {0, 3, 6}) {
        double got = constant_track(hip(), plateau, decimals).initial;
        EXPECT_EQ(units(got, decimals), units(mean, decimals)) << decimals;
        EXPECT_LE(std::abs(got - mean), value_step(decimals) / 2 + 1e-9) << decimals;
    }
}

}  // namespace
}  // namespace hal::analyzer
