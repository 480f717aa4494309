// ASF/AMC reading and AMC writing on small texts: the exact skeleton and
// clip, units, line endings, Latin-1 bytes, and every diagnostic code with
// its message and position.
#include "runtime/acclaim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "diagnostics/render.hpp"
#include "runtime/forward_kinematics.hpp"
#include "test_support.hpp"

namespace hal::runtime {
namespace {

using Codes = std::vector<std::string>;
using A = Axis;
using C = ChannelType;
constexpr double inf = INFINITY;

struct Asf {
    SourceFile file;
    Diagnostics diagnostics;
    std::optional<Skeleton> skeleton;
    explicit Asf(std::string text) : file("t.asf", std::move(text)) { skeleton = read_asf(file, diagnostics); }
    Codes codes() const { return test::codes_at(file, diagnostics); }
    std::string message(std::size_t i) const { return diagnostics.sorted().at(i).message; }
};

struct Amc {
    SourceFile file;
    Diagnostics diagnostics;
    std::optional<Clip> clip;
    Amc(const Skeleton& s, std::string text, AmcReadOptions options = {}) : file("t.amc", std::move(text)) {
        clip = read_amc(file, s, diagnostics, options);
    }
    Codes codes() const { return test::codes_at(file, diagnostics); }
    std::string message(std::size_t i) const { return diagnostics.sorted().at(i).message; }
};

// Bones listed in another order than the joints come out (depth first from
// :hierarchy): lfemur, ltibia, lowerback, head.
const std::string skeleton_text =
    "# test skeleton\n"
    ":version 1.10\n"
    ":name test\n"
    ":units\n"
    "  mass 1.0\n"
    "  length 0.45\n"
    "  angle deg\n"
    ":documentation\n"
    "   free text, with (parentheses) and numbers 1 2 3\n"
    ":root\n"
    "   order TX TY TZ RX RY RZ\n"
    "   axis XYZ\n"
    "   position 1 2 3\n"
    "   orientation 0 0 0\n"
    ":bonedata\n"
    "  begin\n"
    "     id 1\n"
    "     name lfemur\n"
    "     direction 0 -1 0\n"
    "     length 7.5\n"
    "     axis 0 0 20 XYZ\n"
    "    dof rx ry rz\n"
    "    limits (-160.0 20.0)\n"
    "           (-inf inf)\n"
    "           (-60.0 70.0)\n"
    "  end\n"
    "  begin\n"
    "     id 2\n"
    "     name ltibia\n"
    "     direction 0 -1 0\n"
    "     length 7\n"
    "     axis 10 20 30 XYZ\n"
    "    dof rz rx\n"
    "    limits (-10 170) ( 0 inf )\n"
    "  end\n"
    "  begin\n"
    "     id 3\n"
    "     name lowerback\n"
    "     direction 0 1 0\n"
    "     length 2\n"
    "     axis 10 20 30 ZYX\n"
    "  end\n"
    "  begin\n"
    "     id 4\n"
    "     name head\n"
    "     direction 0 0.6 0.8\n"
    "     length 1.5\n"
    "     axis 0 0 0 XYZ\n"
    "    dof ry tx\n"
    "    limits (-30 30) (-inf inf)\n"
    "  end\n"
    ":hierarchy\n"
    "  begin\n"
    "    root lowerback lfemur\n"
    "    lfemur ltibia\n"
    "    lowerback head\n"
    "  end\n";

void expect_matrix(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual(r, c), expected(r, c), 1e-15) << r << "," << c;
}

Eigen::Matrix3d rows(std::initializer_list<double> v) {
    Eigen::Matrix3d m;
    auto it = v.begin();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = *it++;
    return m;
}

TEST(AsfReader, BuildsTheSkeleton) {
    Asf a(skeleton_text);
    ASSERT_TRUE(a.skeleton) << testing::PrintToString(a.codes());
    EXPECT_EQ(a.diagnostics.size(), 0u);
    const Skeleton& s = *a.skeleton;
    EXPECT_EQ(s.source, Skeleton::Source::asf);
    EXPECT_DOUBLE_EQ(s.metres_per_unit, 0.0254 / 0.45);
    EXPECT_EQ(s.asf_root_order, "TX TY TZ RX RY RZ");
    EXPECT_EQ(s.asf_root_axis, "XYZ");

    ASSERT_EQ(s.joints.size(), 5u);
    std::vector<std::string> names;
    std::vector<int> parents;
    for (const Joint& j : s.joints) {
        names.push_back(j.name);
        parents.push_back(j.parent);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"root", "lowerback", "head", "lfemur", "ltibia"}));
    EXPECT_EQ(parents, (std::vector<int>{-1, 0, 1, 0, 3}));

    const Joint& root = s.joints[0];
    EXPECT_EQ(root.offset, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(root.channels,
              (std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Xrotation, C::Yrotation, C::Zrotation}));
    EXPECT_EQ(root.rotation_order, (RotationOrder{{A::Z, A::Y, A::X}}));
    EXPECT_EQ(root.pre, Eigen::Matrix3d::Identity());
    EXPECT_FALSE(root.end_site);
    EXPECT_FALSE(root.asf);

    const Joint& lowerback = s.joints[1];
    EXPECT_EQ(lowerback.offset, Eigen::Vector3d::Zero());  // a child of the root
    EXPECT_TRUE(lowerback.channels.empty());
    EXPECT_EQ(lowerback.rotation_order, (RotationOrder{{A::X, A::Y, A::Z}}));  // written ZYX
    // axis 10 20 30 ZYX: 10 about Z applied first, then 20 about Y, 30 about X:
    // C = Rx(30)·Ry(20)·Rz(10)
    expect_matrix(lowerback.pre, rows({0.9254165783983234, -0.16317591116653482, 0.3420201433256687,    //
                                       0.3187957775971678, 0.823172944645501, -0.46984631039295416,     //
                                       -0.20487412870286215, 0.5438381424823255, 0.8137976813493738}));
    EXPECT_FALSE(lowerback.end_site);  // it has a child
    ASSERT_TRUE(lowerback.asf);
    EXPECT_EQ(lowerback.asf->id, 3);
    EXPECT_EQ(lowerback.asf->axis, Eigen::Vector3d(10, 20, 30));
    EXPECT_EQ(lowerback.asf->axis_order, "ZYX");
    EXPECT_TRUE(lowerback.asf->dof.empty());
    EXPECT_TRUE(lowerback.asf->limits.empty());

    const Joint& head = s.joints[2];
    EXPECT_EQ(head.offset, Eigen::Vector3d(0, 2, 0));  // lowerback: length 2 along +Y
    EXPECT_EQ(head.channels, (std::vector<C>{C::Yrotation, C::Xposition}));
    ASSERT_TRUE(head.end_site);
    EXPECT_NEAR((*head.end_site - Eigen::Vector3d(0, 0.9, 1.2)).norm(), 0, 1e-15);
    EXPECT_EQ(head.asf->limits, (std::vector<std::pair<double, double>>{{-30, 30}, {-inf, inf}}));

    const Joint& lfemur = s.joints[3];
    EXPECT_EQ(lfemur.parent, 0);
    EXPECT_EQ(lfemur.offset, Eigen::Vector3d::Zero());
    EXPECT_EQ(lfemur.channels, (std::vector<C>{C::Xrotation, C::Yrotation, C::Zrotation}));
    EXPECT_EQ(lfemur.rotation_order, (RotationOrder{{A::Z, A::Y, A::X}}));
    // axis 0 0 20 XYZ: C = Rz(20)
    expect_matrix(lfemur.pre, rows({0.9396926207859084, -0.3420201433256687, 0,  //
                                    0.3420201433256687, 0.9396926207859084, 0,   //
                                    0, 0, 1}));
    EXPECT_FALSE(lfemur.end_site);
    ASSERT_TRUE(lfemur.asf);
    EXPECT_EQ(lfemur.asf->id, 1);
    EXPECT_EQ(lfemur.asf->direction, Eigen::Vector3d(0, -1, 0));
    EXPECT_EQ(lfemur.asf->length, 7.5);
    EXPECT_EQ(lfemur.asf->axis, Eigen::Vector3d(0, 0, 20));
    EXPECT_EQ(lfemur.asf->axis_order, "XYZ");
    EXPECT_EQ(lfemur.asf->dof, lfemur.channels);
    EXPECT_EQ(lfemur.asf->limits, (std::vector<std::pair<double, double>>{{-160, 20}, {-inf, inf}, {-60, 70}}));

    const Joint& ltibia = s.joints[4];
    EXPECT_EQ(ltibia.parent, 3);
    EXPECT_EQ(ltibia.offset, Eigen::Vector3d(0, -7.5, 0));                     // lfemur's length · direction
    EXPECT_EQ(ltibia.channels, (std::vector<C>{C::Zrotation, C::Xrotation}));  // as written
    EXPECT_EQ(ltibia.rotation_order, (RotationOrder{{A::Z, A::Y, A::X}}));     // from the axis
    // axis 10 20 30 XYZ: C = Rz(30)·Ry(20)·Rx(10)
    expect_matrix(ltibia.pre, rows({0.8137976813493738, -0.44096961052988237, 0.37852230636979245,  //
                                    0.46984631039295416, 0.8825641192593856, 0.01802831123629725,   //
                                    -0.3420201433256687, 0.16317591116653482, 0.9254165783983234}));
    ASSERT_TRUE(ltibia.end_site);
    EXPECT_EQ(*ltibia.end_site, Eigen::Vector3d(0, -7, 0));
    EXPECT_EQ(ltibia.asf->limits, (std::vector<std::pair<double, double>>{{-10, 170}, {0, inf}}));

    EXPECT_EQ(s.channel_count(), 13u);
}

