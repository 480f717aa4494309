// Helpers shared by the unit tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"

namespace hal::test {

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The bundled examples/*.hal, sorted by name.
inline std::vector<std::filesystem::path> example_scripts() {
    std::vector<std::filesystem::path> result;
    for (const auto& entry : std::filesystem::directory_iterator(HAL_EXAMPLES_DIR))
        if (entry.path().extension() == ".hal") result.push_back(entry.path());
    std::sort(result.begin(), result.end());
    return result;
}

// "line:col CODE" for each diagnostic, in position order.
inline std::vector<std::string> codes_at(const SourceFile& file, const Diagnostics& d) {
    std::vector<std::string> out;
    for (const Diagnostic& x : d.sorted()) {
        LineColumn at = file.locate(x.span.begin);
        out.push_back(std::to_string(at.line) + ":" + std::to_string(at.column) + " " + x.code);
    }
    return out;
}

}  // namespace hal::test
