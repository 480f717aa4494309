// runtime/value_text.hpp: the writers' value text is fmt's correctly rounded
// "{:.6f}", trimmed, whichever path prints it (integer arithmetic, or fmt for
// exact ties and large values).
#include "runtime/value_text.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace {

// The definition: "{:.6f}", trailing zeros and '.' dropped, "-0" as "0".
std::string reference(double v) {
    std::string s = fmt::format("{:.6f}", v);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

std::string printed(double v) {
    std::string out;
    hal::runtime::append_value(out, v);
    return out;
}

TEST(ValueText, ExamplesAsTheWritersPrintThem) {
    EXPECT_EQ(printed(0), "0");
    EXPECT_EQ(printed(-0.0), "0");
    EXPECT_EQ(printed(-0.0000004), "0");
    EXPECT_EQ(printed(0.0000006), "0.000001");
    EXPECT_EQ(printed(-0.5), "-0.5");
    EXPECT_EQ(printed(12.25), "12.25");
    EXPECT_EQ(printed(-180), "-180");
    EXPECT_EQ(printed(2.91706e-15), "0");
    EXPECT_EQ(printed(0.1), "0.1");
    EXPECT_EQ(printed(1e300).size(), 301u);  // fmt's path: 1 and 300 digits
}

TEST(ValueText, SameBytesAsFmtOnRandomValuesOfEveryScale) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> mantissa(-1, 1);
    std::uniform_int_distribution<int> exponent(-30, 20);
    for (int i = 0; i < 200000; ++i) {
        double v = std::ldexp(mantissa(rng), exponent(rng));
        ASSERT_EQ(printed(v), reference(v)) << fmt::format("{:.17g}", v);
    }
}

TEST(ValueText, SameBytesAsFmtOnValuesWrittenWithFewDigits) {
    // values read from files: 6 significant digits, near the 6th decimal's ties
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> digits(-999999, 999999);
    std::uniform_int_distribution<int> scale(-12, 6);
    for (int i = 0; i < 200000; ++i) {
        double v = std::stod(fmt::format("{}e{}", digits(rng), scale(rng)));
        ASSERT_EQ(printed(v), reference(v)) << fmt::format("{:.17g}", v);
    }
}

TEST(ValueText, ExactTiesAndLimitsAsFmt) {
    // k / 2^7 has 7 decimals ending in 5: an exact tie at the 6th
    for (int k = -1000; k <= 1000; ++k) {
        double v = k / 128.0;
        ASSERT_EQ(printed(v), reference(v)) << v;
        v = k / 128.0 + 1024;
        ASSERT_EQ(printed(v), reference(v)) << v;
    }
    for (double v : {0.0000005, -0.0000005, 0.0000015, 0.0000025, 4503599627370495.5, 9007199254740992.0,
                     1e12, -1e12 + 0.1, 999999999999.9999995, 1e18, -1e18, 1.5e19,
                     std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                     -std::numeric_limits<double>::min()})
        EXPECT_EQ(printed(v), reference(v)) << fmt::format("{:.17g}", v);
}

}  // namespace
