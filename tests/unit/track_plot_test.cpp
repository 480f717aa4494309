// figures/track_plot.hpp (hal plot): atoms in their kinetemes' colours where
// the layout puts them, borders where the atoms end, panels on one time
// axis, the labels that are written and those left out (rendered to PNG and
// SVG and read back). And the kinetemes' palette, shared by every figure.
#include <gtest/gtest.h>

#include <cmath>

#include "figures/atom_bars.hpp"
#include "figures/cvi_graph.hpp"
#include "figures/kineteme_colours.hpp"
#include "figures/track_plot.hpp"
#include "plot/thin.hpp"
#include "tests/unit/plot_support.hpp"

namespace hal::figures {
namespace {

unsigned hex(const plot::Colour& c) {
    auto byte = [](double v) { return static_cast<unsigned>(std::lround(v * 255)); };
    return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

checked::Track track(std::vector<checked::Atom> atoms, double initial) {
    checked::Track t;
    t.joint = "LeftHip";
    t.channel = "Xrotation";
    t.initial = initial;
    for (const checked::Atom& a : atoms) t.word.push_back(a.kineteme);
    t.atoms = std::move(atoms);
    return t;
}

// A curve through (0, 0), (0.25 s, 10), (0.5 s, 20), (1 s, 0), straight
// between: sampled at 60 Hz, 61 samples.
std::vector<double> zigzag() {
    std::vector<double> v;
    for (int k = 0; k <= 60; ++k) {
        const double t = k / 60.0;
        v.push_back(t <= 0.5 ? 40 * t : 20 - 40 * (t - 0.5));
    }
    return v;
}

// B 15f +10, G 15f +10, R 30f -20 at 60 fps, over zigzag().
TrackPanel bgr_panel() {
    TrackPanel p;
    p.name = "LeftHip.Xrotation";
    p.curve = zigzag();
    p.curve_rate = 60;
    p.track = track({{Kineteme::B, 15, 10}, {Kineteme::G, 15, 10}, {Kineteme::R, 30, -20}}, 0);
    p.track_rate = 60;
    return p;
}

std::string render(const TrackPlot& plot, const TrackPlotLayout& layout, plot::ImageFormat format, double ppp = 4) {
    plot::Canvas canvas(layout.width, layout.height);
    draw_track_plot(canvas, plot, layout);
    std::string error;
    std::optional<std::string> bytes = canvas.render(format, error, ppp);
    EXPECT_TRUE(bytes) << error;
    return bytes.value_or("");
}

// The pixel at page point (x, y) of an image drawn at 4 pixels per point.
unsigned at(const test::Image& image, double x, double y) {
    return image.pixel(static_cast<int>(std::floor(4 * x)), static_cast<int>(std::floor(4 * y)));
}

TEST(KinetemeColours, OnePaletteForEveryFigure) {
    std::vector<unsigned> colours;
    for (Kineteme k : {Kineteme::B, Kineteme::G, Kineteme::R, Kineteme::Y, Kineteme::H})
        colours.push_back(hex(kineteme_colour(k)));
    EXPECT_EQ(colours, (std::vector<unsigned>{0x0072B2, 0x009E73, 0xD55E00, 0xF0E442, 0x999999}));
    // the CVI graph's four states are the kinetemes' colours; its "no state" is not the hold's
    for (std::int8_t s = 0; s < 4; ++s)
        EXPECT_EQ(hex(state_colour(measures::StateSystem::four, s)), hex(kineteme_colour(static_cast<Kineteme>(s))));
    EXPECT_NE(hex(no_state_colour), hex(kineteme_colour(Kineteme::H)));
}

TEST(AtomBars, AHoldIsAGreyBar) {
    checked::Action action;
    action.name = "rest";
    action.tracks = {track({{Kineteme::H, 20, 0}, {Kineteme::B, 10, 15}}, 0)};
    const AtomBarsLayout layout = atom_bars_layout(action, 10);
    plot::Canvas canvas(layout.width, layout.height);
    draw_atom_bars(canvas, action, "hold", layout);
    std::string error;
    std::optional<std::string> png = canvas.render(plot::ImageFormat::png, error, 4);
    ASSERT_TRUE(png) << error;
    test::Image image(*png);
    // the hold's bar is 0.75 pt thick (no displacement): its middle row, at 4 pixels per point
    plot::Rect h = layout.bar(0, checked::ChannelKind::rotation, action.tracks[0].atoms[0], 0);
    EXPECT_EQ(at(image, h.x + h.width / 2, h.y + h.height / 2), 0x999999u);
    plot::Rect b = layout.bar(0, checked::ChannelKind::rotation, action.tracks[0].atoms[1], 20);
    EXPECT_EQ(at(image, b.x + b.width / 2, b.y + b.height / 2), 0x0072B2u);
}

TEST(TrackPlot, PageSizes) {
    // 36 title + 74 axis and legend + per panel 16 header + 14 strip, 12 between panels; 110 pt of curve, at least 40
    EXPECT_EQ(track_plot_default_height(1), 36 + 74 + 30 + 110);
    EXPECT_EQ(track_plot_default_height(3), 36 + 74 + 3 * 30 + 2 * 12 + 3 * 110);
    EXPECT_EQ(track_plot_min_height(2), 36 + 74 + 2 * 30 + 12 + 2 * 40);
    TrackPlot plot;
    plot.panels = {bgr_panel(), bgr_panel()};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_min_height(2) + 20);
    EXPECT_DOUBLE_EQ(l.panels[0].area.height, 50);  // the 20 pt over the least height, shared
    EXPECT_DOUBLE_EQ(l.panels[1].header.y, l.panels[0].strip.bottom() + 12);
    EXPECT_DOUBLE_EQ(l.panels[1].strip.bottom() + 74, l.height);
}

TEST(TrackPlot, BordersAndValuesComeFromTheAtoms) {
    TrackPlot plot;
    plot.panels = {bgr_panel()};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(1));
    const TrackPanelLayout& p = l.panels[0];
    EXPECT_EQ(p.borders, (std::vector<double>{0, 0.25, 0.5, 1}));
    EXPECT_EQ(p.values, (std::vector<double>{0, 10, 20, 0}));
    // time: 0 to the track's end (1 s) across the page less 64 pt left and 16 right
    EXPECT_EQ(l.time.lo, 0);
    EXPECT_EQ(l.time.hi, 1);
    EXPECT_EQ(l.time(0), 64);
    EXPECT_EQ(l.time(1), 900 - 16);
    // values 0..20, widened by 2 on both sides (-2..22), to ticks 10 apart: -10..30
    EXPECT_EQ(p.value.lo, -10);
    EXPECT_EQ(p.value.hi, 30);
    // atom cells: from start to end, the strip's height
    const plot::Rect g = l.atom_cell(0, 1);
    EXPECT_DOUBLE_EQ(g.x, l.time(0.25));
    EXPECT_DOUBLE_EQ(g.right(), l.time(0.5));
    EXPECT_EQ(g.y, p.strip.y);
    EXPECT_EQ(g.height, p.strip.height);
}

TEST(TrackPlot, AtomsHaveTheirKinetemesColoursAndBordersWhereTheyEnd) {
    TrackPlot plot;
    plot.panels = {bgr_panel()};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(1));
    test::Image image(render(plot, l, plot::ImageFormat::png));
    ASSERT_EQ(image.width(), 3600);
    const TrackPanelLayout& p = l.panels[0];
    const double row = p.strip.y + 2;  // above the letters
    const unsigned colours[] = {0x0072B2, 0x009E73, 0xD55E00};
    for (std::size_t i = 0; i < 3; ++i) {
        const plot::Rect cell = l.atom_cell(0, i);
        EXPECT_EQ(at(image, cell.x + cell.width / 2, row), colours[i]) << "atom " << i;
        // and up to 1.5 pt from its ends
        EXPECT_EQ(at(image, cell.x + 1.5, row), colours[i]) << "atom " << i;
        EXPECT_EQ(at(image, cell.right() - 1.5, row), colours[i]) << "atom " << i;
    }
    // the borders between atoms: a dark 1 pt line at 0.25 s and 0.5 s
    EXPECT_EQ(at(image, l.time(0.25), row), 0x333333u);
    EXPECT_EQ(at(image, l.time(0.5), row), 0x333333u);
    // the curve, in its atom's colour mid-atom: 5 at 0.125 s (B), 15 at 0.375 s (G), 10 at 0.75 s (R)
    EXPECT_EQ(at(image, l.time(0.125), p.value(5)), 0x0072B2u);
    EXPECT_EQ(at(image, l.time(0.375), p.value(15)), 0x009E73u);
    EXPECT_EQ(at(image, l.time(0.75), p.value(10)), 0xD55E00u);
    // the dot on the border value: 20 at 0.5 s
    EXPECT_EQ(at(image, l.time(0.5), p.value(20)), 0x222222u);
}

