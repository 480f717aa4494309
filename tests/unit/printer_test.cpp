#include "grammar/printer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "random_script.hpp"
#include "test_support.hpp"

namespace hal {
namespace {

// fmt(x), asserting that x parses.
std::string formatted(const std::string& text) {
    SourceFile file("f.hal", text);
    Diagnostics d;
    ast::Script s = parse(file, d);
    EXPECT_FALSE(d.has_errors()) << text;
    return format(s);
}

// Both scripts mean the same: the same diagnostics (codes and messages) and
// the same checked values, parts and modifiers.
void checker_view(const ast::Script& x, const SourceFile& fx, const ast::Script& y, const SourceFile& fy) {
    Diagnostics dx, dy;
    std::optional<checked::Script> cx = check(x, fx, dx), cy = check(y, fy, dy);
    ASSERT_EQ(dx.size(), dy.size()) << fy.text();
    for (std::size_t i = 0; i < dx.size(); ++i) {
        EXPECT_EQ(dx.items()[i].code, dy.items()[i].code);
        EXPECT_EQ(dx.items()[i].message, dy.items()[i].message);
    }
    ASSERT_EQ(cx.has_value(), cy.has_value());
    if (!cx) return;
    ASSERT_EQ(cx->actions.size(), cy->actions.size());
    EXPECT_EQ(cx->imports.size(), cy->imports.size());
    EXPECT_EQ(cx->pairs.size(), cy->pairs.size());
    for (std::size_t a = 0; a < cx->actions.size(); ++a) {
        const checked::Action& p = cx->actions[a];
        const checked::Action& q = cy->actions[a];
        EXPECT_EQ(p.frames, q.frames);
        ASSERT_EQ(p.layers.size(), q.layers.size());
        for (std::size_t l = 0; l < p.layers.size(); ++l) {
            ASSERT_EQ(p.layers[l].parts.size(), q.layers[l].parts.size());
            for (std::size_t k = 0; k < p.layers[l].parts.size(); ++k) {
                const checked::Played& u = p.layers[l].parts[k];
                const checked::Played& v = q.layers[l].parts[k];
                EXPECT_EQ(u.name, v.name);
                EXPECT_EQ(u.frames, v.frames);
                ASSERT_EQ(u.modifiers.size(), v.modifiers.size());
                for (std::size_t m = 0; m < u.modifiers.size(); ++m) {
                    EXPECT_EQ(u.modifiers[m].kind, v.modifiers[m].kind);
                    EXPECT_EQ(u.modifiers[m].value, v.modifiers[m].value);
                    EXPECT_EQ(u.modifiers[m].tracks, v.modifiers[m].tracks);
                }
            }
        }
        ASSERT_EQ(p.tracks.size(), q.tracks.size());
        for (std::size_t t = 0; t < p.tracks.size(); ++t) {
            EXPECT_EQ(p.tracks[t].word, q.tracks[t].word);
            ASSERT_EQ(p.tracks[t].atoms.size(), q.tracks[t].atoms.size());
            for (std::size_t k = 0; k < p.tracks[t].atoms.size(); ++k) {
                EXPECT_EQ(p.tracks[t].atoms[k].frames, q.tracks[t].atoms[k].frames);
                EXPECT_EQ(p.tracks[t].atoms[k].displacement, q.tracks[t].atoms[k].displacement);
            }
        }
    }
}

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

TEST(Printer, ExamplesAreCanonical) {
    auto examples = test::example_scripts();
    ASSERT_GE(examples.size(), 3u);
    for (const auto& path : examples) {
        std::string text = test::read_text(path);
        EXPECT_EQ(formatted(text), text) << path;
    }
}

TEST(Printer, CanonicalLayout) {
    EXPECT_EQ(formatted("\n\nhal   1 # v\nrate\t120\n\n\n\naction  walk\n\n"
                        "LeftHip.Xrotation  -12.0|G 14f +3.2   R 31f -21.5\n"
                        " # c\n  k.rx=1.5\n\t j.rx:RYBG   #w\n\n   end   \n\n"),
              "hal 1  # v\nrate 120\n\naction walk\n"
              "  LeftHip.Xrotation   -12.0 | G 14f  +3.2  R 31f -21.5\n"
              "  # c\n"
              "  k.rx              =   1.5\n"
              "  j.rx              : RYBG  #w\n"
              "end\n");
}

// The formatter's contract on thousands of random valid layouts: the output
// is a fixed point, keeps every comment, and means the same script.
TEST(Printer, FixedPointThatKeepsMeaningAndComments) {
    test::RandomScript generator(20261213);
    for (int i = 0; i < 2000; ++i) {
        std::string text = generator.next();
        SourceFile source("r.hal", text);
        Diagnostics d1;
        auto original = parse_and_check(source, d1);
        ASSERT_TRUE(original) << "generator made an invalid script:\n" << text;

        std::string once = formatted(text);
        ASSERT_EQ(formatted(once), once) << text;
        EXPECT_EQ(count(once, "#"), count(text, "#")) << text;

        SourceFile reformatted("r.hal", once);
        Diagnostics d2;
        auto again = parse_and_check(reformatted, d2);
        ASSERT_TRUE(again) << once;
        ASSERT_EQ(again->actions.size(), original->actions.size());
        for (std::size_t a = 0; a < again->actions.size(); ++a) {
            const auto& x = original->actions[a].tracks;
            const auto& y = again->actions[a].tracks;
            ASSERT_EQ(x.size(), y.size());
            for (std::size_t t = 0; t < x.size(); ++t) {
                EXPECT_EQ(x[t].initial, y[t].initial);
                EXPECT_EQ(x[t].word, y[t].word);
                ASSERT_EQ(x[t].atoms.size(), y[t].atoms.size());
                for (std::size_t k = 0; k < x[t].atoms.size(); ++k) {
                    EXPECT_EQ(x[t].atoms[k].frames, y[t].atoms[k].frames);
                    EXPECT_EQ(x[t].atoms[k].displacement, y[t].atoms[k].displacement);
                }
            }
        }
    }
}

// Version 2 lines in random layouts: holds among atoms, import and pair
// lines, durations, play and then lines with modifiers. The formatter only
// needs the file to parse, so the compositions need not make sense; the
// output is a fixed point, keeps every comment, and reads back to the same
// checked values (holds, durations, parts and their modifiers).
TEST(Printer, Version2FixedPointThatKeepsMeaningAndComments) {
    std::mt19937 rng(20261218);
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    auto gap = [&] { return pick(0, 2) == 0 ? std::string("\t") : std::string(pick(1, 3), ' '); };
    auto tail = [&] { return (pick(0, 3) == 0 ? gap() + "# c" + std::to_string(pick(0, 9)) : std::string()) + "\n"; };
    const char* modifiers[] = {"repeat 3", "mirror", "phase 0.5", "phase 12f", "speed 0.75", "duration 2s",
                               "amplitude 1.2", "amplitude 2 on j0.rx j1.rx"};
    for (int i = 0; i < 1000; ++i) {
        std::string text = "hal" + gap() + "2" + tail() + "rate" + gap() + "120" + tail();
        if (pick(0, 1)) text += "import" + gap() + "\"lib.hal\"" + tail();
        if (pick(0, 1)) text += "pair" + gap() + "L" + gap() + "\"R x\"" + tail();
        int actions = pick(1, 3);
        for (int a = 0; a < actions; ++a) {
            text += (pick(0, 1) ? "\n" : "") + std::string("action") + gap() + "a" + std::to_string(a) + tail();
            if (pick(0, 2) == 0) text += gap() + "duration" + gap() + std::to_string(pick(1, 99)) + "f" + tail();
            for (int p = pick(0, 3); p > 0; --p) {
                text += gap() + (p % 2 ? "play" : "then") + gap();
                int kind = pick(0, 2);
                text += kind == 0 ? "a" + std::to_string(pick(0, 3)) : kind == 1 ? "transition" + gap() + "0.4s" : "hold" + gap() + "10f";
                for (int m = pick(0, 3); m > 0; --m) text += gap() + modifiers[pick(0, 7)];
                text += tail();
            }
            for (int t = pick(pick(0, 1), 3); t > 0; --t) {
                text += gap() + "j" + std::to_string(t) + ".rx" + gap() + "0" + gap() + "|";
                for (int k = pick(1, 6); k > 0; --k)
                    text += pick(0, 2) == 0 ? gap() + "H" + gap() + std::to_string(pick(1, 200)) + "f"
                                            : gap() + "G" + gap() + std::to_string(pick(1, 9)) + "f" + gap() + "+1.5";
                text += tail();
                if (pick(0, 2) == 0) text += gap() + "|" + gap() + "H" + gap() + "3f" + gap() + "B 2f +1" + tail();
            }
            text += "end" + tail();
        }
        std::string once = formatted(text);
        ASSERT_EQ(formatted(once), once) << text;
        EXPECT_EQ(count(once, "#"), count(text, "#")) << text;
        // the same values and parts: the checker's view of both (problems and all)
        SourceFile a("a.hal", text), b("a.hal", once);
        Diagnostics da, db;
        ast::Script sa = parse(a, da), sb = parse(b, db);
        ASSERT_FALSE(db.has_errors()) << once;
        checker_view(sa, a, sb, b);
    }
}

}  // namespace
}  // namespace hal
