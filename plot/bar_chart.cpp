#include "plot/bar_chart.hpp"

#include <algorithm>
#include <cmath>

#include "plot/palette.hpp"

namespace hal::plot {
namespace {
constexpr double title_size = 12, label_size = 9, legend_size = 9, legend_row = 14, rotation = 40;
}

Rect BarChartLayout::bar_rect(std::size_t group, std::size_t category, std::size_t groups, double v) const {
    const double band_x = plot.x + band * static_cast<double>(category);
    const double inner = band * 0.8;
    const double x = band_x + (band - inner) / 2 + inner * static_cast<double>(group) / static_cast<double>(groups);
    const double y0 = value(base), y1 = value(v);
    return {x, std::min(y0, y1), bar, std::abs(y1 - y0)};
}

BarChartLayout bar_chart_layout(Canvas& canvas, const BarChart& chart, const Rect& area) {
    BarChartLayout l;
    double legend_width = 0;
    for (const std::string& g : chart.groups) legend_width = std::max(legend_width, canvas.text_width(g, legend_size));
    if (legend_width > 0) legend_width += 12 + 16;
    const double left = area.x + (chart.value_title.empty() ? 50 : 66);
    const double right = area.right() - 12 - (legend_width > 0 ? legend_width + 10 : 0);
    const double n = static_cast<double>(std::max<std::size_t>(chart.categories.size(), 1));
    l.band = std::max(right - left, 1.0) / n;
    double widest = 0;
    for (const std::string& c : chart.categories) widest = std::max(widest, canvas.text_width(c, label_size));
    l.rotated = widest > l.band * 0.95;
    const double label_height =
        l.rotated ? widest * std::sin(rotation * 3.14159265358979 / 180) + label_size : label_size + 2;
    const double top = area.y + (chart.title.empty() ? 12 : 30);
    const double bottom = area.bottom() - 10 - label_height;
    l.plot = {left, top, std::max(right - left, 1.0), std::max(bottom - top, 1.0)};

    std::pair<double, double> d;
    if (chart.value_range) {
        d = *chart.value_range;
    } else {
        double lo = 0, hi = 0;
        for (const auto& g : chart.values)
            for (double v : g)
                if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
        if (chart.reference) lo = std::min(lo, chart.reference->value), hi = std::max(hi, chart.reference->value);
        d = nice_linear_domain(lo, hi);
    }
    l.value = Scale{ScaleKind::linear, d.first, d.second, l.plot.bottom(), l.plot.y};
    l.base = std::clamp(0.0, d.first, d.second);
    const double groups = static_cast<double>(std::max<std::size_t>(chart.groups.size(), 1));
    l.bar = l.band * 0.8 / groups * 0.92;
    if (legend_width > 0)
        l.legend = {l.plot.right() + 10, l.plot.y, legend_width, 8 + legend_row * static_cast<double>(chart.groups.size())};
    return l;
}

void draw_bar_chart(Canvas& canvas, const BarChart& chart, const Rect& area) {
    const BarChartLayout l = bar_chart_layout(canvas, chart, area);
    if (!chart.title.empty())
        canvas.text({l.plot.x + l.plot.width / 2, area.y + 8}, chart.title,
                    {title_size, black, HAlign::middle, VAlign::top, 0, true});
    draw_y_axis(canvas, l.plot, l.value, ticks_for(l.value, 5), {chart.value_title});
    const std::size_t groups = chart.groups.size();
    for (std::size_t g = 0; g < std::min(groups, chart.values.size()); ++g)
        for (std::size_t c = 0; c < std::min(chart.categories.size(), chart.values[g].size()); ++c) {
            const double v = chart.values[g][c];
            if (!std::isfinite(v)) continue;
            const double clamped = std::clamp(v, l.value.lo, l.value.hi);
            canvas.fill_rect(l.bar_rect(g, c, groups, clamped), series_colour(g));
        }
    canvas.line({l.plot.x, l.value(l.base)}, {l.plot.right(), l.value(l.base)}, rgb(0x333333), 0.8);
    for (std::size_t c = 0; c < chart.categories.size(); ++c) {
        const double x = l.plot.x + l.band * (static_cast<double>(c) + 0.5);
        if (l.rotated)
            canvas.text({x, l.plot.bottom() + 6}, chart.categories[c],
                        {label_size, black, HAlign::end, VAlign::middle, rotation});
        else
            canvas.text({x, l.plot.bottom() + 5}, chart.categories[c], {label_size, black, HAlign::middle, VAlign::top});
    }
    if (chart.reference && chart.reference->value >= l.value.lo && chart.reference->value <= l.value.hi) {
        const double y = l.value(chart.reference->value);
        canvas.line({l.plot.x, y}, {l.plot.right(), y}, rgb(0x222222), 1, true);
        const double w = canvas.text_width(chart.reference->label, label_size);
        canvas.fill_rect({l.plot.right() - 4 - w, y - 3 - label_size, w + 4, label_size + 1}, rgb(0xffffff, 0.85));
        canvas.text({l.plot.right() - 2, y - 3}, chart.reference->label, {label_size, rgb(0x222222), HAlign::end});
    }
    if (l.legend.width > 0) {
        canvas.fill_rect(l.legend, rgb(0xffffff, 0.9));
        canvas.stroke_rect(l.legend, rgb(0xaaaaaa), 0.5);
        for (std::size_t g = 0; g < groups; ++g) {
            const double y = l.legend.y + 4 + legend_row * (static_cast<double>(g) + 0.5);
            canvas.fill_rect({l.legend.x + 6, y - 4.5, 12, 9}, series_colour(g));
            canvas.text({l.legend.x + 22, y}, chart.groups[g], {legend_size, black, HAlign::start, VAlign::middle});
        }
    }
}

}  // namespace hal::plot