// The joints' pre, offsets and orders give the Acclaim transform: world(bone)
// = world(parent)·C·M·C⁻¹, bone end = start + length·world·direction, with M
// composed in the axis order whatever the order of the dof.
TEST(AsfReader, ForwardKinematicsFollowsTheAcclaimConvention) {
    Asf a(skeleton_text);
    ASSERT_TRUE(a.skeleton);
    const Skeleton& s = *a.skeleton;
    // root 6, lowerback 0, head (ry, tx), lfemur (rx ry rz), ltibia (rz rx)
    std::vector<double> frame = {1, 2, 3, 10, -20, 30, 15, 0, 40, -25, 12, 35, -5};
    Pose pose;
    ForwardKinematics(s).pose(frame.data(), pose);

    // (an explicit return type: a deduced one would be a lazy Eigen product of temporaries)
    auto Cxyz = [](double ax, double ay, double az) -> Eigen::Matrix3d {
        return axis_rotation(A::Z, az) * axis_rotation(A::Y, ay) * axis_rotation(A::X, ax);
    };
    Eigen::Matrix3d root = Cxyz(10, -20, 30);
    Eigen::Vector3d root_at(1, 2, 3);
    Eigen::Matrix3d c_femur = Cxyz(0, 0, 20), c_tibia = Cxyz(10, 20, 30);
    Eigen::Matrix3d femur = root * c_femur * Cxyz(40, -25, 12) * c_femur.transpose();
    Eigen::Matrix3d tibia = femur * c_tibia * Cxyz(-5, 0, 35) * c_tibia.transpose();
    Eigen::Vector3d knee = root_at + 7.5 * femur * Eigen::Vector3d(0, -1, 0);
    Eigen::Vector3d ankle = knee + 7 * tibia * Eigen::Vector3d(0, -1, 0);
    EXPECT_NEAR((pose.joints[3] - root_at).norm(), 0, 1e-12);
    EXPECT_NEAR((pose.joints[4] - knee).norm(), 0, 1e-12);
    ASSERT_EQ(pose.end_sites.size(), 2u);  // head, ltibia
    EXPECT_NEAR((pose.end_sites[1] - ankle).norm(), 0, 1e-12);
}

