// Diagnostics as JSON values, with nlohmann-json: what `hal check
// --format=json` writes (render_json is the one-object form). Keys keep the
// order they are written in (ordered_json); dump_json writes compact JSON
// and turns every byte that is not part of valid UTF-8 (in a path, or a
// message quoting the source) into U+FFFD, so the output is always JSON.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"

namespace hal {

// {"file","line","column","end_line","end_column","severity","code",
// "message","notes":[{"message"[,"file"],"line","column"}]}: `file` is the
// file the diagnostic is about unless d.file names another; a note has its
// own "file" when it is in another file than the diagnostic.
nlohmann::ordered_json diagnostic_json(const SourceFile& file, const Diagnostic& d);

// A problem without a source position (a file that cannot be read, a bad
// option) in the place of a diagnostic: {"file","severity":"error","message"},
// without "file" when `file` is empty (the problem is about no single file).
nlohmann::ordered_json plain_error_json(const std::string& file, const std::string& message);

std::string dump_json(const nlohmann::ordered_json& value);

}  // namespace hal
