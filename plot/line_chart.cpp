#include "plot/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/palette.hpp"

namespace hal::plot {
namespace {

constexpr double title_size = 12, legend_size = 9, legend_row = 14, legend_sample = 22;

bool drawable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// The data's extent on one axis, or nullopt when nothing is drawable.
std::optional<std::pair<double, double>> extent(const LineChart& chart, bool x_axis) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Series& s : chart.series)
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!drawable(s.x[i], chart.log_x) || !drawable(s.y[i], chart.log_y)) continue;
            double v = x_axis ? s.x[i] : s.y[i];
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
    if (!(lo <= hi)) return std::nullopt;
    return std::pair{lo, hi};
}

Scale scale_for(const LineChart& chart, bool x_axis, double from, double to) {
    const bool log = x_axis ? chart.log_x : chart.log_y;
    const auto& given = x_axis ? chart.x_range : chart.y_range;
    std::pair<double, double> d;
    if (given) d = *given;
    else if (auto e = extent(chart, x_axis)) d = log ? nice_log10_domain(e->first, e->second)
                                                     : nice_linear_domain(e->first, e->second);
    else d = log ? std::pair{1.0, 10.0} : std::pair{0.0, 1.0};
    return Scale{log ? ScaleKind::log10 : ScaleKind::linear, d.first, d.second, from, to};
}

}  // namespace

LineChartLayout line_chart_layout(Canvas& canvas, const LineChart& chart, const Rect& area) {
    double legend_width = 0;
    for (const Series& s : chart.series) legend_width = std::max(legend_width, canvas.text_width(s.name, legend_size));
    if (legend_width > 0) legend_width += legend_sample + 16;
    const double top = area.y + (chart.title.empty() ? 12 : 30);
    const double left = area.x + (chart.y_title.empty() ? 50 : 66);
    const double bottom = area.bottom() - (chart.x_title.empty() ? 28 : 44);
    const double right = area.right() - 12 - (legend_width > 0 ? legend_width + 10 : 0);
    LineChartLayout l;
    l.plot = {left, top, std::max(right - left, 1.0), std::max(bottom - top, 1.0)};
    l.x = scale_for(chart, true, l.plot.x, l.plot.right());
    l.y = scale_for(chart, false, l.plot.bottom(), l.plot.y);
    if (legend_width > 0)
        l.legend = {l.plot.right() + 10, l.plot.y, legend_width, 8 + legend_row * static_cast<double>(chart.series.size())};
    return l;
}

void draw_line_chart(Canvas& canvas, const LineChart& chart, const Rect& area) {
    const LineChartLayout l = line_chart_layout(canvas, chart, area);
    if (!chart.title.empty())
        canvas.text({l.plot.x + l.plot.width / 2, area.y + 8}, chart.title,
                    {title_size, black, HAlign::middle, VAlign::top, 0, true});
    draw_x_axis(canvas, l.plot, l.x, ticks_for(l.x, 6), {chart.x_title});
    draw_y_axis(canvas, l.plot, l.y, ticks_for(l.y, 5), {chart.y_title});
    canvas.stroke_rect(l.plot, rgb(0x333333), 0.8);

    canvas.push_clip(l.plot);
    for (std::size_t si = 0; si < chart.series.size(); ++si) {
        const Series& s = chart.series[si];
        const Colour c = series_colour(si);
        std::vector<Point> run, marks;
        for (std::size_t i = 0; i <= std::min(s.x.size(), s.y.size()); ++i) {
            const bool end = i == std::min(s.x.size(), s.y.size());
            if (!end && drawable(s.x[i], chart.log_x) && drawable(s.y[i], chart.log_y)) {
                Point p{l.x(s.x[i]), l.y(s.y[i])};
                run.push_back(p), marks.push_back(p);
                continue;
            }
            if (s.line) canvas.polyline(run, c, 1.5);
            run.clear();
        }
        if (s.markers) canvas.circles(marks, 2.5, c);
    }
    canvas.pop_clip();

    if (l.legend.width > 0) {
        canvas.fill_rect(l.legend, rgb(0xffffff, 0.9));
        canvas.stroke_rect(l.legend, rgb(0xaaaaaa), 0.5);
        for (std::size_t si = 0; si < chart.series.size(); ++si) {
            const Series& s = chart.series[si];
            const Colour c = series_colour(si);
            const double y = l.legend.y + 4 + legend_row * (static_cast<double>(si) + 0.5);
            const double x = l.legend.x + 6;
            if (s.line) canvas.polyline({{x, y}, {x + legend_sample, y}}, c, 1.5);
            if (s.markers) canvas.circles({{x + legend_sample / 2, y}}, 2.5, c);
            canvas.text({x + legend_sample + 4, y}, s.name, {legend_size, black, HAlign::start, VAlign::middle});
        }
    }
}

}  // namespace hal::plot