TEST(TrackPlot, ConstantAndAbsentTracksHaveGreyStripsAndNoBorders) {
    TrackPanel constant;
    constant.name = "LeftHip.Yrotation";
    constant.curve = std::vector<double>(61, -80);
    constant.curve_rate = 60;
    constant.track = track({}, -80);
    constant.track->form = checked::TrackForm::constant;
    constant.track_rate = 60;
    TrackPanel absent = constant;
    absent.name = "LeftHip.Zrotation";
    absent.track.reset();
    TrackPlot plot;
    plot.panels = {bgr_panel(), constant, absent};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(3));
    EXPECT_TRUE(l.panels[1].borders.empty());
    EXPECT_TRUE(l.panels[2].borders.empty());
    test::Image image(render(plot, l, plot::ImageFormat::png));
    for (std::size_t i : {1, 2}) {
        const plot::Rect& s = l.panels[i].strip;
        // where the first panel has a border, these have none
        EXPECT_EQ(at(image, l.time(0.25), s.y + 2), 0xEEEEEEu) << "panel " << i;
    }
    const std::string svg = render(plot, l, plot::ImageFormat::svg);
    EXPECT_NE(svg.find(">degrees, constant -80</text>"), std::string::npos);
    EXPECT_NE(svg.find(">degrees, not in the action: its rest value</text>"), std::string::npos);
    EXPECT_NE(svg.find(">degrees, 3 atoms</text>"), std::string::npos);
}