TEST(AsfReader, RadiansBecomeDegrees) {
    Asf a(
        ":units\n  angle rad\n  length 1\n"
        ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 1.5707963267948966\n"
        ":bonedata\n  begin\n    name b\n    direction 1 0 0\n    length 2\n"
        "    axis 0 0 0.3490658503988659 XYZ\n    dof rx tz\n    limits (-1 0.5) (-3 4)\n  end\n"
        ":hierarchy\n  begin\n    root b\n  end\n");
    ASSERT_TRUE(a.skeleton) << testing::PrintToString(a.codes());
    const Skeleton& s = *a.skeleton;
    EXPECT_DOUBLE_EQ(s.metres_per_unit, 0.0254);
    const AsfBone& b = *s.joints[1].asf;
    EXPECT_NEAR(b.axis[2], 20, 1e-12);
    EXPECT_NEAR(b.limits[0].first, -57.29577951308232, 1e-12);
    EXPECT_NEAR(b.limits[0].second, 28.64788975654116, 1e-12);
    EXPECT_EQ(b.limits[1], (std::pair<double, double>{-3, 4}));  // tz: a length, not converted
    expect_matrix(s.joints[1].pre, axis_rotation(A::Z, 20));
    expect_matrix(s.joints[0].pre, rows({0, -1, 0, 1, 0, 0, 0, 0, 1}));  // orientation: Rz(90)
}

TEST(AsfReader, AcceptsCrlfMixedLineEndingsAndLatin1) {
    std::string text;
    bool crlf = false;
    for (char c : skeleton_text) {
        if (c == '\n' && (crlf = !crlf)) text += '\r';
        text += c;
    }
    text.replace(text.find("free text"), 4,
                 "fr\xfc"
                 "e");  // a Latin-1 byte in the documentation
    Asf a(text);
    ASSERT_TRUE(a.skeleton) << testing::PrintToString(a.codes());
    EXPECT_EQ(a.skeleton->joints.size(), 5u);
    EXPECT_EQ(a.skeleton->joints[4].asf->limits.size(), 2u);
}

TEST(AsfReader, OrdersJointsDepthFirst) {
    Asf a(
        ":root\n  order RX RY RZ TX TY TZ\n  axis ZXY\n"
        ":bonedata\n"
        "  begin\n name c\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n end\n"
        "  begin\n name b\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n end\n"
        "  begin\n name a\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n end\n"
        "  begin\n name d\n direction 0 0 1\n length 3\n axis 0 0 0 XYZ\n end\n"
        ":hierarchy\n  begin\n    root a d\n    a b\n    b c\n  end\n");
    ASSERT_TRUE(a.skeleton) << testing::PrintToString(a.codes());
    std::vector<std::string> names;
    for (const Joint& j : a.skeleton->joints) names.push_back(j.name);
    EXPECT_EQ(names, (std::vector<std::string>{"root", "a", "b", "c", "d"}));
    const Joint& root = a.skeleton->joints[0];
    EXPECT_EQ(root.channels,
              (std::vector<C>{C::Xrotation, C::Yrotation, C::Zrotation, C::Xposition, C::Yposition, C::Zposition}));
    EXPECT_EQ(root.rotation_order, (RotationOrder{{A::Y, A::X, A::Z}}));
    EXPECT_EQ(a.skeleton->asf_root_order, "RX RY RZ TX TY TZ");
    EXPECT_EQ(a.skeleton->asf_root_axis, "ZXY");
    EXPECT_EQ(a.skeleton->joints[3].offset, Eigen::Vector3d(1, 0, 0));
    EXPECT_DOUBLE_EQ(a.skeleton->metres_per_unit, 0.0254);  // no :units: length 1
}

// ---- ASF diagnostics --------------------------------------------------------

// Lines 1-6; a bone block follows on line 7.
const std::string asf_head = ":units\n  length 0.45\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n:bonedata\n";
const std::string asf_tail = ":hierarchy\n  begin\n    root a\n  end\n";

// A bone block "begin / name a / direction / length / axis / ... / end".
std::string bone_a(const std::string& extra = "") {
    return "  begin\n    name a\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n" + extra + "  end\n";
}

TEST(AsfDiagnostics, UnknownSection) {  // E200
    Asf a(asf_head + bone_a() + asf_tail + ":skin\n  skin.obj\n:bonedat\n  anything\n");
    EXPECT_EQ(a.codes(), (Codes{"19:1 E200"}));
    EXPECT_EQ(a.message(0), "unknown section ':bonedat'");
    EXPECT_FALSE(a.skeleton);
}

TEST(AsfDiagnostics, BadNumber) {  // E201
    Asf a(
        ":units\n  length 0.4x\n:root\n  order TX\n  axis XYZ\n  position 0 inf 0\n"
        ":bonedata\n  begin\n    id 1.5\n    name a\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n"
        "    dof rx\n    limits (nan 1)\n  end\n" +
        asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"2:10 E201", "6:14 E201", "9:8 E201", "15:13 E201"}));
    EXPECT_EQ(a.message(0), "bad number '0.4x'");
    EXPECT_EQ(a.message(1), "bad number 'inf'");
    EXPECT_EQ(a.diagnostics.sorted()[1].notes.at(0).message, "only limits may be inf or -inf");
    EXPECT_EQ(a.message(2), "bad number '1.5'");
    EXPECT_EQ(a.message(3), "bad number 'nan'");
}

