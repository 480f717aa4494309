#include "runtime/bvh.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::runtime {
namespace {

using A = Axis;
using C = ChannelType;

// A small valid file: a root with 6 channels, one joint with 3, an End Site.
const std::string base =
    "HIERARCHY\n"
    "ROOT hip\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT knee\n"
    "\t{\n"
    "\t\tOFFSET 0 -1.5 0.25\n"
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 -2 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.5\n"
    "1 2 3 4 5 6 7 8 9\n"
    "-1 -2 -3 -4 -5 -6 -7 -8 -9\n";

std::string replace(std::string text, std::string_view from, std::string_view to) {
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::string replace_all(std::string text, std::string_view from, std::string_view to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

std::optional<Motion> read(const std::string& text, const BvhReadOptions& options = {}) {
    SourceFile file("t.bvh", text);
    Diagnostics d;
    auto m = read_bvh(file, d, options);
    EXPECT_EQ(d.size(), 0u) << (d.size() ? d.items()[0].message : "");
    EXPECT_EQ(m.has_value(), d.size() == 0u);
    return m;
}

// "line:col CODE message" of every diagnostic, in position order.
std::vector<std::string> errors(const std::string& text, const BvhReadOptions& options = {}) {
    SourceFile file("t.bvh", text);
    Diagnostics d;
    auto m = read_bvh(file, d, options);
    EXPECT_FALSE(m.has_value());
    std::vector<std::string> at = test::codes_at(file, d);
    std::vector<Diagnostic> sorted = d.sorted();
    for (std::size_t i = 0; i < at.size(); ++i) at[i] += " " + sorted[i].message;
    return at;
}

using Strings = std::vector<std::string>;

// ---- reading ------------------------------------------------------------------

TEST(BvhRead, ReadsStructureAndExactValues) {
    auto m = read(base);
    ASSERT_TRUE(m);
    const Skeleton& s = m->skeleton;
    EXPECT_EQ(s.source, Skeleton::Source::bvh);
    ASSERT_EQ(s.joints.size(), 2u);
    const Joint& hip = s.joints[0];
    const Joint& knee = s.joints[1];
    EXPECT_EQ(hip.name, "hip");
    EXPECT_EQ(hip.parent, -1);
    EXPECT_EQ(hip.offset, Eigen::Vector3d(0, 0, 0));
    EXPECT_EQ(hip.channels,
              (std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation}));
    EXPECT_EQ(hip.rotation_order, (RotationOrder{{A::Z, A::X, A::Y}}));
    EXPECT_FALSE(hip.end_site);
    EXPECT_EQ(hip.pre, Eigen::Matrix3d::Identity());
    EXPECT_FALSE(hip.asf);
    EXPECT_EQ(knee.name, "knee");
    EXPECT_EQ(knee.parent, 0);
    EXPECT_EQ(knee.offset, Eigen::Vector3d(0, -1.5, 0.25));
    EXPECT_EQ(knee.channels, (std::vector<C>{C::Zrotation, C::Xrotation, C::Yrotation}));
    ASSERT_TRUE(knee.end_site);
    EXPECT_EQ(*knee.end_site, Eigen::Vector3d(0, -2, 0));
    EXPECT_EQ(knee.pre, Eigen::Matrix3d::Identity());

    const Clip& c = m->clip;
    EXPECT_EQ(c.frame_time, 0.5);
    EXPECT_EQ(c.frames, 2u);
    EXPECT_EQ(c.channels, 9u);
    EXPECT_EQ(c.values, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, -1, -2, -3, -4, -5, -6, -7, -8, -9}));
}

TEST(BvhRead, RotationOrderIsTheListedOrder) {
    for (const RotationOrder& order : all_rotation_orders()) {
        std::string names;
        for (Axis a : order.axes) names += std::string(1, "XYZ"[static_cast<int>(a)]) + "rotation ";
        auto m = read(replace(base, "Zrotation Xrotation Yrotation\n\t\tEnd", names + "\n\t\tEnd"));
        ASSERT_TRUE(m);
        EXPECT_EQ(m->skeleton.joints[1].rotation_order, order) << names;
    }
}

TEST(BvhRead, FewerThanThreeRotationsCompleteTheOrderInXYZOrder) {
    struct Case {
        std::string channels;
        std::vector<C> types;
        RotationOrder order;
    };
    const Case cases[] = {
        {"CHANNELS 1 Yrotation", {C::Yrotation}, {{A::Y, A::X, A::Z}}},
        {"CHANNELS 2 Zrotation Xrotation", {C::Zrotation, C::Xrotation}, {{A::Z, A::X, A::Y}}},
        {"CHANNELS 2 Yrotation Xrotation", {C::Yrotation, C::Xrotation}, {{A::Y, A::X, A::Z}}},
        {"CHANNELS 1 Zrotation", {C::Zrotation}, {{A::Z, A::X, A::Y}}},
        {"CHANNELS 0", {}, {{A::X, A::Y, A::Z}}},
        {"CHANNELS 3 Yposition Zrotation Xposition", {C::Yposition, C::Zrotation, C::Xposition}, {{A::Z, A::X, A::Y}}},
    };
    for (const Case& k : cases) {
        std::size_t n = k.types.size();
        std::string values_line;
        for (std::size_t i = 0; i < 6 + n; ++i) values_line += std::to_string(i) + " ";
        std::string text = replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation", k.channels);
        text =
            replace(text, "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n", values_line + "\n" + values_line + "\n");
        auto m = read(text);
        ASSERT_TRUE(m) << k.channels;
        EXPECT_EQ(m->skeleton.joints[1].channels, k.types) << k.channels;
        EXPECT_EQ(m->skeleton.joints[1].rotation_order, k.order) << k.channels;
        EXPECT_EQ(m->clip.channels, 6 + n);
        EXPECT_EQ(m->clip.at(1, 5 + n), static_cast<double>(5 + n));
    }
}

TEST(BvhRead, NoChannelsLineMeansNoChannels) {
    auto m = read(replace(replace(base, "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n", ""),
                          "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n", "1 2 3 4 5 6\n1 2 3 4 5 6\n"));
    ASSERT_TRUE(m);
    EXPECT_TRUE(m->skeleton.joints[1].channels.empty());
    EXPECT_EQ(m->clip.channels, 6u);
}

