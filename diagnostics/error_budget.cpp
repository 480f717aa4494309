#include "diagnostics/error_budget.hpp"

#include <fmt/format.h>

namespace hal {

Diagnostic& ErrorBudget::error(std::string code, Span span, std::string message) {
    if (spent_) return scratch_ = {};
    if (count_ == limit_) {
        diagnostics_.back().notes.push_back({fmt::format("stopped after {} problems", limit_), std::nullopt});
        spent_ = true;
        return scratch_ = {};
    }
    ++count_;
    return diagnostics_.error(std::move(code), span, std::move(message));
}

std::vector<Diagnostic> capped(std::vector<Diagnostic> sorted, std::size_t limit) {
    if (sorted.size() <= limit || limit == 0) return sorted;
    sorted.resize(limit);
    sorted.back().notes.push_back({fmt::format("stopped after {} problems", limit), std::nullopt});
    return sorted;
}

}  // namespace hal
