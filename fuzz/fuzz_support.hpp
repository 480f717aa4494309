// What the fuzz targets share (fuzz/*.cpp, docs/fuzzing.md). Each target is
// one LLVMFuzzerTestOneInput: linked with libFuzzer (-fsanitize=fuzzer) in
// the fuzz build, and with fuzz/replay_main.cpp in every build, where ctest
// replays tests/fuzz/<target>/ through it. A target returns normally when the
// library handled the input (accepted it, or rejected it with diagnostics);
// anything else — a broken contract the target checks, a crash, a sanitizer
// report — aborts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/render.hpp"
#include "diagnostics/source_file.hpp"

namespace hal::fuzz {

// A broken contract: says which, aborts (libFuzzer keeps the input).
[[noreturn]] inline void fail(const char* what, const std::string& detail = {}) {
    std::fprintf(stderr, "fuzz contract broken: %s%s%s\n", what, detail.empty() ? "" : ": ", detail.c_str());
    std::abort();
}

inline void require(bool condition, const char* what, const std::string& detail = {}) {
    if (!condition) fail(what, detail);
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

// A file of the source tree (HAL_SOURCE_DIR), read whole; aborts when absent
// (the targets' fixed inputs are part of the repository).
inline std::string source_text(const std::string& relative) {
    std::filesystem::path path = std::filesystem::path(HAL_SOURCE_DIR) / relative;
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot read a file of the source tree", path.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Every diagnostic of a rejected input must point inside its file, carry a
// code and a message, and render as text and JSON (what hal prints).
inline void require_renderable(const SourceFile& file, const Diagnostics& diagnostics) {
    std::ostringstream sink;
    for (const Diagnostic& d : diagnostics.items()) {
        const SourceFile& own = d.file ? *d.file : file;
        require(d.span.begin <= d.span.end && d.span.end <= own.text().size(), "diagnostic span inside its file",
                d.code + " " + d.message);
        require(!d.code.empty() && !d.message.empty(), "diagnostic with a code and a message", d.message);
        for (const Note& n : d.notes)
            if (n.span) require(n.span->end <= (n.file ? n.file : &own)->text().size(), "note span inside its file", n.message);
        render_text(sink, file, d);
        render_json(sink, file, d);
    }
}

}  // namespace hal::fuzz
