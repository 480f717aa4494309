#include "grammar/skeleton_check.hpp"

#include <gtest/gtest.h>

#include "grammar/parser.hpp"
#include "test_support.hpp"

namespace hal {
namespace {

using Codes = std::vector<std::string>;

const SkeletonChannels humanoid = {
    {"Hips", {"Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"}},
    {"LeftKnee", {"Zrotation", "Xrotation", "Yrotation"}},
    {"Head", {}},
};

struct Checked {
    SourceFile file;
    Diagnostics diagnostics;
    explicit Checked(std::string text) : file("s.hal", std::move(text)) {
        ast::Script script = parse(file, diagnostics);
        check_tracks_against(script, file, humanoid, diagnostics);
    }
    Codes codes() const { return test::codes_at(file, diagnostics); }
};

TEST(SkeletonCheck, EveryTrackNamesAJointAndOneOfItsChannels) {
    Checked c("hal 1\nrate 120\nskeleton \"h.bvh\"\naction a\n"
              "  LeftKnee.Xrotation = 1\n"
              "  Hips.Yposition = 90\n"
              "  LeftKne.Xrotation = 1\n"
              "  Knee.Xrotation = 1\n"
              "  LeftKnee.Xposition = 1\n"
              "  Head.Xrotation = 1\n"
              "end\n");
    EXPECT_EQ(c.codes(), (Codes{"7:3 E034", "8:3 E034", "9:12 E035", "10:8 E035"}));
    const auto d = c.diagnostics.sorted();
    EXPECT_EQ(d[0].message, "unknown joint 'LeftKne' in skeleton 'h.bvh'");
    ASSERT_EQ(d[0].notes.size(), 1u);
    EXPECT_EQ(d[0].notes[0].message, "did you mean 'LeftKnee'?");
    EXPECT_TRUE(d[1].notes.empty());  // LeftKnee is 4 edits from Knee: too far to guess
    EXPECT_EQ(d[2].message, "joint 'LeftKnee' has no channel 'Xposition'");
    EXPECT_EQ(d[2].notes[0].message, "its channels: Zrotation Xrotation Yrotation");
    EXPECT_EQ(d[3].notes[0].message, "'Head' has no channels in 'h.bvh'");
}

TEST(SkeletonCheck, UnusableSkeletonIsReportedAtItsLine) {
    SourceFile file("s.hal", "hal 1\nrate 120\nskeleton \"missing.bvh\"\n");
    Diagnostics diagnostics;
    ast::Script script = parse(file, diagnostics);
    const ast::SkeletonLine* line = skeleton_line(script);
    ASSERT_NE(line, nullptr);
    skeleton_unusable(*line, file, "no such file", diagnostics);
    EXPECT_EQ(test::codes_at(file, diagnostics), (Codes{"3:10 E036"}));
    EXPECT_EQ(diagnostics.items()[0].message, "cannot use skeleton 'missing.bvh': no such file");
}

}  // namespace
}  // namespace hal
