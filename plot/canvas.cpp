#include "plot/canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace hal::plot {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

std::string xml_escape(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    return buffer;
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
    if (s.size() < suffix.size()) return false;
    for (std::size_t i = 0; i < suffix.size(); ++i) {
        char c = s[s.size() - suffix.size() + i];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != suffix[i]) return false;
    }
    return true;
}

void set_colour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

}  // namespace

std::optional<ImageFormat> image_format_of(std::string_view path) {
    if (ends_with_ci(path, ".svg")) return ImageFormat::svg;
    if (ends_with_ci(path, ".png")) return ImageFormat::png;
    return std::nullopt;
}

namespace {

void select_font(cairo_t* cr, double size, bool bold) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

// The offset from a text's anchor to the start of its baseline, in the text's
// (turned) frame.
Point text_offset(cairo_t* cr, const std::string& text, const TextStyle& style) {
    select_font(cr, style.size, style.bold);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    const double dx = style.h == HAlign::start ? 0 : style.h == HAlign::middle ? -e.x_advance / 2 : -e.x_advance;
    const double cap = 0.72 * style.size;  // the height of capitals and digits, about, for sans faces
    const double dy = style.v == VAlign::baseline ? 0 : style.v == VAlign::middle ? cap / 2 : cap;
    return {dx, dy};
}

}  // namespace

Canvas::Canvas(double width, double height) : width_(width), height_(height) {
    measure_surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    measure_ = cairo_create(measure_surface_);
}

Canvas::~Canvas() {
    cairo_destroy(measure_);
    cairo_surface_destroy(measure_surface_);
}

void Canvas::fill_rect(const Rect& r, const Colour& c) {
    commands_.push_back({Op::fill_rect, c, 1, false, {{r.x, r.y}, {r.width, r.height}}, {}, {}});
}

void Canvas::stroke_rect(const Rect& r, const Colour& c, double line_width) {
    commands_.push_back({Op::stroke_rect, c, line_width, false, {{r.x, r.y}, {r.width, r.height}}, {}, {}});
}

void Canvas::line(Point a, Point b, const Colour& c, double line_width, bool dashed) {
    commands_.push_back({Op::line, c, line_width, dashed, {a, b}, {}, {}});
}

void Canvas::polyline(const std::vector<Point>& points, const Colour& c, double line_width) {
    if (points.size() < 2) return;
    commands_.push_back({Op::polyline, c, line_width, false, points, {}, {}});
}

void Canvas::circle(Point centre, double radius, const Colour& fill) { circles({centre}, radius, fill); }

void Canvas::circles(const std::vector<Point>& centres, double radius, const Colour& fill) {
    if (centres.empty()) return;
    commands_.push_back({Op::discs, fill, radius, false, centres, {}, {}});
}

void Canvas::push_clip(const Rect& r) {
    commands_.push_back({Op::push_clip, {}, 1, false, {{r.x, r.y}, {r.width, r.height}}, {}, {}});
}

void Canvas::pop_clip() { commands_.push_back({Op::pop_clip, {}, 1, false, {}, {}, {}}); }

double Canvas::text_width(std::string_view text, double size, bool bold) {
    select_font(measure_, size, bold);
    std::string s(text);
    cairo_text_extents_t e;
    cairo_text_extents(measure_, s.c_str(), &e);
    return e.x_advance;
}

void Canvas::text(Point anchor, std::string_view text, const TextStyle& style) {
    if (text.empty()) return;
    commands_.push_back({Op::text, style.colour, 1, false, {anchor}, std::string(text), style});
}

void Canvas::replay(cairo_t* cr) const {
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    const double dash[] = {4, 3};
    for (const Command& c : commands_) {
        set_colour(cr, c.colour);
        cairo_set_line_width(cr, c.width);
        cairo_set_dash(cr, c.dashed ? dash : nullptr, c.dashed ? 2 : 0, 0);
        const std::vector<Point>& p = c.points;
        switch (c.op) {
        case Op::fill_rect:
            cairo_rectangle(cr, p[0].x, p[0].y, p[1].x, p[1].y);
            cairo_fill(cr);
            break;
        case Op::stroke_rect:
            cairo_rectangle(cr, p[0].x, p[0].y, p[1].x, p[1].y);
            cairo_stroke(cr);
            break;
        case Op::line:
        case Op::polyline:
            cairo_move_to(cr, p[0].x, p[0].y);
            for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, p[i].x, p[i].y);
            cairo_stroke(cr);
            break;
        case Op::discs:
            for (const Point& centre : p) {
                cairo_new_sub_path(cr);
                cairo_arc(cr, centre.x, centre.y, c.width, 0, 2 * std::numbers::pi);
            }
            cairo_fill(cr);
            break;
        case Op::text: {
            Point offset = text_offset(cr, c.text, c.style);
            cairo_save(cr);
            cairo_translate(cr, p[0].x, p[0].y);
            cairo_rotate(cr, -c.style.rotation_degrees * std::numbers::pi / 180);
            cairo_move_to(cr, offset.x, offset.y);
            cairo_show_text(cr, c.text.c_str());
            cairo_restore(cr);
            break;
        }
        case Op::push_clip:
            cairo_save(cr);
            cairo_rectangle(cr, p[0].x, p[0].y, p[1].x, p[1].y);
            cairo_clip(cr);
            break;
        case Op::pop_clip:
            cairo_restore(cr);
            break;
        }
    }
}