TEST(TrackPlot, PanelsShareTheTimeAxis) {
    TrackPanel longer = bgr_panel();
    longer.name = "LeftKnee.Xrotation";
    longer.track = track({{Kineteme::B, 60, 10}, {Kineteme::G, 60, 10}}, 0);  // 2 s at 60 fps
    longer.curve.resize(121, 20);
    TrackPlot plot;
    plot.panels = {bgr_panel(), longer};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(2));
    EXPECT_EQ(l.time.hi, 2);
    // the 1 s track's R ends mid-page, where the 2 s track's B ends
    EXPECT_DOUBLE_EQ(l.atom_cell(0, 2).right(), l.atom_cell(1, 0).right());
    EXPECT_DOUBLE_EQ(l.atom_cell(0, 2).right(), (64 + 884) / 2.0);
    test::Image image(render(plot, l, plot::ImageFormat::png));
    // right of the shorter track's end, its strip is empty (white)
    EXPECT_EQ(at(image, l.time(1.5), l.panels[0].strip.y + 2), 0xffffffu);
    EXPECT_EQ(at(image, l.time(1.5), l.panels[1].strip.y + 2), 0x009E73u);
}

TEST(TrackPlot, BorderValuesAreLabelledUnlessTheyWouldOverlap) {
    TrackPanel p = bgr_panel();
    TrackPlot plot;
    plot.panels = {p};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(1));
    std::string svg = render(plot, l, plot::ImageFormat::svg);
    // values on ticks 10 apart: 1 place, trailing zeros dropped
    for (const char* label : {">0</text>", ">10</text>", ">20</text>"}) EXPECT_NE(svg.find(label), std::string::npos) << label;
    // a 1-frame atom between two rises: both labels go up-left of their dots, 1/60 s (13.7 pt)
    // apart, so its end's (10.5) would overlap its start's (10), and is left out
    p.track = track({{Kineteme::B, 15, 10}, {Kineteme::G, 1, 0.5}, {Kineteme::B, 44, 9.5}}, 0);
    plot.panels = {p};
    svg = render(plot, track_plot_layout(plot, 900, track_plot_default_height(1)), plot::ImageFormat::svg);
    EXPECT_NE(svg.find(">10</text>"), std::string::npos);
    EXPECT_EQ(svg.find(">10.5</text>"), std::string::npos);
    EXPECT_NE(svg.find(">0</text>"), std::string::npos);
}

