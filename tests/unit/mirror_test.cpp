// Mirroring (runtime/mirror.hpp): pairs by name and by explicit list, the
// sagittal plane, the per-channel rules, and the forward-kinematics
// property: the mirrored clip's joint j' is the reflection of the original's
// joint j, on every frame. Corpus skeletons are measured for symmetry; the
// measured table is below (MirrorCorpus.SymmetryOfEverySkeleton).
#include "runtime/mirror.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/mirror_support.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::runtime {
namespace {

namespace fs = std::filesystem;
using C = ChannelType;
using Pairs = std::vector<std::pair<std::string, std::string>>;

constexpr double pi = 3.14159265358979323846;

Motion humanoid() {
    fs::path path = fs::path(HAL_EXAMPLES_DIR) / "skeletons" / "humanoid.bvh";
    Diagnostics d;
    std::optional<Motion> m = read_bvh(SourceFile(path.string(), test::read_text(path)), d);
    EXPECT_TRUE(m) << path;
    return m ? *m : Motion{};
}

std::optional<Skeleton> corpus_asf(const fs::path& path) {
    Diagnostics d;
    return read_asf(SourceFile(path.string(), test::read_text(path)), d);
}

std::optional<Motion> corpus_bvh(const fs::path& path) {
    Diagnostics d;
    return read_bvh(SourceFile(path.string(), test::read_text(path)), d);
}

MirrorMap map_of(const Skeleton& s, const Pairs& pairs = {}) {
    std::string error;
    std::optional<MirrorMap> map = mirror_map(s, pairs, error);
    EXPECT_TRUE(map) << error;
    return map ? *map : MirrorMap{};
}

std::string error_of(const Skeleton& s, const Pairs& pairs = {}) {
    std::string error;
    EXPECT_FALSE(mirror_map(s, pairs, error));
    return error;
}

Joint joint(std::string name, int parent, Eigen::Vector3d offset, std::vector<ChannelType> channels,
            const char* order = "ZXY") {
    Joint j;
    j.name = std::move(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    j.rotation_order = *RotationOrder::from_name(order);
    return j;
}

const std::vector<ChannelType> rotations = {C::Zrotation, C::Xrotation, C::Yrotation};

// "a<->b" for each pair (a before b in joint order), then "=x" for each joint
// that is its own partner.
std::vector<std::string> partners(const Skeleton& s, const MirrorMap& map) {
    std::vector<std::string> out;
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (map.partner[j] > static_cast<int>(j)) out.push_back(s.joints[j].name + "<->" + s.joints[map.partner[j]].name);
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (map.partner[j] == static_cast<int>(j)) out.push_back("=" + s.joints[j].name);
    return out;
}

// Random channel values: angles in [-180, 180], positions within the
// skeleton's size of the rest offset.
Clip random_clip(const Skeleton& s, std::size_t frames, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    double size = skeleton_height(s);
    std::vector<double> rest = rest_frame(s);
    Clip clip;
    clip.frames = frames;
    clip.channels = s.channel_count();
    clip.values.resize(frames * clip.channels);
    std::size_t i = 0;
    for (std::size_t f = 0; f < frames; ++f)
        for (const Joint& j : s.joints)
            for (ChannelType t : j.channels) {
                std::size_t c = i % clip.channels;
                clip.values[i++] = is_rotation(t) ? 180 * unit(rng) : rest[c] + size * unit(rng);
            }
    return clip;
}

struct ReflectionError {
    double position = 0;  // largest |x'(j') − reflect(x(j))|, joints and end sites, length units
    double rotation = 0;  // largest |W'(j') − M W(j) M| (max coefficient)
};

// How far the mirrored clip's pose is from the reflection of the original's, over every frame.
ReflectionError reflection_error(const Skeleton& s, const Clip& clip, const MirrorMap& map) {
    Clip mirror = mirrored(s, clip, map);
    ForwardKinematics fk(s);
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - 2 * map.normal * map.normal.transpose();
    std::vector<int> end_site(s.joints.size(), -1);
    int e = 0;
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (s.joints[j].end_site) end_site[j] = e++;
    ReflectionError worst;
    Pose a, b;
    for (std::size_t f = 0; f < clip.frames; ++f) {
        fk.pose(clip.frame(f), a);
        fk.pose(mirror.frame(f), b);
        for (std::size_t j = 0; j < s.joints.size(); ++j) {
            int k = map.partner[j];
            worst.position = std::max(worst.position, (b.joints[k] - map.reflect(a.joints[j])).norm());
            worst.rotation =
                std::max(worst.rotation, (b.rotations[k] - m * a.rotations[j] * m).cwiseAbs().maxCoeff());
            if (end_site[j] >= 0 && end_site[k] >= 0)
                worst.position = std::max(worst.position,
                                          (b.end_sites[end_site[k]] - map.reflect(a.end_sites[end_site[j]])).norm());
        }
    }
    return worst;
}

using test::symmetrized;  // tests/unit/mirror_support.hpp

// ---- pairs ------------------------------------------------------------------

TEST(MirrorPairs, HumanoidByName) {
    Motion m = humanoid();
    MirrorMap map = map_of(m.skeleton);
    EXPECT_EQ(partners(m.skeleton, map),
              (std::vector<std::string>{"LeftClavicle<->RightClavicle", "LeftShoulder<->RightShoulder",
                                        "LeftElbow<->RightElbow", "LeftWrist<->RightWrist", "LeftHip<->RightHip",
                                        "LeftKnee<->RightKnee", "LeftAnkle<->RightAnkle", "LeftToe<->RightToe",
                                        "=Hips", "=Spine", "=Chest", "=Neck", "=Head"}));
    // left is +X: the normal points there; the plane is x = 0, found exactly
    EXPECT_EQ(map.normal, Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(map.offset, 0);
    EXPECT_EQ(map.snapped_degrees, 0);
    EXPECT_EQ(map.asymmetry, 0);
    EXPECT_EQ(map.asymmetry_bound, 0);
    EXPECT_EQ(map.size, 184);
}

// Every naming convention of the header, case-insensitive, with a prefix;
// a name whose swap is not a joint ("lowerback") has no partner, and so has
// one whose swap is itself taken.
TEST(MirrorPairs, EveryNamingConvention) {
    const std::vector<std::pair<std::string, std::string>> sides = {
        {"mixamorig:LeftArm", "mixamorig:RightArm"},
        {"leftEye", "rightEye"},
        {"LEFTFOOT", "rightfoot"},
        {"lfemur", "rfemur"},
        {"LThumb", "RThumb"},
        {"UpperLeg_L", "UpperLeg_R"},
        {"hand_l", "hand_r"},
        {"forearm.L", "forearm.R"},
        {"mixamorig:lShin", "mixamorig:rShin"},
    };
    Skeleton s;
    s.joints.push_back(joint("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition, C::Zrotation,
                                                     C::Xrotation, C::Yrotation}));
    s.joints.push_back(joint("lowerback", 0, {0, 5, 0}, rotations));
    for (std::size_t i = 0; i < sides.size(); ++i) {
        double x = 1 + static_cast<double>(i), y = -static_cast<double>(i);
        s.joints.push_back(joint(sides[i].first, 0, {x, y, 0.5}, rotations));
        s.joints.push_back(joint(sides[i].second, 0, {-x, y, 0.5}, rotations));
    }
    MirrorMap map = map_of(s);
    std::vector<std::string> expected;
    for (const auto& [l, r] : sides) expected.push_back(l + "<->" + r);
    expected.push_back("=root");
    expected.push_back("=lowerback");
    EXPECT_EQ(partners(s, map), expected);
    EXPECT_EQ(map.normal, Eigen::Vector3d(1, 0, 0));  // from right to left
    EXPECT_EQ(map.asymmetry, 0);
}

// The CMU ASF bones pair by their l/r prefix; lowerback and the spine stay.
TEST(MirrorPairs, CmuAsfByName) {
    HAL_REQUIRE_CORPUS();
    const std::vector<std::string> expected = {
        "lhipjoint<->rhipjoint", "lfemur<->rfemur",     "ltibia<->rtibia",     "lfoot<->rfoot",
        "ltoes<->rtoes",         "lclavicle<->rclavicle", "lhumerus<->rhumerus", "lradius<->rradius",
        "lwrist<->rwrist",       "lhand<->rhand",       "lfingers<->rfingers", "lthumb<->rthumb",
        "=root",                 "=lowerback",          "=upperback",          "=thorax",
        "=lowerneck",            "=upperneck",          "=head"};
    int skeletons = 0;
    for (const char* set : {"cmu-amc", "hdm05"})
        for (const auto& folder : fs::directory_iterator(test::corpus_dir() / set))
            for (const auto& file : fs::directory_iterator(folder.path())) {
                if (file.path().extension() != ".asf") continue;
                std::optional<Skeleton> s = corpus_asf(file.path());
                ASSERT_TRUE(s) << file.path();
                EXPECT_EQ(partners(*s, map_of(*s)), expected) << file.path();
                ++skeletons;
            }
    EXPECT_EQ(skeletons, 24 + 3);
}

TEST(MirrorPairs, ExplicitPairsOverrideNames) {
    Skeleton s;
    s.joints.push_back(joint("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition}));
    s.joints.push_back(joint("lhand", 0, {3, 0, 0}, rotations));
    s.joints.push_back(joint("rhand", 0, {-3, 0, 0}, rotations));
    s.joints.push_back(joint("LThumb", 0, {2, 1, 0}, rotations));
    s.joints.push_back(joint("RThumb", 0, {0, 1, 0.5}, rotations));  // misnamed: on the plane
    s.joints.push_back(joint("thumb2", 0, {-2, 1, 0}, rotations));   // LThumb's real partner
    s.joints.push_back(joint("lid", 0, {0.5, 9, 0}, rotations));     // an eyelid, not a left side
    s.joints.push_back(joint("rid", 0, {-0.5, 9, 0}, rotations));
    EXPECT_EQ(partners(s, map_of(s)),
              (std::vector<std::string>{"lhand<->rhand", "LThumb<->RThumb", "lid<->rid", "=root", "=thumb2"}));
    // an explicit pair takes both joints, and their name partners stay in
    // place; (x, x) keeps x in place; names are matched ignoring case
    MirrorMap map = map_of(s, {{"LThumb", "thumb2"}, {"lid", "lid"}, {"RID", "rid"}});
    EXPECT_EQ(partners(s, map),
              (std::vector<std::string>{"lhand<->rhand", "LThumb<->thumb2", "=root", "=RThumb", "=lid", "=rid"}));
    EXPECT_EQ(map.normal, Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(map.snapped_degrees, 0);
    // the first joint of an explicit pair is the left one: the normal points to it
    EXPECT_EQ(map_of(s, {{"thumb2", "LThumb"}, {"rhand", "lhand"}}).normal, Eigen::Vector3d(-1, 0, 0));
}

TEST(MirrorPairs, ExplicitPairErrors) {
    Motion m = humanoid();
    const Skeleton& s = m.skeleton;
    EXPECT_EQ(error_of(s, {{"LeftHip", "Tail"}}), "unknown joint 'Tail' in mirror pairs");
    EXPECT_EQ(error_of(s, {{"Wing", "RightHip"}}), "unknown joint 'Wing' in mirror pairs");
    EXPECT_EQ(error_of(s, {{"LeftHip", "RightHip"}, {"LeftHip", "RightKnee"}}), "joint 'LeftHip' is paired twice");
    EXPECT_EQ(error_of(s, {{"LeftHip", "RightHip"}, {"LeftKnee", "righthip"}}), "joint 'RightHip' is paired twice");
    EXPECT_EQ(error_of(s, {{"Spine", "Spine"}, {"Spine", "Spine"}}), "joint 'Spine' is paired twice");
}

// Partners keep the tree: j's parent mirrors to j''s parent.
TEST(MirrorPairs, PartnersMustKeepTheTree) {
    Motion m = humanoid();
    const Skeleton& s = m.skeleton;
    EXPECT_EQ(error_of(s, {{"LeftHip", "RightKnee"}}),
              "'LeftHip' mirrors to 'RightKnee', but its parent 'Hips' does not mirror to 'RightHip'");
    EXPECT_EQ(error_of(s, {{"Hips", "Spine"}}), "the root 'Hips' cannot be paired with 'Spine'");
    Skeleton lone;
    lone.joints.push_back(joint("root", -1, {0, 0, 0}, rotations));
    lone.joints.push_back(joint("lowerback", 0, {0, 1, 0}, rotations));
    EXPECT_EQ(error_of(lone), "no left and right joints to mirror");
    lone.joints.push_back(joint("LeftEye", 1, {0, 1, 0}, rotations));
    lone.joints.push_back(joint("RightEye", 1, {0, 1, 0}, rotations));
    EXPECT_EQ(error_of(lone), "left and right joints coincide in the rest pose: no plane to mirror across");
}

// ---- rules ------------------------------------------------------------------

// Across x = 0 with pre = I: X positions and Y, Z rotations change sign.
TEST(MirrorRules, HumanoidChannels) {
    Motion m = humanoid();
    const Skeleton& s = m.skeleton;
    MirrorMap map = map_of(s);
    int hips = s.find("Hips"), lhip = s.find("LeftHip"), rhip = s.find("RightHip");
    ASSERT_EQ(map.channels[hips].size(), 6u);  // Xposition Yposition Zposition Zrotation Xrotation Yrotation
    const double signs[6] = {-1, 1, 1, -1, 1, -1};
    for (std::size_t c = 0; c < 6; ++c) {
        EXPECT_EQ(map.channels[hips][c].joint, hips);
        EXPECT_EQ(map.channels[hips][c].channel, c);
        EXPECT_EQ(map.channels[hips][c].sign, signs[c]) << c;
        EXPECT_EQ(map.channels[hips][c].shift, 0);
    }
    for (std::size_t c = 0; c < 3; ++c) {  // Zrotation Xrotation Yrotation
        EXPECT_EQ(map.channels[lhip][c].joint, rhip);
        EXPECT_EQ(map.channels[rhip][c].joint, lhip);
        EXPECT_EQ(map.channels[lhip][c].channel, c);
        EXPECT_EQ(map.channels[lhip][c].sign, signs[3 + c]);
        EXPECT_EQ(map.channels[rhip][c].sign, signs[3 + c]);
    }
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        EXPECT_EQ(map.mismatch[j], 0) << s.joints[j].name;
        EXPECT_EQ(map.axis_degrees[j], 0) << s.joints[j].name;
    }
}

// Acclaim-style pre-rotations whose mirror is a non-trivial signed
// permutation P = C'ᵀ M C: rx of the left bone drives ry of the right one,
// and so on, and the right bone must compose in the permuted order.
Skeleton permuted_axes_skeleton(const char* right_order = "XZY") {
    Eigen::Matrix3d m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
    // Π: x → y, y → −z, z → x (det −1); Π2: x ↔ z (det −1)
    Eigen::Matrix3d perm1, perm2;
    perm1 << 0, 0, 1, 1, 0, 0, 0, -1, 0;
    perm2 << 0, 0, 1, 0, 1, 0, 1, 0, 0;
    Eigen::Matrix3d a = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    Eigen::Matrix3d b = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Skeleton s;
    s.source = Skeleton::Source::asf;
    s.joints.push_back(joint("root", -1, {0.3, 10, -0.2}, {C::Xposition, C::Yposition, C::Zposition, C::Xrotation,
                                                           C::Yrotation, C::Zrotation},
                             "ZYX"));
    s.joints.push_back(joint("lbone", 0, {2, 0, 0.5}, {C::Xrotation, C::Yrotation, C::Zrotation}, "ZYX"));
    s.joints.back().pre = a;
    s.joints.push_back(joint("lhand", 1, {3, -1, 0.25}, {C::Xrotation, C::Zrotation, C::Yrotation}, "XYZ"));
    s.joints.back().pre = b;
    s.joints.back().end_site = Eigen::Vector3d(1, 0.5, 0.25);
    s.joints.push_back(joint("rbone", 0, {-2, 0, 0.5}, {C::Yrotation, C::Zrotation, C::Xrotation}, right_order));
    s.joints.back().pre = m * a * perm1.transpose();
    s.joints.push_back(joint("rhand", 3, {-3, -1, 0.25}, {C::Zrotation, C::Xrotation, C::Yrotation}, "ZYX"));
    s.joints.back().pre = m * b * perm2.transpose();
    s.joints.back().end_site = Eigen::Vector3d(-1, 0.5, 0.25);
    return s;
}

TEST(MirrorRules, PermutedAsfAxes) {
    Skeleton s = permuted_axes_skeleton();
    MirrorMap map = map_of(s);
    EXPECT_EQ(map.normal, Eigen::Vector3d(1, 0, 0));
    EXPECT_NEAR(map.offset, 0.3, 1e-15);  // the root (and the pairs' midpoints) at x = 0.3
    // lbone rx ry rz → rbone ry (−), rz (+), rx (−): rbone's channels are Y Z X
    const std::vector<std::pair<std::size_t, double>> lbone = {{0, -1}, {1, 1}, {2, -1}};
    for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(map.channels[1][c].joint, 3);
        EXPECT_EQ(map.channels[1][c].channel, lbone[c].first) << c;
        EXPECT_EQ(map.channels[1][c].sign, lbone[c].second) << c;
    }
    // lhand rx rz ry → rhand rz, rx, ry: all three signs det(P)·1 = −1
    const std::vector<std::size_t> lhand = {0, 1, 2};
    for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(map.channels[2][c].joint, 4);
        EXPECT_EQ(map.channels[2][c].channel, lhand[c]);
        EXPECT_EQ(map.channels[2][c].sign, -1);
    }
    // the root's Xposition crosses the plane x = 0.3
    EXPECT_EQ(map.channels[0][0].sign, -1);
    EXPECT_NEAR(map.channels[0][0].shift, 0.6, 1e-15);
    EXPECT_LT(map.asymmetry, 1e-15);
    EXPECT_LT(*std::max_element(map.axis_degrees.begin(), map.axis_degrees.end()), 1e-12);
    Clip clip = random_clip(s, 2000, 7);
    ReflectionError e = reflection_error(s, clip, map);
    EXPECT_LE(e.position, 1e-6 * map.size);
    EXPECT_LE(e.rotation, 1e-12);

    EXPECT_EQ(error_of(permuted_axes_skeleton("ZYX")),
              "'lbone' rotates in order ZYX, which mirrors to XZY, but 'rbone' rotates in order ZYX");
}

TEST(MirrorRules, ChannelsThatDoNotMirror) {
    Motion m = humanoid();
    Skeleton s = m.skeleton;
    int rhip = s.find("RightHip");
    s.joints[rhip].rotation_order = *RotationOrder::from_name("XYZ");
    EXPECT_EQ(error_of(s), "'LeftHip' rotates in order ZXY, which mirrors to ZXY, but 'RightHip' rotates in order XYZ");
    s.joints[rhip].channels = {C::Zrotation, C::Xrotation};
    s.joints[rhip].rotation_order = *RotationOrder::from_name("ZXY");
    EXPECT_EQ(error_of(s), "'LeftHip' has 3 channels but its mirror 'RightHip' has 2");
    s.joints[rhip].channels = {C::Zrotation, C::Xrotation, C::Xposition};
    EXPECT_EQ(error_of(s), "cannot mirror 'LeftHip': its Yrotation mirrors to Yrotation, which 'RightHip' does not have");
    // position channels across a plane off the axes
    Skeleton slanted;
    slanted.joints.push_back(joint("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition}));
    Eigen::Vector3d side = axis_rotation(Axis::Z, 20) * Eigen::Vector3d(1, 0, 0);
    slanted.joints.push_back(joint("lhand", 0, side, {}));
    slanted.joints.push_back(joint("rhand", 0, -side, {}));
    EXPECT_EQ(error_of(slanted),
              "cannot mirror the position channels of 'root': the plane is 20 degrees off a coordinate plane");
    // a pre-rotation that turns one side by 30° about Y: no signed permutation
    s = m.skeleton;
    s.joints[rhip].pre = axis_rotation(Axis::Y, 30);
    EXPECT_EQ(error_of(s), "cannot mirror 'LeftHip' channel by channel: its mirrored axes are 30 degrees from those "
                           "of 'RightHip'");
}

// ---- the plane --------------------------------------------------------------

// The humanoid turned about the vertical: within mirror_snap_degrees the
// normal snaps onto X and the turn shows as asymmetry; beyond it, the BVH
// root's axes cannot be mirrored.
TEST(MirrorPlane, SnappedNearAnAxis) {
    Motion m = humanoid();
    auto turned = [&](double degrees) {
        Skeleton s = m.skeleton;
        Eigen::Matrix3d r = axis_rotation(Axis::Y, degrees);
        for (Joint& j : s.joints) {
            j.offset = r * j.offset;
            if (j.end_site) j.end_site = Eigen::Vector3d(r * *j.end_site);
        }
        return s;
    };
    Skeleton s = turned(2);
    MirrorMap map = map_of(s);
    EXPECT_EQ(map.normal, Eigen::Vector3d(1, 0, 0));
    EXPECT_NEAR(map.snapped_degrees, 2, 1e-12);
    // The toes' z offsets (12) turn into x: the midpoints' mean, and the plane,
    // is at x = 12·sin θ / 8 pairs. A hand's tip, 92 out, mirrors to
    // (2·1.5·sin θ, 0, −184·sin θ) from its partner's.
    EXPECT_NEAR(map.offset, 1.5 * std::sin(2 * pi / 180), 1e-14);
    EXPECT_NEAR(map.asymmetry, std::sin(2 * pi / 180) * std::sqrt(184 * 184 + 9) / map.size, 1e-12);
    EXPECT_EQ(error_of(turned(20)),
              "cannot mirror 'Hips' channel by channel: its mirrored axes are 40 degrees from its own (the plane is "
              "20 degrees off the axes)");
    // a standing figure facing along X mirrors across z = 0
    map = map_of(turned(90));
    EXPECT_EQ(map.normal, Eigen::Vector3d(0, 0, -1));
    EXPECT_NEAR(map.snapped_degrees, 0, 1e-12);
}

// A figure standing at x = 12.5: the plane is x = 12.5, and the root's
// Xposition becomes 25 − x.
TEST(MirrorPlane, OffsetPlaneShiftsTheRoot) {
    Motion m = humanoid();
    Skeleton s = m.skeleton;
    s.joints[0].offset = Eigen::Vector3d(12.5, 0, 0);
    MirrorMap map = map_of(s);
    EXPECT_EQ(map.offset, 12.5);
    EXPECT_EQ(map.channels[0][0].sign, -1);
    EXPECT_EQ(map.channels[0][0].shift, 25);
    for (std::size_t c = 1; c < 6; ++c) EXPECT_EQ(map.channels[0][c].shift, 0);
    EXPECT_EQ(map.asymmetry, 0);
    Clip clip = random_clip(s, 1000, 11);
    EXPECT_LE(reflection_error(s, clip, map).position, 1e-6 * map.size);
    // twice: the shifted channel within rounding, every other one exactly
    Clip twice = mirrored(s, mirrored(s, clip, map), map);
    for (std::size_t f = 0; f < clip.frames; ++f)
        for (std::size_t c = 0; c < clip.channels; ++c) {
            double v = clip.at(f, c);
            if (c == 0)
                EXPECT_NEAR(twice.at(f, c), v, 4 * 2.3e-16 * (std::abs(v) + 25));
            else
                EXPECT_EQ(twice.at(f, c), v);
        }
}

// ---- forward kinematics -----------------------------------------------------

// The property the notation's `mirror` relies on, on random poses.
TEST(MirrorFk, RandomFramesOnHumanoid) {
    Motion m = humanoid();
    MirrorMap map = map_of(m.skeleton);
    Clip clip = random_clip(m.skeleton, 5000, 2024);
    ReflectionError e = reflection_error(m.skeleton, clip, map);
    EXPECT_LE(e.position, 1e-6 * map.size);
    EXPECT_LE(e.rotation, 1e-12);
}

TEST(MirrorFk, TwiceIsTheOriginal) {
    Motion m = humanoid();
    MirrorMap map = map_of(m.skeleton);
    Clip clip = random_clip(m.skeleton, 500, 5);
    Clip once = mirrored(m.skeleton, clip, map);
    EXPECT_NE(once.values, clip.values);
    Clip twice = mirrored(m.skeleton, once, map);
    EXPECT_EQ(twice.values, clip.values);
    EXPECT_EQ(twice.frame_time, clip.frame_time);
    EXPECT_EQ(twice.frames, clip.frames);
}

// The spine has no partner: its Z and Y turns change sign, its X turn stays,
// and what hangs from it is reflected in place.
TEST(MirrorFk, UnpairedJointReflectsInPlace) {
    Motion m = humanoid();
    const Skeleton& s = m.skeleton;
    MirrorMap map = map_of(s);
    int spine = s.find("Spine"), head = s.find("Head");
    EXPECT_EQ(map.partner[spine], spine);
    Clip clip = m.clip;
    std::size_t at = s.channel_offsets()[spine];
    clip.at(0, at + 0) = 30;   // Zrotation: leans to the left
    clip.at(0, at + 1) = 20;   // Xrotation: bows forward
    clip.at(0, at + 2) = -10;  // Yrotation
    Clip mirror = mirrored(s, clip, map);
    EXPECT_EQ(mirror.at(0, at + 0), -30);
    EXPECT_EQ(mirror.at(0, at + 1), 20);
    EXPECT_EQ(mirror.at(0, at + 2), 10);
    ForwardKinematics fk(s);
    Pose a, b;
    fk.pose(clip.frame(0), a);
    fk.pose(mirror.frame(0), b);
    EXPECT_LT(a.joints[head].x(), -10);  // leaning towards −X, the figure's right
    EXPECT_LE((b.joints[head] - map.reflect(a.joints[head])).norm(), 1e-12 * map.size);
    EXPECT_LE((b.joints[spine] - a.joints[spine]).norm(), 1e-12 * map.size);  // on the plane: in place
}

// ---- the corpus -------------------------------------------------------------

struct Measured {
    const char* skeleton;  // path under the corpus
    double asymmetry;      // upper bound: the measured value rounded up
    double bound;          // upper bound on asymmetry_bound, likewise
    const char* worst;     // the joint with the largest mismatch (an ASF joint's offset is its parent bone)
};

// Measured with this code (asymmetry and asymmetry_bound relative to
// skeleton_height). No corpus skeleton is symmetric within 1e-6: CMU and
// HDM05 bones are measured per subject and per side (lengths and directions
// differ by up to 3% of the height), and the Daz-friendly BVH skeleton (the
// same one in every file) is exact except its head (x offset -0.24384) and
// eyes (x ±4.14528 / ±3.6576). These values are upper bounds.
const Measured measured[] = {
    {"cmu-amc/02/02.asf", 0.00964, 0.0196, "lhumerus"},
    {"cmu-amc/05/05.asf", 0.0086, 0.0287, "lhumerus"},
    {"cmu-amc/06/06.asf", 0.0176, 0.0659, "lhumerus"},
    {"cmu-amc/07/07.asf", 0.0134, 0.0403, "head"},
    {"cmu-amc/08/08.asf", 0.0159, 0.0226, "ltibia"},
    {"cmu-amc/09/09.asf", 0.0147, 0.0267, "lradius"},
    {"cmu-amc/10/10.asf", 0.0173, 0.0597, "lradius"},
    {"cmu-amc/12/12.asf", 0.0145, 0.0497, "lhumerus"},
    {"cmu-amc/127/127.asf", 0.0156, 0.0405, "lhumerus"},
    {"cmu-amc/135/135.asf", 0.0117, 0.0252, "lhumerus"},
    {"cmu-amc/14/14.asf", 0.021, 0.0427, "lhumerus"},
    {"cmu-amc/16/16.asf", 0.0166, 0.0395, "lhumerus"},
    {"cmu-amc/26/26.asf", 0.014, 0.0512, "lradius"},
    {"cmu-amc/27/27.asf", 0.0195, 0.0435, "lhumerus"},
    {"cmu-amc/29/29.asf", 0.0105, 0.037, "lradius"},
    {"cmu-amc/32/32.asf", 0.0132, 0.0266, "head"},
    {"cmu-amc/35/35.asf", 0.0227, 0.0434, "lhumerus"},
    {"cmu-amc/37/37.asf", 0.0125, 0.0455, "lhumerus"},
    {"cmu-amc/38/38.asf", 0.0142, 0.0321, "head"},
    {"cmu-amc/39/39.asf", 0.00834, 0.019, "ltoes"},
    {"cmu-amc/43/43.asf", 0.0217, 0.04, "head"},
    {"cmu-amc/46/46.asf", 0.0136, 0.0378, "lhumerus"},
    {"cmu-amc/49/49.asf", 0.013, 0.0218, "lhumerus"},
    {"cmu-amc/55/55.asf", 0.0138, 0.034, "head"},
    {"cmu-bvh/amc2bvh-raw/16/16_01.bvh", 0.0192, 0.0406, "lhumerus"},
    {"cmu-bvh/daz-friendly/02/02_03.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/07/07_01.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/08/08_01.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/08/08_04.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/08/08_05.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/08/08_07.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/09/09_01.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/10/10_01.bvh", 0.0131, 0.0195, "leftEye"},
    {"cmu-bvh/daz-friendly/13/13_11.bvh", 0.0131, 0.0195, "leftEye"},
    {"hdm05/bd/HDM_bd.asf", 0.0296, 0.0636, "head"},
    {"hdm05/bk/HDM_bk.asf", 0.0193, 0.0538, "lhumerus"},
    {"hdm05/dg/HDM_dg.asf", 0.025, 0.0508, "lhumerus"},
};

std::optional<Skeleton> corpus_skeleton(const fs::path& path) {
    if (path.extension() == ".asf") return corpus_asf(path);
    std::optional<Motion> m = corpus_bvh(path);
    if (!m) return std::nullopt;
    return m->skeleton;
}

// Every corpus skeleton that has left and right: its asymmetry, the joints
// that cause it, and how far its plane was from an axis. Printed as a table.
TEST(MirrorCorpus, SymmetryOfEverySkeleton) {
    HAL_REQUIRE_CORPUS();
    std::set<std::string> listed;
    for (const Measured& row : measured) {
        SCOPED_TRACE(row.skeleton);
        listed.insert(row.skeleton);
        std::optional<Skeleton> s = corpus_skeleton(test::corpus_dir() / row.skeleton);
        ASSERT_TRUE(s);
        MirrorMap map = map_of(*s);
        EXPECT_GT(map.asymmetry, 1e-6);  // not symmetric: the row's bound is the measure
        EXPECT_LE(map.asymmetry, row.asymmetry);
        EXPECT_LE(map.asymmetry_bound, row.bound);
        EXPECT_GE(map.asymmetry_bound, map.asymmetry);
        EXPECT_LE(map.snapped_degrees, 1.9);
        EXPECT_EQ(map.normal, Eigen::Vector3d(1, 0, 0));
        EXPECT_LE(*std::max_element(map.axis_degrees.begin(), map.axis_degrees.end()), 1e-12);
        auto worst = std::max_element(map.mismatch.begin(), map.mismatch.end()) - map.mismatch.begin();
        EXPECT_TRUE(s->joints[worst].name == row.worst || s->joints[map.partner[worst]].name == row.worst)
            << s->joints[worst].name;
        std::vector<std::pair<double, std::string>> culprits;
        for (std::size_t j = 0; j < s->joints.size(); ++j)
            if (map.mismatch[j] > 1e-6 && map.partner[j] >= static_cast<int>(j))
                culprits.emplace_back(map.mismatch[j], s->joints[j].name);
        std::sort(culprits.rbegin(), culprits.rend());
        std::string top;
        for (std::size_t i = 0; i < culprits.size() && i < 4; ++i)
            top += fmt::format(" {} {:.2g}", culprits[i].second, culprits[i].first);
        std::printf("  %-36s asymmetry %.3g bound %.3g plane %.2f deg, %zu of %zu joints off:%s\n", row.skeleton,
                    map.asymmetry, map.asymmetry_bound, map.snapped_degrees, culprits.size(),
                    s->joints.size(), top.c_str());
    }
    // every ASF and CMU BVH of the corpus is in the table
    for (const char* set : {"cmu-amc", "hdm05", "cmu-bvh"})
        for (const auto& file : fs::recursive_directory_iterator(test::corpus_dir() / set)) {
            std::string ext = file.path().extension().string();
            if (ext != ".asf" && ext != ".bvh") continue;
            EXPECT_TRUE(listed.count(fs::relative(file.path(), test::corpus_dir()).generic_string())) << file.path();
        }
}

// Bandai's rest pose has every bone along its parent's ±X (the arms spread
// along X, the legs along Y): it is no posture a plane mirrors, and its
// left/right axis is 6.25°–6.26° from X, beyond mirror_snap_degrees.
TEST(MirrorCorpus, BandaiIsNotMirrorable) {
    HAL_REQUIRE_CORPUS();
    int files = 0;
    std::set<std::string> messages;
    for (const auto& file : fs::directory_iterator(test::corpus_dir() / "bandai-namco" / "dataset-1")) {
        if (file.path().extension() != ".bvh") continue;
        std::optional<Motion> m = corpus_bvh(file.path());
        ASSERT_TRUE(m) << file.path();
        messages.insert(error_of(m->skeleton));
        ++files;
    }
    EXPECT_EQ(files, 32);
    // the skeletons differ a little from file to file
    EXPECT_EQ(messages, (std::set<std::string>{
                            "cannot mirror 'joint_Root' channel by channel: its mirrored axes are 12.5 degrees from "
                            "its own (the plane is 6.25 degrees off the axes)",
                            "cannot mirror 'joint_Root' channel by channel: its mirrored axes are 12.5 degrees from "
                            "its own (the plane is 6.26 degrees off the axes)"}));
}

// Random poses on every corpus skeleton of the table: within asymmetry_bound
// as it is, and within 1e-6 of its size once symmetrized (right offsets the
// reflection of the left ones, unpaired joints on the plane).
TEST(MirrorCorpus, RandomFramesOnEverySkeleton) {
    HAL_REQUIRE_CORPUS();
    unsigned seed = 1;
    for (const Measured& row : measured) {
        SCOPED_TRACE(row.skeleton);
        std::optional<Skeleton> s = corpus_skeleton(test::corpus_dir() / row.skeleton);
        ASSERT_TRUE(s);
        MirrorMap map = map_of(*s);
        Clip clip = random_clip(*s, 300, seed++);
        ReflectionError e = reflection_error(*s, clip, map);
        EXPECT_LE(e.position, map.asymmetry_bound * map.size * (1 + 1e-9));
        EXPECT_LE(e.rotation, 1e-12);

        Skeleton even = symmetrized(*s, map);
        MirrorMap even_map = map_of(even);
        EXPECT_LE(even_map.asymmetry, 1e-12);
        EXPECT_LE(even_map.asymmetry_bound, 1e-12);
        e = reflection_error(even, clip, even_map);
        EXPECT_LE(e.position, 1e-6 * even_map.size);
        EXPECT_LE(e.rotation, 1e-12);
    }
}

// Real clips: a mirrored CMU AMC (and an HDM05 one) and mirrored BVHs are the
// reflection of the originals, within 1e-6 of the size on the symmetrized
// skeleton and within asymmetry_bound on the skeleton as captured; mirroring
// twice gives the clip back.
void check_real_clip(const Motion& motion, const std::string& what) {
    SCOPED_TRACE(what);
    const Skeleton& s = motion.skeleton;
    MirrorMap map = map_of(s);
    ReflectionError e = reflection_error(s, motion.clip, map);
    EXPECT_LE(e.position, map.asymmetry_bound * map.size * (1 + 1e-9));
    EXPECT_LE(e.rotation, 1e-12);
    std::printf("  %-30s %zu frames: as captured %.3g of the size (rest %.3g, bound %.3g)", what.c_str(),
                motion.clip.frames, e.position / map.size, map.asymmetry, map.asymmetry_bound);

    Skeleton even = symmetrized(s, map);
    MirrorMap even_map = map_of(even);
    EXPECT_EQ(even_map.offset, 0);
    e = reflection_error(even, motion.clip, even_map);
    EXPECT_LE(e.position, 1e-6 * even_map.size);
    EXPECT_LE(e.rotation, 1e-12);
    std::printf(", symmetrized %.3g\n", e.position / even_map.size);

    Clip twice = mirrored(s, mirrored(s, motion.clip, map), map);
    for (std::size_t f = 0; f < motion.clip.frames; ++f)
        for (std::size_t j = 0, at = 0; j < s.joints.size(); ++j)
            for (std::size_t c = 0; c < s.joints[j].channels.size(); ++c, ++at) {
                double v = motion.clip.at(f, at), shift = map.channels[j][c].shift;
                if (shift == 0)
                    ASSERT_EQ(twice.at(f, at), v) << f << " " << s.joints[j].name;
                else
                    ASSERT_NEAR(twice.at(f, at), v, 4 * 2.3e-16 * (std::abs(v) + std::abs(shift)));
            }
    Clip even_twice = mirrored(even, mirrored(even, motion.clip, even_map), even_map);
    EXPECT_EQ(even_twice.values, motion.clip.values);  // no shift: the plane is x = 0
}

TEST(MirrorCorpus, AmcClips) {
    HAL_REQUIRE_CORPUS();
    for (const char* trial : {"16_01", "02_01"}) {
        std::optional<Motion> m = corpus::load_cmu_trial(trial);
        ASSERT_TRUE(m) << trial;
        check_real_clip(*m, std::string(trial) + ".amc");
    }
    fs::path hdm = test::corpus_dir() / "hdm05" / "bd";
    std::optional<Motion> m =
        corpus::load_acclaim(hdm / "HDM_bd.asf", hdm / "HDM_bd_kickLFront1Reps_001_120.amc");
    ASSERT_TRUE(m);
    check_real_clip(*m, "HDM_bd_kickLFront1Reps_001_120");
}

TEST(MirrorCorpus, BvhClips) {
    HAL_REQUIRE_CORPUS();
    for (const char* file : {"cmu-bvh/daz-friendly/08/08_01.bvh", "cmu-bvh/amc2bvh-raw/16/16_01.bvh"}) {
        std::optional<Motion> m = corpus_bvh(test::corpus_dir() / file);
        ASSERT_TRUE(m) << file;
        check_real_clip(*m, fs::path(file).filename().string());
    }
}

}  // namespace
}  // namespace hal::runtime
