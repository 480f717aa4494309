#include "runtime/value_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>

namespace hal::runtime {
namespace {

// The slow path: fmt's correctly rounded "{:.6f}", trimmed.
void append_formatted(std::string& out, double v) {
    char buffer[400];  // the longest "{:.6f}" of a double is 317 characters
    char* end = fmt::format_to(buffer, "{:.6f}", v);
    if (std::find(buffer, end, '.') != end) {
        while (end[-1] == '0') --end;
        if (end[-1] == '.') --end;
    }
    if (end - buffer == 2 && buffer[0] == '-' && buffer[1] == '0') {
        out += '0';
        return;
    }
    out.append(buffer, end);
}

// |v| in millionths, correctly rounded, from v's bits with exact integer
// arithmetic (v = m·2^e, so v·10^6 = m·10^6 / 2^-e, below 2^73 / 2^-e):
// false when this does not decide it (an exact tie, whose rounding is
// fmt's to choose, or |v| ≥ 2^52 or a result of 10^18 or more).
bool millionths(double v, std::uint64_t& result) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int biased = static_cast<int>((bits >> 52) & 0x7FF);
    if (biased == 0x7FF) return false;  // inf, nan
    if (biased == 0) {                  // zero or subnormal: rounds to 0
        result = 0;
        return true;
    }
    const std::uint64_t mantissa = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
    const int shift = 1075 - biased;  // v = mantissa / 2^shift
    if (shift <= 0) return false;
    if (shift >= 127) {  // |v| < 2^-74: rounds to 0
        result = 0;
        return true;
    }
    __extension__ typedef unsigned __int128 u128;  // GCC and Clang
    const u128 n = static_cast<u128>(mantissa) * 1000000u;
    const u128 q = n >> shift;
    const u128 r = n - (q << shift);
    const u128 half = u128{1} << (shift - 1);
    if (r == half) return false;
    const u128 rounded = q + (r > half ? 1 : 0);
    if (rounded >= u128{1000000000000000000ull}) return false;
    result = static_cast<std::uint64_t>(rounded);
    return true;
}

}  // namespace

void append_value(std::string& out, double v) {
    std::uint64_t m;
    if (!millionths(v, m)) {
        append_formatted(out, v);
        return;
    }
    if (m == 0) {  // "0.000000" and "-0.000000" both read "0"
        out += '0';
        return;
    }
    static constexpr char pairs[] =
        "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
        "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
        "8081828384858687888990919293949596979899";
    char buffer[32];
    char* p = buffer + sizeof buffer;
    auto fraction = static_cast<std::uint32_t>(m % 1000000);
    std::uint64_t whole = m / 1000000;
    if (fraction != 0) {
        int digits = 6;
        while (fraction % 10 == 0) fraction /= 10, --digits;  // trailing zeros dropped
        for (; digits >= 2; digits -= 2, fraction /= 100) {
            p -= 2;
            std::memcpy(p, pairs + 2 * (fraction % 100), 2);
        }
        if (digits == 1) *--p = static_cast<char>('0' + fraction);
        *--p = '.';
    }
    while (whole >= 100) {
        p -= 2;
        std::memcpy(p, pairs + 2 * (whole % 100), 2);
        whole /= 100;
    }
    if (whole >= 10) {
        p -= 2;
        std::memcpy(p, pairs + 2 * whole, 2);
    } else {
        *--p = static_cast<char>('0' + whole);
    }
    if (std::signbit(v)) *--p = '-';
    out.append(p, buffer + sizeof buffer);
}

}  // namespace hal::runtime