TEST(TrackPlot, TheLegendNamesTheCurvesAndHoldsOnlyWhenThereAreSome) {
    TrackPlot plot;
    plot.curve_label = "filtered curve (low-pass 4 Hz)";
    plot.raw_label = "raw capture";
    plot.panels = {bgr_panel()};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(1));
    std::string svg = render(plot, l, plot::ImageFormat::svg);
    EXPECT_NE(svg.find(">filtered curve (low-pass 4 Hz)</text>"), std::string::npos);
    EXPECT_EQ(svg.find(">raw capture</text>"), std::string::npos);  // no panel has a raw curve
    EXPECT_EQ(svg.find(">H (hold)</text>"), std::string::npos);
    plot.panels[0].raw = plot.panels[0].curve;
    plot.panels[0].track = track({{Kineteme::H, 15, 0}, {Kineteme::B, 45, 20}}, 0);
    svg = render(plot, track_plot_layout(plot, 900, track_plot_default_height(1)), plot::ImageFormat::svg);
    EXPECT_NE(svg.find(">raw capture</text>"), std::string::npos);
    EXPECT_NE(svg.find(">H (hold)</text>"), std::string::npos);
    test::Image image(render(plot, track_plot_layout(plot, 900, track_plot_default_height(1)), plot::ImageFormat::png));
    const TrackPlotLayout held = track_plot_layout(plot, 900, track_plot_default_height(1));
    const plot::Rect h = held.atom_cell(0, 0);
    EXPECT_EQ(at(image, h.x + h.width / 2, h.y + 2), 0x999999u);
}

TEST(PlotThin, KeepsEachColumnsFirstLowestHighestAndLast) {
    using plot::Point;
    // columns 1 wide from x = 0: [0, 1) has 6 points, [1, 2) has 2, [5, 6) has 1
    const std::vector<Point> points = {{0, 5}, {0.2, 9}, {0.4, 1}, {0.5, 7}, {0.6, 0.5}, {0.9, 4},
                                       {1.0, 3}, {1.5, 2}, {5.5, 8}};
    const std::vector<Point> thin = plot::thin_polyline(points, 1);
    std::vector<double> xs;
    for (const Point& p : thin) xs.push_back(p.x);
    // first (0), highest (0.2: 9), lowest (0.6: 0.5), last (0.9); then all of the small columns
    EXPECT_EQ(xs, (std::vector<double>{0, 0.2, 0.6, 0.9, 1.0, 1.5, 5.5}));
    // a column whose first point is its lowest: that point once
    const std::vector<Point> rising = {{0, 0}, {0.1, 1}, {0.2, 2}, {0.3, 3}, {0.4, 4}};
    EXPECT_EQ(plot::thin_polyline(rising, 1).size(), 2u);
    EXPECT_TRUE(plot::thin_polyline({}, 1).empty());
}

TEST(TrackPlot, ALongCurveIsThinnedToThePage) {
    // 10 minutes at 120 fps on 820 points: at most 4 points per half point of width, per polyline
    TrackPanel p;
    p.name = "LeftHip.Xrotation";
    p.curve_rate = 120;
    for (int k = 0; k <= 72000; ++k) p.curve.push_back(30 * std::sin(k / 7.0));
    p.raw = p.curve;
    p.track = track({{Kineteme::B, 36000, 10}, {Kineteme::G, 36000, 10}}, 0);
    p.track_rate = 120;
    TrackPlot plot;
    plot.panels = {p};
    const TrackPlotLayout l = track_plot_layout(plot, 900, track_plot_default_height(1));
    const std::string svg = render(plot, l, plot::ImageFormat::svg);
    // three polylines of the whole curve (raw, outline, the atoms' two halves): without thinning
    // each would have 72001 points, some 1.4 MB of path data
    EXPECT_LT(svg.size(), 1'000'000u);
    test::Image image(render(plot, l, plot::ImageFormat::png, 1));
    // the sine's extremes still reach +30 within the first atom: the curve's centre line there is
    // the first atom's colour (B), drawn 2 pt wide over its dark outline
    const TrackPanelLayout& pl = l.panels[0];
    bool top = false;
    for (int x = static_cast<int>(l.time(0)) + 2; x < static_cast<int>(l.time(300)); ++x)
        top = top || image.pixel(x, static_cast<int>(std::lround(pl.value(30)))) == 0x0072B2u;
    EXPECT_TRUE(top);
}

}  // namespace
}  // namespace hal::figures
