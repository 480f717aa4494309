#include "figures/track_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "figures/kineteme_colours.hpp"
#include "plot/thin.hpp"

namespace hal::figures {

using plot::Colour;
using plot::HAlign;
using plot::Point;
using plot::Rect;
using plot::rgb;
using plot::TextStyle;
using plot::VAlign;

namespace {

// The page's parts, in points.
constexpr double left = 64, right = 16;
constexpr double top = 36;            // the title above the first panel
constexpr double header = 16, strip = 14, gap = 12;
constexpr double bottom = 40 + 34;    // the time axis and its title; the legend's two rows
constexpr double default_area = 110, min_area = 40;
constexpr double label_size = 7.5;
constexpr double thin_step = 0.5;     // curves keep at most 4 points per half point across (plot/thin.hpp)

const Colour ink = rgb(0x333333), grid_colour = rgb(0xdddddd), flat_colour = rgb(0x666666),
             raw_colour = rgb(0x555555), empty_strip = rgb(0xEEEEEE);

double chrome(std::size_t panels) {
    const double n = static_cast<double>(panels);
    return top + bottom + n * (header + strip) + (n - 1) * gap;
}

double seconds_of(const TrackPanel& p) {
    double s = p.curve.empty() ? 0 : static_cast<double>(p.curve.size() - 1) / p.curve_rate;
    if (p.track && p.track->form == checked::TrackForm::quantitative)
        s = std::max(s, p.track->total_frames() / p.track_rate);
    return s;
}

bool has_atoms(const TrackPanel& p) {
    return p.track && p.track->form == checked::TrackForm::quantitative && !p.track->atoms.empty();
}

// The curve's value at `t` seconds: linear between samples, held past the ends.
double value_at(const std::vector<double>& curve, double rate, double t) {
    const double k = t * rate;
    if (k <= 0) return curve.front();
    const double last = static_cast<double>(curve.size() - 1);
    if (k >= last) return curve.back();
    const std::size_t i = static_cast<std::size_t>(std::floor(k));
    const double f = k - static_cast<double>(i);
    return f == 0 ? curve[i] : curve[i] + f * (curve[i + 1] - curve[i]);
}

// The points of `curve` from a to b seconds (a < b): the ends interpolated.
std::vector<Point> stretch(const TrackPanel& p, const TrackPlotLayout& l, const TrackPanelLayout& pl, double a, double b) {
    std::vector<Point> points;
    auto at = [&](double t, double v) { points.push_back({l.time(t), pl.value(v)}); };
    at(a, value_at(p.curve, p.curve_rate, a));
    const std::size_t first = static_cast<std::size_t>(std::max(0.0, std::floor(a * p.curve_rate)) + 1);
    for (std::size_t k = first; k < p.curve.size(); ++k) {
        const double t = static_cast<double>(k) / p.curve_rate;
        if (t >= b) break;
        if (t > a) at(t, p.curve[k]);
    }
    at(b, value_at(p.curve, p.curve_rate, b));
    return plot::thin_polyline(points, thin_step);
}

std::vector<Point> whole(const std::vector<double>& curve, double rate, const TrackPlotLayout& l,
                         const TrackPanelLayout& pl) {
    std::vector<Point> points;
    for (std::size_t k = 0; k < curve.size(); ++k)
        points.push_back({l.time(static_cast<double>(k) / rate), pl.value(curve[k])});
    return plot::thin_polyline(points, thin_step);
}

std::string unit_of(checked::ChannelKind kind) { return kind == checked::ChannelKind::rotation ? "degrees" : "units"; }

// `v` to `decimals` places, trailing zeros (and a lone point) dropped, no "-0".
std::string value_text(double v, int decimals) {
    std::string s = fmt::format("{:.{}f}", v, decimals);
    if (s.find('.') != std::string::npos) {
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

// Places of the border labels: for y ticks 10^k apart (or 2 or 5 × 10^k),
// 2 - k (from 0 to 6): one place for ticks 10 or 20 apart, two for 1 or 5.
int label_decimals(const plot::Scale& value) {
    const plot::Ticks ticks = plot::linear_ticks(value.lo, value.hi, 4);
    if (!(ticks.step > 0)) return 2;
    const int k = static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9));
    return std::clamp(2 - k, 0, 6);
}

bool overlaps(const Rect& a, const Rect& b) {
    return a.x < b.right() + 1 && b.x < a.right() + 1 && a.y < b.bottom() + 1 && b.y < a.bottom() + 1;
}

// The border labels of one panel, in time order, skipping those that would
// overlap one already placed.
void draw_border_values(plot::Canvas& canvas, const TrackPanel& p, const TrackPlotLayout& l, const TrackPanelLayout& pl) {
    const std::vector<checked::Atom>& atoms = p.track->atoms;
    const int decimals = label_decimals(pl.value);
    const double cap = 0.72 * label_size;
    std::vector<Point> dots;
    std::vector<Rect> placed;
    for (std::size_t i = 0; i < pl.borders.size(); ++i) {
        const Point at{l.time(pl.borders[i]), pl.value(pl.values[i])};
        dots.push_back(at);
        // velocity signs before and after the border (0: none, or a hold)
        // (borders may outnumber the atoms' when the curve outlasts the track)
        const int before = i > 0 && i - 1 < atoms.size() ? velocity_sign(atoms[i - 1].kineteme) : 0;
        const int after = i < atoms.size() ? velocity_sign(atoms[i].kineteme) : 0;
        bool above;
        HAlign h;
        if (i == 0) above = after <= 0, h = HAlign::start;
        else if (i + 1 == pl.borders.size()) above = before >= 0, h = HAlign::end;
        else if (before > 0 && after < 0) above = true, h = HAlign::middle;    // a peak
        else if (before < 0 && after > 0) above = false, h = HAlign::middle;   // a valley
        else if (before > 0 || after > 0) above = true, h = HAlign::end;       // rising: the space up-left
        else above = true, h = HAlign::start;                                  // falling or at rest: up-right
        const std::string text = value_text(pl.values[i], decimals);
        const double w = canvas.text_width(text, label_size);
        const double x = h == HAlign::start ? at.x + 3 : h == HAlign::end ? at.x - 3 : at.x;
        const double x0 = h == HAlign::start ? x : h == HAlign::end ? x - w : x - w / 2;
        auto box = [&](bool up) { return up ? Rect{x0, at.y - 4 - cap, w, cap} : Rect{x0, at.y + 4, w, cap}; };
        Rect r = box(above);
        if (r.y < pl.area.y || r.bottom() > pl.area.bottom()) {
            above = !above;
            r = box(above);
        }
        if (r.x < pl.area.x || r.right() > pl.area.right() || r.y < pl.area.y || r.bottom() > pl.area.bottom()) continue;
        if (std::any_of(placed.begin(), placed.end(), [&](const Rect& q) { return overlaps(q, r); })) continue;
        placed.push_back(r);
        canvas.text({x, above ? at.y - 4 : at.y + 4}, text,
                    {label_size, rgb(0x222222), h, above ? VAlign::baseline : VAlign::top});
    }
    canvas.circles(dots, 2.2, rgb(0x222222));
}

void draw_panel(plot::Canvas& canvas, const TrackPanel& p, const TrackPlotLayout& l, std::size_t index,
                const plot::Ticks& time_ticks) {
    const TrackPanelLayout& pl = l.panels[index];
    const bool atoms = has_atoms(p);
    // header: name, unit, what the track is
    std::string what;
    if (!p.track) what = "not in the action: its rest value";
    else if (p.track->form == checked::TrackForm::constant)
        what = fmt::format("constant {}", value_text(p.track->initial, label_decimals(pl.value)));
    else what = fmt::format("{} atom{}", p.track->atoms.size(), p.track->atoms.size() == 1 ? "" : "s");
    const double hy = pl.header.y + pl.header.height / 2;
    canvas.text({pl.header.x, hy}, p.name, {9.5, plot::black, HAlign::start, VAlign::middle, 0, true});
    canvas.text({pl.header.x + canvas.text_width(p.name, 9.5, true) + 8, hy},
                fmt::format("{}, {}", unit_of(p.kind), what), {8.5, ink, HAlign::start, VAlign::middle});

    // the atoms' tints, then the grids and the value axis
    if (atoms)
        for (std::size_t i = 0; i < p.track->atoms.size(); ++i) {
            const Rect cell = l.atom_cell(index, i);
            const unsigned hex = kineteme_hex[static_cast<std::size_t>(p.track->atoms[i].kineteme)];
            canvas.fill_rect({cell.x, pl.area.y, cell.width, pl.area.height}, rgb(hex, 0.12));
        }
    for (double t : time_ticks.major) canvas.line({l.time(t), pl.area.y}, {l.time(t), pl.area.bottom()}, grid_colour, 0.5);
    plot::draw_y_axis(canvas, pl.area, pl.value, plot::ticks_for(pl.value, 4), {"", 8, 9, true});

    canvas.push_clip(pl.area);
    if (!p.raw.empty()) canvas.polyline(whole(p.raw, p.curve_rate, l, pl), raw_colour, 0.9);
    if (atoms) {
        canvas.polyline(whole(p.curve, p.curve_rate, l, pl), ink, 3.4);
        double start = 0;
        for (std::size_t i = 0; i < p.track->atoms.size(); ++i) {
            const double end = pl.borders[i + 1];
            canvas.polyline(stretch(p, l, pl, start, end), kineteme_colour(p.track->atoms[i].kineteme), 2);
            start = end;
        }
        for (std::size_t i = 1; i + 1 < pl.borders.size(); ++i) {
            const double x = l.time(pl.borders[i]);
            canvas.line({x, pl.area.y}, {x, pl.area.bottom()}, ink, 0.6, true);
        }
    } else {
        canvas.polyline(whole(p.curve, p.curve_rate, l, pl), flat_colour, 1.5);
    }
    canvas.pop_clip();
    if (atoms) draw_border_values(canvas, p, l, pl);
    canvas.stroke_rect(pl.area, ink, 0.8);

    // the atom strip
    if (atoms) {
        for (std::size_t i = 0; i < p.track->atoms.size(); ++i) {
            const Kineteme k = p.track->atoms[i].kineteme;
            const Rect cell = l.atom_cell(index, i);
            canvas.fill_rect(cell, kineteme_colour(k));
            const std::string letter(1, to_char(k));
            if (canvas.text_width(letter, 8, true) + 2 <= cell.width)
                canvas.text({cell.x + cell.width / 2, cell.y + cell.height / 2}, letter,
                            {8, kineteme_ink(k), HAlign::middle, VAlign::middle, 0, true});
        }
        for (std::size_t i = 1; i + 1 < pl.borders.size(); ++i) {
            const double x = l.time(pl.borders[i]);
            canvas.line({x, pl.strip.y}, {x, pl.strip.bottom()}, ink, 1);
        }
    } else {
        canvas.fill_rect(pl.strip, empty_strip);
        canvas.text({pl.strip.x + pl.strip.width / 2, pl.strip.y + pl.strip.height / 2},
                    p.track ? "constant: no atoms" : "not in the action", {8, ink, HAlign::middle, VAlign::middle});
    }
    canvas.stroke_rect(pl.strip, ink, 0.6);
}

void draw_legend(plot::Canvas& canvas, const TrackPlot& plot, const TrackPlotLayout& l) {
    bool holds = false, raw = false;
    for (const TrackPanel& p : plot.panels) {
        raw = raw || !p.raw.empty();
        if (has_atoms(p))
            for (const checked::Atom& a : p.track->atoms) holds = holds || a.kineteme == Kineteme::H;
    }
    const char* names[] = {"B (+v, +a)", "G (+v, −a)", "R (−v, −a)", "Y (−v, +a)", "H (hold)"};
    double x = l.legend.x;
    double y = l.legend.y + 7;
    for (int k = 0; k < (holds ? 5 : 4); ++k) {
        canvas.fill_rect({x, y - 5, 12, 10}, kineteme_colour(static_cast<Kineteme>(k)));
        canvas.text({x + 16, y}, names[k], {8.5, plot::black, HAlign::start, VAlign::middle});
        x += 16 + canvas.text_width(names[k], 8.5) + 14;
    }
    x = l.legend.x;
    y += 16;
    auto item = [&](const std::string& name) {
        canvas.text({x + 26, y}, name, {8.5, plot::black, HAlign::start, VAlign::middle});
        x += 26 + canvas.text_width(name, 8.5) + 14;
    };
    canvas.polyline({{x, y}, {x + 22, y}}, ink, 3.4);
    canvas.polyline({{x, y}, {x + 22, y}}, kineteme_colour(Kineteme::B), 2);
    item(plot.curve_label);
    if (raw) {
        canvas.polyline({{x, y}, {x + 22, y}}, raw_colour, 0.9);
        item(plot.raw_label);
    }
    canvas.line({x + 11, y - 6}, {x + 11, y + 6}, ink, 0.6, true);
    item("atom border");
    canvas.circle({x + 11, y}, 2.2, rgb(0x222222));
    item("value at a border");
}

}  // namespace

double track_plot_default_height(std::size_t panels) {
    return chrome(panels) + default_area * static_cast<double>(panels);
}

double track_plot_min_height(std::size_t panels) { return chrome(panels) + min_area * static_cast<double>(panels); }

Rect TrackPlotLayout::atom_cell(std::size_t panel, std::size_t atom) const {
    const TrackPanelLayout& p = panels[panel];
    const double x0 = time(p.borders[atom]), x1 = time(p.borders[atom + 1]);
    return {x0, p.strip.y, x1 - x0, p.strip.height};
}

TrackPlotLayout track_plot_layout(const TrackPlot& plot, double width, double height) {
    TrackPlotLayout l;
    l.width = width;
    l.height = height;
    const std::size_t n = plot.panels.size();
    const double area = std::max((height - chrome(n)) / static_cast<double>(n), min_area);
    double seconds = 0;
    for (const TrackPanel& p : plot.panels) seconds = std::max(seconds, seconds_of(p));
    if (!(seconds > 0)) seconds = 1 / plot.panels.front().curve_rate;
    l.time = {plot::ScaleKind::linear, 0, seconds, left, width - right};
    double y = top;
    for (const TrackPanel& p : plot.panels) {
        TrackPanelLayout pl;
        pl.header = {left, y, width - left - right, header};
        pl.area = {left, pl.header.bottom(), width - left - right, area};
        pl.strip = {left, pl.area.bottom(), width - left - right, strip};
        y = pl.strip.bottom() + gap;
        if (has_atoms(p)) {
            double frames = 0, value = p.track->initial;
            pl.borders.push_back(0);
            pl.values.push_back(value);
            for (const checked::Atom& a : p.track->atoms) {
                frames += a.frames;
                value += a.displacement;
                pl.borders.push_back(frames / p.track_rate);
                pl.values.push_back(value);
            }
        }
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        const std::vector<double>* extents[] = {&p.curve, &p.raw, &pl.values};
        for (const std::vector<double>* c : extents)
            for (double v : *c)
                if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
        if (!(lo <= hi)) lo = hi = 0;
        const double pad = (hi - lo) / 10;
        auto [a, b] = plot::nice_linear_domain(lo - pad, hi + pad, 4);
        pl.value = {plot::ScaleKind::linear, a, b, pl.area.bottom(), pl.area.y};
        l.panels.push_back(pl);
    }
    l.legend = {left, height - 34, width - left - right, 30};
    return l;
}

void draw_track_plot(plot::Canvas& canvas, const TrackPlot& plot, const TrackPlotLayout& l) {
    canvas.fill_rect({0, 0, l.width, l.height}, plot::white);
    canvas.text({l.width / 2, 12}, plot.title, {12, plot::black, HAlign::middle, VAlign::top, 0, true});
    const plot::Ticks time_ticks = plot::ticks_for(l.time, 10);
    for (std::size_t i = 0; i < plot.panels.size(); ++i) draw_panel(canvas, plot.panels[i], l, i, time_ticks);
    const TrackPanelLayout& last = l.panels.back();
    const Rect axis{last.strip.x, l.panels.front().header.y, last.strip.width, last.strip.bottom() - l.panels.front().header.y};
    plot::draw_x_axis(canvas, axis, l.time, time_ticks, {"time (s)", 8, 9, false});
    draw_legend(canvas, plot, l);
}

}  // namespace hal::figures
