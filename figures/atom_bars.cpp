#include "figures/atom_bars.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/cvi_graph.hpp"
#include "figures/kineteme_colours.hpp"

namespace hal::figures {

using plot::HAlign;
using plot::Rect;
using plot::rgb;
using plot::VAlign;

plot::Rect AtomBarsLayout::bar(std::size_t track, checked::ChannelKind kind, const checked::Atom& atom,
                               double start) const {
    const double x0 = time(start / rate), x1 = time((start + atom.frames) / rate);
    const double centre = plot.y + row * (static_cast<double>(track) + 0.5);
    const double largest = kind == checked::ChannelKind::rotation ? largest_rotation : largest_translation;
    const double h = std::max(largest > 0 ? 0.85 * row * std::abs(atom.displacement) / largest : 0.0, 0.75);
    return {x0, centre - h / 2, x1 - x0, h};
}

AtomBarsLayout atom_bars_layout(const checked::Action& action, double rate) {
    AtomBarsLayout l;
    l.rate = rate;
    double frames = 0;
    for (const checked::Track& t : action.tracks) {
        double f = 0;
        for (const checked::Atom& a : t.atoms) {
            f += a.frames;
            double& largest = t.kind == checked::ChannelKind::rotation ? l.largest_rotation : l.largest_translation;
            largest = std::max(largest, std::abs(a.displacement));
        }
        frames = std::max(frames, f);
    }
    const double tracks = static_cast<double>(std::max<std::size_t>(action.tracks.size(), 1));
    l.row = std::clamp(480.0 / tracks, 12.0, 30.0);
    l.width = 900;
    l.plot = {150, 40, l.width - 150 - 24, l.row * tracks};
    l.legend = {20, l.plot.bottom() + 44, l.width - 40, 34};
    l.height = l.legend.bottom() + 8;
    auto [lo, hi] = plot::nice_linear_domain(0, std::max(frames / rate, 1 / rate), 8);
    l.time = {plot::ScaleKind::linear, lo, hi, l.plot.x, l.plot.right()};
    return l;
}

void draw_atom_bars(plot::Canvas& canvas, const checked::Action& action, const std::string& title,
                    const AtomBarsLayout& l) {
    canvas.fill_rect({0, 0, l.width, l.height}, plot::white);
    const plot::Colour ink = rgb(0x333333);
    canvas.text({l.width / 2, 12}, title, {12, plot::black, HAlign::middle, VAlign::top, 0, true});
    plot::draw_x_axis(canvas, l.plot, l.time, plot::ticks_for(l.time, 10), {"time (s)"});
    for (std::size_t i = 0; i < action.tracks.size(); ++i) {
        const checked::Track& t = action.tracks[i];
        const double y = l.plot.y + l.row * (static_cast<double>(i) + 0.5);
        if (i % 2 == 1) canvas.fill_rect({l.plot.x, y - l.row / 2, l.plot.width, l.row}, rgb(0xF4F4F4));
        canvas.text({l.plot.x - 6, y}, t.joint + "." + t.channel,
                    {std::min(9.0, l.row * 0.7), ink, HAlign::end, VAlign::middle});
        if (t.form == checked::TrackForm::constant) {
            canvas.line({l.plot.x, y}, {l.plot.right(), y}, rgb(0xAAAAAA), 0.75);
            continue;
        }
        if (t.form == checked::TrackForm::qualitative) {
            std::string word;
            for (Kineteme k : t.word) word += to_char(k);
            canvas.text({l.plot.x + 4, y}, "word only: " + word, {8, ink, HAlign::start, VAlign::middle});
            continue;
        }
        double start = 0;
        for (const checked::Atom& a : t.atoms) {
            Rect r = l.bar(i, t.kind, a, start);
            canvas.fill_rect(r, kineteme_colour(a.kineteme));
            start += a.frames;
        }
    }
    canvas.stroke_rect(l.plot, ink, 0.8);

    double x = l.legend.x;
    const double y = l.legend.y + 8;
    const char* names[] = {"B (+v, +a): blue", "G (+v, −a): green", "R (−v, −a): red", "Y (−v, +a): yellow",
                           "H (hold): grey"};
    bool holds = false;
    for (const checked::Track& t : action.tracks)
        for (const checked::Atom& a : t.atoms) holds = holds || a.kineteme == Kineteme::H;
    for (int k = 0; k < (holds ? 5 : 4); ++k) {
        canvas.fill_rect({x, y - 5, 14, 10}, kineteme_colour(static_cast<Kineteme>(k)));
        canvas.text({x + 18, y}, names[k], {9, plot::black, HAlign::start, VAlign::middle});
        x += 18 + canvas.text_width(names[k], 9) + 16;
    }
    std::string scale = "bar length: the atom's duration; thickness: |displacement|, ";
    if (l.largest_rotation > 0) scale += fmt::format("85% of a row = {:.3g}° (rotations)", l.largest_rotation);
    if (l.largest_rotation > 0 && l.largest_translation > 0) scale += ", ";
    if (l.largest_translation > 0) scale += fmt::format("85% of a row = {:.3g} units (translations)", l.largest_translation);
    if (l.largest_rotation == 0 && l.largest_translation == 0) scale += "no atoms";
    canvas.text({l.legend.x, y + 18}, scale, {8, ink, HAlign::start, VAlign::middle});
}

}  // namespace hal::figures
