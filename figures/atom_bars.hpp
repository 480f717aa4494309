// The compact representation of an action's tracks as bars, like the
// paper's Figs. 9-10: one row per track (labelled joint.channel), and in it
// one bar per atom, from the atom's start to its end on a time axis in
// seconds (length = duration), coloured by its kineteme (kineteme_colours.hpp:
// B blue, G green, R red, Y yellow, H grey; H is in the legend when the
// action has a hold), its thickness
// proportional to |displacement|: the largest |displacement| of the figure's
// rotation tracks fills 85% of a row, and so for translation tracks
// separately (they are in other units); the legend states both scales. A bar
// is at least 0.75 pt thick, so that an atom of tiny displacement is still
// seen. A constant track is a thin grey line over the clip; a qualitative
// track (a word without durations) shows its word as text.
#pragma once

#include "grammar/checked.hpp"
#include "plot/axes.hpp"
#include "plot/canvas.hpp"

namespace hal::figures {

struct AtomBarsLayout {
    double width = 0, height = 0;
    plot::Rect plot, legend;
    plot::Scale time;       // seconds → x
    double row = 0;         // row height
    double rate = 0;
    double largest_rotation = 0, largest_translation = 0;  // |displacement|, 0: none

    // The bar of `atom`, in row `track` (a track of `kind`), starting at
    // frame `start` of the track.
    plot::Rect bar(std::size_t track, checked::ChannelKind kind, const checked::Atom& atom, double start) const;
};

// Contract: rate > 0.
AtomBarsLayout atom_bars_layout(const checked::Action& action, double rate);

// Draws on a canvas of layout.width × layout.height; `title` above.
void draw_atom_bars(plot::Canvas& canvas, const checked::Action& action, const std::string& title,
                    const AtomBarsLayout& layout);

}  // namespace hal::figures
