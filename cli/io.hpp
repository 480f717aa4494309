// File access for the commands: whole-file reads, and writes that never
// leave a partial file behind (write a sibling temporary, then rename).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "diagnostics/source_file.hpp"

namespace hal::cli {

// Reads `path` ("-" is standard input). On failure returns nullopt and sets
// `error` to a short message naming the file.
std::optional<std::string> read_file(const std::string& path, std::string& error);

// Reads a capture or any large input as a SourceFile named `path`, without
// copying it: a regular file is mapped into memory (read-only; the mapping
// lives as long as the SourceFile and its copies), anything else ("-" is
// standard input, a pipe) is read whole. On failure returns nullopt and sets
// `error` as read_file does; a file of 4 GiB or more is refused.
std::optional<SourceFile> read_mapped(const std::string& path, std::string& error);

// Reads a script ("-" is standard input, named <stdin> in diagnostics). On
// failure reports "hal: error: ..." on standard error and returns nullopt.
std::optional<SourceFile> read_source(const std::string& path);

// The same, reporting nothing: on failure sets `error` ("cannot read ...").
std::optional<SourceFile> read_source(const std::string& path, std::string& error);

// How a file written in `folder` (the current folder when empty) names
// `target`: relative to the folder, lexically normal, '/' separators — or
// absolute when the relative path would climb to the root ("../../../x/y" from
// /a/b/c), which only holds where the two files are now. For a script's
// skeleton line and an AMC's "#!OML:ASF" header.
std::string path_reference(const std::string& target, const std::filesystem::path& folder);

// The action name a capture's file stem makes for its script: letters,
// digits, '_' and '-' kept, anything else '_', and "clip_" first unless it
// starts with a letter or '_'.
std::string action_name(const std::string& path);

// Replaces `path` with `contents` atomically. Returns false and sets `error`
// on failure, leaving `path` as it was.
bool write_file_atomically(const std::string& path, const std::string& contents, std::string& error);

// The same, with the contents produced piece by piece: `produce` is called
// once and hands each piece, in order, to the function it is given (a large
// file goes out through a bounded buffer, never whole in memory).
using TextPieces = std::function<void(std::string_view)>;
bool write_file_atomically(const std::string& path, const std::function<void(const TextPieces&)>& produce,
                           std::string& error);

}  // namespace hal::cli
