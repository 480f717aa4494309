#include "cli/problems.hpp"

#include "diagnostics/json.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {

void Problems::error(const std::string& message, const std::string& file) {
    ++count_;
    render_plain_error(text_, message);
    if (json_) objects_.push_back(plain_error_json(file, message));
}

void Problems::diagnostics(const SourceFile& file, const std::vector<Diagnostic>& sorted) {
    count_ += sorted.size();
    for (const Diagnostic& d : sorted) {
        if (json_) objects_.push_back(diagnostic_json(file, d));
        else render_text(text_, file, d);
    }
}

}  // namespace hal::cli
