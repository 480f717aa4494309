// runtime/decimal_scan.hpp: where the fast path reads a number, it reads the
// same value and stops at the same byte as std::from_chars; elsewhere it
// reads nothing.
#include "runtime/decimal_scan.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace {

using hal::runtime::scan_plain_decimal;

// Whether the fast path agrees with from_chars on `text` (or declines it).
void expect_as_from_chars(const std::string& text, bool must_take = false) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    double fast = 0, slow = 0;
    const char* stop = scan_plain_decimal(begin, end, fast);
    if (must_take) {
        EXPECT_NE(stop, nullptr) << text;
    }
    if (!stop) return;
    auto r = std::from_chars(begin, end, slow);
    ASSERT_EQ(r.ec, std::errc()) << text;
    EXPECT_EQ(stop, r.ptr) << text;
    EXPECT_EQ(std::memcmp(&fast, &slow, sizeof fast), 0) << text << ": " << fast << " vs " << slow;  // -0 too
}

TEST(DecimalScan, ReadsThePlainFormsAsFromChars) {
    for (const char* text : {"0", "-0", "7", "-12.5", "0.00833333", "23.8367", "-51.8648", "1.5e3", "1.5E+3",
                             "2.5e-3", "5.", ".5", "-.5", "12345678901234e-5", "9007199254740992", "1e22",
                             "1e-22", "0.1 2", "3\n", "4\r\n", "-0.000000", "0x10", "1.5.2"})
        expect_as_from_chars(text, true);
}

TEST(DecimalScan, DeclinesWhatItDoesNotDecide) {
    double v = 0;
    for (const char* text : {"", "-", ".", "+1", "--1", "1e", "1e+", "1ex", "inf", "nan", "-inf",
                             "12345678901234567890", "3.88251e-19", "1e23", "1e-23", "18014398509481985"}) {
        const std::string s = text;
        EXPECT_EQ(scan_plain_decimal(s.data(), s.data() + s.size(), v), nullptr) << text;
    }
}

TEST(DecimalScan, AgreesWithFromCharsOnRandomNumbers) {
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<long long> mantissa(-99999999999LL, 99999999999LL);
    std::uniform_int_distribution<int> exponent(-30, 30), style(0, 3), point(0, 12);
    for (int i = 0; i < 300000; ++i) {
        long long m = mantissa(rng);
        std::string digits = std::to_string(std::llabs(m));
        std::size_t at = std::min<std::size_t>(digits.size(), static_cast<std::size_t>(point(rng)));
        std::string text = (m < 0 ? "-" : "") + digits.substr(0, at) + "." + digits.substr(at);
        if (style(rng) == 0) text += fmt::format("e{}", exponent(rng));
        else if (style(rng) == 1) text = fmt::format("{:.6g}", std::ldexp(static_cast<double>(m), exponent(rng)));
        expect_as_from_chars(text + " ");
    }
}

}  // namespace
