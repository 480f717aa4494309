#include "grammar/parser.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace hal {
namespace {

using Codes = std::vector<std::string>;

struct Parsed {
    SourceFile file;
    Diagnostics diagnostics;
    ast::Script script;
    explicit Parsed(std::string text) : file("p.hal", std::move(text)) { script = parse(file, diagnostics); }
    Codes codes() const { return test::codes_at(file, diagnostics); }
    std::string at(ast::Text t) const {
        LineColumn lc = file.locate(file.offset_of(t));
        return std::to_string(lc.line) + ":" + std::to_string(lc.column);
    }
};

const ast::Action& only_action(const ast::Script& s) {
    for (const ast::Item& i : s.items)
        if (auto* a = std::get_if<ast::Action>(&i)) return *a;
    throw std::runtime_error("no action");
}

std::vector<const ast::Track*> tracks(const ast::Action& a) {
    std::vector<const ast::Track*> out;
    for (const ast::ActionItem& i : a.items)
        if (auto* t = std::get_if<ast::Track>(&i)) out.push_back(t);
    return out;
}

TEST(Parser, BuildsAPositionTaggedTree) {
    Parsed p("hal 1\nrate 120\nskeleton \"s.bvh\"\nmeta subject \"16\"\n"
             "action walk\n"
             "  LeftHip.Xrotation -12.0 | G 14f +3.2  R 31f -21.5  # two atoms\n"
             "  Spine.Yrotation = 1.5\n"
             "  \"odd joint\".rz : RYBG\n"
             "end\n");
    ASSERT_TRUE(p.codes().empty());
    ASSERT_EQ(p.script.items.size(), 5u);
    const auto& meta = std::get<ast::MetaLine>(p.script.items[3]);
    EXPECT_EQ(meta.key, "subject");
    EXPECT_EQ(ast::unquote(meta.value), "16");
    const ast::Action& a = only_action(p.script);
    EXPECT_EQ(a.open.name, "walk");
    EXPECT_EQ(p.at(a.open.name), "5:8");
    ASSERT_TRUE(a.end.has_value());
    EXPECT_EQ(p.at(a.end->keyword), "9:1");

    auto t = tracks(a);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0]->head.name.joint, "LeftHip");
    EXPECT_EQ(t[0]->head.name.channel, "Xrotation");
    EXPECT_EQ(t[0]->head.comment, "# two atoms");
    const auto& body = boost::get<ast::AtomsBody>(t[0]->head.body.get());
    EXPECT_EQ(body.initial.number, "-12.0");
    ASSERT_EQ(body.atoms.size(), 2u);
    EXPECT_EQ(body.atoms[1].kineteme, "R");
    EXPECT_EQ(p.at(body.atoms[1].kineteme), "6:41");
    EXPECT_EQ(body.atoms[1].duration.number, "31");
    EXPECT_EQ(body.atoms[1].duration.unit, "f");
    EXPECT_EQ(p.at(body.atoms[1].duration.unit), "6:45");
    EXPECT_EQ(body.atoms[1].displacement.number, "-21.5");
    EXPECT_TRUE(body.atoms[1].displacement.unit.empty());

    EXPECT_EQ(boost::get<ast::ConstantBody>(t[1]->head.body.get()).value.number, "1.5");
    EXPECT_EQ(t[2]->head.name.joint, "\"odd joint\"");
    EXPECT_EQ(boost::get<ast::WordBody>(t[2]->head.body.get()).word, "RYBG");
    EXPECT_EQ(p.at(boost::get<ast::WordBody>(t[2]->head.body.get()).word), "8:20");
}