TEST(BvhRead, SixChannelsOnANonRootJoint) {
    std::string text = replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation",
                               "CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation");
    text = replace(text, "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n",
                   "1 2 3 4 5 6 0 -1.5 0.25 10 20 30\n1 2 3 4 5 6 0 -1.5 0.25 11 21 31\n");
    auto m = read(text);
    ASSERT_TRUE(m);
    const Joint& knee = m->skeleton.joints[1];
    EXPECT_EQ(knee.channels,
              (std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Yrotation, C::Xrotation, C::Zrotation}));
    EXPECT_EQ(knee.rotation_order, (RotationOrder{{A::Y, A::X, A::Z}}));
    EXPECT_EQ(m->clip.channels, 12u);
    EXPECT_EQ(m->clip.at(1, 7), -1.5);
    EXPECT_EQ(m->clip.at(1, 11), 31);
}

TEST(BvhRead, LineEndingsBomTabsAndSpacing) {
    auto expected = read(base);
    ASSERT_TRUE(expected);
    std::string crlf = replace_all(base, "\n", "\r\n");
    // CRLF header with LF data, as in the Daz-friendly 10_01.bvh
    std::string mixed = replace_all(base.substr(0, base.find("1 2 3")), "\n", "\r\n") + base.substr(base.find("1 2 3"));
    std::string bom = "\xEF\xBB\xBF" + crlf;
    std::string tabs = replace(replace(base, "Frames: 2", "Frames:\t2"), "Frame Time: 0.5", "Frame Time:\t0.5");
    std::string spaces = replace_all(replace_all(base, "\t", "   "), " ", "  \t ");
    std::string trailing = replace_all(base, "\n", " \t\n") + "\n\n  \n";
    std::string unterminated = base.substr(0, base.size() - 1);
    std::string glued = replace(replace(base, "Frames: 2", "Frames:2"), "Frame Time: 0.5", "Frame Time:0.5");
    std::string one_line_braces = replace(replace(base, "ROOT hip\n{", "ROOT hip {"),
                                          "End Site\n\t\t{\n\t\t\tOFFSET 0 -2 0\n\t\t}", "End Site { OFFSET 0 -2 0 }");
    std::string keywords_case =
        replace(replace(base, "End Site", "End site"), "CHANNELS 3 Zrotation", "CHANNELS 3 zrotation");
    for (const std::string* text :
         {&crlf, &mixed, &bom, &tabs, &spaces, &trailing, &unterminated, &glued, &one_line_braces, &keywords_case}) {
        auto m = read(*text);
        ASSERT_TRUE(m) << *text;
        ASSERT_EQ(m->skeleton.joints.size(), 2u);
        EXPECT_EQ(m->skeleton.joints[0].name, "hip");
        EXPECT_EQ(m->skeleton.joints[1].name, "knee");
        EXPECT_EQ(m->skeleton.joints[1].channels, expected->skeleton.joints[1].channels);
        EXPECT_EQ(m->skeleton.joints[1].end_site, expected->skeleton.joints[1].end_site);
        EXPECT_EQ(m->clip.frame_time, 0.5);
        EXPECT_EQ(m->clip.values, expected->clip.values);
    }
}

TEST(BvhRead, NumberForms) {
    std::string text = replace(base, "1 2 3 4 5 6 7 8 9", "+1 2.5e+01 -3.22404e-015 .5 5. -.25 +0.125 1E2 1e-400");
    auto m = read(text);
    ASSERT_TRUE(m);
    const double expected[] = {1, 25, -3.22404e-15, 0.5, 5, -0.25, 0.125, 100, 0};
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(m->clip.at(0, i), expected[i]) << i;
}

TEST(BvhRead, NamesAreTheRestOfTheLine) {
    auto m = read(replace(base, "JOINT knee", "JOINT left knee:1 "));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->skeleton.joints[1].name, "left knee:1");
    EXPECT_NE(bvh_profile_problem(m->skeleton), "");
}

TEST(BvhRead, RateOptionOverridesTheFrameTime) {
    auto m = read(base, {.rate = 120});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->clip.frame_time, 1.0 / 120);
    // with a rate given, the file's frame time may be anything
    auto z = read(replace(base, "Frame Time: 0.5", "Frame Time: 0"), {.rate = 30});
    ASSERT_TRUE(z);
    EXPECT_EQ(z->clip.frame_time, 1.0 / 30);
}

TEST(BvhRead, ZeroFrames) {
    auto m = read(replace(base, "Frames: 2\nFrame Time: 0.5\n1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n",
                          "Frames: 0\nFrame Time: 0.5\n"));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->clip.frames, 0u);
    EXPECT_TRUE(m->clip.values.empty());
}

