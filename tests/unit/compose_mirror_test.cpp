// The notation's `mirror` by forward kinematics: an action and `play it
// mirror`, both expanded through the front end (compose::load_program, the
// skeleton facts hal uses: compose/skeleton_facts.hpp) and compiled with
// compiler::compile_action (both methods), give motions whose joint
// positions are each other's reflection on every frame, partners exchanged:
//
//   x'(partner(j), f) = M x(j, f),   M = I − 2 n nᵀ,
//
// the reflection across the plane through the origin parallel to the
// sagittal plane (n the map's normal), root translations included: mirror
// has no shift, so mirror ∘ mirror is exactly the identity (part.hpp).
//
// Why it holds. Each mirrored track is its original with the channel's sign
// (and B↔R, G↔Y where it is −1); both syntheses work on the normalized atom
// x = s + D q(u), in which a sign flip with the kinetemes swapped is the same
// problem, so each mirrored curve is the original's times the sign (to
// rounding), and runtime/mirror.hpp's rule per channel is exactly the
// reflection of every joint's pose on a symmetric skeleton. On a skeleton as
// captured, the rest pose is itself asymmetric, and the error is bounded by
// the map's asymmetry_bound (runtime/mirror.hpp). (runtime::mirrored adds
// 2·offset·n to a root's translation to reflect across the sagittal plane
// itself; without it every joint moves by that same vector, as does the
// reflection: M x = reflect(x) − 2·offset·n, so the bound is the same.)
//
// Bounds: 1e-6 × the skeleton's size on examples/skeletons/humanoid.bvh
// (symmetric) and on a symmetrized copy of the CMU skeleton (right offsets
// the reflection of the left ones, tests/unit/mirror_support.hpp), and
// asymmetry_bound × size on the CMU skeleton as captured. The actions: the
// examples walk, squat and wave by name (examples/NAME.hal's first action,
// whichever of them exist: squat.hal is being written), and the analyzer's
// script of CMU 16_15.amc (every DOF), imported from memory.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cstdio>
#include <filesystem>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "corpus/corpus.hpp"
#include "grammar/checker.hpp"
#include "grammar/script_writer.hpp"
#include "runtime/forward_kinematics.hpp"
#include "runtime/mirror.hpp"
#include "tests/unit/compose_support.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/mirror_support.hpp"