TEST(AsfDiagnostics, WrongValueCount) {  // E202
    Asf a(asf_head + "  begin\n    name a b\n    direction 0 1\n    length 1\n    axis 0 0 0\n    dof\n  end\n" +
          asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"8:12 E202", "9:5 E202", "11:5 E202", "12:5 E202"}));
    EXPECT_EQ(a.message(0), "'name' takes 1 value, found 2");
    EXPECT_EQ(a.message(1), "'direction' takes 3 values, found 2");
    EXPECT_EQ(a.message(2), "'axis' takes 4 values, found 3");
    EXPECT_EQ(a.message(3), "'dof' takes at least 1 value, found 0");
}

TEST(AsfDiagnostics, UnknownField) {  // E203
    Asf a(":units\n  weight 3\n:root\n  order TX\n  axis XYZ\n  offset 0 0 0\n:bonedata\n" +
          bone_a("    colour red\n    bodymass 2\n") + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"2:3 E203", "6:3 E203", "13:5 E203"}));
    EXPECT_EQ(a.message(0), "unknown field 'weight' in ':units'");
    EXPECT_EQ(a.message(1), "unknown field 'offset' in ':root'");
    EXPECT_EQ(a.message(2), "unknown field 'colour' in bone");
}

TEST(AsfDiagnostics, MissingField) {  // E204
    Asf a(
        ":root\n  order TX\n:bonedata\n  begin\n    direction 0 1 0\n  end\n"
        "  begin\n    name a\n    axis 0 0 0 XYZ\n  end\n" +
        asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"1:1 E204", "4:3 E204", "8:10 E204", "8:10 E204"}));
    EXPECT_EQ(a.message(0), "':root' has no 'axis'");
    EXPECT_EQ(a.message(1), "bone has no 'name'");
    EXPECT_EQ(a.message(2), "bone 'a' has no 'direction'");
    EXPECT_EQ(a.message(3), "bone 'a' has no 'length'");
}

TEST(AsfDiagnostics, DuplicateField) {  // E205
    Asf a(asf_head + bone_a("    length 2\n") + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"12:5 E205"}));
    EXPECT_EQ(a.message(0), "duplicate 'length'");
    EXPECT_EQ(a.diagnostics.sorted()[0].notes.at(0).message, "first given here");
}

TEST(AsfDiagnostics, BadAxisOrder) {  // E206
    Asf a(
        ":root\n  order TX\n  axis XXY\n:bonedata\n"
        "  begin\n    name a\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XY\n  end\n" +
        asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"3:8 E206", "9:16 E206"}));
    EXPECT_EQ(a.message(0), "bad axis order 'XXY'");
    EXPECT_EQ(a.message(1), "bad axis order 'XY'");
}

TEST(AsfDiagnostics, UnknownDofAndRootChannel) {  // E207
    Asf a(":root\n  order TX QY\n  axis XYZ\n:bonedata\n" + bone_a("    dof rx rw\n") + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"2:12 E207", "10:12 E207"}));
    EXPECT_EQ(a.message(0), "unknown root channel 'QY'");
    EXPECT_EQ(a.message(1), "unknown dof 'rw'");
}

TEST(AsfDiagnostics, StretchDofIsNotSupported) {  // E208
    Asf a(asf_head + bone_a("    dof rx l\n    limits (0 1) (0 2)\n") + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"12:12 E208"}));
    EXPECT_EQ(a.message(0), "dof 'l' (bone stretch) is not supported");
}

TEST(AsfDiagnostics, DuplicateDof) {  // E209
    Asf a(":root\n  order TX RX tx\n  axis XYZ\n:bonedata\n" + bone_a("    dof rx ry RX\n") + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"2:15 E209", "10:15 E209"}));
    EXPECT_EQ(a.message(0), "duplicate root channel 'tx'");
    EXPECT_EQ(a.message(1), "duplicate dof 'RX'");
}

TEST(AsfDiagnostics, DofLimitsCountMismatch) {  // E210
    Asf a(asf_head + bone_a("    dof rx ry rz\n    limits (-1 1)\n           (-2 2)\n") +
          "  begin\n    name b\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n"
          "    limits (0 1)\n  end\n" +
          ":hierarchy\n  begin\n    root a b\n  end\n");
    EXPECT_EQ(a.codes(), (Codes{"13:5 E210", "21:5 E210"}));
    EXPECT_EQ(a.message(0), "bone 'a' has 3 dof but 2 limits");
    EXPECT_EQ(a.message(1), "bone 'b' has 0 dof but 1 limit");
}

TEST(AsfDiagnostics, BadLimits) {  // E211
    Asf a(asf_head + bone_a("    dof rx ry\n    limits (-1 1\n    (0 1)\n") +
          "  begin\n    name b\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n    dof rx\n"
          "    (0 1)\n    limits -1 1\n  end\n"
          "  begin\n    name c\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n    dof rx\n"
          "    limits (0 1\n  end\n"
          ":hierarchy\n  begin\n    root a b c\n  end\n");
    EXPECT_EQ(a.codes(), (Codes{"14:5 E211", "22:5 E211", "23:12 E211", "31:15 E211"}));
    EXPECT_EQ(a.message(0), "bad limits: expected ')', found '('");
    EXPECT_EQ(a.message(1), "limit pair without 'limits'");
    EXPECT_EQ(a.message(2), "bad limits: expected '(', found '-1'");
    EXPECT_EQ(a.message(3), "bad limits: unfinished '(lo hi)' pair");
}

