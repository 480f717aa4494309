#include "lsp/documents.hpp"

#include <algorithm>

namespace hal::lsp {
namespace {

// UTF-16 units of the character starting with byte `b` (0 for a continuation byte).
unsigned units_of(unsigned char b) {
    if ((b & 0xC0) == 0x80) return 0;
    return b >= 0xF0 ? 2 : 1;
}

std::size_t line_start(std::string_view text, std::uint32_t line, bool& past_end) {
    std::size_t at = 0;
    past_end = false;
    for (std::uint32_t l = 0; l < line; ++l) {
        std::size_t lf = text.find('\n', at);
        if (lf == std::string_view::npos) {
            past_end = true;
            return text.size();
        }
        at = lf + 1;
    }
    return at;
}

}  // namespace

std::size_t offset_at(std::string_view text, Position p) {
    bool past_end = false;
    std::size_t at = line_start(text, p.line, past_end);
    if (past_end) return text.size();
    std::uint32_t units = 0;
    while (at < text.size() && text[at] != '\n' && units < p.character) {
        unsigned u = units_of(static_cast<unsigned char>(text[at]));
        if (units + u > p.character) break;  // inside a surrogate pair: before the character
        units += u;
        ++at;
        // its continuation bytes
        while (at < text.size() && text[at] != '\n' && units_of(static_cast<unsigned char>(text[at])) == 0) ++at;
    }
    return at;
}

Position position_at(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    Position p;
    std::size_t start = 0;
    for (std::size_t i = 0; i < offset; ++i)
        if (text[i] == '\n') {
            ++p.line;
            start = i + 1;
        }
    for (std::size_t i = start; i < offset; ++i) p.character += units_of(static_cast<unsigned char>(text[i]));
    return p;
}

void Documents::open(const std::string& uri, std::int64_t version, std::string text) {
    documents_[uri] = Document{uri, std::move(text), version};
}

void Documents::close(const std::string& uri) { documents_.erase(uri); }

bool Documents::replace(const std::string& uri, std::int64_t version, std::string text) {
    auto it = documents_.find(uri);
    if (it == documents_.end()) return false;
    it->second.text = std::move(text);
    it->second.version = version;
    return true;
}

bool Documents::edit(const std::string& uri, Range range, std::string_view text) {
    auto it = documents_.find(uri);
    if (it == documents_.end()) return false;
    std::string& doc = it->second.text;
    std::size_t begin = offset_at(doc, range.start);
    std::size_t end = offset_at(doc, range.end);
    if (end < begin) std::swap(begin, end);
    doc.replace(begin, end - begin, text);
    return true;
}

bool Documents::set_version(const std::string& uri, std::int64_t version) {
    auto it = documents_.find(uri);
    if (it == documents_.end()) return false;
    it->second.version = version;
    return true;
}

const Document* Documents::find(const std::string& uri) const {
    auto it = documents_.find(uri);
    return it == documents_.end() ? nullptr : &it->second;
}

}  // namespace hal::lsp
