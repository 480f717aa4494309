// Helpers of the codec tests: text <-> checked script, bytes as spans.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "grammar/script_writer.hpp"

namespace hal::test {

// The checked script of `text`; fails the test (and returns nullopt) when it does not check.
inline std::optional<checked::Script> checked_text(const std::string& text) {
    SourceFile file("test.hal", text);
    Diagnostics d;
    std::optional<checked::Script> s = parse_and_check(file, d);
    std::ostringstream report;
    for (const Diagnostic& x : d.sorted()) render_text(report, file, x);
    EXPECT_TRUE(s) << report.str() << text;
    return s;
}

// What the checker says about the text of `script`: "" when it checks.
inline std::string checker_report(const checked::Script& script) {
    std::string text = write_script(script);
    SourceFile file("decoded.hal", text);
    Diagnostics d;
    std::optional<checked::Script> s = parse_and_check(file, d);
    std::ostringstream report;
    for (const Diagnostic& x : d.sorted()) render_text(report, file, x);
    if (!s && report.str().empty()) return "rejected";
    return report.str();
}

}  // namespace hal::test
