// A grouped bar chart: one band per category along the horizontal axis,
// one bar per group inside each band (group i in palette colour i,
// palette.hpp), a legend of the groups right of the plot, a vertical value
// axis with its title, a title above, and an optional horizontal reference
// line with a label (e.g. "paper: 0.82").
//
// Bars rise from 0 (or from the value range's low end when 0 is outside
// it); a NaN value draws no bar. Category labels are horizontal when each
// fits its band, otherwise turned 40° (anchored at their end under the
// band's centre). The value axis spans [min(0, values, reference),
// max(0, values, reference)] widened to nice ticks, or `value_range`.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plot/axes.hpp"
#include "plot/canvas.hpp"

namespace hal::plot {

struct ReferenceLine {
    double value = 0;
    std::string label;
};

struct BarChart {
    std::string title, value_title;
    std::vector<std::string> categories;
    std::vector<std::string> groups;
    std::vector<std::vector<double>> values;  // values[group][category]
    std::optional<std::pair<double, double>> value_range;
    std::optional<ReferenceLine> reference;
};

struct BarChartLayout {
    Rect plot;
    Scale value;           // value → page y
    double band = 0;       // width of a category's band
    double bar = 0;        // width of one bar
    bool rotated = false;  // category labels turned
    Rect legend;
    double base = 0;       // the value bars rise from

    // The rectangle of bar (group, category) for `value`.
    Rect bar_rect(std::size_t group, std::size_t category, std::size_t groups, double value) const;
};

BarChartLayout bar_chart_layout(Canvas& canvas, const BarChart& chart, const Rect& area);
void draw_bar_chart(Canvas& canvas, const BarChart& chart, const Rect& area);

}  // namespace hal::plot
