// A figure: a page of width × height points drawn with cairo, written as SVG
// or PNG, chosen by the output file's extension.
//
// Drawing calls are kept as a display list (rectangles, lines, paths, discs,
// texts, clips); rendering replays the list onto a cairo SVG or image surface
// in memory, and write() puts the bytes in a temporary sibling of the output
// and renames it, so a file is written whole or not at all. (Not a cairo
// recording surface: cairo 1.16 never frees one that was replayed onto an
// SVG surface.) Coordinates: points, origin at the top left,
// y downward. Colours are sRGB in [0, 1].
//
// Text is drawn with cairo's "sans-serif" face, sizes in points. cairo's SVG
// output draws glyphs as outlines, which no reader can search or select; so
// every text() call is also written, after the drawing, as an SVG <text>
// element with fill-opacity 0 at the same place and size (a text layer, as in
// scanned PDFs): the figure's words can be found, copied and tested.
//
// PNG: pixels_per_point pixels per point (default 2), on a white background;
// the image is ceil(width × ppp) × ceil(height × ppp) pixels. SVG: the page
// is width × height points ("pt" units), transparent where nothing is drawn
// (every figure of figures/ paints a white background first).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace hal::plot {

struct Colour {
    double r = 0, g = 0, b = 0, a = 1;
};
// From 0xRRGGBB.
constexpr Colour rgb(unsigned hex, double alpha = 1) {
    return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, alpha};
}
inline constexpr Colour black = rgb(0x000000), white = rgb(0xffffff), grey = rgb(0x808080);

struct Point {
    double x = 0, y = 0;
};
struct Rect {
    double x = 0, y = 0, width = 0, height = 0;
    double right() const { return x + width; }
    double bottom() const { return y + height; }
};

enum class ImageFormat { svg, png };

// The format a path's extension names (".svg" or ".png", any case), if any.
std::optional<ImageFormat> image_format_of(std::string_view path);

// Where a text's anchor point is: horizontally start / middle / end of the
// text, vertically its baseline, its middle (half the ascent of digits and
// capitals) or its top.
enum class HAlign { start, middle, end };
enum class VAlign { baseline, middle, top };

struct TextStyle {
    double size = 10;  // points
    Colour colour = black;
    HAlign h = HAlign::start;
    VAlign v = VAlign::baseline;
    double rotation_degrees = 0;  // counter-clockwise on the page, around the anchor
    bool bold = false;
};

class Canvas {
public:
    // Contract: width > 0, height > 0 (points).
    Canvas(double width, double height);
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    double width() const { return width_; }
    double height() const { return height_; }

    void fill_rect(const Rect& r, const Colour& c);
    void stroke_rect(const Rect& r, const Colour& c, double line_width = 1);
    void line(Point a, Point b, const Colour& c, double line_width = 1, bool dashed = false);
    // An open polyline through `points` (nothing when fewer than 2), one path.
    void polyline(const std::vector<Point>& points, const Colour& c, double line_width = 1.5);
    void circle(Point centre, double radius, const Colour& fill);
    // Filled discs at every point, drawn as one path.
    void circles(const std::vector<Point>& centres, double radius, const Colour& fill);

    // Drawing between push_clip and its pop_clip is clipped to `r`.
    void push_clip(const Rect& r);
    void pop_clip();

    void text(Point anchor, std::string_view text, const TextStyle& style = {});
    // The advance width of `text` in points at `size`.
    double text_width(std::string_view text, double size, bool bold = false);

    // The page rendered to bytes. nullopt with `error` set when cairo fails.
    std::optional<std::string> render(ImageFormat format, std::string& error, double pixels_per_point = 2) const;

    // Renders in the format of path's extension and replaces `path` with it
    // (temporary sibling path + ".hal-tmp", then rename). False, with a short
    // message in `error` ("'x.pdf': a figure is written as .svg or .png"),
    // when the extension is neither, cairo fails or the file cannot be
    // written; `path` is then as it was. Never throws.
    bool write(const std::string& path, std::string& error, double pixels_per_point = 2) const;

private:
    enum class Op { fill_rect, stroke_rect, line, polyline, discs, text, push_clip, pop_clip };
    struct Command {
        Op op;
        Colour colour;
        double width = 1;            // line width; disc radius
        bool dashed = false;
        std::vector<Point> points;   // rect: corner and size; line: two ends; ...
        std::string text;
        TextStyle style;
    };
    double width_, height_;
    std::vector<Command> commands_;
    cairo_surface_t* measure_surface_ = nullptr;  // for text_width
    cairo_t* measure_ = nullptr;

    void replay(cairo_t* cr) const;
};

// Frees cairo's and fontconfig's process-wide caches (fonts, patterns, the
// font configuration), which they otherwise keep until exit — and which
// LeakSanitizer reports. Call it once at the end of a program that drew
// text, when no Canvas exists any more and none will be made (hal measure
// does, after writing its figure; the unit tests do, in a global TearDown).
void release_caches();

}  // namespace hal::plot
