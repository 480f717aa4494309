// Robustness of the front end on hostile input: random byte strings and
// truncations / mutations of every example go through parse, check and both
// renderers. Under the sanitizer build (.ci/run) a crash, an out-of-bounds
// access, undefined behaviour or a leak fails the test; here we assert that
// every rejection comes with a position inside the text.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"
#include "test_support.hpp"

namespace hal {
namespace {

constexpr unsigned seed = 20261213;

// Parses and checks `text`; returns the number of diagnostics. Every
// diagnostic must have a span inside the text and render without trouble.
std::size_t exercise(const std::string& text) {
    SourceFile file("fuzz.hal", text);
    Diagnostics diagnostics;
    ast::Script script = parse(file, diagnostics);
    bool parsed = !diagnostics.has_errors();
    auto checked = check(script, file, diagnostics);
    EXPECT_EQ(checked.has_value(), diagnostics.size() == 0);
    std::ostringstream sink;
    for (const Diagnostic& d : diagnostics.items()) {
        EXPECT_LE(d.span.begin, d.span.end);
        EXPECT_LE(d.span.end, text.size());
        EXPECT_FALSE(d.code.empty());
        EXPECT_FALSE(d.message.empty());
        for (const Note& n : d.notes)
            if (n.span) {
                EXPECT_LE(n.span->end, text.size());
            }
        render_text(sink, file, d);
        render_json(sink, file, d);
    }
    if (parsed) {
        // whatever parses, formats to a fixed point
        std::string once = format(script);
        SourceFile again("fuzz.hal", once);
        Diagnostics d2;
        ast::Script reparsed = parse(again, d2);
        EXPECT_FALSE(d2.has_errors()) << once;
        EXPECT_EQ(format(reparsed), once);
    }
    return diagnostics.size();
}

TEST(Fuzz, RandomByteStrings) {
    std::mt19937 rng(seed);
    // Half the strings draw from all bytes, half from the notation's own
    // characters and words, which reach deeper into the grammar.
    const std::vector<std::string> pieces = {
        "hal", "1", "rate", "120", "skeleton", "meta", "action", "end", "\"", "\\", "#", "|", "=", ":",
        ".", "rx", "Xrotation", "B", "G", "R", "Y", "BGRY", "12f", "0.1s", "5ms", "+3.2", "-1e5",
        "nan", "inf", "deg", " ", "  ", "\t", "\n", "\r\n", "\r", "\xc3\xa9", "\xff", "0", "-", "+"};
    std::size_t rejected = 0;
    for (int i = 0; i < 10000; ++i) {
        std::string text;
        int length = std::uniform_int_distribution<int>(0, 120)(rng);
        if (i % 2 == 0) {
            for (int k = 0; k < length; ++k)
                text += static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
        } else {
            for (int k = 0; k < length / 3; ++k)
                text += pieces[std::uniform_int_distribution<std::size_t>(0, pieces.size() - 1)(rng)];
        }
        rejected += exercise(text) > 0;
    }
    EXPECT_GT(rejected, 9000u);  // random text is almost never a valid script
}

TEST(Fuzz, TruncationsAndMutationsOfExamples) {
    auto examples = test::example_scripts();
    ASSERT_GE(examples.size(), 3u);
    std::mt19937 rng(seed);
    int cases = 0;
    for (const auto& path : examples) {
        const std::string original = test::read_text(path);
        ASSERT_EQ(exercise(original), 0u) << path;
        for (std::size_t cut = 0; cut <= original.size(); cut += 1 + original.size() / 300, ++cases)
            exercise(original.substr(0, cut));
        for (int i = 0; i < 3000; ++i, ++cases) {
            std::string text = original;
            for (int edits = std::uniform_int_distribution<int>(1, 4)(rng); edits > 0; --edits) {
                std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
                char byte = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
                switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
                    case 0: text[at] = byte; break;
                    case 1: text.insert(text.begin() + at, byte); break;
                    case 2: text.erase(at, 1); break;
                    case 3: text[at] ^= static_cast<char>(1 << (byte & 7)); break;
                }
                if (text.empty()) text = " ";
            }
            exercise(text);
        }
    }
    EXPECT_GE(cases, 9000);
}

}  // namespace
}  // namespace hal
