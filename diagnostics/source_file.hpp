// A source text held in memory with its line table: maps byte offsets to
// 1-based line and column (columns count UTF-8 code points, tabs count one;
// a UTF-8 byte order mark at the start is not part of line 1).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics/diagnostic.hpp"

namespace hal {

struct LineColumn {
    std::uint32_t line = 1;    // 1-based
    std::uint32_t column = 1;  // 1-based, in code points
};

// Contract: the text is shorter than 4 GiB (offsets are 32-bit). The text
// never changes; copies share it.
class SourceFile {
public:
    SourceFile(std::string path, std::string text);
    // A text held by `owner` (a mapped file, say), which keeps it alive for as
    // long as any copy of this SourceFile exists.
    SourceFile(std::string path, std::shared_ptr<const void> owner, std::string_view text);

    const std::string& path() const { return path_; }
    std::string_view text() const { return text_; }

    // Byte offset of a view that points into text(). Contract: `piece` is a
    // sub-view of text() (or an empty view at its end).
    std::uint32_t offset_of(std::string_view piece) const;
    // The span of such a view.
    Span span_of(std::string_view piece) const {
        std::uint32_t begin = offset_of(piece);
        return {begin, begin + static_cast<std::uint32_t>(piece.size())};
    }

    LineColumn locate(std::uint32_t offset) const;
    // Byte offset where 1-based line `line` starts.
    std::uint32_t line_offset(std::uint32_t line) const { return line_starts_.at(line - 1); }
    // The text of 1-based line `line`, without its line break.
    std::string_view line_text(std::uint32_t line) const;
    std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }

private:
    void index_lines();

    std::string path_;
    std::shared_ptr<const void> owner_;  // holds the bytes text_ views
    std::string_view text_;
    std::vector<std::uint32_t> line_starts_;
};

// Whether two strings are equal ignoring ASCII letter case.
bool equals_ignoring_case(std::string_view a, std::string_view b);

// Counts the code points in `bytes` (bytes that are not UTF-8 continuation
// bytes); any byte string is accepted.
std::uint32_t count_code_points(std::string_view bytes);

}  // namespace hal
