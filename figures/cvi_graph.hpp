// The compactness/view-invariance (CVI) graph of one joint seen by a camera
// ring, as the paper's Fig. 4 draws it:
//   - the state matrix: time across (seconds, frame k spanning
//     [k/rate, (k+1)/rate]), one row per viewpoint (labelled by the camera's
//     angle on the ring), each frame coloured by that view's state; a run of
//     equal states in a row is one rectangle;
//   - above it, on the same time axis, the view-invariance curve (0..1; the
//     fraction of views in the most frequent state at each frame, a point at
//     each frame's centre, broken where no view has a state) and its mean as
//     a dashed line;
//   - right of it, compactness per view: one horizontal bar per row, its
//     number of segments written at its end, and their mean;
//   - a title naming the clip, the joint, the representation and the state
//     system, and a legend of the state colours.
// Colours (state_colour): four-state B blue, G green, R red (vermillion),
// Y yellow (Okabe–Ito's blue, bluish green, vermillion, yellow); two-state
// rising (+velocity) blue, falling (−velocity) vermillion; "no state"
// (degenerate frame, or a view without segments) a neutral light grey.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "measures/view_invariance.hpp"
#include "plot/axes.hpp"
#include "plot/canvas.hpp"

namespace hal::figures {

plot::Colour state_colour(measures::StateSystem system, std::int8_t state);
inline constexpr plot::Colour no_state_colour = plot::rgb(0xC8C8C8);

struct CviGraph {
    const measures::Cvi* cvi = nullptr;
    double rate = 0;                          // frames per second; > 0
    std::vector<double> view_angles_degrees;  // one per view (row labels); empty: "view i"
    std::string clip, joint, representation;  // for the title
};

// Where everything goes; the page is width × height points.
struct CviLayout {
    double width = 0, height = 0;
    plot::Rect invariance, matrix, compactness, legend;
    plot::Scale time, measure, segments;  // time → x; invariance → y (invariance panel); segments → x (compactness)
    double row = 0;                       // row height
    std::size_t frames = 0;
    double rate = 0;

    // The cell of (view, frame) in the state matrix.
    plot::Rect cell(std::size_t view, std::size_t frame) const;
};

// Contract: cvi.views >= 1, rate > 0.
CviLayout cvi_layout(const measures::Cvi& cvi, double rate);

// Draws the graph on a canvas of layout.width × layout.height.
void draw_cvi_graph(plot::Canvas& canvas, const CviGraph& graph, const CviLayout& layout);

}  // namespace hal::figures
