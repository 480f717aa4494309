// Every clip of the motion-capture corpus (CMU AMC and BVH, HDM05, Bandai)
// analysed with the default options: the script passes the checker and the
// skeleton check, every quantitative track lasts the clip and its
// displacements add up to its end value exactly, and analysing twice gives
// the same bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "analyzer/analyze.hpp"
#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/script_writer.hpp"
#include "grammar/skeleton_check.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::analyzer {
namespace {

namespace fs = std::filesystem;

struct CorpusClip {
    fs::path path;
    fs::path skeleton;  // the BVH itself, or the ASF beside the AMC
};

std::vector<CorpusClip> corpus_clips() {
    std::vector<CorpusClip> clips;
    for (const auto& entry : fs::recursive_directory_iterator(test::corpus_dir())) {
        const fs::path& p = entry.path();
        if (p.extension() == ".bvh") clips.push_back({p, p});
        if (p.extension() == ".amc")
            for (const auto& sibling : fs::directory_iterator(p.parent_path()))
                if (sibling.path().extension() == ".asf") clips.push_back({p, sibling.path()});
    }
    std::sort(clips.begin(), clips.end(), [](const CorpusClip& a, const CorpusClip& b) { return a.path < b.path; });
    return clips;
}

std::optional<runtime::Motion> load(const CorpusClip& clip) {
    Diagnostics d;
    if (clip.path.extension() == ".bvh") return runtime::read_bvh(SourceFile(clip.path.string(), test::read_text(clip.path)), d);
    std::optional<runtime::Skeleton> skeleton =
        runtime::read_asf(SourceFile(clip.skeleton.string(), test::read_text(clip.skeleton)), d);
    if (!skeleton) return std::nullopt;
    std::optional<runtime::Clip> c = runtime::read_amc(SourceFile(clip.path.string(), test::read_text(clip.path)), *skeleton, d);
    if (!c) return std::nullopt;
    return runtime::Motion{*skeleton, *c};
}

SkeletonChannels channels_of(const runtime::Skeleton& s) {
    SkeletonChannels out;
    for (const runtime::Joint& j : s.joints) {
        std::vector<std::string>& names = out[j.name];
        for (runtime::ChannelType t : j.channels) names.emplace_back(s.channel_name(t));
    }
    return out;
}

TEST(AnalyzeCorpus, EveryClipGivesAScriptThatChecks) {
    HAL_REQUIRE_CORPUS();
    std::vector<CorpusClip> clips = corpus_clips();
    ASSERT_EQ(clips.size(), 131u);  // 42 BVH + 89 AMC (MANIFEST.tsv)
    std::size_t atoms = 0, dofs = 0;
    for (const CorpusClip& clip : clips) {
        SCOPED_TRACE(clip.path.string());
        std::optional<runtime::Motion> motion = load(clip);
        ASSERT_TRUE(motion);
        Analysis a = analyze(*motion, {}, {}, {"clip", clip.path.filename().string(), clip.skeleton.filename().string()});
        std::string text = write_script(a.script);
        EXPECT_EQ(text, write_script(analyze(*motion, {}, {}, {"clip", clip.path.filename().string(),
                                                                 clip.skeleton.filename().string()}).script));

        SourceFile file("analysed.hal", text);
        Diagnostics d;
        ast::Script ast = parse(file, d);
        std::optional<checked::Script> checked = check(ast, file, d);
        check_tracks_against(ast, file, channels_of(motion->skeleton), d);
        std::ostringstream report;
        for (const Diagnostic& x : d.sorted()) render_text(report, file, x);
        ASSERT_TRUE(checked && !d.has_errors()) << report.str();

        const checked::Action& action = checked->actions.at(0);
        EXPECT_EQ(action.tracks.size(), motion->skeleton.channel_count());
        for (const checked::Track& t : action.tracks) {
            if (t.form != checked::TrackForm::quantitative) continue;
            EXPECT_EQ(t.total_frames(), static_cast<double>(motion->clip.frames - 1)) << t.joint << "." << t.channel;
            atoms += t.atoms.size();
        }
        dofs += action.tracks.size();
    }
    std::printf("analysed %zu clips: %zu DOFs, %zu atoms\n", clips.size(), dofs, atoms);
}

}  // namespace
}  // namespace hal::analyzer
