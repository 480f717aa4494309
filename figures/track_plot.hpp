// Tracks over time, their atoms coloured by kineteme (hal plot): one panel
// per track, stacked, sharing one time axis (seconds, from 0 to the longest
// panel's end, drawn under the last panel). In a panel:
//   - a header: the track's name, its unit and what it is (atoms, a
//     constant, or not in the action);
//   - the curve area: the curve over time, drawn atom by atom in the atom's
//     kineteme colour (kineteme_colours.hpp) over a dark outline, on a light
//     tint of that colour across the atom's span; the raw curve, when given
//     (a capture's, before filtering), as a thin grey line beneath; a dashed
//     line at every border between atoms; a dot at every border (the start
//     and the end too) on the track's value there, labelled with it (the
//     label goes above a peak or a rise, below a valley or a fall; a label
//     that would overlap one already placed in the panel is left out);
//   - under it, the atom strip: each atom a cell of its kineteme colour from
//     its start to its end, its letter inside when it fits, a dark 1 pt line
//     at each border between atoms. A constant track, or a track the action
//     does not name, is a light grey strip saying so, its curve a grey line.
// A legend of the kinetemes (H only when some panel has a hold) and of the
// lines closes the figure. The y axis of each panel spans its curve, raw
// curve and border values, widened by a tenth on both sides to nice ticks.
// Curves with more samples than the page shows are thinned (plot/thin.hpp:
// at most 4 points per half point across, extremes kept).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grammar/checked.hpp"
#include "plot/axes.hpp"
#include "plot/canvas.hpp"

namespace hal::figures {

struct TrackPanel {
    std::string name;                      // "LeftKnee.Xrotation"
    checked::ChannelKind kind = checked::ChannelKind::rotation;  // degrees | the skeleton's units
    std::vector<double> curve;             // sample k at k / curve_rate seconds
    std::vector<double> raw;               // at the same instants; empty: none
    double curve_rate = 0;                 // > 0
    std::optional<checked::Track> track;   // quantitative or constant; nullopt: not in the action
    double track_rate = 0;                 // the rate the track's frames are counted at (> 0 with a track)
};

struct TrackPlot {
    std::string title;
    std::string curve_label = "curve";     // the legend's name of `curve`
    std::string raw_label = "raw curve";   // and of `raw`
    std::vector<TrackPanel> panels;
};

struct TrackPanelLayout {
    plot::Rect header, area, strip;  // the name line; the curve; the atoms
    plot::Scale value;               // value -> y in `area`
    std::vector<double> borders;     // seconds: 0, then the end of each atom (quantitative tracks)
    std::vector<double> values;      // the track's value at each border (initial + displacements)
};

struct TrackPlotLayout {
    double width = 0, height = 0;
    plot::Scale time;  // seconds -> x, the same for every panel
    std::vector<TrackPanelLayout> panels;
    plot::Rect legend;

    // Atom `atom`'s cell in panel `panel`'s strip (from its start to its end).
    plot::Rect atom_cell(std::size_t panel, std::size_t atom) const;
};

// Page sizes, in points, for `panels` panels: the default height (110 pt of
// curve each) and the least height (40 pt of curve each).
inline constexpr double track_plot_min_width = 400;
double track_plot_default_height(std::size_t panels);
double track_plot_min_height(std::size_t panels);

// Contract: at least one panel; width >= track_plot_min_width; height >=
// track_plot_min_height(panels); every panel's curve has a sample.
TrackPlotLayout track_plot_layout(const TrackPlot& plot, double width, double height);

// Draws on a canvas of layout.width × layout.height.
void draw_track_plot(plot::Canvas& canvas, const TrackPlot& plot, const TrackPlotLayout& layout);

}  // namespace hal::figures
