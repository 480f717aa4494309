#include "diagnostics/diagnostic.hpp"

#include <algorithm>

namespace hal {

Diagnostic& Diagnostics::error(std::string code, Span span, std::string message) {
    items_.push_back({Severity::error, std::move(code), std::move(message), span, {}});
    return items_.back();
}

std::vector<Diagnostic> Diagnostics::sorted() const {
    std::vector<const SourceFile*> files{nullptr};
    for (const Diagnostic& d : items_)
        if (std::find(files.begin(), files.end(), d.file) == files.end()) files.push_back(d.file);
    auto rank = [&](const Diagnostic& d) { return std::find(files.begin(), files.end(), d.file) - files.begin(); };
    std::vector<Diagnostic> result = items_;
    std::stable_sort(result.begin(), result.end(), [&](const Diagnostic& a, const Diagnostic& b) {
        if (rank(a) != rank(b)) return rank(a) < rank(b);
        return a.span.begin < b.span.begin;
    });
    return result;
}

bool Diagnostics::has_errors() const {
    return std::any_of(items_.begin(), items_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}

}  // namespace hal
