// A line chart: named series of (x, y) points, each drawn as a line through
// its points and/or a disc at each, in the palette's colours (palette.hpp,
// series i: colour i), with a legend right of the plot, a title above it,
// axis titles, and linear or log10 axes.
//
// Points whose x or y is not finite (or, on a log axis, not > 0) are not
// drawn, and the line breaks there. Each run of drawable points is one path;
// the markers of a series are one path. The axes span the data widened to
// nice ticks (axes.hpp), or `x_range` / `y_range` when given.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plot/axes.hpp"
#include "plot/canvas.hpp"

namespace hal::plot {

struct Series {
    std::string name;
    std::vector<double> x, y;  // equal lengths
    bool line = true, markers = true;
};

struct LineChart {
    std::string title, x_title, y_title;
    bool log_x = false, log_y = false;
    std::optional<std::pair<double, double>> x_range, y_range;
    std::vector<Series> series;
};

struct LineChartLayout {
    Rect plot;      // the data area
    Scale x, y;     // data → page
    Rect legend;    // the legend's box (empty width: no legend)
};

// Where the chart goes in `area` (text widths are measured on `canvas`).
LineChartLayout line_chart_layout(Canvas& canvas, const LineChart& chart, const Rect& area);

// Draws the chart into `area` of the canvas.
void draw_line_chart(Canvas& canvas, const LineChart& chart, const Rect& area);

}  // namespace hal::plot
