// The view-invariance and compactness measures on a real walk (CMU 16_15,
// subject 16's ASF): the six lower-limb joints, external (curvature of the
// projected joint point) and internal (projected joint angle)
// representations, two- and four-state systems, on rings of 8 and 16
// cameras with the defaults of measures/*.hpp. Prints the tables
// docs/measures.md quotes; asserts the bounds that follow from the
// definitions, and the paper's one firm claim on them (its Fig. 5: "the
// internal representation is clearly better in all the joints concerning
// compactness"). Its view-invariance comparison is mixed (external better
// for some joints, about the same for others): only printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "measures/view_invariance.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/forward_kinematics.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::measures {
namespace {

struct Row {
    std::string joint, representation;
    double invariance2 = 0, compactness2 = 0, invariance4 = 0, compactness4 = 0, degenerate = 0;
};

// The measures of one representation of one joint on `ring`.
Row measure(const std::string& joint, const std::string& representation, const std::vector<ViewFunction>& views,
            double rate) {
    std::size_t degenerate = 0, frames = views.at(0).values.size();
    for (const ViewFunction& v : views)
        for (bool b : v.degenerate) degenerate += b;
    Row row{joint, representation};
    row.degenerate = static_cast<double>(degenerate) / static_cast<double>(views.size() * frames);
    std::vector<ViewSegmentation> segmented = segment_views(views, rate);
    for (StateSystem system : {StateSystem::two, StateSystem::four}) {
        Cvi c = cvi(segmented, system);
        const double k = static_cast<double>(system);
        EXPECT_EQ(c.views, views.size());
        EXPECT_EQ(c.frames, frames);
        for (std::size_t f = 0; f < c.frames; ++f) {
            if (c.counted[f] == 0) continue;
            // pigeonhole: the most frequent of k states holds at least 1/k of the views
            EXPECT_GE(c.invariance[f], 1 / k) << joint << " frame " << f;
            EXPECT_LE(c.invariance[f], 1) << joint << " frame " << f;
        }
        EXPECT_GE(c.mean_invariance, 1 / k) << joint;
        EXPECT_LE(c.mean_invariance, 1) << joint;
        // a walk moves every joint: every view has segments
        for (std::size_t v = 0; v < c.views; ++v) EXPECT_GE(c.compactness[v], 1u) << joint << " view " << v;
        (system == StateSystem::two ? row.invariance2 : row.invariance4) = c.mean_invariance;
        (system == StateSystem::two ? row.compactness2 : row.compactness4) = c.mean_compactness;
    }
    // two states merge four-state segments: never more segments
    EXPECT_LE(row.compactness2, row.compactness4) << joint;
    return row;
}

TEST(MeasuresCorpus, WalkLowerLimbsExternalAndInternal) {
    HAL_REQUIRE_CORPUS();
    std::filesystem::path dir = test::corpus_dir() / "cmu-amc" / "16";
    Diagnostics d;
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(SourceFile("asf", test::read_text(dir / "16.asf")), d);
    ASSERT_TRUE(skeleton);
    std::optional<runtime::Clip> clip = runtime::read_amc(SourceFile("amc", test::read_text(dir / "16_15.amc")), *skeleton, d);
    ASSERT_TRUE(clip);
    runtime::Motion motion{*skeleton, *clip};
    const double rate = motion.clip.rate();
    std::vector<runtime::Pose> poses = runtime::poses(motion);

    // the ring around the box of every joint's trajectory
    std::vector<Trajectory> all;
    for (std::size_t j = 0; j < motion.skeleton.joints.size(); ++j) all.push_back(joint_trajectory(poses, static_cast<int>(j)));

    for (std::size_t count : {8u, 16u}) {
        CameraRingOptions ring_options;
        ring_options.count = count;
        CameraRing ring = camera_ring(all, ring_options);
        std::printf("16_15: %zu frames at %g Hz; ring of %zu cameras, radius %.2f, target (%.2f, %.2f, %.2f)\n",
                    motion.clip.frames, rate, ring.cameras.size(), ring.radius, ring.target.x(), ring.target.y(),
                    ring.target.z());
        std::vector<Row> rows;
        for (const char* name : {"lfemur", "rfemur", "ltibia", "rtibia", "lfoot", "rfoot"}) {
            std::optional<LimbJoints> limb = limb_joints(motion.skeleton, name);
            ASSERT_TRUE(limb) << name;
            Limb points = limb_trajectories(motion.skeleton, poses, *limb);
            std::vector<ViewFunction> external, internal;
            for (const Camera& c : ring.cameras) {
                external.push_back(external_function(c, points.joint, rate));
                internal.push_back(internal_function(c, points));
            }
            Row e = measure(name, "external", external, rate), i = measure(name, "internal", internal, rate);
            // the paper's compactness claim, which holds here by a wide margin
            // (the curvature of a walking joint's image has far more extrema
            // than its angle)
            EXPECT_LT(i.compactness2, e.compactness2) << name;
            EXPECT_LT(i.compactness4, e.compactness4) << name;
            rows.push_back(e);
            rows.push_back(i);
        }
        // the hip angle between the trunk (hip to upperback) and the thigh,
        // for comparison with the skeleton's own parent axis (lhipjoint: the
        // pelvis, sideways)
        for (const char* name : {"lfemur", "rfemur"}) {
            std::optional<LimbJoints> limb = limb_joints(motion.skeleton, name);
            limb->proximal = motion.skeleton.find("upperback");
            ASSERT_GE(limb->proximal, 0);
            Limb points = limb_trajectories(motion.skeleton, poses, *limb);
            std::vector<ViewFunction> internal;
            for (const Camera& c : ring.cameras) internal.push_back(internal_function(c, points));
            rows.push_back(measure(name, "internal, trunk-thigh", internal, rate));
        }
        std::printf("| joint | representation | view-invariance 2-state | compactness 2-state | view-invariance 4-state | "
                    "compactness 4-state | degenerate frames |\n|---|---|---|---|---|---|---|\n");
        for (const Row& r : rows)
            std::printf("| %s | %s | %.3f | %.2f | %.3f | %.2f | %.1f%% |\n", r.joint.c_str(), r.representation.c_str(),
                        r.invariance2, r.compactness2, r.invariance4, r.compactness4, 100 * r.degenerate);
    }
}

}  // namespace
}  // namespace hal::measures