TEST(BvhRead, NestedJointsInFileOrder) {
    const std::string text =
        "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
        " JOINT b\n {\n  OFFSET 1 0 0\n  CHANNELS 1 Xrotation\n"
        "  JOINT c\n  {\n   OFFSET 2 0 0\n   CHANNELS 1 Yrotation\n  }\n"
        " }\n"
        " JOINT d\n {\n  OFFSET 3 0 0\n  CHANNELS 1 Zrotation\n  End Site\n  {\n   OFFSET 4 0 0\n  }\n }\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 4 5 6\n";
    auto m = read(text);
    ASSERT_TRUE(m);
    const auto& j = m->skeleton.joints;
    ASSERT_EQ(j.size(), 4u);
    EXPECT_EQ(j[0].name + j[1].name + j[2].name + j[3].name, "abcd");
    EXPECT_EQ(j[1].parent, 0);
    EXPECT_EQ(j[2].parent, 1);
    EXPECT_EQ(j[3].parent, 0);
    EXPECT_FALSE(j[2].end_site);
    EXPECT_EQ(*j[3].end_site, Eigen::Vector3d(4, 0, 0));
    EXPECT_EQ(m->skeleton.channel_offsets(), (std::vector<std::size_t>{0, 3, 4, 5}));
    EXPECT_EQ(m->clip.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

// ---- errors -------------------------------------------------------------------

TEST(BvhErrors, Hierarchy) {
    EXPECT_EQ(errors(""), Strings{"1:1 E115 empty file: a BVH file starts with 'HIERARCHY'"});
    EXPECT_EQ(errors(" \r\n\t\n"), Strings{"3:1 E115 empty file: a BVH file starts with 'HIERARCHY'"});
    EXPECT_EQ(errors("HIERARCHIE\n"), Strings{"1:1 E101 expected 'HIERARCHY', found 'HIERARCHIE'"});
    EXPECT_EQ(errors("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 1\n"),
              Strings{"2:1 E107 empty hierarchy: no ROOT before 'MOTION'"});
    EXPECT_EQ(errors("HIERARCHY\n"), Strings{"2:1 E115 unexpected end of file: expected 'ROOT'"});
    EXPECT_EQ(errors("HIERARCHY\nJOINT a\n"), Strings{"2:1 E101 expected 'ROOT', found 'JOINT'"});
    EXPECT_EQ(errors(replace(base, "ROOT hip", "ROOT")), Strings{"2:5 E101 expected a joint name after 'ROOT'"});
    EXPECT_EQ(errors(replace(base, "JOINT knee\n\t{", "JOINT knee\n\t(")),
              Strings{"7:2 E102 expected '{' after joint 'knee', found '('"});
    EXPECT_EQ(errors(replace(base, "\t}\n}\nMOTION", "\t}\nMOTION")),
              Strings{"15:1 E102 missing '}' closing joint 'hip'"});
    // braces are counted: a missing one shows where the file ends up one short
    EXPECT_EQ(errors(replace(base, "\t\t}\n\t}\n}", "\t}\n}")), Strings{"15:1 E102 missing '}' closing joint 'hip'"});
    EXPECT_EQ(errors(replace(base, "\t\t\tOFFSET 0 -2 0\n\t\t}", "\t\t\tOFFSET 0 -2 0\n\t\tJOINT toe")),
              Strings{"13:3 E102 missing '}' closing 'End Site'"});
    EXPECT_EQ(errors(replace(base, "\t\t\tOFFSET 0 -2 0\n\t\t}", "\t\t\tOFFSET 0 -2 0\n\t\t)")),
              Strings{"13:3 E101 expected '}' closing 'End Site', found ')'"});
    EXPECT_EQ(errors(replace(base, "}\nMOTION", "}\n}\nMOTION")), Strings{"16:1 E102 unmatched '}': no joint is open"});
    EXPECT_EQ(errors(replace(base, "CHANNELS 3 Zrotation", "CHANNELS 3 Zrotatoin")),
              Strings{"9:14 E103 unknown channel 'Zrotatoin'"});
    EXPECT_EQ(
        errors(replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 7 Zrotation Xrotation Yrotation")),
        Strings{"9:12 E104 channel count must be a whole number from 0 to 6, found '7'"});
    EXPECT_EQ(errors(replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS three")),
              Strings{"9:12 E104 channel count must be a whole number from 0 to 6, found 'three'"});
    EXPECT_EQ(errors(replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS")),
              Strings{"9:11 E104 missing channel count after 'CHANNELS'"});
    EXPECT_EQ(errors(replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation")),
              Strings{"9:12 E104 'CHANNELS 3' is followed by 2 channel names"});
    EXPECT_EQ(errors(replace(base, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 1 Zrotation Xrotation")),
              Strings{"9:12 E104 'CHANNELS 1' is followed by 2 channel names"});
    EXPECT_EQ(errors(replace(base, "JOINT knee", "JOINT hip")), Strings{"6:8 E105 duplicate joint name 'hip'"});
    EXPECT_EQ(errors(replace(base, "Zrotation Xrotation Yrotation\n\t\tEnd", "Zrotation Xrotation Zrotation\n\t\tEnd")),
              Strings{"9:34 E106 channel 'Zrotation' is listed twice"});
    EXPECT_EQ(errors(replace(base, "OFFSET 0 -1.5 0.25", "OFFSET 0 -1.5")),
              Strings{"8:3 E101 'OFFSET' needs 3 numbers, found 2"});
    EXPECT_EQ(errors(replace(base, "OFFSET 0 -1.5 0.25", "OFFSET 0 -1,5 0.25")),
              Strings{"8:12 E112 '-1,5' is not a number"});
    EXPECT_EQ(errors(replace(base, "OFFSET 0 -1.5 0.25", "OFFSET 0 nan 0.25")),
              Strings{"8:12 E113 'nan' is not a finite number"});
    EXPECT_EQ(errors(replace(base, "\t\tOFFSET 0 -1.5 0.25\n", "")),
              Strings{"8:3 E101 expected 'OFFSET' in joint 'knee', found 'CHANNELS'"});
    EXPECT_EQ(errors(replace(base, "End Site", "End Sight")),
              Strings{"10:7 E101 expected 'Site' after 'End', found 'Sight'"});
    EXPECT_EQ(errors(replace(base, "\t}\n}\nMOTION", "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 0 0\n\t\t}\n\t}\n}\nMOTION")),
              Strings{"14:3 E101 a second 'End Site' in joint 'knee'"});
    EXPECT_EQ(errors(replace(base, "}\nMOTION", "}\nROOT other\n{\n}\nMOTION")),
              Strings{"16:1 E101 expected 'MOTION', found a second 'ROOT'"});
    EXPECT_EQ(errors(replace(base, "}\nMOTION", "}\nmotion?")),
              Strings{"16:1 E101 expected 'MOTION', found 'motion?'"});
    EXPECT_EQ(errors(replace(base, "\t\tEnd Site", "\t\tCHANNELS 0\n\t\tEnd Site")),
              Strings{"10:3 E101 unexpected 'CHANNELS': joint 'knee' has one OFFSET then one CHANNELS line, before its "
                      "children"});
    EXPECT_EQ(errors(replace(base, "\t\tEnd Site", "\t\tJoint_X")),
              Strings{"10:3 E101 expected 'JOINT', 'End Site' or '}', found 'Joint_X'"});
}

TEST(BvhErrors, NonStructuralHierarchyErrorsAreAllReported) {
    std::string text = replace(base, "JOINT knee", "JOINT hip");
    text = replace(text, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrot Xrotation Xrotation");
    text = replace(text, "-1 -2 -3 -4 -5 -6 -7 -8 -9", "-1 -2 -3 -4 -5 -6 -7 -8 x");
    EXPECT_EQ(errors(text),
              (Strings{"6:8 E105 duplicate joint name 'hip'", "9:14 E103 unknown channel 'Zrot'",
                       "9:29 E106 channel 'Xrotation' is listed twice", "20:25 E112 'x' is not a number"}));
}

TEST(BvhErrors, Truncated) {
    std::string cut = base.substr(0, base.find("\t\tEnd Site"));
    EXPECT_EQ(errors(cut), Strings{"10:1 E115 unexpected end of file: joint 'knee' is not closed"});
    EXPECT_EQ(errors(base.substr(0, base.find("MOTION"))),
              Strings{"16:1 E115 unexpected end of file: no MOTION section"});
    EXPECT_EQ(errors(base.substr(0, base.find("OFFSET 0 -2"))),
              Strings{"12:4 E115 unexpected end of file: expected 'OFFSET' in the End Site of 'knee'"});
    EXPECT_EQ(errors(base.substr(0, base.find("\t\t}\n\t}"))),
              Strings{"13:1 E115 unexpected end of file: End Site is not closed"});
    EXPECT_EQ(errors(base.substr(0, base.find("Frames"))),
              Strings{"17:1 E115 unexpected end of file: expected 'Frames:'"});
    EXPECT_EQ(errors(base.substr(0, base.find("Frame Time"))),
              Strings{"18:1 E115 unexpected end of file: expected 'Frame Time:'"});
    EXPECT_EQ(errors(base.substr(0, base.find(" 2\nFrame"))),
              Strings{"17:8 E115 unexpected end of file: expected a frame count after 'Frames:'"});
    // a cut in the middle of a frame line: the line is short and a frame is missing
    EXPECT_EQ(errors(base.substr(0, base.find(" -5 -6"))), Strings{"20:12 E111 frame 2 has 4 values, expected 9"});
    EXPECT_EQ(errors(base.substr(0, base.find("-1 -2"))),
              Strings{"17:9 E110 frame count is 2 but 1 frame line follows"});
}

TEST(BvhErrors, MotionHeader) {
    EXPECT_EQ(errors(replace(base, "Frames: 2", "Frame: 2")), Strings{"17:1 E101 expected 'Frames:', found 'Frame:'"});
    EXPECT_EQ(errors(replace(base, "Frames: 2", "Frames: 2.0")),
              Strings{"17:9 E101 expected a whole frame count after 'Frames:', found '2.0'"});
    EXPECT_EQ(errors(replace(base, "Frames: 2", "Frames: -2")),
              Strings{"17:9 E101 expected a whole frame count after 'Frames:', found '-2'"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5\n", "")),
              Strings{"18:1 E114 missing 'Frame Time:' line after 'Frames:'"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Time:")),
              Strings{"18:12 E114 missing frame time after 'Frame Time:'"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Time: 0")),
              Strings{"18:13 E114 frame time must be positive, found '0'"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Time: -0.01")),
              Strings{"18:13 E114 frame time must be positive, found '-0.01'"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Time: inf")),
              Strings{"18:13 E113 'inf' is not a finite number"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Time: 1/120")),
              Strings{"18:13 E112 '1/120' is not a number"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Time: 0.5 s")),
              Strings{"18:17 E101 unexpected 's' after the frame time"});
    EXPECT_EQ(errors(replace(base, "Frame Time: 0.5", "Frame Tim: 0.5")),
              Strings{"18:7 E101 expected 'Time:' after 'Frame', found 'Tim:'"});
}

TEST(BvhErrors, FrameLines) {
    EXPECT_EQ(errors(replace(base, "Frames: 2", "Frames: 3")),
              Strings{"17:9 E110 frame count is 3 but 2 frame lines follow"});
    EXPECT_EQ(errors(replace(base, "Frames: 2", "Frames: 1")),
              Strings{"17:9 E110 frame count is 1 but 2 frame lines follow"});
    EXPECT_EQ(errors(replace(base, "-1 -2 -3 -4 -5 -6 -7 -8 -9\n", "")),
              Strings{"17:9 E110 frame count is 2 but 1 frame line follows"});
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8")),
              Strings{"19:16 E111 frame 1 has 8 values, expected 9"});
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10 11")),
              Strings{"19:19 E111 frame 1 has 11 values, expected 9"});
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10 11")),
              Strings{"19:19 E111 frame 1 has 11 values, expected 9"});
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 four 5 6 7 8 9")),
              Strings{"19:7 E112 'four' is not a number"});
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9x")),
              Strings{"19:17 E112 '9x' is not a number"});
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 +-4 ++5 0x6 7 8 9")),
              (Strings{"19:7 E112 '+-4' is not a number", "19:11 E112 '++5' is not a number",
                       "19:15 E112 '0x6' is not a number"}));
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 nan 5 -nan inf -infinity 1e999")),
              (Strings{"19:7 E113 'nan' is not a finite number", "19:13 E113 '-nan' is not a finite number",
                       "19:18 E113 'inf' is not a finite number", "19:22 E113 '-infinity' is not a finite number",
                       "19:32 E113 '1e999' is out of range"}));
    // a split frame: two short lines, one error each, and the count
    EXPECT_EQ(errors(replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5\n6 7 8 9")),
              (Strings{"17:9 E110 frame count is 2 but 3 frame lines follow",
                       "19:10 E111 frame 1 has 5 values, expected 9", "20:8 E111 frame 2 has 4 values, expected 9"}));
}

TEST(BvhRead, UnkeptValuesAreCheckedTheSameButNotStored) {
    BvhReadOptions unkept;
    unkept.keep_values = false;
    auto kept = read(base);
    auto checked = read(base, unkept);
    ASSERT_TRUE(kept && checked);
    EXPECT_EQ(checked->clip.frames, 2u);
    EXPECT_EQ(checked->clip.channels, 9u);
    EXPECT_TRUE(checked->clip.values.empty());
    EXPECT_EQ(kept->clip.values.size(), 18u);
    EXPECT_EQ(checked->skeleton.joints.size(), kept->skeleton.joints.size());
    // every frame problem is found either way, at the same place
    for (const std::string& bad :
         {replace(base, "Frames: 2", "Frames: 3"), replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8"),
          replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10 11"),
          replace(base, "-1 -2 -3 -4 -5 -6 -7 -8 -9", "-1 -2 -3 -4 -5 -6 -7 -8 nan"),
          replace(base, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5\n6 7 8 9")})
        EXPECT_EQ(errors(bad, unkept), errors(bad));
}

TEST(BvhRead, BlankLinesBetweenAndAfterFramesKeepTheValuesInPlace) {
    auto m = read(replace(base, "1 2 3 4 5 6 7 8 9\n", "1 2 3 4 5 6 7 8 9\n\n  \r\n") + "\n\n");
    ASSERT_TRUE(m);
    ASSERT_EQ(m->clip.values.size(), 18u);
    EXPECT_EQ(m->clip.at(1, 0), -1);
    EXPECT_EQ(m->clip.at(1, 8), -9);
}

TEST(BvhErrors, AWrongValueCountCausesNoCascade) {
    std::string text = replace(base, "Frames: 2", "Frames: 6");
    text += "1 2 3 4 5 6 7 8\n1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n";
    EXPECT_EQ(errors(text), Strings{"21:16 E111 frame 3 has 8 values, expected 9"});
}

TEST(BvhErrors, AllMotionProblemsUpToTwenty) {
    std::string text = replace(base, "Frames: 2", "Frames: 32");
    for (int i = 0; i < 30; ++i) text += "1 2 3 4 5 6 7 8 x\n";
    SourceFile file("t.bvh", text);
    Diagnostics d;
    EXPECT_FALSE(read_bvh(file, d));
    ASSERT_EQ(d.size(), 20u);
    for (std::size_t i = 0; i < 20; ++i) {
        EXPECT_EQ(d.items()[i].code, "E112");
        EXPECT_EQ(file.locate(d.items()[i].span.begin).line, 21 + i);
        EXPECT_EQ(d.items()[i].notes.size(), i == 19 ? 1u : 0u);
    }
    EXPECT_EQ(d.items()[19].notes[0].message, "stopped after 20 problems");

    // exactly 20: no note
    std::string twenty = replace(base, "Frames: 2", "Frames: 22");
    for (int i = 0; i < 20; ++i) twenty += "1 2 3 4 5 6 7 8 x\n";
    Diagnostics d20;
    EXPECT_FALSE(read_bvh(SourceFile("t.bvh", twenty), d20));
    ASSERT_EQ(d20.size(), 20u);
    EXPECT_TRUE(d20.items()[19].notes.empty());
}

TEST(BvhRead, AnyNestingDepth) {
    // read without recursion: no depth limit, even under the sanitizers
    const int depth = 100000;
    std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
    for (int i = 1; i < depth; ++i) text += fmt::format("JOINT j{}\n{{\nOFFSET 0 1 0\n", i);
    text += "End Site\n{\nOFFSET 0 2 0\n}\n";
    for (int i = 0; i < depth; ++i) text += "}\n";
    text += "MOTION\nFrames: 0\nFrame Time: 1\n";
    auto m = read(text);
    ASSERT_TRUE(m);
    ASSERT_EQ(m->skeleton.joints.size(), static_cast<std::size_t>(depth));
    EXPECT_EQ(m->skeleton.joints.back().parent, depth - 2);
    EXPECT_EQ(m->skeleton.joints.back().end_site, Eigen::Vector3d(0, 2, 0));
    EXPECT_EQ(bvh_profile_problem(m->skeleton),
              "the root 'r' does not have the channels Xposition Yposition "
              "Zposition and three rotations in its rotation order");
}

TEST(BvhErrors, NotesPointAtTheFirstDefinition) {
    SourceFile file("t.bvh", replace(base, "JOINT knee", "JOINT hip"));
    Diagnostics d;
    EXPECT_FALSE(read_bvh(file, d));
    ASSERT_EQ(d.size(), 1u);
    ASSERT_EQ(d.items()[0].notes.size(), 1u);
    EXPECT_EQ(d.items()[0].notes[0].message, "first defined here");
    ASSERT_TRUE(d.items()[0].notes[0].span);
    EXPECT_EQ(file.locate(d.items()[0].notes[0].span->begin).line, 2u);
    EXPECT_EQ(file.locate(d.items()[0].notes[0].span->begin).column, 6u);
}

TEST(BvhErrors, ExistingDiagnosticsAreKept) {
    SourceFile file("t.bvh", base);
    Diagnostics d;
    d.error("E999", {0, 0}, "earlier");
    EXPECT_TRUE(read_bvh(file, d));
    EXPECT_EQ(d.size(), 1u);
}

// Fixed-seed mutations of a valid file (bytes changed, inserted, deleted,
// lines cut): the reader either gives a consistent motion or reports
// diagnostics whose spans lie in the text, never more than 20.
TEST(BvhRead, MutationsGiveAMotionOrDiagnostics) {
    std::mt19937 rng(2024);
    const std::string alphabet = " \t\r\n{}+-.eE0123456789:xnaif\xEF\xBB\xBF";
    std::size_t read_ok = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string text = base;
        int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits && !text.empty(); ++e) {
            std::size_t at = rng() % text.size();
            switch (rng() % 4) {
                case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
                case 1: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
                case 2: text.erase(at, 1 + rng() % 8); break;
                case 3: text.resize(at); break;
            }
        }
        SourceFile file("m.bvh", text);
        Diagnostics d;
        auto m = read_bvh(file, d);
        ASSERT_EQ(m.has_value(), d.size() == 0) << text;
        ASSERT_LE(d.size(), 20u) << text;
        for (const Diagnostic& x : d.items()) {
            ASSERT_LE(x.span.begin, x.span.end) << text;
            ASSERT_LE(x.span.end, text.size()) << text;
            ASSERT_TRUE(x.code.size() == 4 && x.code.rfind("E1", 0) == 0) << x.code;
            ASSERT_FALSE(x.message.empty());
        }
        if (m) {
            ++read_ok;
            ASSERT_EQ(m->clip.channels, m->skeleton.channel_count());
            ASSERT_EQ(m->clip.values.size(), m->clip.frames * m->clip.channels);
            for (double v : m->clip.values) ASSERT_TRUE(std::isfinite(v));
            ASSERT_GT(m->clip.frame_time, 0);
            if (bvh_profile_problem(m->skeleton).empty()) {
                auto again = read(write_bvh(*m));
                ASSERT_TRUE(again) << text;
            }
        }
    }
    EXPECT_GT(read_ok, 30u);  // the mutations also reach the valid paths (59 with this seed)
}

// ---- writing ------------------------------------------------------------------

Motion small_motion() {
    Motion m;
    Joint root;
    root.name = "Hips";
    root.channels = {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Yrotation, C::Xrotation};
    root.rotation_order = {{A::Z, A::Y, A::X}};
    Joint leg;
    leg.name = "Left_Leg2";
    leg.parent = 0;
    leg.offset = {1.25, -0.0000001, 3};
    leg.channels = {C::Xrotation, C::Zrotation, C::Yrotation};
    leg.rotation_order = {{A::X, A::Z, A::Y}};
    leg.end_site = Eigen::Vector3d(0, -10, 0.5);
    Joint arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.offset = {-2, 1e6, 0};
    arm.channels = {C::Zrotation, C::Xrotation, C::Yrotation};
    m.skeleton.joints = {root, leg, arm};
    m.clip.frame_time = 1.0 / 120;
    m.clip.channels = 12;
    m.clip.frames = 2;
    m.clip.values = {0.5,  -0.0, 100.000000004, 1e-7, -1e-7, 12.3456789, 1,  2,  3,  4,  5,  6,
                     -0.5, 0,    -123456.5,     7,    8,     9,          10, 11, 12, 13, 14, 15.0000005};
    return m;
}

TEST(BvhWrite, ExactText) {
    EXPECT_EQ(bvh_profile_problem(small_motion().skeleton), "");
    EXPECT_EQ(write_bvh(small_motion()),
              "HIERARCHY\n"
              "ROOT Hips\n"
              "{\n"
              "\tOFFSET 0 0 0\n"
              "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
              "\tJOINT Left_Leg2\n"
              "\t{\n"
              "\t\tOFFSET 1.25 0 3\n"
              "\t\tCHANNELS 3 Xrotation Zrotation Yrotation\n"
              "\t\tEnd Site\n"
              "\t\t{\n"
              "\t\t\tOFFSET 0 -10 0.5\n"
              "\t\t}\n"
              "\t}\n"
              "\tJOINT arm\n"
              "\t{\n"
              "\t\tOFFSET -2 1000000 0\n"
              "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
              "\t}\n"
              "}\n"
              "MOTION\n"
              "Frames: 2\n"
              "Frame Time: 0.00833333333\n"
              "0.5 0 100 0 0 12.345679 1 2 3 4 5 6\n"
              "-0.5 0 -123456.5 7 8 9 10 11 12 13 14 15.000001\n");
}

TEST(BvhWrite, FrameTimeHasNineSignificantDigits) {
    Motion m = small_motion();
    for (auto [t, text] :
         {std::pair{1.0 / 30, "0.0333333333"}, {0.033333, "0.033333"}, {0.5, "0.5"}, {1.0 / 60, "0.0166666667"}}) {
        m.clip.frame_time = t;
        EXPECT_NE(write_bvh(m).find(std::string("\nFrame Time: ") + text + "\n"), std::string::npos) << text;
    }
}

TEST(BvhWrite, DepthFirstOrderWhateverTheIndexOrder) {
    // root, then two children, then a grandchild of the first child: the file
    // lists root, a, a1, b, and the values follow the file order.
    Motion m = small_motion();
    Joint grandchild;
    grandchild.name = "leg_tip";
    grandchild.parent = 1;
    grandchild.channels = {C::Zrotation, C::Xrotation, C::Yrotation};
    m.skeleton.joints.push_back(grandchild);
    m.clip.channels = 15;
    m.clip.frames = 1;
    m.clip.values = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    ASSERT_EQ(bvh_profile_problem(m.skeleton), "");
    std::string text = write_bvh(m);
    EXPECT_NE(text.find("1 2 3 4 5 6 7 8 9 13 14 15 10 11 12\n"), std::string::npos) << text;
    auto back = read(text);
    ASSERT_TRUE(back);
    ASSERT_EQ(back->skeleton.joints.size(), 4u);
    EXPECT_EQ(back->skeleton.joints[2].name, "leg_tip");
    EXPECT_EQ(back->skeleton.joints[2].parent, 1);
    EXPECT_EQ(back->skeleton.joints[3].name, "arm");
    EXPECT_EQ(back->skeleton.joints[3].parent, 0);
}

TEST(BvhWrite, ProfileProblems) {
    auto problem = [](auto change) {
        Motion m = small_motion();
        change(m.skeleton);
        return bvh_profile_problem(m.skeleton);
    };
    EXPECT_EQ(problem([](Skeleton& s) { s.joints.clear(); }), "the skeleton has no joints");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[1].name = "Left Leg"; }),
              "joint name 'Left Leg' is not plain: names are [A-Za-z0-9_] only");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[1].name = ""; }),
              "joint name '' is not plain: names are [A-Za-z0-9_] only");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[2].name = "Hips"; }), "joint name 'Hips' is used twice");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[2].parent = -1; }), "joint 'arm' is a second root");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[1].parent = 2; }), "joint 'Left_Leg2' comes before its parent");
    EXPECT_EQ(problem([](Skeleton& s) {
                  s.joints[0].offset = {0, 1, 0};
              }),
              "the root 'Hips' has offset 0 1 0: the profile's root offset is 0 0 0");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[2].pre = axis_rotation(Axis::X, 10); }),
              "joint 'arm' has a pre-rotation (ASF axis): fold it into its rotations");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[2].offset.x() = NAN; }),
              "joint 'arm' has an offset that is not finite");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[0].channels.erase(s.joints[0].channels.begin()); }),
              "the root 'Hips' does not have the channels Xposition Yposition Zposition and three rotations in its "
              "rotation order");
    EXPECT_EQ(problem([](Skeleton& s) {
                  s.joints[0].rotation_order = {{A::Z, A::X, A::Y}};
              }),
              "the root 'Hips' does not have the channels Xposition Yposition Zposition and three rotations in its "
              "rotation order");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[1].channels.insert(s.joints[1].channels.begin(), C::Xposition); }),
              "joint 'Left_Leg2' has position channels: only the root may");
    EXPECT_EQ(problem([](Skeleton& s) { s.joints[1].channels.pop_back(); }),
              "joint 'Left_Leg2' does not have exactly three rotation channels in its rotation order");
    EXPECT_EQ(problem([](Skeleton& s) {
                  s.joints[1].channels = {C::Xrotation, C::Yrotation, C::Zrotation};
              }),
              "joint 'Left_Leg2' does not have exactly three rotation channels in its rotation order");
}

