// plot/: the canvas writes SVG and PNG (whole or not at all), line and bar
// charts draw what they are given: labels in the SVG's text layer, one path
// per series line, bars in their colours at their places in the PNG.
#include <gtest/gtest.h>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <string>

#include "plot/bar_chart.hpp"
#include "plot/canvas.hpp"
#include "plot/line_chart.hpp"
#include "plot/palette.hpp"
#include "tests/unit/plot_support.hpp"

namespace hal::plot {
namespace {

namespace fs = std::filesystem;

// The colour of every <path> whose style has `property` (stroke or fill) in
// cairo's "property:rgb(r%,g%,b%)" form, as 0xRRGGBB.
std::vector<unsigned> path_colours(const std::string& svg, const std::string& property) {
    std::vector<unsigned> out;
    const std::string key = property + ":rgb(";
    for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) {
        const std::size_t end = svg.find('>', at);
        const std::string element = svg.substr(at, end - at);
        const std::size_t style = element.find("style=\"");
        if (style == std::string::npos) continue;
        const std::string rules = element.substr(style + 7, element.find('"', style + 7) - style - 7);
        std::size_t c = (";" + rules).find(";" + key);  // the property itself, not e.g. "fill-rule"
        if (c == std::string::npos) continue;
        const char* p = rules.c_str() + c + key.size();
        unsigned rgb = 0;
        for (int i = 0; i < 3; ++i) {
            char* next = nullptr;
            const double percent = std::strtod(p, &next);
            rgb = rgb << 8 | static_cast<unsigned>(std::lround(percent * 255 / 100));
            p = next + 2;  // past "%," (or "%)")
        }
        out.push_back(rgb);
    }
    return out;
}

std::size_t count(const std::vector<unsigned>& v, unsigned x) { return static_cast<std::size_t>(std::count(v.begin(), v.end(), x)); }

LineChart tiny_chart() {
    LineChart chart;
    chart.title = "Rate and distortion";
    chart.x_title = "size (% of file)";
    chart.y_title = "mean error (deg)";
    chart.log_x = true;
    chart.series = {{"alpha", {1, 10, 100}, {3, 2, 1}},
                    {"beta", {2, 20, 200}, {2.5, 1.5, 0.5}},
                    {"gamma", {5, 50, 500}, {1, 0.8, 0.2}, true, false}};
    return chart;
}

TEST(PlotCanvas, FormatComesFromTheExtension) {
    EXPECT_EQ(image_format_of("a/b.svg"), ImageFormat::svg);
    EXPECT_EQ(image_format_of("B.PNG"), ImageFormat::png);
    EXPECT_EQ(image_format_of("x.pdf"), std::nullopt);
    EXPECT_EQ(image_format_of("svg"), std::nullopt);
}

TEST(PlotCanvas, WritesWholeFilesOrNone) {
    const fs::path dir = fs::temp_directory_path() / "hal_plot_canvas_test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    Canvas canvas(50, 40);
    canvas.fill_rect({0, 0, 50, 40}, white);
    std::string error;
    EXPECT_FALSE(canvas.write((dir / "figure.pdf").string(), error));
    EXPECT_EQ(error, "'" + (dir / "figure.pdf").string() + "': a figure is written as .svg or .png");
    EXPECT_FALSE(fs::exists(dir / "figure.pdf"));
    EXPECT_FALSE(canvas.write((dir / "missing" / "f.svg").string(), error));
    EXPECT_EQ(error, "cannot write '" + (dir / "missing" / "f.svg").string() + "': No such file or directory");
    ASSERT_TRUE(canvas.write((dir / "f.svg").string(), error)) << error;
    ASSERT_TRUE(canvas.write((dir / "f.png").string(), error)) << error;
    EXPECT_FALSE(fs::exists(dir / "f.svg.hal-tmp"));
    EXPECT_FALSE(fs::exists(dir / "f.png.hal-tmp"));
    EXPECT_EQ(test::read_file_bytes(dir / "f.png").substr(1, 3), "PNG");
    EXPECT_NE(test::read_file_bytes(dir / "f.svg").find("width=\"50pt\" height=\"40pt\""), std::string::npos);
    fs::remove_all(dir);
}

TEST(PlotCanvas, PngHasTheRequestedPixelSize) {
    Canvas canvas(120, 80);
    std::string error;
    for (double ppp : {1.0, 2.0, 1.5}) {
        std::optional<std::string> png = canvas.render(ImageFormat::png, error, ppp);
        ASSERT_TRUE(png) << error;
        test::Image image(*png);
        EXPECT_EQ(image.width(), static_cast<int>(std::ceil(120 * ppp)));
        EXPECT_EQ(image.height(), static_cast<int>(std::ceil(80 * ppp)));
        EXPECT_EQ(image.pixel(0, 0), 0xffffffu);  // white background
    }
}

TEST(LineChart, SvgHasTheLabelsAndOnePathPerSeriesLine) {
    Canvas canvas(480, 320);
    LineChart chart = tiny_chart();
    draw_line_chart(canvas, chart, {0, 0, 480, 320});
    std::string error;
    std::optional<std::string> svg = canvas.render(ImageFormat::svg, error);
    ASSERT_TRUE(svg) << error;
    for (const char* text : {">Rate and distortion</text>", ">size (% of file)</text>", ">mean error (deg)</text>",
                             ">alpha</text>", ">beta</text>", ">gamma</text>", ">1</text>", ">10</text>", ">100</text>"})
        EXPECT_NE(svg->find(text), std::string::npos) << text;
    // the x axis spans the data widened to 1..500: decades 1, 10, 100 labelled, not 1000
    EXPECT_EQ(svg->find(">1000</text>"), std::string::npos);
    const std::vector<unsigned> strokes = path_colours(*svg, "stroke"), fills = path_colours(*svg, "fill");
    // each series: its line, and the legend's sample of it
    EXPECT_EQ(count(strokes, 0x0072B2), 2u);
    EXPECT_EQ(count(strokes, 0xD55E00), 2u);
    EXPECT_EQ(count(strokes, 0x009E73), 2u);
    // markers: one path per series, and the legend's marker; gamma has none
    EXPECT_EQ(count(fills, 0x0072B2), 2u);
    EXPECT_EQ(count(fills, 0xD55E00), 2u);
    EXPECT_EQ(count(fills, 0x009E73), 0u);
}

TEST(LineChart, ANonFiniteOrNonPositivePointBreaksTheLine) {
    Canvas canvas(480, 320);
    LineChart chart;
    chart.log_y = true;
    chart.series = {{"broken", {1, 2, 3, 4, 5, 6}, {1, 2, NAN, 4, -1, 6}, true, false}};
    draw_line_chart(canvas, chart, {0, 0, 480, 320});
    std::string error;
    std::optional<std::string> svg = canvas.render(ImageFormat::svg, error);
    ASSERT_TRUE(svg) << error;
    // runs {1, 2} and {4}, {6}: one path of two points (single points draw no
    // line), and the legend's sample
    EXPECT_EQ(count(path_colours(*svg, "stroke"), 0x0072B2), 2u);
}

TEST(BarChart, BarsHaveTheirGroupsColoursWhereTheLayoutPutsThem) {
    BarChart chart;
    chart.title = "Reproducibility";
    chart.value_title = "fraction";
    chart.categories = {"lfemur.rx", "ltibia.rx", "lfoot.rx"};
    chart.groups = {"ours", "paper"};
    chart.values = {{0.9, 0.5, 0.7}, {0.8, NAN, 0.6}};
    chart.value_range = {{0.0, 1.0}};
    chart.reference = ReferenceLine{0.82, "paper: 0.82"};
    const Rect area{0, 0, 400, 300};
    Canvas canvas(400, 300);
    canvas.fill_rect(area, white);
    draw_bar_chart(canvas, chart, area);
    const BarChartLayout layout = bar_chart_layout(canvas, chart, area);
    std::string error;
    std::optional<std::string> png = canvas.render(ImageFormat::png, error, 1);
    ASSERT_TRUE(png) << error;
    test::Image image(*png);
    ASSERT_EQ(image.width(), 400);
    auto centre = [&](std::size_t g, std::size_t c, double v) {
        Rect r = layout.bar_rect(g, c, 2, v);
        return image.pixel(static_cast<int>(r.x + r.width / 2), static_cast<int>(r.y + r.height / 2));
    };
    EXPECT_EQ(centre(0, 0, 0.9), 0x0072B2u);
    EXPECT_EQ(centre(0, 1, 0.5), 0x0072B2u);
    EXPECT_EQ(centre(1, 2, 0.6), 0xD55E00u);
    // bar (1, 1) is NaN: no bar, the background shows
    EXPECT_EQ(centre(1, 1, 0.5), 0xffffffu);
    // a bar's height is its value on the axis: 0.5 of a 0..1 axis is half the plot
    EXPECT_DOUBLE_EQ(layout.bar_rect(0, 1, 2, 0.5).height, layout.plot.height / 2);
    // above the 0.5 bar, inside the plot but clear of the 0.82 line: background
    Rect r = layout.bar_rect(0, 1, 2, 0.5);
    EXPECT_EQ(image.pixel(static_cast<int>(r.x + r.width / 2), static_cast<int>(layout.value(0.65))), 0xffffffu);
    // long labels are turned
    EXPECT_TRUE(layout.rotated == (canvas.text_width("lfemur.rx", 9) > layout.band * 0.95));
    std::optional<std::string> svg = canvas.render(ImageFormat::svg, error);
    ASSERT_TRUE(svg);
    EXPECT_NE(svg->find(">paper: 0.82</text>"), std::string::npos);
    EXPECT_NE(svg->find(">ltibia.rx</text>"), std::string::npos);
}

}  // namespace
}  // namespace hal::plot
