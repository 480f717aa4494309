#include "figures/cvi_graph.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/kineteme_colours.hpp"
#include "plot/palette.hpp"

namespace hal::figures {

using plot::Colour;
using plot::HAlign;
using plot::Point;
using plot::Rect;
using plot::rgb;
using plot::TextStyle;
using plot::VAlign;

Colour state_colour(measures::StateSystem system, std::int8_t state) {
    if (system == measures::StateSystem::four) {
        // B blue, G green, R red, Y yellow: the kinetemes' palette (kineteme_colours.hpp)
        if (state >= 0 && state <= 3) return kineteme_colour(static_cast<Kineteme>(state));
        return no_state_colour;
    }
    switch (state) {
    case 0: return rgb(0x0072B2);  // rising
    case 1: return rgb(0xD55E00);  // falling
    default: return no_state_colour;
    }
}

Rect CviLayout::cell(std::size_t view, std::size_t frame) const {
    const double x0 = time(static_cast<double>(frame) / rate), x1 = time(static_cast<double>(frame + 1) / rate);
    return {x0, matrix.y + row * static_cast<double>(view), x1 - x0, row};
}

CviLayout cvi_layout(const measures::Cvi& cvi, double rate) {
    CviLayout l;
    l.frames = cvi.frames;
    l.rate = rate;
    const double views = static_cast<double>(std::max<std::size_t>(cvi.views, 1));
    l.row = std::clamp(320.0 / views, 10.0, 28.0);
    l.width = 960;
    const double left = 70, right_panel = 150, gap = 24;
    const double matrix_width = l.width - left - gap - right_panel - 20;
    l.invariance = {left, 40, matrix_width, 100};
    l.matrix = {left, l.invariance.bottom() + 16, matrix_width, l.row * views};
    l.compactness = {l.matrix.right() + gap, l.matrix.y, right_panel, l.matrix.height};
    l.legend = {left, l.matrix.bottom() + 48, l.width - left - 20, 34};
    l.height = l.legend.bottom() + 10;
    const double duration = static_cast<double>(std::max<std::size_t>(cvi.frames, 1)) / rate;
    l.time = {plot::ScaleKind::linear, 0, duration, l.matrix.x, l.matrix.right()};
    l.measure = {plot::ScaleKind::linear, 0, 1, l.invariance.bottom(), l.invariance.y};
    std::size_t most = 1;
    for (std::size_t c : cvi.compactness) most = std::max(most, c);
    auto [lo, hi] = plot::nice_linear_domain(0, static_cast<double>(most), 3);
    l.segments = {plot::ScaleKind::linear, lo, hi, l.compactness.x, l.compactness.right() - 24};
    return l;
}

void draw_cvi_graph(plot::Canvas& canvas, const CviGraph& graph, const CviLayout& l) {
    const measures::Cvi& cvi = *graph.cvi;
    const bool four = cvi.system == measures::StateSystem::four;
    canvas.fill_rect({0, 0, l.width, l.height}, plot::white);
    const Colour ink = rgb(0x333333);

    // title
    std::string title = fmt::format("{} — {}, {} representation, {}", graph.clip, graph.joint, graph.representation,
                                    four ? "4-state system (B G R Y)" : "2-state system (rising, falling)");
    canvas.text({l.width / 2, 12}, title, {12, plot::black, HAlign::middle, VAlign::top, 0, true});

    // view-invariance curve
    plot::Ticks inv_ticks = plot::linear_ticks(0, 1, 2);
    plot::draw_y_axis(canvas, l.invariance, l.measure, inv_ticks, {"view-invariance"});
    canvas.stroke_rect(l.invariance, ink, 0.8);
    std::vector<Point> run;
    for (std::size_t k = 0; k <= cvi.frames; ++k) {
        if (k < cvi.frames && std::isfinite(cvi.invariance[k])) {
            run.push_back({l.time((static_cast<double>(k) + 0.5) / l.rate), l.measure(cvi.invariance[k])});
            continue;
        }
        canvas.polyline(run, plot::black, 1);
        run.clear();
    }
    if (std::isfinite(cvi.mean_invariance)) {
        const double y = l.measure(cvi.mean_invariance);
        canvas.line({l.invariance.x, y}, {l.invariance.right(), y}, rgb(0xCC79A7), 1.2, true);
        canvas.text({l.invariance.right() + 4, y}, fmt::format("mean {:.3f}", cvi.mean_invariance),
                    {9, rgb(0x8B3A6B), HAlign::start, VAlign::middle});
    }

    // state matrix: runs of equal state, one rectangle each
    for (std::size_t v = 0; v < cvi.views; ++v) {
        std::size_t k = 0;
        while (k < cvi.frames) {
            std::size_t end = k + 1;
            while (end < cvi.frames && cvi.state(v, end) == cvi.state(v, k)) ++end;
            Rect first = l.cell(v, k), last = l.cell(v, end - 1);
            canvas.fill_rect({first.x, first.y, last.right() - first.x, first.height},
                             state_colour(cvi.system, cvi.state(v, k)));
            k = end;
        }
        std::string label = v < graph.view_angles_degrees.size() ? fmt::format("{:g}°", graph.view_angles_degrees[v])
                                                                 : fmt::format("view {}", v);
        canvas.text({l.matrix.x - 6, l.matrix.y + l.row * (static_cast<double>(v) + 0.5)}, label,
                    {std::min(9.0, l.row * 0.8), ink, HAlign::end, VAlign::middle});
    }
    canvas.stroke_rect(l.matrix, ink, 0.8);
    canvas.text({12, l.matrix.y + l.matrix.height / 2}, "viewpoint (camera angle)",
                {10, plot::black, HAlign::middle, VAlign::top, 90});
    plot::draw_x_axis(canvas, l.matrix, l.time, plot::ticks_for(l.time, 10), {"time (s)", 9, 10, false});

    // compactness per view
    canvas.text({l.compactness.x + l.compactness.width / 2, l.compactness.y - 6}, "compactness (segments)",
                {9, plot::black, HAlign::middle});
    for (std::size_t v = 0; v < cvi.views; ++v) {
        const double c = static_cast<double>(cvi.compactness[v]);
        const double y = l.matrix.y + l.row * static_cast<double>(v);
        const double h = std::max(l.row * 0.7, 1.0);
        canvas.fill_rect({l.segments(0), y + (l.row - h) / 2, l.segments(c) - l.segments(0), h}, rgb(0x56B4E9));
        canvas.text({l.segments(c) + 3, y + l.row / 2}, fmt::format("{}", cvi.compactness[v]),
                    {std::min(8.0, l.row * 0.75), ink, HAlign::start, VAlign::middle});
    }
    plot::Rect axis = {l.segments(l.segments.lo), l.compactness.y, l.segments(l.segments.hi) - l.segments(l.segments.lo),
                       l.compactness.height};
    plot::draw_x_axis(canvas, axis, l.segments, plot::ticks_for(l.segments, 3), {"", 9, 10, false});
    canvas.line({axis.x, axis.y}, {axis.x, axis.bottom()}, ink, 0.8);
    if (std::isfinite(cvi.mean_compactness)) {
        const double x = l.segments(cvi.mean_compactness);
        canvas.line({x, axis.y}, {x, axis.bottom()}, rgb(0xCC79A7), 1.2, true);
        canvas.text({axis.x + axis.width / 2, axis.bottom() + 30}, fmt::format("mean {:.2f}", cvi.mean_compactness),
                    {9, rgb(0x8B3A6B), HAlign::middle, VAlign::top});
    }

    // legend
    std::vector<std::pair<std::int8_t, std::string>> entries;
    if (four)
        entries = {{0, "B (+v, +a): blue"},
                   {1, "G (+v, −a): green"},
                   {2, "R (−v, −a): red"},
                   {3, "Y (−v, +a): yellow"}};
    else
        entries = {{0, "rising (+v): blue"}, {1, "falling (−v): red"}};
    entries.push_back({measures::no_state, "no state (degenerate view)"});
    double x = l.legend.x;
    const double y = l.legend.y + 8;
    canvas.text({x, y}, "state:", {9, plot::black, HAlign::start, VAlign::middle, 0, true});
    x += canvas.text_width("state:", 9, true) + 8;
    for (const auto& [state, text] : entries) {
        canvas.fill_rect({x, y - 5, 14, 10}, state_colour(cvi.system, state));
        canvas.stroke_rect({x, y - 5, 14, 10}, ink, 0.4);
        canvas.text({x + 18, y}, text, {9, plot::black, HAlign::start, VAlign::middle});
        x += 18 + canvas.text_width(text, 9) + 16;
    }
    canvas.text({l.legend.x, y + 18},
                "view-invariance: the fraction of views in the most frequent state at each instant (views with a "
                "state only); compactness: segments per view",
                {8, ink, HAlign::start, VAlign::middle});
}

}  // namespace hal::figures
