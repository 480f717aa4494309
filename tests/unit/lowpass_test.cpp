#include "analyzer/lowpass.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double rate = 120;
constexpr std::size_t n = 361;  // 3 s

// sin(π·m·i/(n−1)): zero at both ends, and an exact harmonic of the odd
// extension's period 2(n−1), at m·rate/(2(n−1)) Hz = m/6 Hz here.
double harmonic(int m, std::size_t i) { return std::sin(pi * m * static_cast<double>(i) / static_cast<double>(n - 1)); }
double hz(int m) { return m * rate / (2.0 * (n - 1)); }

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
}

TEST(Lowpass, StraightLinesPassUnchanged) {
    std::vector<double> line(n), constant(n, -7.25);
    for (std::size_t i = 0; i < n; ++i) line[i] = 3 - 0.125 * static_cast<double>(i);
    EXPECT_LT(max_difference(lowpass(line, rate), line), 1e-12);
    EXPECT_LT(max_difference(lowpass(constant, rate), constant), 1e-12);
}

// A line plus harmonics up to the cutoff (6 Hz: m = 36) comes back as it is,
// at the ends too; harmonics above cutoff·1.25 (m > 45) are removed.
TEST(Lowpass, KeepsWhatIsBelowTheCutoffAndRemovesWhatIsAbove) {
    ASSERT_DOUBLE_EQ(hz(36), 6);
    std::vector<double> kept(n), noisy(n);
    for (std::size_t i = 0; i < n; ++i) {
        kept[i] = 10 + 0.05 * static_cast<double>(i) + 20 * harmonic(7, i) + 5 * harmonic(36, i);
        noisy[i] = kept[i] + 2 * harmonic(46, i) + 1 * harmonic(160, i) + 0.5 * harmonic(359, i);
    }
    std::vector<double> out = lowpass(noisy, rate, {6, 0.25});
    EXPECT_LT(max_difference(out, kept), 1e-9);
    EXPECT_EQ(out.size(), n);
}

// In the roll-off the gain is a raised cosine: one half at its middle.
TEST(Lowpass, RaisedCosineRolloff) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = harmonic(40, i);  // 6.667 Hz
    // cutoff 6 Hz, stop 7.333 Hz: 6.667 Hz is the middle
    std::vector<double> out = lowpass(x, rate, {6, 2.0 / 9});
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(out[i], 0.5 * x[i], 1e-9) << i;
}

// 503 samples: 2·502 has the factor 251, so the curve is continued to 505
// samples (2·504 = 2^4·3^2·7) by point reflection. Lines still pass exactly;
// a slow sine keeps its shape, fast ones go.
TEST(Lowpass, LengthsWithLargePrimeFactorsAreContinued) {
    const std::size_t m = 503;
    std::vector<double> line(m), slow(m), noisy(m);
    for (std::size_t i = 0; i < m; ++i) {
        double t = static_cast<double>(i) / rate;
        line[i] = -4 + 0.75 * static_cast<double>(i);
        slow[i] = 30 * std::sin(2 * pi * 1.1 * t + 0.4) + 2 * t;
        noisy[i] = slow[i] + 1.5 * std::sin(2 * pi * 17 * t) + 0.8 * std::sin(2 * pi * 43 * t + 1);
    }
    EXPECT_LT(max_difference(lowpass(line, rate), line), 1e-10);
    std::vector<double> out = lowpass(noisy, rate, {6, 0.25});
    ASSERT_EQ(out.size(), m);
    // the first sample is kept (the line starts there), and the step its
    // noise makes fades away from the ends: in the middle third what remains
    // is below 1% of the noise's amplitude
    double worst = 0;
    for (std::size_t i = m / 3; i < 2 * m / 3; ++i) worst = std::max(worst, std::abs(out[i] - slow[i]));
    EXPECT_LT(worst, 0.023);
    EXPECT_EQ(out.front(), noisy.front());
}

TEST(Lowpass, ShortCurvesAreLeftAlone) {
    std::vector<double> two = {1, 5};
    EXPECT_EQ(lowpass(two, rate), two);
    EXPECT_TRUE(lowpass(std::vector<double>{}, rate).empty());
}

}  // namespace
}  // namespace hal::analyzer
