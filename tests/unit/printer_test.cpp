#include "grammar/printer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace
}  // namespace hal