std::optional<std::string> Canvas::render(ImageFormat format, std::string& error, double pixels_per_point) const {
    std::string bytes;
    cairo_status_t status;
    if (format == ImageFormat::svg) {
        cairo_surface_t* svg = cairo_svg_surface_create_for_stream(append_to_string, &bytes, width_, height_);
        cairo_svg_surface_set_document_unit(svg, CAIRO_SVG_UNIT_PT);
        cairo_t* cr = cairo_create(svg);
        replay(cr);
        status = cairo_status(cr);
        cairo_destroy(cr);
        cairo_surface_finish(svg);
        if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(svg);
        cairo_surface_destroy(svg);
        if (status == CAIRO_STATUS_SUCCESS) {
            // the text layer (see canvas.hpp), before the closing tag
            std::string layer = "<g fill-opacity=\"0\" font-family=\"sans-serif\">\n";
            for (const Command& c : commands_) {
                if (c.op != Op::text) continue;
                const char* anchor = c.style.h == HAlign::start ? "start" : c.style.h == HAlign::middle ? "middle" : "end";
                const double cap = 0.72 * c.style.size;
                double dy = c.style.v == VAlign::baseline ? 0 : c.style.v == VAlign::middle ? cap / 2 : cap;
                // rotated text turns around its anchor; the baseline offset dy is in the turned frame
                layer += "<text x=\"0\" y=\"" + number(dy) + "\" font-size=\"" + number(c.style.size) +
                         "\" text-anchor=\"" + anchor + "\"" + (c.style.bold ? " font-weight=\"bold\"" : "") +
                         " transform=\"translate(" + number(c.points[0].x) + "," + number(c.points[0].y) + ")";
                if (c.style.rotation_degrees != 0) layer += " rotate(" + number(-c.style.rotation_degrees) + ")";
                layer += "\"";
                layer += ">" + xml_escape(c.text) + "</text>\n";
            }
            layer += "</g>\n";
            std::size_t end = bytes.rfind("</svg>");
            if (end == std::string::npos) {
                error = "cairo wrote no closing </svg>";
                return std::nullopt;
            }
            bytes.insert(end, layer);
        }
    } else {
        const int w = static_cast<int>(std::ceil(width_ * pixels_per_point - 1e-9));
        const int h = static_cast<int>(std::ceil(height_ * pixels_per_point - 1e-9));
        cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, std::max(w, 1), std::max(h, 1));
        cairo_t* cr = cairo_create(image);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        cairo_scale(cr, pixels_per_point, pixels_per_point);
        replay(cr);
        status = cairo_status(cr);
        cairo_destroy(cr);
        if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_write_to_png_stream(image, append_to_string, &bytes);
        cairo_surface_destroy(image);
    }
    if (status != CAIRO_STATUS_SUCCESS) {
        error = std::string("cairo: ") + cairo_status_to_string(status);
        return std::nullopt;
    }
    return bytes;
}

bool Canvas::write(const std::string& path, std::string& error, double pixels_per_point) const {
    std::optional<ImageFormat> format = image_format_of(path);
    if (!format) {
        error = "'" + path + "': a figure is written as .svg or .png";
        return false;
    }
    std::optional<std::string> bytes = render(*format, error, pixels_per_point);
    if (!bytes) {
        error = "cannot draw '" + path + "': " + error;
        return false;
    }
    const std::string temporary = path + ".hal-tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            error = "cannot write '" + path + "': " + std::strerror(errno);
            return false;
        }
        out.write(bytes->data(), static_cast<std::streamsize>(bytes->size()));
        out.flush();
        if (!out) {
            error = "cannot write '" + path + "': write error";
            std::remove(temporary.c_str());
            return false;
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        error = "cannot replace '" + path + "': " + std::strerror(errno);
        std::remove(temporary.c_str());
        return false;
    }
    return true;
}

void release_caches() {
    cairo_debug_reset_static_data();
    FcFini();
}

}  // namespace hal::plot
