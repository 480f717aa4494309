// plot/axes.hpp: scales, nice ticks and tick labels, exact values.
#include <gtest/gtest.h>

#include <vector>

#include "plot/axes.hpp"

namespace hal::plot {
namespace {

using V = std::vector<double>;

TEST(Axes, LinearAndLogScalesMapEndsAndInteriorPoints) {
    Scale x{ScaleKind::linear, 0, 10, 100, 300};
    EXPECT_EQ(x(0), 100);
    EXPECT_EQ(x(10), 300);
    EXPECT_EQ(x(5), 200);
    Scale y{ScaleKind::linear, 0, 1, 400, 100};  // grows upward
    EXPECT_EQ(y(0.25), 325);
    EXPECT_EQ(y(1), 100);
    Scale log{ScaleKind::log10, 1, 100, 0, 200};
    EXPECT_EQ(log(1), 0);
    EXPECT_EQ(log(10), 100);
    EXPECT_EQ(log(100), 200);
}

TEST(Axes, NiceStepIsTheSmallestOneTwoFiveStepWithinTarget) {
    EXPECT_EQ(nice_step(10, 5), 2);
    EXPECT_EQ(nice_step(1, 5), 0.2);
    EXPECT_EQ(nice_step(0.7, 5), 0.2);
    EXPECT_EQ(nice_step(3, 5), 1);
    EXPECT_EQ(nice_step(7, 5), 2);
    EXPECT_EQ(nice_step(100, 10), 10);
    EXPECT_EQ(nice_step(11, 5), 5);
    EXPECT_EQ(nice_step(0.2, 4), 0.05);
}

TEST(Axes, LinearTicksAreExactDecimals) {
    Ticks t = linear_ticks(0, 1, 5);
    EXPECT_EQ(t.step, 0.2);
    EXPECT_EQ(t.major, (V{0, 0.2, 0.4, 0.6, 0.8, 1}));
    EXPECT_TRUE(t.minor.empty());
    EXPECT_EQ(linear_ticks(0.1, 0.3, 4).major, (V{0.1, 0.15, 0.2, 0.25, 0.3}));
    EXPECT_EQ(linear_ticks(-0.35, 0.72, 5).major, (V{0, 0.5}));
    EXPECT_EQ(linear_ticks(-30, 45, 5).major, (V{-20, 0, 20, 40}));
    EXPECT_EQ(linear_ticks(0, 1, 2).major, (V{0, 0.5, 1}));
    EXPECT_EQ(linear_ticks(3, 3).major, (V{3}));
}

TEST(Axes, LogTicksAreDecadesWithTwoAndFiveMinors) {
    Ticks t = log10_ticks(0.5, 2000);
    EXPECT_EQ(t.major, (V{1, 10, 100, 1000}));
    EXPECT_EQ(t.minor, (V{0.5, 2, 5, 20, 50, 200, 500, 2000}));
    EXPECT_EQ(t.step, 0);
    // fewer than two decades: the 2 and 5 marks become labelled ticks
    Ticks few = log10_ticks(2, 50);
    EXPECT_EQ(few.major, (V{2, 5, 10, 20, 50}));
    EXPECT_TRUE(few.minor.empty());
    EXPECT_EQ(log10_ticks(0.01, 1).major, (V{0.01, 0.1, 1}));
}

TEST(Axes, NiceDomainsWidenToTicks) {
    EXPECT_EQ(nice_linear_domain(0.3, 9.7), (std::pair{0.0, 10.0}));
    EXPECT_EQ(nice_linear_domain(-0.35, 0.72), (std::pair{-0.5, 1.0}));
    EXPECT_EQ(nice_linear_domain(3, 3), (std::pair{1.0, 5.0}));  // ±1.5, then step 1
    EXPECT_EQ(nice_linear_domain(0, 0), (std::pair{-1.0, 1.0}));
    EXPECT_EQ(nice_log10_domain(0.3, 70), (std::pair{0.2, 100.0}));
    EXPECT_EQ(nice_log10_domain(1, 1000), (std::pair{1.0, 1000.0}));
    EXPECT_EQ(nice_log10_domain(5, 5), (std::pair{2.0, 10.0}));
}

TEST(Axes, TickLabelsAreShort) {
    EXPECT_EQ(format_tick(0.6, 0.2), "0.6");
    EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
    EXPECT_EQ(format_tick(10, 5), "10");
    EXPECT_EQ(format_tick(1.5, 0.5), "1.5");
    EXPECT_EQ(format_tick(-0.0, 0.5), "0.0");
    EXPECT_EQ(format_tick(-0.0, 2), "0");
    EXPECT_EQ(format_tick(-1e-17, 0.1), "0.0");
    EXPECT_EQ(format_tick(-20, 20), "-20");
    EXPECT_EQ(format_tick(1234.5678, 0), "1234.57");
    EXPECT_EQ(format_log10_tick(0.01), "0.01");
    EXPECT_EQ(format_log10_tick(0.5), "0.5");
    EXPECT_EQ(format_log10_tick(0.002), "0.002");
    EXPECT_EQ(format_log10_tick(20), "20");
    EXPECT_EQ(format_log10_tick(1000), "1000");
    EXPECT_EQ(format_log10_tick(1e7), "1e+07");
    EXPECT_EQ(format_log10_tick(1e-4), "1e-04");
}

}  // namespace
}  // namespace hal::plot
