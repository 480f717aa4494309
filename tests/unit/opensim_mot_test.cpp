// measures/opensim_mot.hpp: what the reader accepts, every diagnostic at its
// line and column, the table as a motion; and the corpus's OpenSim file.
#include <gtest/gtest.h>

#include <cmath>

#include "analyzer/curves.hpp"
#include "measures/opensim_mot.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::measures {
namespace {

const char* const good =
    "Coordinates\n"
    "version=1\n"
    "nRows=3\n"
    "nColumns=4\n"
    "inDegrees=yes\n"
    "\n"
    "Units are S.I. units (second, meters, Newtons, ...)\n"
    "endheader\n"
    "time\tpelvis_tx\thip_flexion_r\tknee_angle_r\n"
    "      0.00000000\t      0.5\t    -21.25\t -9.8\n"
    "      0.01700000\t      0.6\t    -20.75\t-11.5\n"
    "      0.03300000\t      0.7\t    -20.50\t-13.5\n";

TEST(OpenSimMot, ReadsTheTable) {
    Diagnostics d;
    std::optional<MotTable> t = read_mot(SourceFile("a.mot", good), d);
    ASSERT_TRUE(t);
    EXPECT_EQ(d.size(), 0u);
    EXPECT_EQ(t->name, "Coordinates");
    EXPECT_EQ(t->times, (std::vector<double>{0, 0.017, 0.033}));
    EXPECT_DOUBLE_EQ(t->frame_time, 0.0165);
    ASSERT_EQ(t->columns.size(), 3u);
    EXPECT_EQ(t->columns[0].label, "pelvis_tx");
    EXPECT_TRUE(t->columns[0].translation);
    EXPECT_FALSE(t->columns[1].translation);
    EXPECT_EQ(t->columns[2].values, (std::vector<double>{-9.8, -11.5, -13.5}));
    EXPECT_EQ(t->find("knee_angle_r"), 2);
    EXPECT_EQ(t->find("time"), -1);
}

TEST(OpenSimMot, RadiansCRLFAndOldHeaders) {
    const char* text =
        "walk\r\ndatarows 2\r\ndatacolumns 3\r\ninDegrees=no\r\nendheader\r\n"
        "time knee_angle_l pelvis_ty\r\n0 1.5707963267948966 1\r\n0.5 -3.141592653589793 2\r\n\r\n";
    Diagnostics d;
    std::optional<MotTable> t = read_mot(SourceFile("b.mot", text), d);
    ASSERT_TRUE(t);
    EXPECT_NEAR(t->columns[0].values[0], 90, 1e-12);
    EXPECT_NEAR(t->columns[0].values[1], -180, 1e-12);
    EXPECT_EQ(t->columns[1].values, (std::vector<double>{1, 2}));  // a translation stays as written
    EXPECT_EQ(t->frame_time, 0.5);
}

std::vector<std::string> problems(const std::string& text) {
    SourceFile file("x.mot", text);
    Diagnostics d;
    EXPECT_FALSE(read_mot(file, d));
    return test::codes_at(file, d);
}

TEST(OpenSimMot, EveryProblemAtItsLineAndColumn) {
    EXPECT_EQ(problems(""), (std::vector<std::string>{"1:1 E401"}));
    EXPECT_EQ(problems("name\nversion=1\n"), (std::vector<std::string>{"3:1 E401"}));
    EXPECT_EQ(problems("n\nnRows=x3\nendheader\ntime a\n0 1\n1 2\n"), (std::vector<std::string>{"2:7 E402"}));
    EXPECT_EQ(problems("n\ninDegrees=maybe\nendheader\ntime a\n0 1\n1 2\n"), (std::vector<std::string>{"2:11 E402"}));
    EXPECT_EQ(problems("n\nendheader\n"), (std::vector<std::string>{"3:1 E403"}));
    EXPECT_EQ(problems("n\nendheader\nt a\n0 1\n1 2\n"), (std::vector<std::string>{"3:1 E403"}));
    EXPECT_EQ(problems("n\nendheader\ntime a b a\n0 1 2 3\n1 2 3 4\n"), (std::vector<std::string>{"3:10 E403"}));
    EXPECT_EQ(problems("n\nnColumns=3\nendheader\ntime a\n0 1\n1 2\n"), (std::vector<std::string>{"2:10 E407"}));
    EXPECT_EQ(problems("n\nendheader\ntime a\n0 1\n1 2 3\n2\n"), (std::vector<std::string>{"5:5 E404", "6:1 E404"}));
    EXPECT_EQ(problems("n\nendheader\ntime a\n0 1\n1 2x\n"), (std::vector<std::string>{"5:3 E405"}));
    EXPECT_EQ(problems("n\nendheader\ntime a\n0 1\n1 nan\n"), (std::vector<std::string>{"5:3 E405"}));
    EXPECT_EQ(problems("n\nendheader\ntime a\n0 1\n1 2\n  1 3\n"), (std::vector<std::string>{"6:3 E406"}));
    // 0, 0.1, 0.5, 0.6: step 0.2, the second row is 0.1 early, the third 0.1 late: the first off by more than half a step
    EXPECT_EQ(problems("n\nendheader\ntime a\n0 1\n0.01 2\n0.5 3\n0.6 4\n"), (std::vector<std::string>{"5:1 E406"}));
    EXPECT_EQ(problems("n\nnRows=3\nendheader\ntime a\n0 1\n1 2\n"), (std::vector<std::string>{"2:7 E407"}));
    EXPECT_EQ(problems("n\nendheader\ntime a\n0 1\n"), (std::vector<std::string>{"3:1 E408"}));
}

TEST(OpenSimMot, AsAMotion) {
    Diagnostics d;
    std::optional<MotTable> t = read_mot(SourceFile("a.mot", good), d);
    ASSERT_TRUE(t);
    runtime::Motion m = mot_motion(*t);
    ASSERT_EQ(m.skeleton.joints.size(), 4u);
    EXPECT_EQ(m.skeleton.joints[0].name, "ground");
    EXPECT_TRUE(m.skeleton.joints[0].channels.empty());
    EXPECT_EQ(m.skeleton.joints[1].channels, std::vector<runtime::ChannelType>{runtime::ChannelType::Xposition});
    EXPECT_EQ(m.skeleton.joints[2].channels, std::vector<runtime::ChannelType>{runtime::ChannelType::Xrotation});
    EXPECT_EQ(m.clip.frames, 3u);
    EXPECT_EQ(m.clip.channels, 3u);
    EXPECT_DOUBLE_EQ(m.clip.frame_time, 0.0165);
    std::string error;
    std::optional<std::vector<analyzer::Dof>> dofs = analyzer::select_dofs(m.skeleton, "knee_angle_r", error);
    ASSERT_TRUE(dofs) << error;
    std::vector<analyzer::Curve> c = analyzer::curves_of(m, *dofs);
    EXPECT_EQ(c.at(0).values, (std::vector<double>{-9.8, -11.5, -13.5}));
}

TEST(OpenSimMot, TheCorpusGaitFile) {
    HAL_REQUIRE_CORPUS();
    std::filesystem::path path = test::corpus_dir() / "gait" / "opensim-gait2354" / "subject01_walk1_ik.mot";
    Diagnostics d;
    std::optional<MotTable> t = read_mot(SourceFile(path.string(), test::read_text(path)), d);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->name, "Coordinates");
    EXPECT_EQ(t->times.size(), 151u);   // nRows=151
    EXPECT_EQ(t->columns.size(), 23u);  // nColumns=24, time included
    EXPECT_NEAR(1 / t->frame_time, 60, 0.5);
    for (const char* c : {"hip_flexion_r", "hip_flexion_l", "knee_angle_r", "knee_angle_l", "ankle_angle_r", "ankle_angle_l"})
        EXPECT_GE(t->find(c), 0) << c;
    EXPECT_TRUE(t->columns[static_cast<std::size_t>(t->find("pelvis_tx"))].translation);
}

}  // namespace
}  // namespace hal::measures
