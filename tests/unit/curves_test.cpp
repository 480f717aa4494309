// Curves (all_dofs, curves_of) and the DOF selection (select_dofs): exact
// columns, names, unwrapped values and messages on hand-built skeletons, and
// the lower body of real skeletons of each corpus family.
#include "analyzer/curves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::analyzer {
namespace {

using runtime::ChannelType;
using runtime::Joint;
using runtime::Skeleton;
using CT = ChannelType;

const std::vector<CT> rotations3 = {CT::Zrotation, CT::Xrotation, CT::Yrotation};
const std::vector<CT> root6 = {CT::Xposition, CT::Yposition, CT::Zposition,
                               CT::Zrotation, CT::Xrotation, CT::Yrotation};

Joint joint(std::string name, int parent, Eigen::Vector3d offset, std::vector<CT> channels) {
    Joint j;
    j.name = std::move(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    return j;
}

// A BVH biped resting standing with its arms out wider than it is tall (as
// CMU's T-pose), and a short Tail stub on the hips. Joints 0..14:
//   Hips ─ LeftUpLeg ─ LeftLeg ─ LeftFoot
//        ─ RightUpLeg ─ RightLeg ─ RightFoot
//        ─ Spine ─ Neck ─ Head
//                ─ LeftArm ─ LeftForeArm
//                ─ RightArm ─ RightForeArm
//        ─ Tail
// `lying`: the rest pose along X instead, the left leg along +X beside the
// spine and the right one along -X (as Bandai's).
Skeleton biped(bool lying = false) {
    auto v = [&](double x, double y) { return lying ? Eigen::Vector3d(y, x, 0) : Eigen::Vector3d(x, y, 0); };
    double left_leg = lying ? 45 : -45;
    Skeleton s;
    s.joints = {
        joint("Hips", -1, v(0, 100), root6),
        joint("LeftUpLeg", 0, v(10, 0), rotations3),
        joint("LeftLeg", 1, v(0, left_leg), rotations3),
        joint("LeftFoot", 2, v(0, left_leg), rotations3),
        joint("RightUpLeg", 0, v(-10, 0), rotations3),
        joint("RightLeg", 4, v(0, -45), rotations3),
        joint("RightFoot", 5, v(0, -45), rotations3),
        joint("Spine", 0, v(0, 10), rotations3),
        joint("Neck", 7, v(0, 40), rotations3),
        joint("Head", 8, v(0, 10), rotations3),
        joint("LeftArm", 7, v(20, 35), rotations3),
        joint("LeftForeArm", 10, v(40, 0), rotations3),
        joint("RightArm", 7, v(-20, 35), rotations3),
        joint("RightForeArm", 12, v(-40, 0), rotations3),
        joint("Tail", 0, v(0, -5), rotations3),
    };
    s.joints[3].end_site = Eigen::Vector3d(0, 0, 10);
    s.joints[6].end_site = Eigen::Vector3d(0, 0, 10);
    s.joints[9].end_site = v(0, 10);
    s.joints[11].end_site = v(40, 0);
    s.joints[13].end_site = v(-40, 0);
    s.joints[14].end_site = v(0, -5);
    return s;
}

// An ASF-like skeleton: root, lhipjoint (no dof) ─ lfemur ─ ltibia, rfemur.
Skeleton acclaim_legs() {
    Skeleton s;
    s.source = Skeleton::Source::asf;
    s.joints = {
        joint("root", -1, {0, 0, 0}, {CT::Xposition, CT::Yposition, CT::Zposition, CT::Xrotation, CT::Yrotation,
                                      CT::Zrotation}),
        joint("lhipjoint", 0, {0, 0, 0}, {}),
        joint("lfemur", 1, {2, -2, 0}, {CT::Xrotation, CT::Yrotation, CT::Zrotation}),
        joint("ltibia", 2, {0, -8, 0}, {CT::Xrotation}),
        joint("rfemur", 0, {-2, -2, 0}, {CT::Xrotation, CT::Yrotation, CT::Zrotation}),
    };
    return s;
}

std::vector<std::size_t> columns(const std::vector<Dof>& dofs) {
    std::vector<std::size_t> out;
    for (const Dof& d : dofs) out.push_back(d.column);
    return out;
}

std::vector<std::string> names(const std::vector<Dof>& dofs) {
    std::vector<std::string> out;
    for (const Dof& d : dofs) out.push_back(d.joint + "." + d.channel_name);
    return out;
}

// The joints the selected DOFs belong to, each once, in order.
std::vector<std::string> joints_of(const std::vector<Dof>& dofs) {
    std::vector<std::string> out;
    for (const Dof& d : dofs)
        if (out.empty() || out.back() != d.joint) out.push_back(d.joint);
    return out;
}

std::vector<Dof> selected(const Skeleton& s, std::string_view selection) {
    std::string error;
    std::optional<std::vector<Dof>> dofs = select_dofs(s, selection, error);
    EXPECT_TRUE(dofs) << selection << ": " << error;
    EXPECT_EQ(error, "") << selection;
    return dofs.value_or(std::vector<Dof>{});
}

std::string error_of(const Skeleton& s, std::string_view selection) {
    std::string error;
    EXPECT_FALSE(select_dofs(s, selection, error)) << selection;
    return error;
}

// ---- all_dofs -------------------------------------------------------------

TEST(Curves, AllDofsAreInClipColumnOrder) {
    Skeleton s = biped();
    std::vector<Dof> dofs = all_dofs(s);
    ASSERT_EQ(dofs.size(), 6u + 14 * 3);
    for (std::size_t i = 0; i < dofs.size(); ++i) EXPECT_EQ(dofs[i].column, i);
    std::vector<std::string> all = names(dofs);
    EXPECT_EQ(std::vector<std::string>(all.begin(), all.begin() + 9),
              (std::vector<std::string>{"Hips.Xposition", "Hips.Yposition", "Hips.Zposition", "Hips.Zrotation",
                                        "Hips.Xrotation", "Hips.Yrotation", "LeftUpLeg.Zrotation",
                                        "LeftUpLeg.Xrotation", "LeftUpLeg.Yrotation"}));
    EXPECT_EQ(dofs[47].joint, "Tail");
    EXPECT_EQ(dofs[47].channel, CT::Yrotation);
}

TEST(Curves, ChannelNamesAndKindsFollowTheSkeleton) {
    std::vector<Dof> asf = all_dofs(acclaim_legs());
    EXPECT_EQ(names(asf), (std::vector<std::string>{"root.tx", "root.ty", "root.tz", "root.rx", "root.ry", "root.rz",
                                                    "lfemur.rx", "lfemur.ry", "lfemur.rz", "ltibia.rx", "rfemur.rx",
                                                    "rfemur.ry", "rfemur.rz"}));
    EXPECT_EQ(columns(asf), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
    EXPECT_EQ(asf[0].kind, checked::ChannelKind::translation);
    EXPECT_EQ(asf[2].kind, checked::ChannelKind::translation);
    EXPECT_EQ(asf[3].kind, checked::ChannelKind::rotation);
    EXPECT_EQ(asf[9].kind, checked::ChannelKind::rotation);
    std::vector<Dof> bvh = all_dofs(biped());
    EXPECT_EQ(bvh[0].channel_name, "Xposition");
    EXPECT_EQ(bvh[0].kind, checked::ChannelKind::translation);
    EXPECT_EQ(bvh[3].channel_name, "Zrotation");
    EXPECT_EQ(bvh[3].kind, checked::ChannelKind::rotation);
}

TEST(Curves, NoChannelsNoDofs) {
    Skeleton s;
    EXPECT_TRUE(all_dofs(s).empty());
    s.joints = {joint("only", -1, {0, 0, 0}, {})};
    EXPECT_TRUE(all_dofs(s).empty());
}

// ---- curves_of ------------------------------------------------------------

// root: Xposition, Zrotation; arm: Xrotation — three frames.
runtime::Motion turning() {
    runtime::Motion m;
    m.skeleton.joints = {joint("root", -1, {0, 0, 0}, {CT::Xposition, CT::Zrotation}),
                         joint("arm", 0, {1, 0, 0}, {CT::Xrotation})};
    m.clip.frames = 3;
    m.clip.channels = 3;
    m.clip.values = {170, 170, -170,   // frame 0
                     -170, -170, 170,  // frame 1
                     -150, -150, 10};  // frame 2
    return m;
}

TEST(Curves, RotationsAreUnwrappedTranslationsKept) {
    runtime::Motion m = turning();
    std::vector<Dof> dofs = all_dofs(m.skeleton);
    std::vector<Curve> curves = curves_of(m, dofs);
    ASSERT_EQ(curves.size(), 3u);
    EXPECT_EQ(curves[0].values, (std::vector<double>{170, -170, -150}));  // a translation: as stored
    EXPECT_EQ(curves[1].values, (std::vector<double>{170, 190, 210}));
    // -170 → 170 is -20° the short way: -190; then 10 is 200° from -190,
    // and 10 - 360 = -350 is 160° from it
    EXPECT_EQ(curves[2].values, (std::vector<double>{-170, -190, -350}));
    EXPECT_EQ(curves[1].dof.joint, "root");
    EXPECT_EQ(curves[1].dof.channel, CT::Zrotation);
    EXPECT_EQ(m.clip.values, turning().clip.values);  // the motion itself is not changed
}

TEST(Curves, AreInTheOrderOfTheDofsGiven) {
    runtime::Motion m = turning();
    std::vector<Dof> all = all_dofs(m.skeleton);
    std::vector<Dof> two = {all[2], all[0]};
    std::vector<Curve> curves = curves_of(m, two);
    ASSERT_EQ(curves.size(), 2u);
    EXPECT_EQ(curves[0].dof.column, 2u);
    EXPECT_EQ(curves[0].values, (std::vector<double>{-170, -190, -350}));
    EXPECT_EQ(curves[1].dof.column, 0u);
    EXPECT_EQ(curves[1].values, (std::vector<double>{170, -170, -150}));
    EXPECT_TRUE(curves_of(m, std::vector<Dof>{}).empty());
}

TEST(Curves, OfAClipWithoutFramesAreEmpty) {
    runtime::Motion m = turning();
    m.clip.frames = 0;
    m.clip.values.clear();
    std::vector<Curve> curves = curves_of(m, all_dofs(m.skeleton));
    ASSERT_EQ(curves.size(), 3u);
    for (const Curve& c : curves) EXPECT_TRUE(c.values.empty());
}

// ---- select_dofs: forms ----------------------------------------------------

TEST(DofSelection, GroupsInHelpOrder) {
    std::vector<std::string> listed;
    for (const DofGroup& g : dof_groups()) {
        listed.emplace_back(g.name);
        EXPECT_FALSE(g.description.empty()) << g.name;
    }
    EXPECT_EQ(listed, (std::vector<std::string>{"all", "rotations", "lower-body", "upper-body", "hip-flexion"}));
}

TEST(DofSelection, AllAndRotations) {
    Skeleton s = biped();
    EXPECT_EQ(columns(selected(s, "all")), columns(all_dofs(s)));
    std::vector<Dof> rotations = selected(s, "rotations");
    ASSERT_EQ(rotations.size(), 45u);
    EXPECT_EQ(rotations[0].column, 3u);
    EXPECT_EQ(rotations.back().column, 47u);
    for (const Dof& d : rotations) EXPECT_EQ(d.kind, checked::ChannelKind::rotation);
}

TEST(DofSelection, JointAloneIsAllItsChannels) {
    Skeleton s = biped();
    EXPECT_EQ(names(selected(s, "LeftLeg")),
              (std::vector<std::string>{"LeftLeg.Zrotation", "LeftLeg.Xrotation", "LeftLeg.Yrotation"}));
    EXPECT_EQ(columns(selected(s, "LeftLeg")), (std::vector<std::size_t>{9, 10, 11}));
    EXPECT_EQ(columns(selected(s, "Hips")), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST(DofSelection, JointDotChannelInEitherSpellingAnyCase) {
    Skeleton bvh = biped();
    EXPECT_EQ(columns(selected(bvh, "Hips.Xposition")), (std::vector<std::size_t>{0}));
    EXPECT_EQ(columns(selected(bvh, "Hips.yPOSITION")), (std::vector<std::size_t>{1}));
    EXPECT_EQ(columns(selected(bvh, "Hips.tz")), (std::vector<std::size_t>{2}));
    EXPECT_EQ(columns(selected(bvh, "Hips.RZ")), (std::vector<std::size_t>{3}));
    EXPECT_EQ(columns(selected(bvh, "Head.xrotation")), (std::vector<std::size_t>{31}));
    Skeleton asf = acclaim_legs();
    EXPECT_EQ(names(selected(asf, "lfemur.rx")), (std::vector<std::string>{"lfemur.rx"}));
    EXPECT_EQ(names(selected(asf, "lfemur.Zrotation")), (std::vector<std::string>{"lfemur.rz"}));
    EXPECT_EQ(names(selected(asf, "root.TY")), (std::vector<std::string>{"root.ty"}));
}

TEST(DofSelection, InColumnOrderEachOnce) {
    Skeleton s = biped();
    EXPECT_EQ(columns(selected(s, "Tail,Head,Hips.Yrotation,Hips,LeftUpLeg.Xrotation,Head,Head.Zrotation")),
              (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 7, 30, 31, 32, 45, 46, 47}));
    EXPECT_EQ(columns(selected(s, "rotations,all")), columns(all_dofs(s)));
}

TEST(DofSelection, BlanksAroundItemsIgnored) {
    Skeleton s = biped();
    EXPECT_EQ(columns(selected(s, "  Head ,\tNeck\t")), (std::vector<std::size_t>{27, 28, 29, 30, 31, 32}));
    EXPECT_EQ(columns(selected(s, " lower-body , Spine")), columns(selected(s, "lower-body,Spine")));
}

TEST(DofSelection, GroupNamesAreExactAndWinOverJoints) {
    Skeleton s = biped();
    s.joints[14].name = "all";  // a joint with a group's name: the group wins alone...
    EXPECT_EQ(selected(s, "all").size(), 48u);
    EXPECT_EQ(columns(selected(s, "all.Xrotation")), (std::vector<std::size_t>{46}));  // ...not with a channel
    EXPECT_EQ(error_of(biped(), "ALL"), "unknown joint 'ALL' (did you mean 'all'?)");
}

// ---- select_dofs: errors, exact messages ----------------------------------

TEST(DofSelection, EmptyItemsAreErrors) {
    Skeleton s = biped();
    EXPECT_EQ(error_of(s, ""), "empty dof selection");
    EXPECT_EQ(error_of(s, " \t "), "empty dof selection");
    EXPECT_EQ(error_of(s, "Head,,Neck"), "empty item in dof selection 'Head,,Neck'");
    EXPECT_EQ(error_of(s, "Head, "), "empty item in dof selection 'Head, '");
    EXPECT_EQ(error_of(s, ",Head"), "empty item in dof selection ',Head'");
}

TEST(DofSelection, UnknownJointsWithAGuessWhenClose) {
    Skeleton s = biped();
    EXPECT_EQ(error_of(s, "LeftFot"), "unknown joint 'LeftFot' (did you mean 'LeftFoot'?)");
    EXPECT_EQ(error_of(s, "head"), "unknown joint 'head' (did you mean 'Head'?)");  // names are exact
    EXPECT_EQ(error_of(s, "Hedd.Xrotation"), "unknown joint 'Hedd' (did you mean 'Head'?)");
    EXPECT_EQ(error_of(s, "Head,Elbow"), "unknown joint 'Elbow'");
    EXPECT_EQ(error_of(s, "lower-bdy"), "unknown joint 'lower-bdy' (did you mean 'lower-body'?)");
    EXPECT_EQ(error_of(s, "upperbody"), "unknown joint 'upperbody' (did you mean 'upper-body'?)");
    EXPECT_EQ(error_of(s, "legs"), "unknown joint 'legs'");
    Skeleton asf = acclaim_legs();
    EXPECT_EQ(error_of(asf, "lfemr"), "unknown joint 'lfemr' (did you mean 'lfemur'?)");
    EXPECT_EQ(error_of(asf, "lfxxur"), "unknown joint 'lfxxur' (did you mean 'lfemur'?)");  // 2 edits of 6
    EXPECT_EQ(error_of(asf, "lxxxur"), "unknown joint 'lxxxur'");                             // 3 edits
    EXPECT_EQ(error_of(asf, ".rx"), "unknown joint ''");
}

TEST(DofSelection, ChannelsAJointDoesNotHave) {
    Skeleton asf = acclaim_legs();
    EXPECT_EQ(error_of(asf, "rfemur.tx"), "joint 'rfemur' has no channel 'tx' (it has rx, ry, rz)");
    EXPECT_EQ(error_of(asf, "ltibia.Yrotation"), "joint 'ltibia' has no channel 'Yrotation' (it has rx)");
    EXPECT_EQ(error_of(asf, "ltibia.bend"), "joint 'ltibia' has no channel 'bend' (it has rx)");
    EXPECT_EQ(error_of(asf, "ltibia."), "joint 'ltibia' has no channel '' (it has rx)");
    EXPECT_EQ(error_of(asf, "lhipjoint"), "joint 'lhipjoint' has no channels");
    EXPECT_EQ(error_of(asf, "lhipjoint.rx"), "joint 'lhipjoint' has no channels");
    EXPECT_EQ(error_of(biped(), "Head.Xposition"),
              "joint 'Head' has no channel 'Xposition' (it has Zrotation, Xrotation, Yrotation)");
}

TEST(DofSelection, FirstBadItemIsReported) {
    EXPECT_EQ(error_of(biped(), "Head,Hed,Nek"), "unknown joint 'Hed' (did you mean 'Head'?)");
}

// ---- lower-body and upper-body ----------------------------------------------

const std::vector<std::string> biped_lower = {"Hips",       "LeftUpLeg", "LeftLeg",  "LeftFoot",
                                              "RightUpLeg", "RightLeg",  "RightFoot"};
const std::vector<std::string> biped_upper = {"Spine",       "Neck",     "Head", "LeftArm",
                                              "LeftForeArm", "RightArm", "RightForeArm", "Tail"};

TEST(DofSelection, LowerBodyIsTheRootAndTheLegs) {
    Skeleton s = biped();
    EXPECT_EQ(joints_of(selected(s, "lower-body")), biped_lower);
    EXPECT_EQ(selected(s, "lower-body").size(), 6u + 6 * 3);
    // the short Tail is no leg; upper-body is every other joint
    EXPECT_EQ(joints_of(selected(s, "upper-body")), biped_upper);
    EXPECT_EQ(columns(selected(s, "lower-body,upper-body")), columns(all_dofs(s)));
}

TEST(DofSelection, LowerBodyDoesNotDependOnTheRestOrientation) {
    Skeleton s = biped(/*lying=*/true);
    EXPECT_EQ(joints_of(selected(s, "lower-body")), biped_lower);
    EXPECT_EQ(joints_of(selected(s, "upper-body")), biped_upper);
}

TEST(DofSelection, PlaceholderRootsAreWalkedThrough) {
    Skeleton s = biped();
    // Root ─ Stub ─ Hips ...: two single-child links above the pelvis, one without channels
    for (Joint& j : s.joints) j.parent = j.parent < 0 ? 1 : j.parent + 2;
    s.joints.insert(s.joints.begin(), {joint("Root", -1, {0, 0, 0}, root6), joint("Stub", 0, {0, 0, 0}, {})});
    std::vector<std::string> expected = {"Root"};
    expected.insert(expected.end(), biped_lower.begin(), biped_lower.end());
    EXPECT_EQ(joints_of(selected(s, "lower-body")), expected);
    EXPECT_EQ(joints_of(selected(s, "upper-body")), biped_upper);
}

TEST(DofSelection, ChainsAreAllLowerBody) {
    Skeleton s;
    s.joints = {joint("a", -1, {0, 0, 0}, root6), joint("b", 0, {0, 1, 0}, rotations3)};
    EXPECT_EQ(joints_of(selected(s, "lower-body")), (std::vector<std::string>{"a", "b"}));
    EXPECT_TRUE(selected(s, "upper-body").empty());
}

// ---- the corpus ---------------------------------------------------------------

Skeleton corpus_skeleton(const std::string& relative) {
    std::filesystem::path path = test::corpus_dir() / relative;
    SourceFile file(path.filename().string(), test::read_text(path));
    Diagnostics d;
    if (path.extension() == ".asf") {
        std::optional<Skeleton> s = runtime::read_asf(file, d);
        EXPECT_TRUE(s) << relative;
        return s.value_or(Skeleton{});
    }
    std::optional<runtime::Motion> m = runtime::read_bvh(file, d);
    EXPECT_TRUE(m) << relative;
    return m ? m->skeleton : Skeleton{};
}

// Lower-body and upper-body split the DOFs; returns lower-body's joints.
std::vector<std::string> lower_body_of(const std::string& relative) {
    Skeleton s = corpus_skeleton(relative);
    std::vector<Dof> lower = selected(s, "lower-body"), upper = selected(s, "upper-body");
    EXPECT_EQ(lower.size() + upper.size(), all_dofs(s).size()) << relative;
    EXPECT_EQ(columns(selected(s, "lower-body,upper-body")), columns(all_dofs(s))) << relative;
    return joints_of(lower);
}

// CMU and HDM05 ASF: the root and both legs; lhipjoint and rhipjoint belong
// to them too but have no dof.
const std::vector<std::string> acclaim_lower = {"root",   "lfemur", "ltibia", "lfoot", "ltoes",
                                                "rfemur", "rtibia", "rfoot",  "rtoes"};

TEST(DofCorpus, LowerBodyOfCmuAsf) {
    HAL_REQUIRE_CORPUS();
    EXPECT_EQ(lower_body_of("cmu-amc/16/16.asf"), acclaim_lower);
    Skeleton s = corpus_skeleton("cmu-amc/16/16.asf");
    EXPECT_EQ(error_of(s, "lhipjoint"), "joint 'lhipjoint' has no channels");
    EXPECT_EQ(selected(s, "lower-body").size(), 20u);
}

TEST(DofCorpus, LowerBodyOfHdm05Asf) {
    HAL_REQUIRE_CORPUS();
    EXPECT_EQ(lower_body_of("hdm05/bd/HDM_bd.asf"), acclaim_lower);
}

TEST(DofCorpus, LowerBodyOfCmuBvh) {
    HAL_REQUIRE_CORPUS();
    EXPECT_EQ(lower_body_of("cmu-bvh/daz-friendly/02/02_03.bvh"),
              (std::vector<std::string>{"hip", "rButtock", "rThigh", "rShin", "rFoot", "lButtock", "lThigh",
                                        "lShin", "lFoot"}));
    EXPECT_EQ(lower_body_of("cmu-bvh/amc2bvh-raw/16/16_01.bvh"),
              (std::vector<std::string>{"hip", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rhipjoint",
                                        "rfemur", "rtibia", "rfoot", "rtoes"}));
}

TEST(DofCorpus, LowerBodyOfBandaiBvh) {
    HAL_REQUIRE_CORPUS();
    EXPECT_EQ(lower_body_of("bandai-namco/dataset-1/dataset-1_kick_normal_001.bvh"),
              (std::vector<std::string>{"joint_Root", "Hips", "UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L",
                                        "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"}));
}

// ---- leg_joints: hip, knee and ankle of each leg (hal measure views' default joints)

std::vector<std::string> leg_names(const Skeleton& s) {
    std::vector<std::string> names;
    for (const LegJoints& leg : leg_joints(s))
        for (int j : {leg.hip, leg.knee, leg.ankle}) names.push_back(s.joints[j].name);
    return names;
}

TEST(LegJoints, HipKneeAnkleOfEachLeg) {
    EXPECT_EQ(leg_names(biped()), (std::vector<std::string>{"LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg",
                                                             "RightLeg", "RightFoot"}));
    EXPECT_EQ(leg_names(biped(true)), leg_names(biped()));  // whatever the rest orientation
}

TEST(LegJoints, AShortBoneAboveTheThighIsWalkedPast) {
    // a CMU-like leg: a short pelvis bone, then a shin longer than the thigh
    Skeleton s;
    s.joints = {joint("root", -1, {0, 0, 0}, root6),
                joint("lhip", 0, {0, 0, 0}, {}),
                joint("lfemur", 1, {2, -2, 0}, rotations3),
                joint("ltibia", 2, {0, -7.2, 0}, rotations3),
                joint("lfoot", 3, {0, -7.4, 0}, rotations3),
                joint("ltoes", 4, {0, -1, 2}, rotations3),
                joint("chest", 0, {0, 5, 0}, rotations3),
                joint("neck", 6, {0, 5, 0}, rotations3),
                joint("head", 7, {0, 5, 0}, rotations3),
                joint("larm", 6, {5, 4, 0}, rotations3),
                joint("rarm", 6, {-5, 4, 0}, rotations3),
                joint("spine2", 6, {0, 1, 0}, rotations3)};
    s.joints[5].end_site = Eigen::Vector3d(0, 0, 1);
    s.joints[8].end_site = Eigen::Vector3d(0, 3, 0);
    s.joints[9].end_site = Eigen::Vector3d(8, 0, 0);
    s.joints[10].end_site = Eigen::Vector3d(-8, 0, 0);
    EXPECT_EQ(leg_names(s), (std::vector<std::string>{"lfemur", "ltibia", "lfoot"}));
}

TEST(LegJoints, NoneWithoutLegs) {
    Skeleton s;
    EXPECT_TRUE(leg_joints(s).empty());
    s.joints = {joint("a", -1, {0, 0, 0}, root6), joint("b", 0, {0, 10, 0}, rotations3)};
    EXPECT_TRUE(leg_joints(s).empty());
}

TEST(DofCorpus, LegJointsOfCmuAsfAndBvh) {
    HAL_REQUIRE_CORPUS();
    EXPECT_EQ(leg_names(corpus_skeleton("cmu-amc/16/16.asf")),
              (std::vector<std::string>{"lfemur", "ltibia", "lfoot", "rfemur", "rtibia", "rfoot"}));
    EXPECT_EQ(leg_names(corpus_skeleton("cmu-bvh/daz-friendly/02/02_03.bvh")),
              (std::vector<std::string>{"rThigh", "rShin", "rFoot", "lThigh", "lShin", "lFoot"}));
}

// ---- hip_flexion_dof: the gait cycle's default curve (the --dof group hip-flexion)

TEST(HipFlexion, TheLeftHipsChannelAboutTheLeftRightAxis) {
    std::string error;
    EXPECT_EQ(hip_flexion_dof(biped(), error), "LeftUpLeg.Xrotation");
    EXPECT_EQ(error, "");
    // lying along X: the left–right axis is Y (the line between the hips)
    EXPECT_EQ(hip_flexion_dof(biped(true), error), "LeftUpLeg.Yrotation");
    EXPECT_EQ(error, "");
    std::optional<std::vector<Dof>> dofs = select_dofs(biped(), "hip-flexion", error);
    ASSERT_TRUE(dofs) << error;
    ASSERT_EQ(dofs->size(), 1u);
    EXPECT_EQ((*dofs)[0].joint, "LeftUpLeg");
    EXPECT_EQ((*dofs)[0].channel, CT::Xrotation);
}

TEST(HipFlexion, NoneWithoutLegs) {
    Skeleton s;
    s.joints = {joint("a", -1, {0, 0, 0}, root6), joint("b", 0, {0, 10, 0}, rotations3)};
    std::string error;
    EXPECT_EQ(hip_flexion_dof(s, error), "");
    EXPECT_EQ(error, "no legs found from the skeleton's shape");
    EXPECT_FALSE(select_dofs(s, "hip-flexion", error));
    EXPECT_EQ(error, "hip-flexion: no legs found from the skeleton's shape");
}

TEST(DofCorpus, HipFlexionOfCmuAsfAndBvh) {
    HAL_REQUIRE_CORPUS();
    std::string error;
    EXPECT_EQ(hip_flexion_dof(corpus_skeleton("cmu-amc/16/16.asf"), error), "lfemur.rx");
    EXPECT_EQ(hip_flexion_dof(corpus_skeleton("hdm05/bd/HDM_bd.asf"), error), "lfemur.rx");
    EXPECT_EQ(hip_flexion_dof(corpus_skeleton("cmu-bvh/daz-friendly/02/02_03.bvh"), error), "lThigh.Xrotation");
    EXPECT_EQ(hip_flexion_dof(corpus_skeleton("cmu-bvh/amc2bvh-raw/16/16_01.bvh"), error), "lfemur.Xrotation");
    EXPECT_EQ(error, "");
}

// Unwrapped rotation curves of a real capture step by at most half a turn;
// translations are the clip's values.
TEST(DofCorpus, CurvesOfACmuCaptureAreContinuous) {
    HAL_REQUIRE_CORPUS();
    runtime::Motion m{corpus_skeleton("cmu-amc/16/16.asf"), {}};
    std::filesystem::path amc = test::corpus_dir() / "cmu-amc/16/16_01.amc";
    SourceFile file(amc.filename().string(), test::read_text(amc));
    Diagnostics d;
    std::optional<runtime::Clip> clip = runtime::read_amc(file, m.skeleton, d);
    ASSERT_TRUE(clip);
    m.clip = *clip;
    std::vector<Curve> curves = curves_of(m, all_dofs(m.skeleton));
    ASSERT_EQ(curves.size(), m.clip.channels);
    for (const Curve& c : curves) {
        ASSERT_EQ(c.values.size(), m.clip.frames);
        EXPECT_EQ(c.values[0], m.clip.at(0, c.dof.column));
        for (std::size_t f = 1; f < c.values.size(); ++f) {
            if (c.dof.kind == checked::ChannelKind::translation) {
                EXPECT_EQ(c.values[f], m.clip.at(f, c.dof.column));
                continue;
            }
            EXPECT_LE(std::abs(c.values[f] - c.values[f - 1]), 180.0) << c.dof.joint << " frame " << f;
            double turns = (c.values[f] - m.clip.at(f, c.dof.column)) / 360.0;
            EXPECT_NEAR(turns, std::round(turns), 1e-9) << c.dof.joint << " frame " << f;
        }
    }
}

}  // namespace
}  // namespace hal::analyzer
