// How the writers print a channel value or offset: fixed point with at most
// 6 decimals, trailing zeros (and a trailing '.') dropped, "-0" as "0". A
// reader reads it back within half the 6th decimal.
#pragma once

#include <string>

namespace hal::runtime {

// Appends v's text: the correctly rounded 6-decimal value, as fmt's "{:.6f}"
// then trimmed (the same bytes: exact integer arithmetic where that decides
// the rounding, fmt itself for exact ties and very large values).
void append_value(std::string& out, double v);

}  // namespace hal::runtime