TEST(AsfDiagnostics, UnterminatedBlock) {  // E212
    Asf a(asf_head + "  begin\n    name a\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n" +
          ":hierarchy\n  begin\n    root a\n");
    EXPECT_EQ(a.codes(), (Codes{"7:3 E212", "13:3 E212"}));
    EXPECT_EQ(a.message(0), "'begin' without 'end'");
}

TEST(AsfDiagnostics, ContentOutsideABlock) {  // E213
    Asf a(asf_head + "    name a\n" + bone_a() + "  end\n" + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"7:5 E213", "14:3 E213"}));
    EXPECT_EQ(a.message(0), "expected 'begin', found 'name'");
    EXPECT_EQ(a.message(1), "'end' without 'begin'");
}

TEST(AsfDiagnostics, BoneDefinedTwice) {  // E214
    Asf a(asf_head + bone_a() + bone_a() + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"14:10 E214"}));
    EXPECT_EQ(a.message(0), "bone 'a' defined twice");
    EXPECT_EQ(a.diagnostics.sorted()[0].notes.at(0).span->begin, a.file.line_offset(8) + 9);
}

TEST(AsfDiagnostics, UndefinedBoneInHierarchy) {  // E215, and no E218 for the typo's target
    Asf a(asf_head + bone_a() + ":hierarchy\n  begin\n    rot a\n    root b\n  end\n");
    EXPECT_EQ(a.codes(), (Codes{"15:5 E215", "16:10 E215"}));
    EXPECT_EQ(a.message(0), "bone 'rot' is not defined");
    EXPECT_EQ(a.message(1), "bone 'b' is not defined");
}

TEST(AsfDiagnostics, TwoParents) {  // E216
    Asf a(asf_head + bone_a() + "  begin\n    name b\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n" +
          ":hierarchy\n  begin\n    root a b\n    a b root\n  end\n");
    EXPECT_EQ(a.codes(), (Codes{"22:7 E216", "22:9 E216"}));
    EXPECT_EQ(a.message(0), "bone 'b' has two parents");
    EXPECT_EQ(a.message(1), "'root' cannot have a parent");
}

TEST(AsfDiagnostics, Cycle) {  // E217
    std::string bones;
    for (const char* n : {"a", "b", "c", "d"})
        bones +=
            std::string("  begin\n    name ") + n + "\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n";
    Asf a(asf_head + bones + ":hierarchy\n  begin\n    root a\n    b c\n    c d\n    d b\n  end\n");
    EXPECT_EQ(a.codes(), (Codes{"36:7 E217"}));
    EXPECT_EQ(a.message(0), "cycle in ':hierarchy': b -> c -> d -> b");
}

TEST(AsfDiagnostics, BoneNotInHierarchy) {  // E218
    Asf a(asf_head + bone_a() + "  begin\n    name b\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n" +
          asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"14:10 E218"}));
    EXPECT_EQ(a.message(0), "bone 'b' is not in ':hierarchy'");
}

TEST(AsfDiagnostics, MissingSection) {  // E219
    Asf a(":bonedata\n" + bone_a());
    EXPECT_EQ(a.codes(), (Codes{"1:1 E219", "1:1 E219"}));
    EXPECT_EQ(a.message(0), "missing ':root' section");
    EXPECT_EQ(a.message(1), "missing ':hierarchy' section");
}

TEST(AsfDiagnostics, DuplicateSection) {  // E220
    Asf a(asf_head + bone_a() + asf_tail + ":root\n  order TX\n");
    EXPECT_EQ(a.codes(), (Codes{"17:1 E220"}));
    EXPECT_EQ(a.message(0), "duplicate section ':root'");
}

TEST(AsfDiagnostics, BadUnit) {  // E221
    Asf a(":units\n  length 0\n  angle grad\n:root\n  order TX\n  axis XYZ\n:bonedata\n" + bone_a() + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"2:10 E221", "3:9 E221"}));
    EXPECT_EQ(a.message(0), "the length unit must be above 0");
    EXPECT_EQ(a.message(1), "unknown angle unit 'grad'");
}

TEST(AsfDiagnostics, RootIsReserved) {  // E222
    Asf a(asf_head + bone_a() +
          "  begin\n    name root\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n" + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"14:10 E222"}));
    EXPECT_EQ(a.message(0), "bone name 'root' is reserved for the root");
}

TEST(AsfDiagnostics, NegativeLength) {  // E223
    Asf a(asf_head + "  begin\n    name a\n    direction 0 1 0\n    length -1\n    axis 0 0 0 XYZ\n  end\n" + asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"10:12 E223"}));
    EXPECT_EQ(a.message(0), "bone length must not be negative");
}

TEST(AsfDiagnostics, UnexpectedText) {  // E224
    Asf a("VICON\n:units extra\n  length 0.45\n:root\n  order TX\n  axis XYZ\n:bonedata\n" +
          std::string("  begin now\n    name a\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n") +
          asf_tail);
    EXPECT_EQ(a.codes(), (Codes{"1:1 E224", "2:8 E224", "8:9 E224"}));
    EXPECT_EQ(a.message(0), "unexpected 'VICON' before the first section");
    EXPECT_EQ(a.message(1), "unexpected 'extra' after ':units'");
    EXPECT_EQ(a.message(2), "unexpected 'now' after 'begin'");
}

