// Where a command's problems go. As text always: "hal: error: ..." lines and
// rendered diagnostics on a stream (standard error, or a per-file buffer when
// files are worked on in parallel). With --format=json also as JSON objects
// for the command's document (cli/json_output.hpp): a diagnostic as
// diagnostic_json, a problem without a position as plain_error_json
// (diagnostics/json.hpp); then diagnostics go to the JSON only, as for
// hal check --format=json, and plain errors to both.
#pragma once

#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"

namespace hal::cli {

class Problems {
public:
    explicit Problems(std::ostream& text = std::cerr, bool json = false) : text_(text), json_(json) {}

    // "hal: error: message"; in the JSON {"file","severity":"error","message"},
    // without "file" when `file` is empty (a problem of no single file).
    void error(const std::string& message, const std::string& file = {});

    // Each of `sorted` (already capped), rendered or as JSON.
    void diagnostics(const SourceFile& file, const std::vector<Diagnostic>& sorted);

    bool json() const { return json_; }
    std::ostream& text() { return text_; }
    // The JSON objects, in the order reported (empty without --format=json).
    const std::vector<nlohmann::ordered_json>& objects() const { return objects_; }
    // How many problems were reported (in either form).
    std::size_t count() const { return count_; }

private:
    std::ostream& text_;
    bool json_;
    std::vector<nlohmann::ordered_json> objects_;
    std::size_t count_ = 0;
};

}  // namespace hal::cli
