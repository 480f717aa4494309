// file: URIs and the paths they name (RFC 8089, as editors send them:
// "file:///home/a/walk%20slow.hal").
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hal::lsp {

// The path of a file: URI, percent-decoded; nullopt for any other scheme
// or a host other than empty or "localhost".
std::optional<std::string> path_of_uri(std::string_view uri);

// The file: URI of an absolute path (relative paths are made absolute
// against the current directory), percent-encoding all but unreserved
// characters and '/'.
std::string uri_of_path(const std::string& path);

}  // namespace hal::lsp