TEST(AsfDiagnostics, StopsAfterTwentyProblems) {
    std::string bad;
    for (int i = 0; i < 30; ++i) bad += "    colour red\n";
    Asf a(asf_head + bone_a(bad) + asf_tail);
    ASSERT_EQ(a.diagnostics.size(), 20u);
    EXPECT_EQ(a.diagnostics.items().back().notes.back().message, "stopped after 20 problems");
    EXPECT_FALSE(a.skeleton);
}

// ---- AMC --------------------------------------------------------------------

const Skeleton& test_skeleton() {
    static const Skeleton s = [] {
        Asf a(skeleton_text);
        return *a.skeleton;
    }();
    return s;
}

// Frame 2 gives its bones in another order, and a 3-digit exponent.
const std::string motion_text =
    "#!OML:ASF test.asf\n"
    ":FULLY-SPECIFIED\n"
    ":DEGREES\n"
    "1\n"
    "root 1 2 3 10 20 30\n"
    "lfemur 1.5 -2.25 3e-1\n"
    "ltibia 4 5\n"
    "head 6 7\n"
    "2\n"
    "head 16 17\n"
    "root 11 12 13 -3.22404e-015 1e+002 30\n"
    "ltibia 14 15\n"
    "lfemur\t11  12\t13 \n";

const std::vector<double> motion_values = {
    // root (6), head (ry tx), lfemur (rx ry rz), ltibia (rz rx)
    1,  2,  3,  10, 20,           30,  6,  7,  1.5, -2.25, 0.3, 4,  5,   // frame 1
    11, 12, 13, -3.22404e-15, 100, 30, 16, 17, 11,  12,    13,  14, 15,  // frame 2
};

TEST(AmcReader, ReadsValuesInSkeletonChannelOrder) {
    Amc m(test_skeleton(), motion_text);
    ASSERT_TRUE(m.clip) << testing::PrintToString(m.codes());
    EXPECT_EQ(m.diagnostics.size(), 0u);
    EXPECT_EQ(m.clip->frames, 2u);
    EXPECT_EQ(m.clip->channels, 13u);
    EXPECT_DOUBLE_EQ(m.clip->frame_time, 1.0 / 120);
    EXPECT_EQ(m.clip->values, motion_values);
}

TEST(AmcReader, UsesTheGivenRate) {
    Amc m(test_skeleton(), motion_text, AmcReadOptions{60});
    ASSERT_TRUE(m.clip);
    EXPECT_DOUBLE_EQ(m.clip->frame_time, 1.0 / 60);
}

TEST(AmcReader, RadiansBecomeDegreesOnRotationChannelsOnly) {
    std::string text = motion_text;
    text.replace(text.find(":DEGREES"), 8, ":RADIANS");
    Amc m(test_skeleton(), text);
    ASSERT_TRUE(m.clip) << testing::PrintToString(m.codes());
    const double k = 180 / 3.14159265358979323846;
    for (std::size_t c = 0; c < 13; ++c) {
        bool rotation = c >= 3 && c != 7;  // root TX TY TZ and head tx are lengths
        EXPECT_DOUBLE_EQ(m.clip->at(0, c), motion_values[c] * (rotation ? k : 1)) << c;
    }
}

TEST(AmcReader, AcceptsMixedLineEndingsAndLatin1) {
    std::string text;
    bool crlf = false;
    for (char c : motion_text) {
        if (c == '\n' && (crlf = !crlf)) text += '\r';
        text += c;
    }
    text.replace(text.find("test.asf"), 8, "X:\\f\xfcr Bonn\\test.ASF");
    Amc m(test_skeleton(), text);
    ASSERT_TRUE(m.clip) << testing::PrintToString(m.codes());
    EXPECT_EQ(m.clip->values, motion_values);
}

TEST(AmcReader, AcceptsABoneWithoutDofGivenWithNoValues) {
    Amc m(test_skeleton(), "1\nroot 1 2 3 4 5 6\nlowerback\nhead 1 2\nlfemur 1 2 3\nltibia 1 2");
    ASSERT_TRUE(m.clip) << testing::PrintToString(m.codes());
    EXPECT_EQ(m.clip->frames, 1u);
}

// ---- AMC diagnostics --------------------------------------------------------

const std::string frame_1 = "1\nroot 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2 3\nltibia 1 2\n";  // lines 1-5

TEST(AmcDiagnostics, UnknownBone) {  // E300, and no E306 for that frame
    Amc m(test_skeleton(), frame_1 + "2\nroot 1 2 3 4 5 6\nhed 1 2\nlfemur 1 2 3\nltibia 1 2\n");
    EXPECT_EQ(m.codes(), (Codes{"8:1 E300"}));
    EXPECT_EQ(m.message(0), "bone 'hed' is not in the skeleton");
    EXPECT_FALSE(m.clip);
}

TEST(AmcDiagnostics, WrongValueCount) {  // E301
    Amc m(test_skeleton(), "1\nroot 1 2 3 4 5\nhead 1 2 3 4\nlfemur 1 2 3\nltibia 1 2\nlowerback 0\n");
    EXPECT_EQ(m.codes(), (Codes{"2:1 E301", "3:1 E301", "6:1 E301"}));
    EXPECT_EQ(m.message(0), "bone 'root' takes 6 values, found 5");
    EXPECT_EQ(m.message(1), "bone 'head' takes 2 values, found 4");
    EXPECT_EQ(m.message(2), "bone 'lowerback' takes 0 values, found 1");
    Span whole = m.diagnostics.sorted()[1].span;
    EXPECT_EQ(whole.end - whole.begin, 12u);  // "head 1 2 3 4"
}

