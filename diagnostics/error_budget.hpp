// How many errors one reader reports: up to `limit`, then the next one adds
// the note "stopped after N problems" to the last reported, and spent()
// tells the reader to stop. Errors past the limit are dropped (error()
// returns a scratch diagnostic for them).
#pragma once

#include <cstddef>
#include <string>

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

}  // namespace hal