// Printing with 6 decimals moves a value by at most 0.5e-6; reading the
// printed decimal back adds at most half an ulp of the result.
bool within_print_precision(double a, double b) {
    return std::abs(a - b) <= 0.5e-6 + std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(b));
}

bool within_print_precision(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    for (int i = 0; i < 3; ++i)
        if (!within_print_precision(a[i], b[i])) return false;
    return true;
}

void expect_same_structure(const Skeleton& a, const Skeleton& b) {
    ASSERT_EQ(a.joints.size(), b.joints.size());
    for (std::size_t i = 0; i < a.joints.size(); ++i) {
        const Joint& x = a.joints[i];
        const Joint& y = b.joints[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.parent, y.parent) << x.name;
        EXPECT_EQ(x.channels, y.channels) << x.name;
        EXPECT_EQ(x.rotation_order, y.rotation_order) << x.name;
        EXPECT_EQ(y.pre, Eigen::Matrix3d::Identity());
        EXPECT_TRUE(within_print_precision(x.offset, y.offset)) << x.name;
        ASSERT_EQ(x.end_site.has_value(), y.end_site.has_value()) << x.name;
        if (x.end_site) {
            EXPECT_TRUE(within_print_precision(*x.end_site, *y.end_site)) << x.name;
        }
    }
}

