#include "diagnostics/render.hpp"
#include "diagnostics/json.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hal {
namespace {

const char* severity_name(Severity s) { return s == Severity::error ? "error" : "warning"; }

// The source line of `span`, then an underline: '^' under its first code
// point, '~' under the rest of it on that line. Tabs in the source are
// repeated in the underline so the two stay aligned.
bool is_control(unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7f; }

// `text` with control bytes (but tabs) written \xNN, so nothing a file holds
// reaches the terminal raw.
std::string escaped(std::string_view text) {
    std::string out;
    for (char ch : text) {
        unsigned char c = static_cast<unsigned char>(ch);
        if (is_control(c)) out += fmt::format("\\x{:02x}", c);
        else out += ch;
    }
    return out;
}

void render_excerpt(std::ostream& out, const SourceFile& file, Span span) {
    LineColumn at = file.locate(span.begin);
    std::string_view line = file.line_text(at.line);
    std::string gutter = std::to_string(at.line);
    std::string blank(gutter.size(), ' ');
    out << ' ' << gutter << " | " << escaped(line) << '\n';

    std::uint32_t line_begin = file.line_offset(at.line);
    std::size_t before = std::min<std::size_t>(span.begin - line_begin, line.size());
    std::string marks;
    for (std::size_t i = 0; i < before; ++i) {
        unsigned char c = static_cast<unsigned char>(line[i]);
        if (is_control(c)) marks += "    ";  // as wide as its \xNN
        else if ((c & 0xC0) != 0x80) marks += c == '\t' ? '\t' : ' ';
    }
    std::size_t end = std::min<std::size_t>(span.end - line_begin, line.size());
    std::string_view marked = end > before ? line.substr(before, end - before) : std::string_view();
    std::uint32_t width = count_code_points(marked);
    for (char c : marked) width += is_control(static_cast<unsigned char>(c)) ? 3 : 0;
    marks += '^';
    if (width > 1) marks.append(width - 1, '~');
    out << ' ' << blank << " | " << marks << '\n';
}

}  // namespace

void render_text(std::ostream& out, const SourceFile& rendered, const Diagnostic& d) {
    const SourceFile& file = d.file ? *d.file : rendered;
    LineColumn at = file.locate(d.span.begin);
    out << fmt::format("{}:{}:{}: {}[{}]: {}\n", file.path(), at.line, at.column,
                       severity_name(d.severity), d.code, escaped(d.message));
    render_excerpt(out, file, d.span);
    for (const Note& note : d.notes) {
        if (note.span) {
            const SourceFile& where = note.file ? *note.file : file;
            LineColumn n = where.locate(note.span->begin);
            out << fmt::format("{}:{}:{}: note: {}\n", where.path(), n.line, n.column, escaped(note.message));
            render_excerpt(out, where, *note.span);
        } else {
            out << "note: " << escaped(note.message) << '\n';
        }
    }
}

std::string json_quote(std::string_view text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) out += fmt::format("\\u{:04x}", c);
                else out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

nlohmann::ordered_json diagnostic_json(const SourceFile& rendered, const Diagnostic& d) {
    const SourceFile& file = d.file ? *d.file : rendered;
    LineColumn at = file.locate(d.span.begin);
    LineColumn end = file.locate(d.span.end);
    nlohmann::ordered_json notes = nlohmann::ordered_json::array();
    for (const Note& note : d.notes) {
        nlohmann::ordered_json n = {{"message", note.message}};
        if (note.span) {
            const SourceFile& where = note.file ? *note.file : file;
            LineColumn p = where.locate(note.span->begin);
            if (&where != &file) n["file"] = where.path();
            n["line"] = p.line;
            n["column"] = p.column;
        }
        notes.push_back(std::move(n));
    }
    return {{"file", file.path()},     {"line", at.line},
            {"column", at.column},     {"end_line", end.line},
            {"end_column", end.column}, {"severity", severity_name(d.severity)},
            {"code", d.code},          {"message", d.message},
            {"notes", std::move(notes)}};
}

std::string dump_json(const nlohmann::ordered_json& value) {
    return value.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void render_json(std::ostream& out, const SourceFile& rendered, const Diagnostic& d) {
    out << dump_json(diagnostic_json(rendered, d));
}

void render_plain_error(std::ostream& out, const std::string& message) {
    out << "hal: error: " << message << '\n';
}

nlohmann::ordered_json plain_error_json(const std::string& file, const std::string& message) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    if (!file.empty()) object["file"] = file;
    object["severity"] = "error";
    object["message"] = message;
    return object;
}

}  // namespace hal
