#include "diagnostics/source_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace hal {

SourceFile::SourceFile(std::string path, std::string text) : path_(std::move(path)) {
    auto owned = std::make_shared<const std::string>(std::move(text));
    text_ = *owned;
    owner_ = std::move(owned);
    index_lines();
}

SourceFile::SourceFile(std::string path, std::shared_ptr<const void> owner, std::string_view text)
    : path_(std::move(path)), owner_(std::move(owner)), text_(text) {
    index_lines();
}

void SourceFile::index_lines() {
    // a UTF-8 byte order mark is not part of line 1: columns start after it
    line_starts_.push_back(text_.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0);
    const char* const begin = text_.data();
    const char* const end = begin + text_.size();
    for (const char* p = begin; p < end;) {
        const void* found = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        if (!found) break;
        p = static_cast<const char*>(found) + 1;
        line_starts_.push_back(static_cast<std::uint32_t>(p - begin));
    }
}

std::uint32_t SourceFile::offset_of(std::string_view piece) const {
    return static_cast<std::uint32_t>(piece.data() - text_.data());
}

LineColumn SourceFile::locate(std::uint32_t offset) const {
    offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
    offset = std::max(offset, line_starts_[0]);
    auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    auto index = static_cast<std::uint32_t>(next - line_starts_.begin()) - 1;
    std::string_view before(text_.data() + line_starts_[index], offset - line_starts_[index]);
    return {index + 1, count_code_points(before) + 1};
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
    if (line == 0 || line > line_starts_.size()) return {};
    std::uint32_t begin = line_starts_[line - 1];
    std::uint32_t end = line < line_starts_.size() ? line_starts_[line] - 1
                                                   : static_cast<std::uint32_t>(text_.size());
    std::string_view result(text_.data() + begin, end - begin);
    if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
    return result;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

std::uint32_t count_code_points(std::string_view bytes) {
    std::uint32_t count = 0;
    for (unsigned char c : bytes)
        if ((c & 0xC0) != 0x80) ++count;
    return count;
}

}  // namespace hal