void expect_same_values(const Clip& a, const Clip& b) {
    ASSERT_EQ(a.frames, b.frames);
    ASSERT_EQ(a.channels, b.channels);
    ASSERT_EQ(a.values.size(), b.values.size());
    std::size_t off = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i) off += !within_print_precision(a.values[i], b.values[i]);
    EXPECT_EQ(off, 0u);
    // 9 significant digits
    EXPECT_LE(std::abs(a.frame_time - b.frame_time), 0.5e-8 * a.frame_time);
}

TEST(BvhWrite, RoundTripOfAHandBuiltMotion) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(-180, 180), length(-50, 50);
    Motion m;
    m.skeleton.joints.resize(12);
    for (std::size_t i = 0; i < m.skeleton.joints.size(); ++i) {
        Joint& j = m.skeleton.joints[i];
        j.name = fmt::format("j{}", i);
        j.parent = i == 0 ? -1 : static_cast<int>((i - 1) / 2);  // a binary tree, breadth first
        j.rotation_order = all_rotation_orders()[i % 6];
        if (i == 0)
            j.channels = {C::Xposition, C::Yposition, C::Zposition};
        else
            j.offset = {length(rng), length(rng), length(rng)};
        for (Axis a : j.rotation_order.axes) j.channels.push_back(static_cast<C>(3 + static_cast<int>(a)));
        if (i >= 6) j.end_site = Eigen::Vector3d(length(rng), length(rng), length(rng));
    }
    // Depth-first order, which the reader gives back.
    {
        std::vector<Joint> dfs;
        std::vector<int> new_index(m.skeleton.joints.size());
        auto visit = [&](auto&& self, int i) -> void {
            new_index[i] = static_cast<int>(dfs.size());
            Joint j = m.skeleton.joints[i];
            if (j.parent >= 0) j.parent = new_index[j.parent];
            dfs.push_back(j);
            for (std::size_t c = 0; c < m.skeleton.joints.size(); ++c)
                if (m.skeleton.joints[c].parent == i) self(self, static_cast<int>(c));
        };
        visit(visit, 0);
        m.skeleton.joints = dfs;
    }
    m.clip.channels = m.skeleton.channel_count();
    m.clip.frames = 50;
    m.clip.frame_time = 1.0 / 120;
    for (std::size_t f = 0; f < m.clip.frames; ++f)
        for (std::size_t c = 0; c < m.clip.channels; ++c) m.clip.values.push_back(c < 3 ? length(rng) : angle(rng));
    m.clip.values[5] = -0.0;
    m.clip.values[6] = 1e-9;
    ASSERT_EQ(bvh_profile_problem(m.skeleton), "");

    std::string text = write_bvh(m);
    auto back = read(text);
    ASSERT_TRUE(back);
    expect_same_structure(m.skeleton, back->skeleton);
    expect_same_values(m.clip, back->clip);
    // and writing again gives the same text
    EXPECT_EQ(write_bvh(*back), text);
    EXPECT_EQ(text.find('\r'), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
}

