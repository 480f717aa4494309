// File access for the commands: whole-file reads, and writes that never
// leave a partial file behind (write a sibling temporary, then rename).
#pragma once

#include <optional>
#include <string>

#include "diagnostics/source_file.hpp"

namespace hal::cli {

// Reads `path` ("-" is standard input). On failure returns nullopt and sets
// `error` to a short message naming the file.
std::optional<std::string> read_file(const std::string& path, std::string& error);

// Reads a script ("-" is standard input, named <stdin> in diagnostics). On
// failure reports "hal: error: ..." on standard error and returns nullopt.
std::optional<SourceFile> read_source(const std::string& path);

// Replaces `path` with `contents` atomically. Returns false and sets `error`
// on failure, leaving `path` as it was.
bool write_file_atomically(const std::string& path, const std::string& contents, std::string& error);

}  // namespace hal::cli
