// Every clip of the motion-capture corpus through the codec: analyze, write
// the script, parse and check it, encode, decode, write again: the same
// bytes (issue 7's acceptance). Prints the sizes docs/codec.md reports; the
// same with holds (notation 2, as `hal analyze` writes by default).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "analyzer/analyze.hpp"
#include "codec/decode.hpp"
#include "codec/encode.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "tests/unit/codec_support.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::codec {
namespace {

namespace fs = std::filesystem;

struct Clip {
    fs::path path, skeleton;  // skeleton: the BVH itself, or the ASF beside the AMC
};

std::vector<Clip> clips() {
    std::vector<Clip> out;
    for (const auto& entry : fs::recursive_directory_iterator(test::corpus_dir())) {
        const fs::path& p = entry.path();
        if (p.extension() == ".bvh") out.push_back({p, p});
        if (p.extension() == ".amc")
            for (const auto& sibling : fs::directory_iterator(p.parent_path()))
                if (sibling.path().extension() == ".asf") out.push_back({p, sibling.path()});
    }
    std::sort(out.begin(), out.end(), [](const Clip& a, const Clip& b) { return a.path < b.path; });
    return out;
}

std::optional<runtime::Motion> load(const Clip& clip) {
    Diagnostics d;
    if (clip.path.extension() == ".bvh") return runtime::read_bvh(SourceFile(clip.path.string(), test::read_text(clip.path)), d);
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(SourceFile(clip.skeleton.string(), test::read_text(clip.skeleton)), d);
    if (!skeleton) return std::nullopt;
    std::optional<runtime::Clip> c = runtime::read_amc(SourceFile(clip.path.string(), test::read_text(clip.path)), *skeleton, d);
    if (!c) return std::nullopt;
    return runtime::Motion{*skeleton, *c};
}

TEST(CodecCorpus, EveryClipRoundTripsByteForByte) {
    HAL_REQUIRE_CORPUS();
    std::vector<Clip> all = clips();
    ASSERT_EQ(all.size(), 131u);  // 42 BVH + 89 AMC (MANIFEST.tsv)
    std::uintmax_t text_bytes = 0, coded_bytes = 0, capture_bytes = 0;
    double dof_seconds = 0;
    // lossy sizes for docs/codec.md: rotation step (degrees), translation step (length units)
    const std::vector<std::pair<double, double>> lossy = {{0.1, 0.01}, {0.5, 0.05}, {1, 0.1}, {2, 0.2}};
    std::vector<std::uintmax_t> lossy_bytes(lossy.size(), 0);
    for (const Clip& clip : all) {
        SCOPED_TRACE(clip.path.string());
        std::optional<runtime::Motion> motion = load(clip);
        ASSERT_TRUE(motion);
        analyzer::Analysis a = analyzer::analyze(*motion, {}, {}, {"clip", clip.path.filename().string(),
                                                                   clip.skeleton.filename().string()});
        std::string text = write_script(a.script);
        std::optional<checked::Script> checked = test::checked_text(text);
        ASSERT_TRUE(checked);
        EncodeResult e = encode(*checked);
        ASSERT_TRUE(e.bytes) << e.error;
        DecodeResult d = decode(*e.bytes);
        ASSERT_TRUE(d.script) << "byte " << d.error.offset << ": " << d.error.message;
        ASSERT_EQ(write_script(*d.script), text);
        text_bytes += text.size();
        coded_bytes += e.bytes->size();
        capture_bytes += fs::file_size(clip.path);
        dof_seconds += static_cast<double>(a.counts.dofs) * static_cast<double>(motion->clip.frames - 1) / checked->rate;
        for (std::size_t i = 0; i < lossy.size(); ++i) {
            EncodeOptions o;
            o.steps.rotation = lossy[i].first;
            o.steps.translation = lossy[i].second;
            EncodeResult l = encode(*checked, o);
            ASSERT_TRUE(l.bytes) << l.error;
            DecodeResult back = decode(*l.bytes);
            ASSERT_TRUE(back.script) << back.error.message;
            ASSERT_EQ(test::checker_report(*back.script), "");
            lossy_bytes[i] += l.bytes->size();
        }
        // the text spends at least 2 bytes per number (digit and blank) and more on names; the
        // codec under 2 bytes per number at 3 decimals: less than half the text
        EXPECT_LT(e.bytes->size(), text.size() / 2);
    }
    std::printf("codec corpus: %zu clips, text %ju bytes, encoded %ju bytes (%.2f%% of the text, %.3f%% of the "
                "%ju capture bytes), %.1f bits per DOF-second\n",
                all.size(), text_bytes, coded_bytes, 100.0 * static_cast<double>(coded_bytes) / static_cast<double>(text_bytes),
                100.0 * static_cast<double>(coded_bytes) / static_cast<double>(capture_bytes), capture_bytes,
                8.0 * static_cast<double>(coded_bytes) / dof_seconds);
    for (std::size_t i = 0; i < lossy.size(); ++i)
        std::printf("codec corpus: --value-step %g --translation-step %g: %ju bytes (%.3f%% of the capture bytes), "
                    "%.1f bits per DOF-second\n",
                    lossy[i].first, lossy[i].second, lossy_bytes[i],
                    100.0 * static_cast<double>(lossy_bytes[i]) / static_cast<double>(capture_bytes),
                    8.0 * static_cast<double>(lossy_bytes[i]) / dof_seconds);
}

// Notation 2 on the corpus: each clip analysed with holds (hal analyze's
// default hold speed) round trips byte for byte, lossless and lossy; and a
// notation-1 script relabelled 'hal 2' costs the notation byte and two
// decisions (no holds; no stated duration for its one action) more: one or
// two bytes.
TEST(CodecCorpus, HoldsRoundTripByteForByte) {
    HAL_REQUIRE_CORPUS();
    std::vector<Clip> all = clips();
    ASSERT_EQ(all.size(), 131u);
    std::uintmax_t text_bytes = 0, coded_bytes = 0, lossy_bytes = 0, one_bytes = 0, two_bytes = 0;
    std::size_t holds = 0, atoms = 0, with_holds = 0, two_more = 0;
    for (const Clip& clip : all) {
        SCOPED_TRACE(clip.path.string());
        std::optional<runtime::Motion> motion = load(clip);
        ASSERT_TRUE(motion);
        analyzer::ScriptOrigin origin{"clip", clip.path.filename().string(), clip.skeleton.filename().string()};
        analyzer::AnalyzeOptions options;
        options.holds.speed = analyzer::default_hold_speed;
        analyzer::Analysis a = analyzer::analyze(*motion, {}, options, origin);
        std::string text = write_script(a.script);
        std::optional<checked::Script> checked = test::checked_text(text);
        ASSERT_TRUE(checked);
        EncodeResult e = encode(*checked);
        ASSERT_TRUE(e.bytes) << e.error;
        DecodeResult d = decode(*e.bytes);
        ASSERT_TRUE(d.script) << "byte " << d.error.offset << ": " << d.error.message;
        ASSERT_EQ(write_script(*d.script), text);
        EncodeOptions o;
        o.steps = {1.0, 0.1, std::nullopt};
        EncodeResult l = encode(*checked, o);
        ASSERT_TRUE(l.bytes) << l.error;
        DecodeResult back = decode(*l.bytes);
        ASSERT_TRUE(back.script) << back.error.message;
        ASSERT_EQ(test::checker_report(*back.script), "");
        text_bytes += text.size();
        coded_bytes += e.bytes->size();
        lossy_bytes += l.bytes->size();
        holds += a.counts.holds;
        atoms += a.counts.atoms;
        with_holds += a.counts.holds > 0;
        EXPECT_EQ(checked->version, a.counts.holds > 0 ? 2 : 1);

        // the notation-1 analysis (no holds), and the same script as notation 2
        analyzer::Analysis plain = analyzer::analyze(*motion, {}, {}, origin);
        ASSERT_EQ(plain.script.version, 1);
        EncodeResult one = encode(plain.script);
        plain.script.version = 2;
        EncodeResult two = encode(plain.script);
        ASSERT_TRUE(one.bytes && two.bytes);
        std::size_t more = two.bytes->size() - one.bytes->size();
        EXPECT_TRUE(more == 1 || more == 2) << more;
        one_bytes += one.bytes->size();
        two_bytes += two.bytes->size();
        two_more += more == 2;
    }
    EXPECT_GT(with_holds, 0u);
    std::printf("codec corpus, holds: %zu clips (%zu with holds, %zu of %zu atoms holds), text %ju bytes, encoded %ju "
                "bytes (%.2f%% of the text), --value-step 1 --translation-step 0.1: %ju bytes\n",
                all.size(), with_holds, holds, atoms, text_bytes, coded_bytes,
                100.0 * static_cast<double>(coded_bytes) / static_cast<double>(text_bytes), lossy_bytes);
    std::printf("codec corpus, no holds: notation 1 %ju bytes, the same scripts as notation 2 %ju bytes (%zu clips 2 "
                "bytes more, the others 1)\n", one_bytes, two_bytes, two_more);
}

}  // namespace
}  // namespace hal::codec