// ---- the corpus ---------------------------------------------------------------

struct ManifestRow {
    std::string path;
    std::map<std::string, std::string> notes;  // "joints" -> "43", "Frames:" -> "317", ...
    std::string root_channels, joint_channels;
};

// The BVH rows of MANIFEST.tsv, with their validation notes, e.g.
// "joints=43 channels=132; Frames:=317, motion lines=317; Frame Time=0.00833333;
//  root channels: Xposition ...; joint channels: Zrotation ...".
std::vector<ManifestRow> manifest_bvh_rows() {
    std::istringstream in(test::read_text(test::corpus_dir() / "MANIFEST.tsv"));
    std::string line;
    std::getline(in, line);
    auto split = [](const std::string& s, char sep) {
        std::vector<std::string> out;
        std::string cell;
        std::istringstream cells(s);
        while (std::getline(cells, cell, sep)) out.push_back(cell);
        if (!s.empty() && s.back() == sep) out.emplace_back();
        return out;
    };
    std::vector<std::string> header = split(line, '\t');
    auto column = [&](const std::string& name) {
        auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
    };
    const std::size_t path = column("local_path"), format = column("format"), notes = column("validation_notes");
    std::vector<ManifestRow> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> cells = split(line, '\t');
        if (cells.size() <= std::max({path, format, notes}) || cells[format] != "BVH") continue;
        ManifestRow row;
        row.path = cells[path];
        for (std::string part : split(cells[notes], ';')) {
            part.erase(0, part.find_first_not_of(' '));
            if (part.rfind("root channels: ", 0) == 0)
                row.root_channels = part.substr(15);
            else if (part.rfind("joint channels: ", 0) == 0)
                row.joint_channels = part.substr(16);
            else
                for (std::string item : split(part, ','))
                    // "joints=43 channels=132" holds two; "motion lines=317" one
                    for (std::string pair :
                         std::count(item.begin(), item.end(), '=') > 1 ? split(item, ' ') : std::vector{item}) {
                        pair.erase(0, pair.find_first_not_of(' '));
                        std::size_t eq = pair.find('=');
                        if (eq != std::string::npos) row.notes[pair.substr(0, eq)] = pair.substr(eq + 1);
                    }
        }
        rows.push_back(row);
    }
    return rows;
}

