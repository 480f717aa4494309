// Conversion keeps the motion: forward kinematics of the converted file
// equals that of the input, on the corpus's cross-format pair (CMU 16_01 as
// ASF/AMC and as a raw amc2bvh conversion) and on every corpus clip.
#include <gtest/gtest.h>

#include <filesystem>

#include "corpus.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"
#include "test_support.hpp"

namespace hal::runtime {
namespace {

namespace fs = std::filesystem;

SourceFile source(const fs::path& path) { return SourceFile(path.filename().string(), test::read_text(path)); }

Motion read_acclaim(const fs::path& asf_path, const fs::path& amc_path) {
    Diagnostics d;
    SourceFile asf = source(asf_path);
    std::optional<Skeleton> skeleton = read_asf(asf, d);
    EXPECT_TRUE(skeleton) << asf_path;
    SourceFile amc = source(amc_path);
    std::optional<Clip> clip = read_amc(amc, *skeleton, d);
    EXPECT_TRUE(clip) << amc_path;
    EXPECT_EQ(d.size(), 0u);
    return {*skeleton, *clip};
}

Motion read_bvh_text(const std::string& name, std::string text, const BvhReadOptions& options = {}) {
    SourceFile file(name, std::move(text));
    Diagnostics d;
    std::optional<Motion> m = read_bvh(file, d, options);
    EXPECT_TRUE(m) << name << ": " << (d.size() ? d.items()[0].message : "");
    return *m;
}

// Writes `m` as BVH (through the writer's profile) and reads it back.
Motion through_bvh(const Motion& m) {
    std::string problem;
    std::optional<Motion> profile = to_bvh_profile(m, problem);
    EXPECT_TRUE(profile) << problem;
    if (!profile) return m;
    return read_bvh_text("converted.bvh", write_bvh(*profile));
}

// Largest distance between the same joints (matched by name) of two motions
// over all frames, and between their end sites when `end_sites`.
double max_distance(const Motion& a, const Motion& b, const std::vector<std::string>& joints) {
    std::vector<Pose> pa = poses(a), pb = poses(b);
    EXPECT_EQ(pa.size(), pb.size());
    double worst = 0;
    for (const std::string& name : joints) {
        int ja = a.skeleton.find(name), jb = b.skeleton.find(name);
        EXPECT_GE(ja, 0) << name;
        EXPECT_GE(jb, 0) << name;
        if (ja < 0 || jb < 0) continue;
        for (std::size_t f = 0; f < std::min(pa.size(), pb.size()); ++f)
            worst = std::max(worst, (pa[f].joints[ja] - pb[f].joints[jb]).norm());
    }
    return worst;
}

std::vector<std::string> joint_names(const Skeleton& s) {
    std::vector<std::string> names;
    for (const Joint& j : s.joints) names.push_back(j.name);
    return names;
}

bool descends_from(const Skeleton& s, int j, int ancestor) {
    for (j = s.joints[j].parent; j >= 0; j = s.joints[j].parent)
        if (j == ancestor) return true;
    return false;
}

TEST(Conversion, AmcToBvhKeepsEveryJointOfCmu16_01) {
    HAL_REQUIRE_CORPUS();
    fs::path dir = test::corpus_dir();
    Motion amc = read_acclaim(dir / "cmu-amc/16/16.asf", dir / "cmu-amc/16/16_01.amc");
    Motion bvh = through_bvh(amc);
    double height = skeleton_height(amc.skeleton);
    ASSERT_GT(height, 0);
    EXPECT_LT(max_distance(amc, bvh, joint_names(amc.skeleton)), 1e-4 * height);
    // end sites (the leaf bones' tips) too
    std::vector<Pose> pa = poses(amc), pb = poses(bvh);
    for (std::size_t f = 0; f < pa.size(); ++f)
        for (std::size_t e = 0; e < pa[f].end_sites.size(); ++e)
            ASSERT_LT((pa[f].end_sites[e] - pb[f].end_sites[e]).norm(), 1e-4 * height) << f << " " << e;
}

// The independent conversion agrees outside the thorax subtree; inside it,
// its known defect shows: the thorax's children sit on the thorax instead of
// the thorax's length (2.17484 units in 16.asf) further on.
TEST(Conversion, AgreesWithAmc2bvhOutsideItsThoraxDefect) {
    HAL_REQUIRE_CORPUS();
    fs::path dir = test::corpus_dir();
    Motion amc = read_acclaim(dir / "cmu-amc/16/16.asf", dir / "cmu-amc/16/16_01.amc");
    Motion ours = through_bvh(amc);
    Motion theirs = read_bvh_text("16_01.bvh", test::read_text(dir / "cmu-bvh/amc2bvh-raw/16/16_01.bvh"), {120.0});
    EXPECT_EQ(theirs.clip.frames, amc.clip.frames);
    theirs.skeleton.joints[0].name = "root";  // amc2bvh calls the root "hip"

    // its Frame Time is wrong (0.033333 s: 30 fps for a 120 fps capture); an
    // honest reader reports what the file says
    Motion as_written = read_bvh_text("16_01.bvh", test::read_text(dir / "cmu-bvh/amc2bvh-raw/16/16_01.bvh"));
    EXPECT_DOUBLE_EQ(as_written.clip.frame_time, 0.033333);

    const Skeleton& s = amc.skeleton;
    int thorax = s.find("thorax");
    ASSERT_GE(thorax, 0);
    std::vector<std::string> outside, inside;
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        (descends_from(s, static_cast<int>(j), thorax) ? inside : outside).push_back(s.joints[j].name);
    ASSERT_FALSE(inside.empty());
    double height = skeleton_height(s);
    EXPECT_LT(max_distance(ours, theirs, outside), 1e-4 * height);

    // the defect: in their file the thorax's children sit on the thorax
    std::vector<Pose> pt = poses(theirs), po = poses(ours);
    int their_thorax = theirs.skeleton.find("thorax");
    double thorax_length = s.joints[thorax].asf->length;
    EXPECT_NEAR(thorax_length, 2.17484, 1e-9);
    for (const char* child : {"lowerneck", "lclavicle", "rclavicle"}) {
        int jt = theirs.skeleton.find(child), jo = ours.skeleton.find(child);
        ASSERT_GE(jt, 0);
        ASSERT_GE(jo, 0);
        for (std::size_t f = 0; f < pt.size(); ++f) {
            EXPECT_LT((pt[f].joints[jt] - pt[f].joints[their_thorax]).norm(), 1e-9) << child << " " << f;
            EXPECT_NEAR((po[f].joints[jo] - po[f].joints[ours.skeleton.find("thorax")]).norm(), thorax_length, 1e-4 * height)
                << child << " " << f;
        }
    }
}

// Every corpus clip survives BVH conversion with its forward kinematics.
TEST(Conversion, EveryCorpusClipKeepsItsMotionThroughBvh) {
    HAL_REQUIRE_CORPUS();
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(test::corpus_dir())) {
        fs::path p = entry.path();
        Motion input;
        if (p.extension() == ".bvh") {
            input = read_bvh_text(p.filename().string(), test::read_text(p));
        } else if (p.extension() == ".amc") {
            fs::path asf;
            for (const auto& e : fs::directory_iterator(p.parent_path()))
                if (e.path().extension() == ".asf") asf = e.path();
            input = read_acclaim(asf, p);
        } else {
            continue;
        }
        ++files;
        Motion output = through_bvh(input);
        double height = skeleton_height(input.skeleton);
        // every joint of the output is where the input's joint of that name is
        // (the corpus's names are plain already; a placeholder root may be dropped)
        EXPECT_GE(output.skeleton.joints.size() + 1, input.skeleton.joints.size()) << p;
        EXPECT_LT(max_distance(input, output, joint_names(output.skeleton)), 1e-4 * height) << p;
    }
    EXPECT_GT(files, 100);
}

// read → write → read is exact to the printed precision (6 decimals) for
// every corpus BVH: the motion in the writer's profile (the file itself when
// it is in the profile already) comes back with the same structure and values.
TEST(Conversion, EveryCorpusBvhComesBackFromTheWriter) {
    HAL_REQUIRE_CORPUS();
    const double printed = 0.5e-6 * (1 + 1e-9);  // half the last printed digit, and rounding
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(test::corpus_dir())) {
        if (entry.path().extension() != ".bvh") continue;
        ++files;
        Motion read = read_bvh_text(entry.path().filename().string(), test::read_text(entry.path()));
        std::string problem;
        std::optional<Motion> profile = to_bvh_profile(read, problem);
        ASSERT_TRUE(profile) << entry.path() << ": " << problem;
        Motion back = read_bvh_text("written.bvh", write_bvh(*profile));
        ASSERT_EQ(back.skeleton.joints.size(), profile->skeleton.joints.size()) << entry.path();
        for (std::size_t j = 0; j < back.skeleton.joints.size(); ++j) {
            const Joint& a = profile->skeleton.joints[j];
            const Joint& b = back.skeleton.joints[j];
            EXPECT_EQ(a.name, b.name);
            EXPECT_EQ(a.parent, b.parent);
            EXPECT_EQ(a.channels, b.channels);
            EXPECT_LE((a.offset - b.offset).cwiseAbs().maxCoeff(), printed) << entry.path() << " " << a.name;
        }
        ASSERT_EQ(back.clip.values.size(), profile->clip.values.size());
        double worst = 0;
        for (std::size_t i = 0; i < back.clip.values.size(); ++i)
            worst = std::max(worst, std::abs(back.clip.values[i] - profile->clip.values[i]));
        EXPECT_LE(worst, printed) << entry.path();
        EXPECT_NEAR(back.clip.frame_time, profile->clip.frame_time, 1e-9 * profile->clip.frame_time);
    }
    EXPECT_EQ(files, 42);
}

}  // namespace
}  // namespace hal::runtime
