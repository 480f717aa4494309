// The swing rules under the fidelity bound (analyzer/segments.hpp,
// "Fidelity"): synthetic curves with known answers, then the bound checked
// on every corpus clip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/paper_synthesis.hpp"
#include "corpus/corpus.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::analyzer {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;
constexpr double rate = 120;

std::string word_of(const std::vector<Segment>& segments) {
    std::string w;
    for (const Segment& s : segments) w += to_char(s.kineteme);
    return w;
}

// The analyzer's rules at 120 fps: 50 ms, the two swing rules, and the bound.
SegmentOptions bounded(double mean = default_fidelity.mean, double max = default_fidelity.max) {
    SegmentOptions o;
    o.max_mean_error = mean;
    o.max_error = max;
    return o;
}

SegmentOptions unbounded() { return SegmentOptions{}; }

SegmentOptions paper_rules() {
    SegmentOptions o;
    o.min_swing = o.min_speed_swing = 0;
    return o;
}

std::vector<double> sampled(double seconds, auto f) {
    std::vector<double> x;
    for (std::size_t k = 0; k <= static_cast<std::size_t>(seconds * rate); ++k) x.push_back(f(static_cast<double>(k) / rate));
    return x;
}

// A 0.5 Hz sine of 30° with a 0.3° wobble at 3 Hz: the wobble adds speed
// bumps (acceleration runs of 1/6 s, longer than the 50 ms rule) that the
// paper's rules keep; the bounded swing rules drop them, and the word is the
// sine's.
TEST(Fidelity, SineWithSmallWobbleKeepsTheSinesWord) {
    std::vector<double> sine = sampled(4, [](double t) { return 30 * std::sin(2 * pi * 0.5 * t); });
    std::vector<double> wobbly =
        sampled(4, [](double t) { return 30 * std::sin(2 * pi * 0.5 * t) + 0.3 * std::sin(2 * pi * 3 * t); });
    const std::string sine_word = word_of(segment(sine, rate, paper_rules()));
    EXPECT_EQ(sine_word, "GRYBGRYB");  // two periods from 0: G to the peak, R, Y, B back to the start
    EXPECT_GT(word_of(segment(wobbly, rate, paper_rules())).size(), sine_word.size());  // the wobble is seen
    EXPECT_EQ(word_of(segment(wobbly, rate, bounded())), sine_word);
}

// A heading that turns steadily through 720° in 10 s, with a 30° turn back
// lasting 0.3 s in the middle: 4% of the range, a swing artifact by the 5%
// rule. Without the bound it goes; with it, never (its removal costs far
// more than the 2° allowed at any frame), whatever the mean bound.
TEST(Fidelity, ThirtyDegreeTurnIsNeverRemoved) {
    auto smoothstep = [](double u) { return u <= 0 ? 0.0 : u >= 1 ? 1.0 : u * u * (3 - 2 * u); };
    std::vector<double> heading = sampled(10, [&](double t) { return 72 * t - 30 * smoothstep((t - 5) / 0.3); });
    EXPECT_EQ(word_of(segment(heading, rate, paper_rules())).find('R') != std::string::npos, true);
    EXPECT_EQ(word_of(segment(heading, rate, unbounded())).find('R'), std::string::npos);
    for (double mean : {0.25, 1.0, 100.0})
        EXPECT_NE(word_of(segment(heading, rate, bounded(mean, 2))).find('R'), std::string::npos) << "mean bound " << mean;
}

// The bound off (infinite) is the words preset, run for run.
TEST(Fidelity, InfiniteBoundIsTheWordsPreset) {
    std::vector<double> wobbly =
        sampled(4, [](double t) { return 30 * std::sin(2 * pi * 0.5 * t) + 0.3 * std::sin(2 * pi * 3 * t); });
    SegmentOptions words = unbounded();
    EXPECT_EQ(word_of(segment(wobbly, rate, words)), word_of(segment(wobbly, rate, bounded(INFINITY, INFINITY))));
    AnalyzeOptions w = words_analysis(), d = AnalyzeOptions{};
    EXPECT_EQ(w.fidelity.mean, d.fidelity.mean);
    EXPECT_EQ(w.holds.speed, 0);
    AnalyzeOptions def = default_analysis();
    EXPECT_EQ(def.fidelity.mean, default_fidelity.mean);
    EXPECT_EQ(def.holds.speed, default_hold_speed);
}

