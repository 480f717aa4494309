// The one vocabulary every stage reports problems in: a diagnostic is a
// severity, a stable code (documented in docs/diagnostics.md), a short
// lower-case message, the byte span it is about, and optional notes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hal {

class SourceFile;

// Half-open byte range [begin, end) in a SourceFile's text.
struct Span {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
};

enum class Severity { error, warning };

struct Note {
    std::string message;
    std::optional<Span> span;          // a second place, if any
    const SourceFile* file = nullptr;  // the file of `span` when it is not the diagnostic's
};

struct Diagnostic {
    Severity severity = Severity::error;
    std::string code;  // e.g. "E041"
    std::string message;
    Span span;
    std::vector<Note> notes;
    // The file `span` is in, when it is not the one the diagnostics are
    // rendered against (an imported script's, notation 2).
    const SourceFile* file = nullptr;
};

// Collects diagnostics in the order they are found; sorted() orders them by
// position (stable, so problems found at one place keep their order).
class Diagnostics {
public:
    Diagnostic& error(std::string code, Span span, std::string message);
    void add(Diagnostic d) { items_.push_back(std::move(d)); }

    const std::vector<Diagnostic>& items() const { return items_; }
    Diagnostic& back() { return items_.back(); }  // contract: not empty
    // Ordered by file (the rendered file first, then others as they first
    // appear), then by position.
    std::vector<Diagnostic> sorted() const;
    bool has_errors() const;
    std::size_t size() const { return items_.size(); }

private:
    std::vector<Diagnostic> items_;
};

}  // namespace hal