TEST(AmcDiagnostics, BadNumber) {  // E302
    Amc m(test_skeleton(), "1\nroot 1 2 3 4 5 x6\nhead 1 2,5\nlfemur +1 2 +-3\nltibia 1 2\n");
    EXPECT_EQ(m.codes(), (Codes{"2:16 E302", "3:8 E302", "4:13 E302"}));
    EXPECT_EQ(m.message(0), "bad number 'x6'");
    EXPECT_EQ(m.message(1), "bad number '2,5'");
    EXPECT_EQ(m.message(2), "bad number '+-3'");
}

TEST(AmcDiagnostics, NotFinite) {  // E303
    Amc m(test_skeleton(), "1\nroot 1 2 3 nan 5 6\nhead 1 -inf\nlfemur 1 2 1e999\nltibia 1 2\n");
    EXPECT_EQ(m.codes(), (Codes{"2:12 E303", "3:8 E303", "4:12 E303"}));
    EXPECT_EQ(m.message(0), "value is not finite: 'nan'");
    EXPECT_EQ(m.message(1), "value is not finite: '-inf'");
    EXPECT_EQ(m.message(2), "value out of range: '1e999'");
}

TEST(AmcDiagnostics, FrameOutOfSequence) {  // E304, counted on from the number given
    std::string rest = "root 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2 3\nltibia 1 2\n";
    Amc m(test_skeleton(), "0\n" + rest + "3\n" + rest + "4\n" + rest + "4\n" + rest);
    EXPECT_EQ(m.codes(), (Codes{"1:1 E304", "6:1 E304", "16:1 E304"}));
    EXPECT_EQ(m.message(0), "frame 0 out of sequence: expected 1");
    EXPECT_EQ(m.message(1), "frame 3 out of sequence: expected 1");
    EXPECT_EQ(m.message(2), "frame 4 out of sequence: expected 5");
}

TEST(AmcDiagnostics, DuplicateBone) {  // E305
    Amc m(test_skeleton(), "1\nroot 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2 3\nhead 1 2\nltibia 1 2\n");
    EXPECT_EQ(m.codes(), (Codes{"5:1 E305"}));
    EXPECT_EQ(m.message(0), "bone 'head' given twice in frame 1");
    EXPECT_EQ(m.diagnostics.sorted()[0].notes.at(0).span->begin, m.file.line_offset(3));
}

TEST(AmcDiagnostics, MissingBone) {  // E306
    Amc m(test_skeleton(), "1\nroot 1 2 3 4 5 6\nltibia 1 2\n" + std::string("2\nroot 1 2 3 4 5 6\nhead 1 2\n") +
                               "3\nroot 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2 3\nltibia 1 2\n");
    EXPECT_EQ(m.codes(), (Codes{"1:1 E306", "4:1 E306"}));
    EXPECT_EQ(m.message(0), "frame 1 has no line for bone 'head' (and 1 more)");
    EXPECT_EQ(m.message(1), "frame 2 has no line for bone 'lfemur' (and 1 more)");
}

TEST(AmcDiagnostics, TruncatedLastFrame) {  // E307
    Amc m(test_skeleton(), frame_1 + "2\nroot 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2 3\n");
    EXPECT_EQ(m.codes(), (Codes{"6:1 E307"}));
    EXPECT_EQ(m.message(0), "last frame 2 is incomplete: no line for bone 'ltibia'");
}

TEST(AmcDiagnostics, FileEndsInsideALine) {  // E307, not E301
    Amc m(test_skeleton(), frame_1 + "2\nroot 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2");
    EXPECT_EQ(m.codes(), (Codes{"9:1 E307"}));
    EXPECT_EQ(m.message(0), "the file ends inside frame 2: bone 'lfemur' has 2 of 3 values");
}

TEST(AmcDiagnostics, NoFrames) {  // E308
    Amc m(test_skeleton(), "#!OML:ASF t.asf\n:FULLY-SPECIFIED\n:DEGREES\n");
    EXPECT_EQ(m.codes(), (Codes{"4:1 E308"}));
    EXPECT_EQ(m.message(0), "no frames");
}

TEST(AmcDiagnostics, BoneLineBeforeTheFirstFrame) {  // E309, once
    Amc m(test_skeleton(), ":DEGREES\nroot 1 2 3 4 5 6\nhead 1 2\n" + frame_1);
    EXPECT_EQ(m.codes(), (Codes{"2:1 E309"}));
    EXPECT_EQ(m.message(0), "expected a frame number, found 'root'");
}

TEST(AmcDiagnostics, BadHeaderLine) {  // E310
    Amc m(test_skeleton(), ":DEGREES\n:RADIANS\n:SPEED 4\n" + frame_1 + ":DEGREES\n");
    EXPECT_EQ(m.codes(), (Codes{"2:1 E310", "3:1 E310", "9:1 E310"}));
    EXPECT_EQ(m.message(0), "':RADIANS' conflicts with ':DEGREES'");
    EXPECT_EQ(m.message(1), "unknown header line ':SPEED'");
    EXPECT_EQ(m.message(2), "header line ':DEGREES' after the first frame");
}

TEST(AmcDiagnostics, UnexpectedText) {  // E311
    Amc m(test_skeleton(), ":DEGREES yes\n1 frame\nroot 1 2 3 4 5 6\nhead 1 2\nlfemur 1 2 3\nltibia 1 2\n");
    EXPECT_EQ(m.codes(), (Codes{"1:10 E311", "2:3 E311"}));
    EXPECT_EQ(m.message(0), "unexpected 'yes' after ':DEGREES'");
    EXPECT_EQ(m.message(1), "unexpected 'frame' after the frame number");
}

TEST(AmcDiagnostics, PositionsWithCrlf) {
    Amc m(test_skeleton(), "1\r\nroot 1 2 3 4 5 6\r\nhead 1 x\r\nlfemur 1 2 3\nltibia 1 2\r\n");
    EXPECT_EQ(m.codes(), (Codes{"3:8 E302"}));
}