namespace hal {
namespace {

namespace fs = std::filesystem;

struct FkError {
    double position = 0;  // largest |x'(j') − M x(j)| over frames, joints and end sites
    std::size_t frames = 0;
};

FkError reflection_error(const runtime::Skeleton& s, const runtime::Clip& original, const runtime::Clip& mirrored,
                         const runtime::MirrorMap& map) {
    FkError e;
    EXPECT_EQ(original.frames, mirrored.frames);
    EXPECT_EQ(original.channels, s.channel_count());
    EXPECT_EQ(mirrored.channels, s.channel_count());
    if (original.frames != mirrored.frames) return e;
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - 2 * map.normal * map.normal.transpose();
    std::vector<int> end_site(s.joints.size(), -1);
    for (std::size_t j = 0, n = 0; j < s.joints.size(); ++j)
        if (s.joints[j].end_site) end_site[j] = static_cast<int>(n++);
    runtime::ForwardKinematics fk(s);
    runtime::Pose a, b;
    for (std::size_t f = 0; f < original.frames; ++f) {
        fk.pose(original.frame(f), a);
        fk.pose(mirrored.frame(f), b);
        for (std::size_t j = 0; j < s.joints.size(); ++j) {
            std::size_t k = static_cast<std::size_t>(map.partner[j]);
            e.position = std::max(e.position, (b.joints[k] - m * a.joints[j]).norm());
            if (end_site[j] >= 0 && end_site[k] >= 0)
                e.position = std::max(e.position, (b.end_sites[static_cast<std::size_t>(end_site[k])] -
                                                   m * a.end_sites[static_cast<std::size_t>(end_site[j])])
                                                      .norm());
        }
    }
    e.frames = original.frames;
    return e;
}

runtime::MirrorMap map_of(const runtime::Skeleton& s) {
    std::string error;
    std::optional<runtime::MirrorMap> map = runtime::mirror_map(s, {}, error);
    EXPECT_TRUE(map) << error;
    return map ? *map : runtime::MirrorMap{};
}

// A script at `path` that imports `import` and plays its action `action`,
// as it is and mirrored: both flat scripts.
struct Expanded {
    checked::Script original, mirrored;
};

std::optional<Expanded> expand_both(const std::string& path, const std::string& header, const std::string& import,
                                    const std::string& action, const runtime::Skeleton& skeleton,
                                    const compose::ReadText& read) {
    std::string text = header + fmt::format(
                                    "import \"{}\"\n\naction original_\n  play {}\nend\n\naction mirrored_\n"
                                    "  play {} mirror\nend\n",
                                    import, action, action);
    auto c = test::compose_text(path, text, &skeleton, read);
    EXPECT_TRUE(c->ok()) << c->report();
    std::optional<checked::Script> original = c->expand("original_");
    std::optional<checked::Script> mirrored = c->expand("mirrored_");
    EXPECT_TRUE(original && mirrored) << c->report();
    if (!original || !mirrored) return std::nullopt;
    return Expanded{std::move(*original), std::move(*mirrored)};
}

// Compiles both with `method` onto `skeleton`; returns the FK error, and
// whether the mirror changed the motion (a symmetric one, a squat, is its
// own mirror).
FkError compiled_error(const Expanded& e, const runtime::Skeleton& skeleton, compiler::Method method,
                       bool* changed = nullptr) {
    compiler::CompileOptions options;
    options.method = method;
    runtime::Motion a = compiler::compile_action(e.original, e.original.actions.front(), skeleton, options);
    runtime::Motion b = compiler::compile_action(e.mirrored, e.mirrored.actions.front(), skeleton, options);
    EXPECT_GE(a.clip.frames, 2u);
    if (changed) *changed = a.clip.values != b.clip.values;
    return reflection_error(skeleton, a.clip, b.clip, map_of(skeleton));
}

TEST(ComposeMirror, ExamplesByForwardKinematics) {
    runtime::Skeleton skeleton = test::humanoid_skeleton();
    runtime::MirrorMap map = map_of(skeleton);
    ASSERT_EQ(map.asymmetry_bound, 0);
    int found = 0, changed = 0;
    for (const char* name : {"walk", "squat", "wave"}) {
        fs::path path = fs::path(HAL_EXAMPLES_DIR) / (std::string(name) + ".hal");
        if (!fs::exists(path)) {
            std::printf("  examples/%s.hal: not there (yet): skipped\n", name);
            continue;
        }
        SCOPED_TRACE(path.string());
        ++found;
        SourceFile file(path.string(), test::read_text(path));
        Diagnostics d;
        std::optional<checked::Script> script = parse_and_check(file, d);
        ASSERT_TRUE(script);
        const std::string header = fmt::format("hal 2\nrate {}\nskeleton \"{}\"\n", script->rate, script->skeleton);
        std::optional<Expanded> e =
            expand_both((fs::path(HAL_EXAMPLES_DIR) / "__mirror_test.hal").string(), header, path.filename().string(),
                        script->actions.front().name, skeleton, test::reader());
        ASSERT_TRUE(e);
        for (compiler::Method method : {compiler::Method::smooth, compiler::Method::paper}) {
            bool differs = false;
            FkError error = compiled_error(*e, skeleton, method, &differs);
            changed += differs;
            std::printf("  %-10s %-6s %4zu frames: largest |x' - M x| %.3g of the size%s\n", name,
                        std::string(compiler::method_name(method)).c_str(), error.frames, error.position / map.size,
                        differs ? "" : " (symmetric: its own mirror)");
            EXPECT_LE(error.position, 1e-6 * map.size) << compiler::method_name(method);
        }
    }
    EXPECT_GE(found, 2);    // walk and wave at least
    EXPECT_GE(changed, 4);  // walk and wave, both methods: mirroring moved them
}

// CMU 16_15 (a walk), analysed with every DOF: the script is imported from
// memory, as its own module, and mirrored on the ASF skeleton as captured
// and symmetrized.
TEST(ComposeMirror, CmuAnalysisByForwardKinematics) {
    HAL_REQUIRE_CORPUS();
    std::optional<runtime::Motion> motion = corpus::load_cmu_trial("16_15");
    ASSERT_TRUE(motion);
    analyzer::Analysis analysis = analyzer::analyze(*motion, {}, {}, {"clip_16_15", "16_15.amc", "16.asf"});
    checked::Script clip = analysis.script;
    clip.skeleton = "16.asf";
    ASSERT_EQ(clip.actions.size(), 1u);
    const std::string action = clip.actions.front().name;
    const std::string folder = "/virtual/cmu/";
    compose::ReadText read = test::reader({{folder + "clip.hal", write_script(clip)}});
    const std::string header = fmt::format("hal 2\nrate {}\nskeleton \"16.asf\"\n", clip.rate);

    const runtime::Skeleton& captured = motion->skeleton;
    runtime::MirrorMap map = map_of(captured);
    runtime::Skeleton even = test::symmetrized(captured, map);
    runtime::MirrorMap even_map = map_of(even);
    ASSERT_LE(even_map.asymmetry_bound, 1e-12);
    std::printf("  16.asf: asymmetry %.3g, bound %.3g of the size %.4g; plane offset %.3g\n", map.asymmetry,
                map.asymmetry_bound, map.size, map.offset);
    struct Variant {
        const runtime::Skeleton* skeleton;
        const char* what;
        double bound, size;
    };
    for (const Variant& v :
         {Variant{&captured, "as captured", map.asymmetry_bound * map.size + 1e-9 * map.size, map.size},
          Variant{&even, "symmetrized", 1e-6 * even_map.size, even_map.size}}) {
        const runtime::Skeleton* skeleton = v.skeleton;
        const char* what = v.what;
        const double bound = v.bound;
        SCOPED_TRACE(what);
        std::optional<Expanded> e = expand_both(folder + "main.hal", header, "clip.hal", action, *skeleton, read);
        ASSERT_TRUE(e);
        EXPECT_EQ(e->original.actions.front().tracks.size(), clip.actions.front().tracks.size());
        for (compiler::Method method : {compiler::Method::smooth, compiler::Method::paper}) {
            bool differs = false;
            FkError error = compiled_error(*e, *skeleton, method, &differs);
            EXPECT_TRUE(differs);
            std::printf("  16_15 %-11s %-6s %4zu frames: largest |x' - M x| %.3g of the size (bound %.3g)\n", what,
                        std::string(compiler::method_name(method)).c_str(), error.frames, error.position / v.size,
                        bound / v.size);
            EXPECT_LE(error.position, bound) << compiler::method_name(method);
        }
    }
}

}  // namespace
}  // namespace hal
