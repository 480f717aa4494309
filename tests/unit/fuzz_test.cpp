// Robustness of the front end on hostile input: random byte strings and
// truncations / mutations of every example and of notation 2's constructs
// (imports, pairs, durations, play and then lines with every modifier,
// transitions, holds) go through parse, check, composition (load_program
// with an import served from memory, check_composition against the
// humanoid's skeleton facts, the first action expanded and written) and
// both renderers. Under the sanitizer build (.ci/run) a crash, an out-of-bounds
// access, undefined behaviour or a leak fails the test; here we assert that
// every rejection comes with a position inside the text.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>
#include <sstream>

#include "compose/expand.hpp"
#include "compose/program.hpp"
#include "compose/skeleton_facts.hpp"
#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"
#include "grammar/script_writer.hpp"
#include "tests/unit/compose_support.hpp"
#include "test_support.hpp"

namespace hal {
namespace {

constexpr unsigned seed = 20261213;

// The script every fuzzed text may import ("part.hal", at another rate);
// the examples may be imported by their names too.
const char* const imported = R"(hal 2
rate 60
action left_leg
  LeftHip.Xrotation  -30 | B 13f +15  G 20f +25  R 13f -22  Y 20f -18
  LeftKnee.Xrotation   5 | B 26f +30  G  7f +10  R 16f -30  Y 17f -10
end
action arms
  LeftShoulder.Zrotation  0 | H 10f  B 20f +10  G 20f +10  H 10f
end
)";

// Notation 2's constructs, all of them valid together (composition included).
const char* const composed = R"(hal 2
rate 120
skeleton "skeletons/humanoid.bvh"
import "part.hal"
pair LeftHip RightHip
pair Head Head

action layered
  play routine duration 5s
  play arms duration 5s
end

action walk
  play left_leg repeat 2
  play left_leg mirror phase 0.5 repeat 2
  Spine.Xrotation = 3
end

action routine
  play walk speed 0.8 amplitude 1.5 on LeftHip.Xrotation
  then transition 0.4s
  then stand duration 1s
  then hold 100ms
  then transition 12f
  then left_leg mirror phase 66f repeat 2 amplitude 0.5
end

action stand
  duration 2s
  Spine.Xrotation = 0
  LeftElbow.Yrotation 0 | H 60f  B 30f +5  G 30f +5  H 120f
end
)";

// How many texts reached composition, and how many of those expanded.
std::size_t composed_texts = 0, expanded_texts = 0;

// Composition of `text` (it checked): imports from memory only, the
// humanoid's rest values and mirror rules. Every diagnostic must point into
// its own file and render.
std::size_t compose_all(const std::string& text, std::ostream& sink) {
    static const runtime::Skeleton skeleton = test::humanoid_skeleton();
    static const std::map<std::string, std::string> files = [] {
        std::map<std::string, std::string> m{{"part.hal", imported}};
        for (const auto& path : test::example_scripts()) m[path.filename().string()] = test::read_text(path);
        return m;
    }();
    compose::ReadText read = [](const std::string& path, std::string& error) -> std::optional<std::string> {
        auto it = files.find(path);
        if (it != files.end()) return it->second;
        error = "cannot read '" + path + "': not in the fuzz test's memory";
        return std::nullopt;
    };
    Diagnostics diagnostics;
    compose::Program program = compose::load_program(SourceFile("fuzz.hal", text), read, diagnostics);
    const checked::Script* script = program.main().script ? &*program.main().script : nullptr;
    compose::SkeletonFacts facts = compose::skeleton_facts(&skeleton, script, true, diagnostics);
    if (script && !diagnostics.has_errors()) {
        ++composed_texts;
        compose::check_composition(program, facts, diagnostics);
        if (!diagnostics.has_errors()) {
            std::optional<checked::Script> flat = compose::expand(program, "", facts, diagnostics);
            if (flat) sink << write_script(*flat);
            expanded_texts += flat.has_value();
        }
    }
    for (const Diagnostic& d : diagnostics.items()) {
        const SourceFile& file = d.file ? *d.file : *program.main().file;
        EXPECT_LE(d.span.begin, d.span.end);
        EXPECT_LE(d.span.end, file.text().size());
        EXPECT_FALSE(d.code.empty());
        for (const Note& n : d.notes)
            if (n.span) {
                EXPECT_LE(n.span->end, (n.file ? n.file : &file)->text().size());
            }
        render_text(sink, *program.main().file, d);
        render_json(sink, *program.main().file, d);
    }
    return diagnostics.size();
}

// Parses and checks `text`; returns the number of diagnostics. Every
// diagnostic must have a span inside the text and render without trouble.
std::size_t exercise(const std::string& text) {
    SourceFile file("fuzz.hal", text);
    Diagnostics diagnostics;
    ast::Script script = parse(file, diagnostics);
    bool parsed = !diagnostics.has_errors();
    auto checked = check(script, file, diagnostics);
    EXPECT_EQ(checked.has_value(), diagnostics.size() == 0);
    std::size_t composed = 0;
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
    if (checked) composed += compose_all(text, sink);
    if (parsed) {
        // whatever parses, formats to a fixed point
        std::string once = format(script);
        SourceFile again("fuzz.hal", once);
        Diagnostics d2;
        ast::Script reparsed = parse(again, d2);
        EXPECT_FALSE(d2.has_errors()) << once;
        EXPECT_EQ(format(reparsed), once);
    }
    return diagnostics.size() + composed;
}

TEST(Fuzz, RandomByteStrings) {
    std::mt19937 rng(seed);
    // Half the strings draw from all bytes, half from the notation's own
    // characters and words, which reach deeper into the grammar.
    const std::vector<std::string> pieces = {
        "hal", "1", "rate", "120", "skeleton", "meta", "action", "end", "\"", "\\", "#", "|", "=", ":",
        ".", "rx", "Xrotation", "B", "G", "R", "Y", "BGRY", "12f", "0.1s", "5ms", "+3.2", "-1e5",
        "nan", "inf", "deg", " ", "  ", "\t", "\n", "\r\n", "\r", "\xc3\xa9", "\xff", "0", "-", "+",
        "hal 2\n", "H", "H 3f", "play", "then", "import", "\"part.hal\"", "pair", "duration", "repeat", "mirror",
        "phase", "speed", "amplitude", "on", "transition", "hold", "0.5", "66f", "left_leg", "arms",
        "action a\n  play left_leg", "\nend\n"};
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
    std::vector<std::pair<std::string, std::string>> sources;  // name, text
    for (const auto& path : examples) sources.emplace_back(path.string(), test::read_text(path));
    sources.emplace_back("notation 2's constructs", composed);
    sources.emplace_back("the imported part", imported);
    composed_texts = expanded_texts = 0;
    std::mt19937 rng(seed);
    int cases = 0;
    for (const auto& [path, original] : sources) {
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
    EXPECT_GE(cases, 3000 * static_cast<int>(sources.size()));
    std::printf("  %d cases, %zu composed (they checked), %zu of them expanded\n", cases, composed_texts,
                expanded_texts);
    EXPECT_GT(composed_texts, 1000u);
    EXPECT_GT(expanded_texts, 500u);
}

}  // namespace
}  // namespace hal
