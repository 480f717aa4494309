// Renders diagnostics for people (compiler style, with the source line and an
// underline) and for tools (JSON). The only place that formats a diagnostic.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"

namespace hal {

// file:line:col: error[CODE]: message
//    N | source line
//      |     ^~~~
//   note: ...
// `file` is the file the diagnostic is about unless d.file names another; a
// note's span is in the diagnostic's file unless note.file names another.
void render_text(std::ostream& out, const SourceFile& file, const Diagnostic& d);

// One JSON object (no trailing newline): {"file":..,"line":..,"column":..,
// "end_line":..,"end_column":..,"severity":..,"code":..,"message":..,"notes":[..]}
// (a note in another file than the diagnostic's has its own "file").
void render_json(std::ostream& out, const SourceFile& file, const Diagnostic& d);

// A problem that belongs to no source position (unreadable file, bad usage):
// "hal: error: message" on one line.
void render_plain_error(std::ostream& out, const std::string& message);

// The same problem as JSON is plain_error_json (diagnostics/json.hpp).

// JSON string literal with the required escapes, bytes of 0x20 and above as
// they are: for hal view's page (viewer/page.cpp, script_safe_json_string);
// the commands' JSON is written with nlohmann-json (diagnostics/json.hpp).
std::string json_quote(std::string_view text);

}  // namespace hal
