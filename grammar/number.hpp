// Numbers as the notation reads them: decimal text with an optional sign,
// exponent, or the words nan / inf / infinity (which the checker rejects).
#pragma once

#include <string_view>

namespace hal {

// Largest magnitude a value, displacement or duration may have.
inline constexpr double max_magnitude = 1e9;

enum class NumberStatus { ok, nan, infinite, out_of_range, underflow };

struct Number {
    double value = 0;
    NumberStatus status = NumberStatus::ok;
    bool has_sign = false;  // written with a leading '+' or '-'
};

// Contract: `text` is what the grammar's number rule matched.
Number read_number(std::string_view text);

}  // namespace hal