// Every corpus clip, every DOF: the default analysis's script, compiled by
// the paper's synthesis, lies from the filtered curve it was made from by at
// most the mean bound more than the paper's own segmentation does (the bound
// is checked stretch by stretch against max(bound, the stretch's error with
// the duration rule alone), so over a DOF the mean grows by at most the
// bound), plus the rounding of the values written (decimals) and what holds
// add (they are a measured rest: below the hold speed for every interval).
std::vector<double> curve_of(const checked::Track& track, std::size_t frames) {
    compiler::TrackCurve c = compiler::paper_curve(track, rate);
    std::vector<double> x(frames);
    for (std::size_t k = 0; k < frames; ++k) x[k] = c.value(static_cast<double>(k) / rate);
    return x;
}

TEST(Fidelity, BoundHoldsOnEveryCorpusClip) {
    HAL_REQUIRE_CORPUS();
    std::vector<fs::path> clips;
    for (const auto& entry : fs::recursive_directory_iterator(test::corpus_dir()))
        if (entry.path().extension() == ".bvh" || entry.path().extension() == ".amc") clips.push_back(entry.path());
    std::sort(clips.begin(), clips.end());
    ASSERT_EQ(clips.size(), 131u);
    AnalyzeOptions with_bound = default_analysis(), paper = paper_segmentation();
    with_bound.holds.speed = 0;  // the bound alone: no holds, the paper's one cutoff, no glitch repair
    with_bound.cutoff.per_dof = false;
    with_bound.glitches = {};
    std::size_t dofs = 0, checked_dofs = 0;
    double worst_excess = -INFINITY;
    for (const fs::path& path : clips) {
        SCOPED_TRACE(path.string());
        std::optional<runtime::Motion> motion;
        if (path.extension() == ".bvh") {
            Diagnostics d;
            motion = runtime::read_bvh(SourceFile(path.string(), test::read_text(path)), d);
        } else {
            fs::path asf;
            for (const auto& sibling : fs::directory_iterator(path.parent_path()))
                if (sibling.path().extension() == ".asf") asf = sibling.path();
            motion = corpus::load_acclaim(asf, path);
        }
        ASSERT_TRUE(motion);
        if (motion->clip.rate() != rate) continue;  // the Bandai clips (30 fps): the same rules, checked at 120 fps only
        const std::size_t frames = motion->clip.frames;
        const double height = runtime::skeleton_height(motion->skeleton);
        std::vector<Curve> curves = curves_of(*motion, all_dofs(motion->skeleton));
        const checked::Action bounded_action = analyze(*motion, {}, with_bound, {}).script.actions.at(0);
        const checked::Action paper_action = analyze(*motion, {}, paper, {}).script.actions.at(0);
        ASSERT_EQ(bounded_action.tracks.size(), curves.size());
        for (std::size_t i = 0; i < curves.size(); ++i) {
            ++dofs;
            const checked::Track &b = bounded_action.tracks[i], &p = paper_action.tracks[i];
            if (b.form != checked::TrackForm::quantitative || p.form != checked::TrackForm::quantitative) continue;
            std::vector<double> filtered = lowpass(curves[i].values, rate, with_bound.lowpass);
            std::vector<double> xb = curve_of(b, frames), xp = curve_of(p, frames);
            double eb = 0, ep = 0;
            for (std::size_t k = 0; k < frames; ++k) {
                eb += std::abs(xb[k] - filtered[k]);
                ep += std::abs(xp[k] - filtered[k]);
            }
            eb /= static_cast<double>(frames);
            ep /= static_cast<double>(frames);
            const bool rotation = curves[i].dof.kind == checked::ChannelKind::rotation;
            const double degree = rotation ? 1 : pi / 180 * height / 2;
            const double rounding = value_step(with_bound.track.decimals);  // both scripts' values rounded
            EXPECT_LE(eb, ep + default_fidelity.mean * degree + rounding) << curves[i].dof.name();
            worst_excess = std::max(worst_excess, (eb - ep) / degree);
            ++checked_dofs;
        }
    }
    std::printf("%zu DOFs, %zu quantitative in both: the bounded mean error exceeds the paper rules' by at most %.3f deg\n",
                dofs, checked_dofs, worst_excess);
}

}  // namespace
}  // namespace hal::analyzer
