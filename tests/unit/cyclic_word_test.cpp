// analyzer/cyclic_word.hpp on words and curves with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "analyzer/cyclic_word.hpp"

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(CyclicWord, PeriodIsTheSmallestShift) {
    EXPECT_EQ(word_period("BGRYBGRYBG"), 4u);
    EXPECT_EQ(word_period("BGRYBGRY"), 4u);
    EXPECT_EQ(word_period("BGBGRY"), 6u);
    EXPECT_EQ(word_period("B"), 1u);
    EXPECT_EQ(word_period("BG"), 2u);
    EXPECT_EQ(word_period("BGB"), 2u);
}

TEST(CyclicWord, UnitIsTheFirstRotation) {
    EXPECT_EQ(cycle_unit("RYBGRYBG"), "BGRY");
    EXPECT_EQ(cycle_unit("YBGRYBGR"), "BGRY");
    EXPECT_EQ(cycle_unit("RYBGRYBG", 8), "BGRYBGRY");
    EXPECT_EQ(cycle_unit("GBGRYB"), "BGBGRY");
}

checked::Track track_of(std::string_view word, double frames_each) {
    checked::Track t;
    for (char c : word) {
        Kineteme k = *kineteme_from_char(c);
        t.atoms.push_back({k, frames_each, velocity_sign(k) * 1.0});
        t.word.push_back(k);
    }
    return t;
}

TEST(CyclicWord, RepetitionFindsOnePeriodPerCycle) {
    // 4 atoms of 30 frames at 120 fps: a 1 s cycle
    Repetition r = repetition(track_of("YBGRYBGRYBGRYB", 30), 120, 1.0);
    EXPECT_EQ(r.unit, "BGRY");
    EXPECT_DOUBLE_EQ(r.unit_seconds, 1.0);
    EXPECT_DOUBLE_EQ(r.periods, 3.0);  // 12 inner atoms
    EXPECT_TRUE(r.repeats);
    // the knee's two waves per cycle: the word's own period is half a cycle
    Repetition knee = repetition(track_of("YBGRYBGRYBGRYBGRYB", 15), 120, 1.0);
    EXPECT_EQ(knee.unit, "BGRYBGRY");
    EXPECT_TRUE(knee.repeats);
    // a stride of another shape breaks the period
    EXPECT_FALSE(repetition(track_of("YBGRYBGBGRYBGRYB", 30), 120, 1.0).repeats);
    // a cycle 40% off the word's period
    EXPECT_FALSE(repetition(track_of("YBGRYBGRYBGRYB", 30), 120, 1.4).repeats);
    // fewer than 1.5 periods
    EXPECT_FALSE(repetition(track_of("YBGRYB", 30), 120, 1.0).repeats);
}

TEST(CyclicWord, CycleOfASineIsItsPeriod) {
    std::vector<double> x(600);  // 5 s at 120 Hz
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 20 * std::sin(2 * pi * 0.9 * static_cast<double>(i) / 120) + 3;
    EXPECT_NEAR(cycle_seconds(x, 120), 1 / 0.9, 1.0 / 120);
    // a second harmonic does not move it
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 8 * std::sin(2 * pi * 1.8 * static_cast<double>(i) / 120 + 1);
    EXPECT_NEAR(cycle_seconds(x, 120), 1 / 0.9, 1.0 / 120);
    // too short: under three times the shortest lag
    EXPECT_EQ(cycle_seconds(std::span(x).first(200), 120), 0);
}

}  // namespace
}  // namespace hal::analyzer
