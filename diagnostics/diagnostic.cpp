#include "diagnostics/diagnostic.hpp"

#include <algorithm>

namespace hal {

Diagnostic& Diagnostics::error(std::string code, Span span, std::string message) {
    items_.push_back({Severity::error, std::move(code), std::move(message), span, {}});
    return items_.back();
}

std::vector<Diagnostic> Diagnostics::sorted() const {
    std::vector<Diagnostic> result = items_;
    std::stable_sort(result.begin(), result.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return a.span.begin < b.span.begin;
    });
    return result;
}

bool Diagnostics::has_errors() const {
    return std::any_of(items_.begin(), items_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}

}  // namespace hal
