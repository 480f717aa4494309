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

// The same problem as a JSON object, in the place of a diagnostic (what
// --format=json prints for it): {"file":..,"severity":"error","message":..}.
void render_plain_error_json(std::ostream& out, const std::string& file, const std::string& message);

// JSON string literal with the required escapes.
std::string json_quote(std::string_view text);

}  // namespace hal
