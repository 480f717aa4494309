// Where a writer's text goes: appended to a buffer that is either kept whole
// (the text as a string) or handed on in chunks of about `chunk` bytes, so a
// large file is written through a bounded buffer.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <utility>

namespace hal::runtime {

class TextSink {
public:
    // Keeps the text whole: take it with text() at the end.
    TextSink() = default;
    // Hands each full chunk to `drain` (in order), and the rest on flush().
    explicit TextSink(std::function<void(std::string_view)> drain, std::size_t chunk = std::size_t{1} << 20)
        : drain_(std::move(drain)), chunk_(chunk) {
        text_.reserve(chunk_ + 65536);
    }

    // The buffer to append to; call maybe_flush() between appends.
    std::string& text() { return text_; }
    void maybe_flush() {
        if (drain_ && text_.size() >= chunk_) flush();
    }
    void flush() {
        if (!drain_ || text_.empty()) return;
        drain_(text_);
        text_.clear();
    }

private:
    std::function<void(std::string_view)> drain_;
    std::size_t chunk_ = 0;
    std::string text_;
};

}  // namespace hal::runtime
