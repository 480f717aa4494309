// Words of cyclic motions: how a track's word repeats, and the gait cycle
// of a walk.
//
//   - A word's period is the smallest p with w[i] == w[i + p] wherever both
//     exist: "BGRYBGRYBG" has period 4. Its unit is one period, written from
//     the rotation that is first in B < G < R < Y order, so that the same
//     cycle entered at a different phase reads the same ("RYBG" and "BGRY"
//     are both "BGRY").
//   - The gait cycle of a curve is the lag, between 0.6 s and 2.5 s, of the
//     first peak of its autocorrelation (mean removed) that reaches 70% of
//     the highest peak (later strong peaks are multiples of the cycle): hip
//     flexion repeats once per stride. Lags leave at least 0.6 s of overlap.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "grammar/checked.hpp"

namespace hal::analyzer {

std::size_t word_period(std::string_view word);

// The first `period` letters of `word` in their canonical rotation
// (`period` = word_period(word) when 0).
std::string cycle_unit(std::string_view word, std::size_t period = 0);

// How a track's word repeats with a known cycle (seconds). The end atoms are
// left out (they are partial). The period is the smallest multiple of the
// word's own period that lasts closest to the cycle; `repeats` when it lasts
// within 25% of the cycle and the word holds at least 1.5 periods.
struct Repetition {
    std::string unit;           // one cycle's word, canonical rotation
    double unit_seconds = 0;    // the mean duration of `unit.size()` atoms
    double periods = 0;         // how many units the inner word holds
    bool repeats = false;
};
Repetition repetition(const checked::Track& track, double rate, double cycle_seconds);

// The word of a track's atoms, as letters ("BGRY").
std::string word_of(const checked::Track& track);

// The cycle of `curve` sampled at `rate`, in seconds; 0 when the curve is
// shorter than three times the shortest lag or has no peak in the range.
double cycle_seconds(std::span<const double> curve, double rate, double shortest = 0.6, double longest = 2.5);

}  // namespace hal::analyzer
