// The documents the editor has open, as the editor has them: text kept in
// sync by full and incremental changes (textDocument/didChange).
//
// Positions are LSP's: a 0-based line and a 0-based character counted in
// UTF-16 code units from the start of the line. Lines end at LF (the
// notation's line break; a CR before it is the last character of its line).
// Text that is not UTF-8 is still accepted: every byte that is not a UTF-8
// continuation byte counts one unit, a lead byte of a 4-byte sequence two.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace hal::lsp {

struct Position {
    std::uint32_t line = 0;
    std::uint32_t character = 0;  // UTF-16 code units
    bool operator==(const Position&) const = default;
};

struct Range {
    Position start, end;
};

// The byte offset of `p` in `text`; a line past the end gives text.size(), a
// character past its line's end gives the end of the line (before its LF).
std::size_t offset_at(std::string_view text, Position p);

// The position of byte `offset` (clamped to text.size()); an offset inside a
// multi-byte character counts the character as started.
Position position_at(std::string_view text, std::size_t offset);

struct Document {
    std::string uri;
    std::string text;
    std::int64_t version = 0;
};

class Documents {
public:
    void open(const std::string& uri, std::int64_t version, std::string text);
    void close(const std::string& uri);
    // The whole text replaced. Returns false when the document is not open.
    bool replace(const std::string& uri, std::int64_t version, std::string text);
    // [range) replaced by `text`. Returns false when the document is not open.
    bool edit(const std::string& uri, Range range, std::string_view text);
    bool set_version(const std::string& uri, std::int64_t version);

    const Document* find(const std::string& uri) const;
    const std::map<std::string, Document>& all() const { return documents_; }

private:
    std::map<std::string, Document> documents_;
};

}  // namespace hal::lsp
