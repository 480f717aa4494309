#include "grammar/checker.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace hal {
namespace {

using Codes = std::vector<std::string>;

struct Checked {
    SourceFile file;
    Diagnostics diagnostics;
    std::optional<checked::Script> script;
    explicit Checked(std::string text) : file("c.hal", std::move(text)) {
        script = parse_and_check(file, diagnostics);
    }
    Codes codes() const { return test::codes_at(file, diagnostics); }
    std::string message(std::size_t i) const { return diagnostics.sorted().at(i).message; }
};

const std::string header = "hal 1\nrate 120\n";

TEST(Checker, GivesValuesToAValidScript) {
    Checked c(header +
              "skeleton \"skeletons/humanoid.bvh\"\nmeta subject \"hand \\\"made\\\"\"\n"
              "action walk\n"
              "  LeftHip.Xrotation -12.5deg | G 0.1s +3.25  R 100ms -21.5  Y 6f -1deg\n"
              "  Hips.Yposition = 90\n"
              "  rfemur.rx : RYBG\n"
              "end\n");
    ASSERT_TRUE(c.script) << c.codes().size();
    const checked::Script& s = *c.script;
    EXPECT_EQ(s.rate, 120);
    EXPECT_EQ(s.skeleton, "skeletons/humanoid.bvh");
    ASSERT_EQ(s.meta.size(), 1u);
    EXPECT_EQ(s.meta[0].second, "hand \"made\"");
    ASSERT_EQ(s.actions.size(), 1u);
    const auto& tracks = s.actions[0].tracks;
    ASSERT_EQ(tracks.size(), 3u);

    EXPECT_EQ(tracks[0].joint, "LeftHip");
    EXPECT_EQ(tracks[0].kind, checked::ChannelKind::rotation);
    EXPECT_EQ(tracks[0].form, checked::TrackForm::quantitative);
    EXPECT_EQ(tracks[0].initial, -12.5);
    ASSERT_EQ(tracks[0].atoms.size(), 3u);
    EXPECT_DOUBLE_EQ(tracks[0].atoms[0].frames, 12);  // 0.1 s at 120 fps
    EXPECT_DOUBLE_EQ(tracks[0].atoms[1].frames, 12);  // 100 ms
    EXPECT_EQ(tracks[0].atoms[2].frames, 6);
    EXPECT_EQ(tracks[0].atoms[0].displacement, 3.25);
    EXPECT_EQ(tracks[0].atoms[2].displacement, -1);
    EXPECT_EQ(tracks[0].word, (std::vector<Kineteme>{Kineteme::G, Kineteme::R, Kineteme::Y}));
    EXPECT_DOUBLE_EQ(tracks[0].total_frames(), 30);

    EXPECT_EQ(tracks[1].kind, checked::ChannelKind::translation);
    EXPECT_EQ(tracks[1].form, checked::TrackForm::constant);
    EXPECT_EQ(tracks[1].initial, 90);

    EXPECT_EQ(tracks[2].form, checked::TrackForm::qualitative);
    EXPECT_EQ(tracks[2].word,
              (std::vector<Kineteme>{Kineteme::R, Kineteme::Y, Kineteme::B, Kineteme::G}));
}

TEST(Checker, ReturnsNothingWhenAnythingIsWrong) {
    Checked c(header + "action a\n  j.rx 0 | B 1f -1\nend\n");
    EXPECT_FALSE(c.script);
    EXPECT_EQ(c.codes(), (Codes{"4:17 E044"}));
    EXPECT_EQ(c.message(0), "B atom with a negative displacement: B and G rise (velocity +)");
}

TEST(Checker, TransitionMessagesGiveThePhysicalReason) {
    Checked c(header + "action a\n  j.rx : BYRGBRGY\nend\n");
    EXPECT_EQ(c.codes(), (Codes{"4:11 E041", "4:13 E041", "4:15 E042", "4:16 E041", "4:17 E042"}));
    EXPECT_EQ(c.message(0),
              "forbidden transition B\u2192Y: velocity cannot turn negative while acceleration is positive");
    EXPECT_EQ(c.message(1),
              "forbidden transition R\u2192G: velocity cannot turn positive while acceleration is negative");
    EXPECT_EQ(c.message(2),
              "forbidden transition B\u2192R: velocity and acceleration cannot change sign at the same instant");
}

TEST(Checker, TracksOfAnActionLastAlike) {
    Checked ok(header + "action a\n  j.rx 0 | B 0.1s +1\n  k.rx 0 | Y 12f -1\nend\n");
    EXPECT_TRUE(ok.script);
    Checked bad(header + "action a\n  j.rx 0 | B 12f +1\n  k.rx 0 | Y 13f -1\n  l.rx = 0\nend\n");
    EXPECT_EQ(bad.codes(), (Codes{"5:3 E031"}));
    EXPECT_EQ(bad.message(0), "track lasts 13 frames, but j.rx lasts 12");
    // the total most tracks share is the reference, wherever the odd one is
    Checked odd_first(header + "action a\n  j.rx 0 | B 13f +1\n  k.rx 0 | Y 12f -1\n  l.rx 0 | Y 12f -1\nend\n");
    EXPECT_EQ(odd_first.codes(), (Codes{"4:3 E031"}));
    EXPECT_EQ(odd_first.message(0), "track lasts 13 frames, but k.rx lasts 12");
}

TEST(Checker, HeaderIsRequiredAndSingle) {
    EXPECT_EQ(Checked("action a\n  j.rx = 0\nend\n").codes(), (Codes{"1:1 E010", "1:1 E012"}));
    EXPECT_EQ(Checked("rate 120\nhal 1\nrate 60\nhal 2\naction a\n  j.rx = 0\nend\n").codes(),
              (Codes{"2:1 E010", "3:1 E013", "4:1 E013"}));
    EXPECT_EQ(Checked("hal 1\nrate 0\naction a\n  j.rx = 0\nend\n").codes(), (Codes{"2:6 E062"}));
    EXPECT_EQ(Checked("hal 1\nrate 120hz\naction a\n  j.rx = 0\nend\n").codes(), (Codes{"2:9 E050"}));
}

TEST(Checker, NumbersOutsideTheDomain) {
    Checked c(header + "action a\n  j.rx 1e10 | B 1e400f +nan  G 1f +INF\nend\n");
    EXPECT_EQ(c.codes(), (Codes{"4:8 E062", "4:17 E062", "4:24 E060", "4:35 E061"}));
}

TEST(Checker, EveryProblemOfAnAtomIsFound) {
    Checked c(header + "action a\n  j.tx 0 | B 0f +1  G 2.5f +1deg  R 3 -1  Y 1x 0  B 1f 1  G 1f +0\nend\n");
    EXPECT_EQ(c.codes(), (Codes{"4:14 E047", "4:23 E048", "4:30 E051", "4:37 E049", "4:46 E050",
                                "4:48 E046", "4:56 E046", "4:64 E045"}));
}

TEST(Checker, DuplicateNamesPointAtTheFirst) {
    Checked c(header + "meta a \"1\"\nmeta a \"2\"\naction x\n  j.rx = 0\n  j.rx = 1\nend\n"
                       "action x\n  j.rx = 0\nend\naction y\nend\n");
    EXPECT_EQ(c.codes(), (Codes{"4:6 E013", "7:3 E030", "9:8 E018", "12:8 E019"}));
    const Diagnostic d = c.diagnostics.sorted()[1];
    ASSERT_EQ(d.notes.size(), 1u);
    ASSERT_TRUE(d.notes[0].span);
    EXPECT_EQ(c.file.locate(d.notes[0].span->begin).line, 6u);
}

}  // namespace
}  // namespace hal
