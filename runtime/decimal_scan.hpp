// A fast path for the numbers capture files are made of: "-12.5", "0.00833",
// "7", "1.5e3". scan_plain_decimal reads [-]digits[.digits][(e|E)[+|-]digits]
// with at most 19 digits whose value m·10^k has m ≤ 2^53 and |k| ≤ 22; m and
// 10^|k| are then exact doubles, and one multiplication or division of
// them is the correctly rounded value (Clinger's fast path) — the value
// std::from_chars gives. Anything else (a '+', more digits, a larger
// exponent, an 'e' with no digits, inf, nan) returns nullptr: the caller
// then reads it with std::from_chars, so results and diagnostics are the same
// either way.
#pragma once

#include <cstdint>

namespace hal::runtime {

// Reads from p (before end); returns the end of the number, or nullptr when
// it is not in the fast path's form (nothing is read then).
inline const char* scan_plain_decimal(const char* p, const char* end, double& value) {
    static constexpr double powers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const bool negative = p < end && *p == '-';
    if (negative) ++p;
    std::uint64_t m = 0;
    int digits = 0, fraction = 0;
    while (p < end && static_cast<unsigned>(*p - '0') < 10) {
        m = m * 10 + static_cast<unsigned>(*p - '0');
        ++digits, ++p;
    }
    if (p < end && *p == '.') {
        ++p;
        while (p < end && static_cast<unsigned>(*p - '0') < 10) {
            m = m * 10 + static_cast<unsigned>(*p - '0');
            ++digits, ++fraction, ++p;
        }
    }
    if (digits == 0 || digits > 19) return nullptr;
    int exponent = -fraction;
    if (p < end && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        bool minus = q < end && *q == '-';
        if (q < end && (*q == '-' || *q == '+')) ++q;
        if (q == end || static_cast<unsigned>(*q - '0') >= 10) return nullptr;  // from_chars stops before the 'e'
        int e = 0;
        while (q < end && static_cast<unsigned>(*q - '0') < 10) {
            if (e > 1000) return nullptr;
            e = e * 10 + (*q - '0');
            ++q;
        }
        exponent += minus ? -e : e;
        p = q;
    }
    if (m > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22) return nullptr;
    double v = static_cast<double>(m);
    v = exponent < 0 ? v / powers[-exponent] : v * powers[exponent];
    value = negative ? -v : v;
    return p;
}

}  // namespace hal::runtime
