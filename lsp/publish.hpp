// The checker's diagnostics as LSP diagnostics: each with its range (in
// UTF-16 positions of its own file), severity, code, message, source "hal",
// and its notes as relatedInformation (a note without a place points at the
// diagnostic's own range). Diagnostics in an imported file go to that file's
// URI.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/script_front_end.hpp"
#include "diagnostics/source_file.hpp"
#include "lsp/documents.hpp"

namespace hal::lsp {

// The range of bytes [span) of `file` in LSP positions.
Range range_of(const SourceFile& file, Span span);

nlohmann::json to_json(Position p);
nlohmann::json to_json(Range r);

// URI → its diagnostics (a JSON array), in hal check's order. `main_uri`
// names the front end's main file; it is always present (possibly empty).
std::map<std::string, nlohmann::json> lsp_diagnostics(const cli::FrontEnd& front, const std::string& main_uri);

}  // namespace hal::lsp
