// The colours of series and groups: Okabe and Ito's palette, told apart by
// readers with the common colour-vision deficiencies (and in grey scale by
// lightness, mostly). Order: blue, vermillion, bluish green, orange, reddish
// purple, sky blue, yellow, black; series i takes colour i mod 8.
#pragma once

#include <array>
#include <cstddef>

#include "plot/canvas.hpp"

namespace hal::plot {

inline constexpr std::array<Colour, 8> okabe_ito = {rgb(0x0072B2), rgb(0xD55E00), rgb(0x009E73), rgb(0xE69F00),
                                                    rgb(0xCC79A7), rgb(0x56B4E9), rgb(0xF0E442), rgb(0x000000)};

inline constexpr Colour series_colour(std::size_t i) { return okabe_ito[i % okabe_ito.size()]; }

}  // namespace hal::plot
