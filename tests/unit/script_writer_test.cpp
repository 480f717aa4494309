#include "grammar/script_writer.hpp"

#include <gtest/gtest.h>

#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"
#include "random_script.hpp"
#include "test_support.hpp"

namespace hal {
namespace {

std::optional<checked::Script> read_back(const std::string& text) {
    SourceFile file("w.hal", text);
    Diagnostics d;
    auto script = parse_and_check(file, d);
    EXPECT_EQ(d.size(), 0u) << text;
    return script;
}

void expect_same(const checked::Script& a, const checked::Script& b) {
    EXPECT_EQ(a.rate, b.rate);
    EXPECT_EQ(a.skeleton, b.skeleton);
    EXPECT_EQ(a.meta, b.meta);
    ASSERT_EQ(a.actions.size(), b.actions.size());
    for (std::size_t i = 0; i < a.actions.size(); ++i) {
        EXPECT_EQ(a.actions[i].name, b.actions[i].name);
        ASSERT_EQ(a.actions[i].tracks.size(), b.actions[i].tracks.size());
        for (std::size_t t = 0; t < a.actions[i].tracks.size(); ++t) {
            const checked::Track& x = a.actions[i].tracks[t];
            const checked::Track& y = b.actions[i].tracks[t];
            EXPECT_EQ(x.joint, y.joint);
            EXPECT_EQ(x.channel, y.channel);
            EXPECT_EQ(x.form, y.form);
            EXPECT_EQ(x.initial, y.initial);
            EXPECT_EQ(x.word, y.word);
            ASSERT_EQ(x.atoms.size(), y.atoms.size());
            for (std::size_t k = 0; k < x.atoms.size(); ++k) {
                EXPECT_EQ(x.atoms[k].kineteme, y.atoms[k].kineteme);
                EXPECT_DOUBLE_EQ(x.atoms[k].frames, y.atoms[k].frames);
                EXPECT_EQ(x.atoms[k].displacement, y.atoms[k].displacement);
            }
        }
    }
}

TEST(ScriptWriter, WritesCanonicalTextThatReadsBackExactly) {
    checked::Script s;
    s.rate = 120;
    s.skeleton = "skeletons/cmu \"16\".asf";
    s.meta = {{"source", "cmu-amc/16/16_01.amc"}, {"subject", "16"}};
    checked::Track hip{"lfemur", "rx", checked::ChannelKind::rotation, checked::TrackForm::quantitative, -12.25, {}, {}};
    hip.atoms = {{Kineteme::G, 14, 3.2}, {Kineteme::R, 31, -21.5}, {Kineteme::Y, 18, -0.1 - 0.2},
                 {Kineteme::B, 29, 24}};
    hip.word = {Kineteme::G, Kineteme::R, Kineteme::Y, Kineteme::B};
    checked::Track held{"odd joint", "Yrotation", checked::ChannelKind::rotation, checked::TrackForm::constant, -0.0, {}, {}};
    checked::Track sketch{"head", "rz", checked::ChannelKind::rotation, checked::TrackForm::qualitative, 0, {},
                          {Kineteme::R, Kineteme::Y, Kineteme::B, Kineteme::G}};
    s.actions.push_back({"walk", {hip, held, sketch}});

    std::string text = write_script(s, {2});
    EXPECT_EQ(text,
              "hal 1\n"
              "rate 120\n"
              "skeleton \"skeletons/cmu \\\"16\\\".asf\"\n"
              "meta source \"cmu-amc/16/16_01.amc\"\n"
              "meta subject \"16\"\n"
              "\n"
              "action walk\n"
              "  lfemur.rx               -12.25 | G 14f                 +3.2  R 31f                -21.5\n"
              "                                 | Y 18f -0.30000000000000004  B 29f                  +24\n"
              "  \"odd joint\".Yrotation =      0\n"
              "  head.rz               : RYBG\n"
              "end\n");
    auto back = read_back(text);
    ASSERT_TRUE(back);
    expect_same(s, *back);
}

TEST(ScriptWriter, SecondsWhenNotAWholeFrame) {
    checked::Script s;
    s.rate = 30;
    checked::Track t{"j", "rx", checked::ChannelKind::rotation, checked::TrackForm::quantitative, 0, {}, {}};
    t.atoms = {{Kineteme::B, 1.5, 1}};
    s.actions.push_back({"a", {t}});
    std::string text = write_script(s);
    EXPECT_NE(text.find("B 0.05s +1"), std::string::npos) << text;
    auto back = read_back(text);
    ASSERT_TRUE(back);
    EXPECT_DOUBLE_EQ(back->actions[0].tracks[0].atoms[0].frames, 1.5);
}

// Any valid script, checked, written and read again, is the same script,
// and what is written is canonical.
TEST(ScriptWriter, RoundTripsRandomScripts) {
    test::RandomScript generator(7);
    for (int i = 0; i < 500; ++i) {
        auto original = read_back(generator.next());
        ASSERT_TRUE(original);
        std::string text = write_script(*original);
        SourceFile file("w.hal", text);
        Diagnostics d;
        EXPECT_EQ(format(parse(file, d)), text);
        auto back = read_back(text);
        ASSERT_TRUE(back) << text;
        expect_same(*original, *back);
    }
}

}  // namespace
}  // namespace hal