TEST(AmcDiagnostics, StopsAfterTwentyProblems) {
    std::string text = frame_1;
    for (int i = 0; i < 30; ++i) text += "hed 1 2\n";
    Amc m(test_skeleton(), text);
    ASSERT_EQ(m.diagnostics.size(), 20u);
    EXPECT_EQ(m.diagnostics.items().back().notes.back().message, "stopped after 20 problems");
}

// ---- AMC writing ------------------------------------------------------------

TEST(AmcWriter, NamesTheSkeletonInTheHeaderAsCmuDoes) {
    Clip clip;
    clip.frames = 0;
    clip.channels = 13;
    EXPECT_EQ(write_amc(test_skeleton(), clip, "../skeletons/16.asf"),
              "#!OML:ASF ../skeletons/16.asf\n:FULLY-SPECIFIED\n:DEGREES\n");
    EXPECT_EQ(amc_header_asf(write_amc(test_skeleton(), clip, "../skeletons/16.asf")), "../skeletons/16.asf");
    EXPECT_EQ(amc_header_asf("#!OML:ASF F:\\VICON\\USERDATA\\Justin.ASF \r\n:FULLY-SPECIFIED\n"),
              "F:\\VICON\\USERDATA\\Justin.ASF");
    EXPECT_EQ(amc_header_asf(write_amc(test_skeleton(), clip)), "");
    EXPECT_EQ(amc_header_asf(":FULLY-SPECIFIED\n"), "");
    EXPECT_EQ(amc_header_asf(""), "");
}

TEST(AmcWriter, WritesTheDocumentedText) {
    Clip clip;
    clip.frames = 2;
    clip.channels = 13;
    clip.values = {1,   2,     3,  10.5, -20.25, 30,  6,  -1e-7, 1.0000004, 123.4567894, -0.0, 4,  5,
                   0.1, 0.125, -3, 1e-6, 2.5e-7, 1e6, 16, 17,    11,        12,          13,   14, 15};
    EXPECT_EQ(write_amc(test_skeleton(), clip),
              "#!OML:ASF\n:FULLY-SPECIFIED\n:DEGREES\n"
              "1\n"
              "root 1 2 3 10.5 -20.25 30\n"
              "head 6 0\n"
              "lfemur 1 123.456789 0\n"
              "ltibia 4 5\n"
              "2\n"
              "root 0.1 0.125 -3 0.000001 0 1000000\n"
              "head 16 17\n"
              "lfemur 11 12 13\n"
              "ltibia 14 15\n");
}

TEST(AmcWriter, RoundTripsWithinHalfAMillionth) {
    Clip clip;
    clip.frames = 50;
    clip.channels = 13;
    for (std::size_t i = 0; i < clip.frames * clip.channels; ++i)
        clip.values.push_back(std::sin(0.37 * static_cast<double>(i)) * 180 / (1 + static_cast<double>(i % 7)));
    std::string text = write_amc(test_skeleton(), clip);
    Amc m(test_skeleton(), text);
    ASSERT_TRUE(m.clip) << testing::PrintToString(m.codes());
    ASSERT_EQ(m.clip->values.size(), clip.values.size());
    for (std::size_t i = 0; i < clip.values.size(); ++i)
        EXPECT_LE(std::abs(m.clip->values[i] - clip.values[i]), 0.5e-6 + 1e-13) << i;
}

// ---- mutations ---------------------------------------------------------------

// Random byte edits of a valid text, with bytes that matter to the scanners.
std::string mutate(const std::string& text, std::mt19937& rng) {
    static const std::string alphabet = " \t\r\n:#()-+.e0123456789xinfa\xfc";
    std::string t = text;
    std::uniform_int_distribution<int> edits(1, 6), kind(0, 3);
    for (int n = edits(rng); n > 0 && !t.empty(); --n) {
        std::size_t at = std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(rng);
        char c = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
        switch (kind(rng)) {
            case 0: t[at] = c; break;
            case 1: t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), c); break;
            case 2: t.erase(at, std::uniform_int_distribution<std::size_t>(1, 12)(rng)); break;
            case 3: t.resize(at); break;
        }
    }
    return t;
}

// A result exactly when there is no diagnostic; every span inside the text;
// every diagnostic renders.
void expect_consistent(const SourceFile& file, const Diagnostics& d, bool has_result) {
    EXPECT_EQ(has_result, d.size() == 0) << file.text();
    EXPECT_LE(d.size(), 20u);
    std::ostringstream out;
    for (const Diagnostic& x : d.items()) {
        EXPECT_LE(x.span.begin, x.span.end);
        EXPECT_LE(x.span.end, file.text().size());
        render_text(out, file, x);
    }
}

TEST(AcclaimMutations, ReadersStayConsistentOnDamagedFiles) {
    std::mt19937 rng(11);
    for (int i = 0; i < 3000; ++i) {
        SourceFile asf("m.asf", mutate(skeleton_text, rng));
        Diagnostics d;
        std::optional<Skeleton> s = read_asf(asf, d);
        expect_consistent(asf, d, s.has_value());
        if (s) {
            for (std::size_t j = 1; j < s->joints.size(); ++j) {
                ASSERT_LT(s->joints[j].parent, static_cast<int>(j));
            }
        }
        SourceFile amc("m.amc", mutate(motion_text, rng));
        Diagnostics d2;
        std::optional<Clip> clip = read_amc(amc, test_skeleton(), d2);
        expect_consistent(amc, d2, clip.has_value());
        if (clip) {
            EXPECT_EQ(clip->values.size(), clip->frames * clip->channels);
        }
    }
}

}  // namespace
}  // namespace hal::runtime
