// The colours of the kinetemes, one palette for every figure that shows
// atoms (atom_bars.hpp, track_plot.hpp, the CVI graph's four states) and for
// anything else that draws them (hal view's page takes the same hex values):
//   B blue, G bluish green, R vermillion, Y yellow — Okabe and Ito's
//   (plot/palette.hpp), told apart with the common colour-vision
//   deficiencies — and H, a hold, a neutral mid grey (darker than the CVI
//   graph's light grey "no state").
// Text written on a kineteme's colour is white on B, G and R, black on Y and H.
#pragma once

#include <array>
#include <cstddef>

#include "grammar/kineteme.hpp"
#include "plot/canvas.hpp"

namespace hal::figures {

// 0xRRGGBB, indexed by Kineteme (B, G, R, Y, H).
inline constexpr std::array<unsigned, 5> kineteme_hex = {0x0072B2, 0x009E73, 0xD55E00, 0xF0E442, 0x999999};

inline constexpr plot::Colour kineteme_colour(Kineteme k) { return plot::rgb(kineteme_hex[static_cast<std::size_t>(k)]); }

// The colour of text drawn on kineteme_colour(k).
inline constexpr plot::Colour kineteme_ink(Kineteme k) {
    return k == Kineteme::Y || k == Kineteme::H ? plot::black : plot::white;
}

}  // namespace hal::figures
