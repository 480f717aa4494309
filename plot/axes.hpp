// Axes: scales (data → page), tick selection and tick labels — pure
// functions — and the drawing of an axis with its ticks, labels and title.
//
// Linear ticks use "nice" steps: 1, 2 or 5 × 10^k, the smallest such step
// giving at most `target` intervals over the range; the ticks are the
// step's multiples inside [lo, hi] (a tick within 1e-9 steps of an end
// counts as inside). Each tick is computed as i × m / 10^−k (or i × m × 10^k),
// so 0.3 is the double nearest 0.3, not 3 × 0.1.
//
// Log10 ticks: the major ticks are the decades 10^k inside [lo, hi], the
// minor ones 2 × 10^k and 5 × 10^k inside it. When the range holds fewer
// than two decades, the 2 and 5 marks are promoted to major (labelled) ticks,
// so an axis always has labels to read.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "plot/canvas.hpp"

namespace hal::plot {

enum class ScaleKind { linear, log10 };

// Maps the data interval [lo, hi] onto the page interval [from, to]
// (from > to for a y axis, which grows upward). Log10: by log10 of the value.
// Contract: lo < hi; log10: 0 < lo.
struct Scale {
    ScaleKind kind = ScaleKind::linear;
    double lo = 0, hi = 1;
    double from = 0, to = 1;

    double operator()(double value) const;
};

// The smallest of 1, 2, 5 × 10^k with span / step <= target intervals.
// Contract: span > 0, target >= 1.
double nice_step(double span, int target);

struct Ticks {
    std::vector<double> major, minor;
    double step = 0;  // linear: the step between majors; log10: 0
};

// Contract: lo <= hi, finite; target >= 1. lo == hi: the one tick lo.
Ticks linear_ticks(double lo, double hi, int target = 5);
// Contract: 0 < lo <= hi.
Ticks log10_ticks(double lo, double hi);

// [lo, hi] widened outward to multiples of nice_step(hi − lo, target).
// lo == hi widens by 1 each way (or by |lo| / 2 when lo != 0).
std::pair<double, double> nice_linear_domain(double lo, double hi, int target = 5);
// [lo, hi] widened outward to the nearest 1, 2 or 5 × 10^k marks.
// Contract: 0 < lo <= hi. lo == hi: the marks below and above.
std::pair<double, double> nice_log10_domain(double lo, double hi);

// A linear tick's label: as many decimals as the step needs (step 0.25:
// two; step 5: none), no trailing "-0". step 0: up to 6 significant digits.
std::string format_tick(double value, double step);
// A log axis label: plain decimal from 0.001 to 10^6 (0.01, 0.5, 20, 1000),
// otherwise "1e-05", "2e+07".
std::string format_log10_tick(double value);

struct AxisStyle {
    std::string title;
    double label_size = 9, title_size = 10;
    bool grid = true;  // light lines across the plot at the major ticks
};

// The horizontal axis below `plot` (scale from plot.x to plot.right()), and
// the vertical one left of it (scale from plot.bottom() to plot.y).
void draw_x_axis(Canvas& canvas, const Rect& plot, const Scale& scale, const Ticks& ticks, const AxisStyle& style);
void draw_y_axis(Canvas& canvas, const Rect& plot, const Scale& scale, const Ticks& ticks, const AxisStyle& style);

// Ticks for a scale: linear_ticks or log10_ticks of its domain.
Ticks ticks_for(const Scale& scale, int target = 5);

}  // namespace hal::plot
