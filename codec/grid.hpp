// Quantization grids: a value is a whole number q of steps, and the value of
// q is computed so that a decimal step gives the double a reader of the
// decimal text would get.
//
// A step that is exactly units / 10^decimals (units a whole number, decimals
// 0..9; 0.001, 0.25, 2) gives value(q) = (q * units) / 10^decimals, one
// correctly rounded division: the double nearest to the decimal number, what
// parsing its shortest text gives back. Any other step (1/3) gives q * step.
// Encoder and decoder derive the grid from the step alone (grid_for_step), so
// they compute the same values bit for bit.
#pragma once

#include <cstdint>
#include <optional>

namespace hal::codec {

inline constexpr int max_decimals = 9;
inline constexpr std::int64_t max_steps = std::int64_t{1} << 53;  // |q| limit: integers exact in a double

struct Grid {
    double step = 1;
    int decimals = 0;         // -1: not a decimal step
    std::int64_t units = 1;   // step = units / 10^decimals (when decimals >= 0)

    double value(std::int64_t q) const;
    // The q with value(q) == v exactly (|q| <= 2^53), if any.
    std::optional<std::int64_t> exact(double v) const;
    // The nearest q (round half away from zero) to v / step, if |q| <= 2^53.
    std::optional<std::int64_t> nearest(double v) const;
};

// The grid of 10^-decimals (decimals 0..9).
Grid decimal_grid(int decimals);

// The grid of a positive finite step, decimal when it is one.
Grid grid_for_step(double step);

// 10^n for n in 0..9, exact.
double power_of_ten(int n);

}  // namespace hal::codec
