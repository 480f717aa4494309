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

void expect_same_composition(const checked::Script& a, const checked::Script& b) {
    EXPECT_EQ(a.version, b.version);
    ASSERT_EQ(a.imports.size(), b.imports.size());
    for (std::size_t i = 0; i < a.imports.size(); ++i) EXPECT_EQ(a.imports[i].path, b.imports[i].path);
    ASSERT_EQ(a.pairs.size(), b.pairs.size());
    for (std::size_t i = 0; i < a.pairs.size(); ++i) {
        EXPECT_EQ(a.pairs[i].left, b.pairs[i].left);
        EXPECT_EQ(a.pairs[i].right, b.pairs[i].right);
    }
    ASSERT_EQ(a.actions.size(), b.actions.size());
    for (std::size_t i = 0; i < a.actions.size(); ++i) {
        const checked::Action &x = a.actions[i], &y = b.actions[i];
        ASSERT_EQ(x.frames.has_value(), y.frames.has_value()) << x.name;
        if (x.frames) EXPECT_DOUBLE_EQ(*x.frames, *y.frames);
        ASSERT_EQ(x.layers.size(), y.layers.size()) << x.name;
        for (std::size_t l = 0; l < x.layers.size(); ++l) {
            ASSERT_EQ(x.layers[l].parts.size(), y.layers[l].parts.size());
            for (std::size_t p = 0; p < x.layers[l].parts.size(); ++p) {
                const checked::Played &u = x.layers[l].parts[p], &v = y.layers[l].parts[p];
                EXPECT_EQ(u.kind, v.kind);
                EXPECT_EQ(u.name, v.name);
                EXPECT_DOUBLE_EQ(u.frames, v.frames);
                ASSERT_EQ(u.modifiers.size(), v.modifiers.size()) << u.name;
                for (std::size_t m = 0; m < u.modifiers.size(); ++m) {
                    EXPECT_EQ(u.modifiers[m].kind, v.modifiers[m].kind);
                    EXPECT_DOUBLE_EQ(u.modifiers[m].value, v.modifiers[m].value);
                    EXPECT_EQ(u.modifiers[m].in_frames, v.modifiers[m].in_frames);
                    EXPECT_EQ(u.modifiers[m].tracks, v.modifiers[m].tracks);
                }
            }
        }
    }
    expect_same(a, b);
}

checked::Modifier modifier(checked::Modifier::Kind kind, double value = 0, bool in_frames = false,
                           std::vector<std::string> tracks = {}) {
    checked::Modifier m;
    m.kind = kind;
    m.value = value;
    m.in_frames = in_frames;
    m.tracks = std::move(tracks);
    return m;
}

checked::Played played(checked::Played::Kind kind, std::string name, double frames,
                       std::vector<checked::Modifier> modifiers = {}) {
    checked::Played p;
    p.kind = kind;
    p.name = std::move(name);
    p.frames = frames;
    p.modifiers = std::move(modifiers);
    return p;
}

// Notation 2's composition: imports, pairs, stated durations, and layers of
// played parts with every modifier, written as play and then lines.
TEST(ScriptWriter, WritesCompositionThatReadsBackExactly) {
    using Kind = checked::Modifier::Kind;
    using Part = checked::Played::Kind;
    checked::Script s;
    s.version = 2;
    s.rate = 120;
    s.skeleton = "skeletons/humanoid.bvh";
    s.imports = {{"moves.hal", {}}, {"more moves/legs.hal", {}}};
    s.pairs = {{"LeftHip", "RightHip", {}, {}}, {"odd joint", "Head", {}, {}}};
    checked::Track spine{"Spine", "Xrotation", checked::ChannelKind::rotation, checked::TrackForm::constant, 3, {}, {}};
    checked::Action routine;
    routine.name = "routine";
    routine.tracks = {spine};
    routine.layers.push_back({{played(Part::action, "walk", 0,
                                      {modifier(Kind::repeat, 3), modifier(Kind::mirror), modifier(Kind::phase, 0.5),
                                       modifier(Kind::speed, 0.75)}),
                               played(Part::transition, "", 48),
                               played(Part::hold, "", 30),
                               played(Part::action, "stand", 0, {modifier(Kind::duration, 1.5), modifier(Kind::phase, 66, true)})}});
    routine.layers.push_back({{played(Part::action, "arms", 0,
                                      {modifier(Kind::amplitude, 1.2, false, {"LeftElbow.Xrotation", "odd joint.Yrotation"}),
                                       modifier(Kind::duration, 420)})}});
    checked::Action stand;
    stand.name = "stand";
    stand.frames = 240;
    stand.tracks = {spine};
    checked::Track hip{"LeftHip", "Xrotation", checked::ChannelKind::rotation, checked::TrackForm::quantitative, 0, {}, {}};
    hip.atoms = {{Kineteme::B, 10, 5}, {Kineteme::G, 10, 5}, {Kineteme::H, 20, 0}};
    hip.word = {Kineteme::B, Kineteme::G, Kineteme::H};
    checked::Action timed;
    timed.name = "timed";
    timed.frames = 40;  // stated, and its tracks' own
    timed.tracks = {hip};
    s.actions = {routine, stand, timed};

    std::string text = write_script(s);
    EXPECT_EQ(text,
              "hal 2\n"
              "rate 120\n"
              "skeleton \"skeletons/humanoid.bvh\"\n"
              "import \"moves.hal\"\n"
              "import \"more moves/legs.hal\"\n"
              "pair LeftHip RightHip\n"
              "pair \"odd joint\" Head\n"
              "\n"
              "action routine\n"
              "  play walk repeat 3 mirror phase 0.5 speed 0.75\n"
              "  then transition 48f\n"
              "  then hold 30f\n"
              "  then stand duration 0.0125s phase 66f\n"
              "  play arms amplitude 1.2 on LeftElbow.Xrotation \"odd joint\".Yrotation duration 420f\n"
              "  Spine.Xrotation = 3\n"
              "end\n"
              "\n"
              "action stand\n"
              "  duration 240f\n"
              "  Spine.Xrotation = 3\n"
              "end\n"
              "\n"
              "action timed\n"
              "  duration 40f\n"
              "  LeftHip.Xrotation   0 | B 10f +5  G 10f +5  H 20f\n"
              "end\n");
    SourceFile file("w.hal", text);
    Diagnostics d;
    EXPECT_EQ(format(parse(file, d)), text);
    auto back = read_back(text);
    ASSERT_TRUE(back);
    expect_same_composition(s, *back);
}

// The hand-written examples (composition among them), checked, written and
// read again, are the same scripts.
TEST(ScriptWriter, RoundTripsTheExamples) {
    for (const auto& path : test::example_scripts()) {
        auto original = read_back(test::read_text(path));
        ASSERT_TRUE(original) << path;
        std::string text = write_script(*original);
        auto back = read_back(text);
        ASSERT_TRUE(back) << path << "\n" << text;
        expect_same_composition(*original, *back);
    }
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
