// How many errors one reader reports: up to `limit`, then the next one adds
// the note "stopped after N problems" to the last reported, and spent()
// tells the reader to stop. Errors past the limit are dropped (error()
// returns a scratch diagnostic for them).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "diagnostics/diagnostic.hpp"

namespace hal {

class ErrorBudget {
public:
    static constexpr std::size_t default_limit = 20;

    explicit ErrorBudget(Diagnostics& diagnostics, std::size_t limit = default_limit)
        : diagnostics_(diagnostics), limit_(limit) {}

    Diagnostic& error(std::string code, Span span, std::string message);

    bool spent() const { return spent_; }
    std::size_t count() const { return count_; }  // errors reported through this budget

private:
    Diagnostics& diagnostics_;
    std::size_t limit_;
    std::size_t count_ = 0;
    bool spent_ = false;
    Diagnostic scratch_;
};

// The first `limit` of `sorted` diagnostics, the last with ErrorBudget's note
// "stopped after N problems" when there were more: how the notation's
// problems are capped where they are reported, as the readers cap theirs.
std::vector<Diagnostic> capped(std::vector<Diagnostic> sorted, std::size_t limit = ErrorBudget::default_limit);

}  // namespace hal
