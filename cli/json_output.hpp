// --format=json for every command: one JSON document, written with
// nlohmann-json on one line followed by a newline (the form of hal check
// --format=json, docs/diagnostics.md). Keys keep the order they are written
// in. Numbers are written as fmt's "{}" writes them, so a report reads the
// same as before the library: a whole number without ".0" (175, not 175.0),
// other values in their shortest form that reads back exactly; a value that
// is not finite is null (JSON has no NaN).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hal::cli {

using Json = nlohmann::ordered_json;

// The document as text, with its newline.
std::string json_text(const Json& document);

// json_text(document) on standard output.
void print_json(const Json& document);

// What a command prints instead of its report for one input when it fails:
// {"file":..,"errors":N,"diagnostics":[..]} (hal check's object for a file).
Json file_problems_json(const std::string& file, const std::vector<Json>& problems);

// Adds "errors" and "diagnostics" to a report that is still printed although
// the command fails (hal diff --fail-above, hal compress-bench with a clip
// that could not be read).
void add_problems(Json& report, const std::vector<Json>& problems);

}  // namespace hal::cli