TEST(Parser, SplitsNumbersFromTheirUnits) {
    Parsed p("action a\n  j.rx 1e5 | B 12f +3.2deg  G 2e +1E-3  R .5s -inf\nend\n");
    ASSERT_TRUE(p.codes().empty());
    auto atoms = ast::atoms_of(*tracks(only_action(p.script))[0]);
    ASSERT_EQ(atoms.size(), 3u);
    EXPECT_EQ(boost::get<ast::AtomsBody>(tracks(only_action(p.script))[0]->head.body.get()).initial.number, "1e5");
    EXPECT_EQ(atoms[0]->displacement.number, "+3.2");
    EXPECT_EQ(atoms[0]->displacement.unit, "deg");
    EXPECT_EQ(atoms[1]->duration.number, "2");  // no digits after 'e': it is a unit
    EXPECT_EQ(atoms[1]->duration.unit, "e");
    EXPECT_EQ(atoms[1]->displacement.number, "+1E-3");
    EXPECT_EQ(atoms[2]->duration.number, ".5");
    EXPECT_EQ(atoms[2]->duration.unit, "s");
    EXPECT_EQ(atoms[2]->displacement.number, "-inf");
}

TEST(Parser, ContinuationLinesAndTheirCommentsJoinTheTrackAbove) {
    Parsed p("action a\n  j.rx 0 | B 1f +1\n  # between\n    | G 1f +1  # tail\nend\n");
    ASSERT_TRUE(p.codes().empty());
    const ast::Action& a = only_action(p.script);
    ASSERT_EQ(a.items.size(), 1u);
    const ast::Track& t = std::get<ast::Track>(a.items[0]);
    ASSERT_EQ(t.continuations.size(), 2u);
    EXPECT_TRUE(t.continuations[0].bar.empty());
    EXPECT_EQ(t.continuations[0].comment, "# between");
    EXPECT_EQ(t.continuations[1].atoms.size(), 1u);
    EXPECT_EQ(t.continuations[1].comment, "# tail");
    EXPECT_EQ(ast::atoms_of(t).size(), 2u);
}

TEST(Parser, ABlankLineEndsATrack) {
    Parsed p("action a\n  j.rx 0 | B 1f +1\n\n  | G 1f +1\nend\n");
    EXPECT_EQ(p.codes(), (Codes{"4:3 E020"}));
}

TEST(Parser, RecoversAtTheNextLine) {
    Parsed p("hal 1\nrate 120\naction a\n"
             "  j.rx 0 | B 1f\n"         // missing displacement
             "  k.rx 0 | B 1f +1\n"      // fine
             "  l.rx 0 B 1f +1\n"        // missing '|'
             "  m.rx 0 | B 1f +1 3\n"    // garbage after the atoms
             "  9.rx = 1\n"              // bad track name
             "end\n");
    EXPECT_EQ(p.codes(), (Codes{"4:16 E001", "6:10 E001", "7:20 E001", "8:3 E001"}));
    EXPECT_EQ(tracks(only_action(p.script)).size(), 1u);
    EXPECT_EQ(p.diagnostics.sorted()[0].message,
              "expected a signed displacement (e.g. +3.2), found end of line");
    EXPECT_EQ(p.diagnostics.sorted()[1].message, "expected '|' after the initial value, found 'B'");
    EXPECT_EQ(p.diagnostics.sorted()[2].message, "expected an atom (e.g. G 14f +3.2), found '3'");
}

TEST(Parser, ReportsStructureProblems) {
    Parsed p("j.rx = 1\nend\naction a\n  rate 120\naction b\n  k.rx = 2\n");
    EXPECT_EQ(p.codes(), (Codes{"1:1 E015", "2:1 E017", "3:1 E016", "4:3 E014", "5:1 E016"}));
}

TEST(Parser, HeaderAfterAnActionIsMisplaced) {
    Parsed p("hal 1\naction a\n  j.rx = 1\nend\nrate 120\n");
    EXPECT_EQ(p.codes(), (Codes{"5:1 E014"}));
}

TEST(Parser, UnterminatedString) {
    Parsed p("hal 1\nskeleton \"abc\n");
    EXPECT_EQ(p.codes(), (Codes{"2:14 E001"}));
    EXPECT_EQ(p.diagnostics.items()[0].message, "expected a closing '\"', found end of line");
}

TEST(Parser, EmptyAndCommentOnlyFilesParse) {
    EXPECT_TRUE(Parsed("").codes().empty());
    EXPECT_TRUE(Parsed("# nothing\n\n").codes().empty());
}

}  // namespace
}  // namespace hal
