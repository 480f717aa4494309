#include "lsp/publish.hpp"

#include "lsp/uri.hpp"

namespace hal::lsp {
namespace {

Position position_in(const SourceFile& file, std::uint32_t offset) {
    offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(file.text().size()));
    LineColumn at = file.locate(offset);
    std::uint32_t start = file.line_offset(at.line);
    Position p = position_at(file.text().substr(start, offset - start), offset - start);
    p.line = at.line - 1;
    return p;
}

}  // namespace

Range range_of(const SourceFile& file, Span span) {
    return {position_in(file, span.begin), position_in(file, span.end)};
}

nlohmann::json to_json(Position p) { return {{"line", p.line}, {"character", p.character}}; }
nlohmann::json to_json(Range r) { return {{"start", to_json(r.start)}, {"end", to_json(r.end)}}; }

std::map<std::string, nlohmann::json> lsp_diagnostics(const cli::FrontEnd& front, const std::string& main_uri) {
    std::map<std::string, nlohmann::json> out;
    out[main_uri] = nlohmann::json::array();
    const SourceFile& main = front.file();
    auto uri_of = [&](const SourceFile& file) { return &file == &main ? main_uri : uri_of_path(file.path()); };
    for (const Diagnostic& d : front.diagnostics.sorted()) {
        const SourceFile& file = d.file ? *d.file : main;
        std::string uri = uri_of(file);
        Range range = range_of(file, d.span);
        nlohmann::json related = nlohmann::json::array();
        for (const Note& note : d.notes) {
            const SourceFile& where = note.file ? *note.file : file;
            Range at = note.span ? range_of(where, *note.span) : range;
            related.push_back({{"location", {{"uri", note.span ? uri_of(where) : uri}, {"range", to_json(at)}}},
                               {"message", note.message}});
        }
        nlohmann::json item = {{"range", to_json(range)},
                               {"severity", d.severity == Severity::error ? 1 : 2},
                               {"code", d.code},
                               {"source", "hal"},
                               {"message", d.message}};
        if (!related.empty()) item["relatedInformation"] = std::move(related);
        auto& list = out[uri];
        if (list.is_null()) list = nlohmann::json::array();
        list.push_back(std::move(item));
    }
    return out;
}

}  // namespace hal::lsp
