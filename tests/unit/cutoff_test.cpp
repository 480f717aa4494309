// Per-DOF cutoffs (analyzer/cutoff.hpp) and the residuals they are chosen
// from (analyzer/lowpass.hpp, lowpass_residuals), on curves whose content is
// known.
#include "analyzer/cutoff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "analyzer/lowpass.hpp"

namespace hal::analyzer {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rate = 120;

// n samples of f(t) plus white noise of RMS sigma (fixed seed)
template <class F>
std::vector<double> sampled(std::size_t n, F f, double sigma) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0, sigma);
    std::vector<double> x;
    for (std::size_t k = 0; k < n; ++k) x.push_back(f(static_cast<double>(k) / rate) + (sigma > 0 ? noise(rng) : 0));
    return x;
}

// On a length the transform takes as it is (2(n-1) = 480 = 2^5·3·5), the
// residual from the spectrum is the RMS of curve - lowpass(curve), exactly.
TEST(LowpassResiduals, AreTheRmsOfWhatTheFilterRemoves) {
    std::vector<double> x = sampled(241, [](double t) { return 10 * std::sin(2 * pi * 1.3 * t) + 3 * t; }, 0.5);
    const std::vector<double> cutoffs{2, 4, 7.5, 20};
    std::vector<double> r = lowpass_residuals(x, rate, cutoffs, 0.25);
    ASSERT_EQ(r.size(), cutoffs.size());
    for (std::size_t c = 0; c < cutoffs.size(); ++c) {
        std::vector<double> y = lowpass(x, rate, {cutoffs[c], 0.25});
        double sum = 0;
        for (std::size_t k = 0; k < x.size(); ++k) sum += (x[k] - y[k]) * (x[k] - y[k]);
        EXPECT_NEAR(r[c], std::sqrt(sum / static_cast<double>(x.size())), 1e-12) << cutoffs[c] << " Hz";
    }
    EXPECT_EQ(lowpass_residuals(std::vector<double>{1, 2}, rate, cutoffs, 0.25), std::vector<double>(4, 0.0));
}

// A 1 Hz movement in noise: nothing above 4 Hz is movement, the least cutoff.
TEST(ChooseCutoff, SlowMovementInNoiseTakesTheLeast) {
    std::vector<double> x = sampled(600, [](double t) { return 20 * std::sin(2 * pi * t); }, 0.1);
    EXPECT_EQ(choose_cutoff(x, rate, 0.25, {true, 4, 12, 0.5}), 4);
}

// A 5.5 Hz component of 0.3 (RMS 0.21) over noise of RMS 0.02: every cutoff
// below 5.5 Hz removes part of it (the filter keeps all only up to its
// cutoff), so the residual stays above the noise until 5.5 Hz.
TEST(ChooseCutoff, FastComponentRaisesTheCutoffToIt) {
    std::vector<double> x =
        sampled(600, [](double t) { return 20 * std::sin(2 * pi * t) + 0.3 * std::sin(2 * pi * 5.5 * t); }, 0.02);
    EXPECT_EQ(choose_cutoff(x, rate, 0.25, {true, 4, 12, 0.5}), 5.5);
    EXPECT_EQ(choose_cutoff(x, rate, 0.25, {true, 4, 5, 0.5}), 5);  // clamped
}

// No noise to measure (a polynomial): the greatest cutoff allowed.
TEST(ChooseCutoff, NoNoiseTakesTheGreatest) {
    std::vector<double> x = sampled(600, [](double t) { return t * t * t - 2 * t; }, 0);
    EXPECT_EQ(choose_cutoff(x, rate, 0.25, {true, 4, 7, 0.5}), 7);
}

}  // namespace
}  // namespace hal::analyzer