std::string channel_list(const Joint& j) {
    std::string s;
    for (ChannelType t : j.channels) {
        if (!s.empty()) s += ' ';
        s += bvh_name(t);
    }
    return s;
}

std::optional<Motion> read_corpus_file(const std::string& relative, std::string* rendered = nullptr) {
    SourceFile file(relative, test::read_text(test::corpus_dir() / relative));
    Diagnostics d;
    auto m = read_bvh(file, d);
    if (rendered)
        for (const Diagnostic& x : d.sorted()) *rendered += x.code + " " + x.message + "\n";
    return m;
}

TEST(BvhCorpus, EveryFileReadsAndMatchesTheManifest) {
    HAL_REQUIRE_CORPUS();
    std::vector<ManifestRow> rows = manifest_bvh_rows();
    // every *.bvh in the corpus is in the manifest
    std::size_t on_disk = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::corpus_dir()))
        if (e.path().extension() == ".bvh") {
            ++on_disk;
            std::string rel = std::filesystem::relative(e.path(), test::corpus_dir()).generic_string();
            EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [&](const ManifestRow& r) { return r.path == rel; }))
                << rel;
        }
    EXPECT_EQ(rows.size(), on_disk);
    EXPECT_GE(rows.size(), 40u);
    for (const ManifestRow& row : rows) {
        SCOPED_TRACE(row.path);
        std::string problems;
        auto m = read_corpus_file(row.path, &problems);
        ASSERT_TRUE(m) << problems;
        // The manifest counts ROOT and JOINT, not End Sites.
        ASSERT_TRUE(row.notes.count("joints") && row.notes.count("channels") && row.notes.count("Frames:") &&
                    row.notes.count("motion lines") && row.notes.count("Frame Time"));
        EXPECT_EQ(std::to_string(m->skeleton.joints.size()), row.notes.at("joints"));
        EXPECT_EQ(std::to_string(m->clip.channels), row.notes.at("channels"));
        EXPECT_EQ(std::to_string(m->clip.frames), row.notes.at("Frames:"));
        EXPECT_EQ(std::to_string(m->clip.frames), row.notes.at("motion lines"));
        EXPECT_EQ(m->clip.frame_time, std::stod(row.notes.at("Frame Time")));
        EXPECT_EQ(m->clip.values.size(), m->clip.frames * m->clip.channels);
        EXPECT_EQ(channel_list(m->skeleton.joints[0]), row.root_channels);
        for (std::size_t i = 1; i < m->skeleton.joints.size(); ++i)
            EXPECT_EQ(channel_list(m->skeleton.joints[i]), row.joint_channels) << m->skeleton.joints[i].name;
    }
}

TEST(BvhCorpus, KnownValues) {
    HAL_REQUIRE_CORPUS();
    // First values of frame 1 and the Spine offset repeated by its position
    // channels (Bandai), as printed in the files.
    auto daz = read_corpus_file("cmu-bvh/daz-friendly/07/07_01.bvh");
    ASSERT_TRUE(daz);
    EXPECT_EQ(daz->clip.at(0, 0), 49.9895);
    EXPECT_EQ(daz->clip.at(0, 2), -171.262);
    EXPECT_EQ(daz->clip.at(0, 12), 2.91706e-15);
    EXPECT_EQ(daz->skeleton.joints[1].name, "abdomen");
    EXPECT_EQ(daz->skeleton.joints[1].offset, Eigen::Vector3d(0, 20.6881, -0.73152));
    EXPECT_EQ(daz->skeleton.joints[1].rotation_order, (RotationOrder{{A::Z, A::X, A::Y}}));
    EXPECT_EQ(daz->skeleton.joints[0].rotation_order, (RotationOrder{{A::Z, A::Y, A::X}}));
    auto bandai = read_corpus_file("bandai-namco/dataset-1/dataset-1_walk_normal_001.bvh");
    ASSERT_TRUE(bandai);
    int spine = bandai->skeleton.find("Spine");
    ASSERT_GE(spine, 0);
    EXPECT_EQ(bandai->skeleton.joints[spine].offset.x(), 15.7357);
    EXPECT_EQ(bandai->clip.at(0, bandai->skeleton.channel_offsets()[spine]), 15.7357);
    auto raw = read_corpus_file("cmu-bvh/amc2bvh-raw/16/16_01.bvh");
    ASSERT_TRUE(raw);
    EXPECT_EQ(raw->clip.frame_time, 0.033333);  // what the file says (wrong: the capture is 120 fps)
}

TEST(BvhCorpus, RoundTripOfTheFilesInTheWriterProfile) {
    HAL_REQUIRE_CORPUS();
    std::size_t in_profile = 0, others = 0;
    for (const ManifestRow& row : manifest_bvh_rows()) {
        SCOPED_TRACE(row.path);
        auto m = read_corpus_file(row.path);
        ASSERT_TRUE(m);
        std::string problem = bvh_profile_problem(m->skeleton);
        if (row.path.rfind("bandai-namco/", 0) == 0) {
            // every Bandai joint has position channels
            EXPECT_EQ(problem, "joint 'Hips' has position channels: only the root may");
            ++others;
            continue;
        }
        ASSERT_EQ(problem, "");
        ++in_profile;
        std::string text = write_bvh(*m);
        auto back = read(text);
        ASSERT_TRUE(back);
        expect_same_structure(m->skeleton, back->skeleton);
        expect_same_values(m->clip, back->clip);
        EXPECT_EQ(back->clip.frame_time, m->clip.frame_time);
    }
    EXPECT_EQ(in_profile, 10u);
    EXPECT_EQ(others, 32u);
}

}  // namespace
}  // namespace hal::runtime
