// The fixpoint: analyze(compile(s)) gives back s — the same kineteme word on
// every quantitative track, every atom border within 1 frame, and constant
// tracks constant at their value — for every example script and for the
// analyzer's scripts (default options, every DOF) of the 20 CMU walks listed
// in ../shared/mocap/README.md, of the seven other stand-ins for the paper's
// actions there and of a Bandai walk, and for the paper's segmentation of the
// 20 walks (analyzer::paper_segmentation), with both synthesis methods
// (compiler/compile.hpp, default options), compiled at the script's rate.
//
// The analysis used (fixpoint_options). The analyzer's filter and its swing
// rules exist to remove capture noise; a compiled curve has none, so the
// language's test of reconstructivity reads the compiled curve as it is:
//   - low-pass cutoff at the sampling rate: above Nyquist, so every
//     component of the transform (the highest is just below rate / 2,
//     analyzer/lowpass.hpp) has gain 1 and the filter returns the curve to
//     rounding (a constant, exactly);
//   - min_swing = min_speed_swing = 0: no stroke or speed bump is too faint
//     (every atom of the script is meant, however small);
//   - artifacts: runs shorter than 1 frame — a script's atoms last whole
//     frames, so only a sign flicker inside one frame interval could go (and
//     such a run cannot be placed on a frame anyway);
//   - constant only when the range is 0 (tolerances 0): a compiled constant
//     track is exactly constant, and a quantitative one of small range
//     (under the default 0.5°) must come back quantitative;
//   - 6 decimals instead of 3: every segment must move at least 1.5 value
//     steps (analyzer/track_builder.hpp), and an analyzer script may hold a
//     displacement of 0.001 (one step at 3 decimals: borders at 0.0005 and
//     0.0020), which the analysis of its compiled curve would have to repair
//     away. Values are not compared, only words, borders and constants.
//
// Why borders move, and by at most 1 frame. Extrema (G|R, Y|B) come back on
// their frame: the compiled velocity is 0 there and changes sign. An
// inflection is found where the second difference c[k] = x[k+1] - 2x[k] +
// x[k-1] changes sign, and c at the border frame straddles two pieces: a
// velocity jump Δv there (the paper's per-atom fit at almost every inflection;
// the smooth fit where it gives up a C¹ coupling) makes c[b] ≈ Δv/rate: a
// jump with the sign of the acceleration before the border carries that sign
// one frame on (the border comes back 1 frame late), one against it ends it
// a frame early. With C¹, unequal jerks on the two sides (more than about
// 5:1) can do the same. Measured on the 20 walks when this was
// written: paper 11882 of 13848 inflections 1 frame off, smooth about a
// third (4565: 3338 where C¹ was given up, 1227 by jerk); no extremum moves.
// The test prints its counts.
//
// With the analyzer's default options instead, the fixpoint fails, by design
// of those options (measured when this was written, 20 walks): 416 (smooth)
// and 429 (paper) of 1121 words differ, mostly by lost atoms — the 60%
// speed-swing rule cancels acceleration runs whose speed change the synthesis
// made smaller than the filtered capture's (173 and 182 words with that rule
// alone) — and the 4 Hz filter moves borders by up to 40 frames (675 and 674
// of the equal words have a border more than 1 frame off) and, without the
// swing rules, adds ripple atoms to most tracks. Constants stay constant.
//
// Qualitative tracks have no durations:
// they are left out of the compiled action (compile_action's contract) and
// of the comparison.
//
// Composition (notation 2). The examples go through the composition stage
// (every action expanded, as hal compile does; a timeless pose compiles to
// one frame and is left out), and so do composed actions: repeats, layers
// with a mirrored and phased part, parts joined one after another with
// their speed, amplitude, phase and duration modified, and every example
// mirrored and slowed down. Their analysis must give back the expanded
// words, holds included (analysed with holds below 1e-6 deg/s, as
// tests/unit/holds_test.cpp's fixpoint with holds): joins are atom borders
// like any other (compose_joins_test.cpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "compiler/roundtrip.hpp"
#include "grammar/checker.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "corpus/corpus.hpp"
#include "tests/unit/compose_support.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::compiler {
namespace {

analyzer::AnalyzeOptions fixpoint_options(double rate, bool holds = false) {
    analyzer::AnalyzeOptions o;
    // holds (notation 2): below 1e-6 deg/s, as tests/unit/holds_test.cpp's
    // fixpoint with holds explains — a compiled hold is exactly constant
    if (holds) o.holds.speed = 1e-6;
    o.lowpass.cutoff_hz = rate;  // above Nyquist: every component passes
    o.segments.artifact = 1;
    o.segments.unit = analyzer::SegmentOptions::Unit::frames;
    o.segments.min_swing = 0;
    o.segments.min_speed_swing = 0;
    o.track.rotation_tolerance = 0;
    o.track.translation_tolerance = 0;
    o.track.decimals = 6;
    return o;
}

// The borders of a quantitative track, in frames from its start: the end of
// every atom but the last.
std::vector<double> borders(const checked::Track& t) {
    std::vector<double> b;
    double at = 0;
    for (std::size_t i = 0; i + 1 < t.atoms.size(); ++i) b.push_back(at += t.atoms[i].frames);
    return b;
}

std::string word(const checked::Track& t) {
    std::string w;
    for (Kineteme k : t.word) w += to_char(k);
    return w;
}

struct Tally {
    std::size_t quantitative = 0, words_equal = 0, borders_within = 0, constant = 0, constant_kept = 0;
    std::size_t holds = 0, poses = 0;  // H atoms compared; timeless poses left out
    // the borders of the tracks whose words are equal: how many, and how many
    // moved, by kind (an extremum is a G|R or Y|B border, the rest inflections)
    std::size_t extrema = 0, extrema_moved = 0, inflections = 0, inflections_moved = 0;
    double worst_border = 0;        // frames, over the tracks whose words are equal
    std::string worst_where;
    std::vector<std::string> differences;  // one line per track that is not given back
};

// Compiles the action (qualitative tracks left out), analyses the DOFs its
// tracks drive, and compares each track with its analysis.
void fixpoint(const checked::Script& script, const checked::Action& original, const runtime::Skeleton& skeleton,
              Method method, const analyzer::AnalyzeOptions& analysis, const std::string& context, Tally& tally) {
    checked::Action action{original.name, {}};
    action.frames = original.frames;
    for (const checked::Track& t : original.tracks) {
        if (t.form == checked::TrackForm::qualitative) continue;
        for (const checked::Atom& a : t.atoms) tally.holds += is_hold(a.kineteme);
        action.tracks.push_back(t);
    }
    std::vector<analyzer::Dof> every = analyzer::all_dofs(skeleton), dofs;
    for (const checked::Track& t : action.tracks) {
        std::string error;
        std::optional<std::size_t> column = column_of(skeleton, t, error);
        ASSERT_TRUE(column) << context << ": " << error;
        auto dof = std::find_if(every.begin(), every.end(), [&](const analyzer::Dof& d) { return d.column == *column; });
        ASSERT_NE(dof, every.end()) << context;
        dofs.push_back(*dof);
    }
    CompileOptions options;
    options.method = method;
    runtime::Motion compiled = compile_action(script, action, skeleton, options);
    ASSERT_GE(compiled.clip.frames, 2u) << context;
    analyzer::Analysis back = analyzer::analyze(compiled, dofs, analysis, {});
    const std::vector<checked::Track>& got = back.script.actions.at(0).tracks;
    ASSERT_EQ(got.size(), action.tracks.size()) << context;
    for (std::size_t i = 0; i < got.size(); ++i) {
        const checked::Track& want = action.tracks[i];
        const checked::Track& have = got[i];
        std::string where = context + " " + want.joint + "." + want.channel;
        if (want.form == checked::TrackForm::constant) {
            ++tally.constant;
            if (have.form == checked::TrackForm::constant && std::abs(have.initial - want.initial) <= 5e-7) ++tally.constant_kept;
            else tally.differences.push_back(where + ": constant " + std::to_string(want.initial) + " came back as " +
                                              (have.form == checked::TrackForm::constant ? "constant " + std::to_string(have.initial)
                                                                                         : "word " + word(have)));
            continue;
        }
        ++tally.quantitative;
        if (have.form != checked::TrackForm::quantitative || word(have) != word(want)) {
            tally.differences.push_back(where + ": word " + word(want) + " came back as " +
                                        (have.form == checked::TrackForm::constant ? "constant" : word(have)));
            continue;
        }
        ++tally.words_equal;
        std::vector<double> a = borders(want), b = borders(have);
        double worst = 0;
        std::size_t worst_at = 0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            bool extremum = velocity_sign(want.atoms[k].kineteme) != velocity_sign(want.atoms[k + 1].kineteme);
            ++(extremum ? tally.extrema : tally.inflections);
            if (a[k] != b[k]) ++(extremum ? tally.extrema_moved : tally.inflections_moved);
            if (std::abs(a[k] - b[k]) > worst) {
                worst = std::abs(a[k] - b[k]);
                worst_at = k;
            }
        }
        if (worst > tally.worst_border) {
            tally.worst_border = worst;
            tally.worst_where = where + " border " + std::to_string(worst_at + 1) + " (" + std::to_string(a[worst_at]) +
                                " -> " + std::to_string(b[worst_at]) + ")";
        }
        if (worst <= 1) ++tally.borders_within;
        else tally.differences.push_back(where + ": border " + std::to_string(worst_at + 1) + " at frame " +
                                         std::to_string(a[worst_at]) + " came back at " + std::to_string(b[worst_at]));
    }
}

void expect_fixpoint(const Tally& t, const std::string& what) {
    std::cout << what << ": " << t.quantitative << " quantitative tracks, " << t.words_equal << " words equal, "
              << t.borders_within << " with every border within 1 frame, worst border " << t.worst_border << " frames"
              << (t.worst_where.empty() ? "" : " (" + t.worst_where + ")") << "; borders moved: " << t.extrema_moved
              << " of " << t.extrema << " extrema, " << t.inflections_moved << " of " << t.inflections
              << " inflections; " << t.constant_kept << " of " << t.constant << " constant tracks constant"
              << (t.holds ? "; " + std::to_string(t.holds) + " holds among the atoms" : "")
              << (t.poses ? "; " + std::to_string(t.poses) + " timeless poses left out" : "") << "\n";
    std::string differences;
    for (const std::string& d : t.differences) differences += "  " + d + "\n";
    EXPECT_EQ(t.words_equal, t.quantitative) << what << "\n" << differences;
    EXPECT_EQ(t.borders_within, t.quantitative) << what << "\n" << differences;
    EXPECT_LE(t.worst_border, 1) << what;
    EXPECT_EQ(t.constant_kept, t.constant) << what << "\n" << differences;
    EXPECT_GT(t.quantitative, 0u) << what;
}

runtime::Skeleton humanoid() {
    std::filesystem::path path = std::filesystem::path(HAL_EXAMPLES_DIR) / "skeletons" / "humanoid.bvh";
    Diagnostics d;
    std::optional<runtime::Motion> m = runtime::read_bvh(SourceFile(path.string(), test::read_text(path)), d);
    EXPECT_TRUE(m) << path;
    return m ? m->skeleton : runtime::Skeleton{};
}

// A corpus clip: an AMC (with its ASF, at 120 fps) or a BVH, by its path in the corpus.
runtime::Motion load_clip(const std::string& path, const std::string& asf = "") {
    std::filesystem::path file = test::corpus_dir() / path;
    Diagnostics d;
    if (asf.empty()) {
        std::optional<runtime::Motion> m = runtime::read_bvh(SourceFile(path, test::read_text(file)), d);
        EXPECT_TRUE(m) << path;
        return m ? *m : runtime::Motion{};
    }
    auto skeleton = runtime::read_asf(SourceFile(asf, test::read_text(test::corpus_dir() / asf)), d);
    EXPECT_TRUE(skeleton) << asf;
    if (!skeleton) return {};
    auto clip = runtime::read_amc(SourceFile(path, test::read_text(file)), *skeleton, d);
    EXPECT_TRUE(clip) << path;
    if (!clip) return {};
    return {*skeleton, *clip};
}

runtime::Motion load_walk(const std::string& trial) {
    std::string subject = trial.substr(0, trial.find('_'));
    return load_clip("cmu-amc/" + subject + "/" + trial + ".amc", "cmu-amc/" + subject + "/" + subject + ".asf");
}

// Every action of every example, expanded by the composition stage (what
// hal compile compiles).
void examples(Method method) {
    runtime::Skeleton skeleton = humanoid();
    Tally tally;
    std::vector<std::filesystem::path> scripts = test::example_scripts();
    ASSERT_GE(scripts.size(), 3u);
    for (const std::filesystem::path& path : scripts) {
        auto composed = test::compose_file(path, &skeleton);
        ASSERT_TRUE(composed->ok()) << path << "\n" << composed->report();
        const checked::Script& script = *composed->program.main().script;
        ASSERT_FALSE(script.actions.empty()) << path;
        for (const checked::Action& action : script.actions) {
            std::optional<checked::Script> flat = composed->expand(action.name);
            ASSERT_TRUE(flat) << path << " " << action.name << "\n" << composed->report();
            const checked::Action& expanded = flat->actions.front();
            if (action_seconds(expanded, flat->rate) == 0) {
                ++tally.poses;
                continue;
            }
            fixpoint(*flat, expanded, skeleton, method, fixpoint_options(flat->rate, true),
                     path.filename().string() + " " + action.name, tally);
        }
    }
    expect_fixpoint(tally, std::string("examples, ") + std::string(method_name(method)));
}

// Composed actions, on a left-leg cycle and an arm movement of their own,
// joined directly and through transitions and a hold
// (whole frames throughout: speed 0.5, phase 0.5 on atom borders; a phase
// only in a layer of its own, since it moves where the part starts), and every
// example's first action mirrored and slowed down.
const char* const composed_script = R"(hal 2
rate 120
skeleton "skeletons/humanoid.bvh"

action steps
  play left_leg repeat 4
end

action both_legs
  play left_leg repeat 3
  play left_leg mirror phase 0.5 repeat 3
  play arm repeat 2 amplitude 1.5
end

action direct
  play left_leg
  then left_leg speed 0.5
  then left_leg amplitude 0.5
  then left_leg duration 264f
  then left_leg mirror mirror
end

action bridged
  play left_leg
  then transition 0.4s
  then arm
  then hold 0.25s
  then transition 0.3s
  then left_leg mirror
  then transition 0.5s
end

action left_leg
  LeftHip.Xrotation  -30 | B 26f +15  G 40f +25  R 26f -22  Y 40f -18
  LeftKnee.Xrotation   5 | B 53f +30  G 13f +10  R 33f -30  Y 33f -10
  LeftAnkle.Xrotation  0 | B  4f  +3  G  7f  +3  R 22f  -9  Y 33f  -7  B 10f +13
                         | G  8f +12  R 10f  -9  Y 22f  -8  B 16f  +2
end

action arm
  RightShoulder.Zrotation  80 | R 50f -40  Y 49f -30  B 50f +30  G 49f +40
  RightElbow.Yrotation     10 | B 33f +20  G 66f +25  R 66f -25  Y 33f -20
end
)";

void composed(Method method) {
    runtime::Skeleton skeleton = humanoid();
    Tally tally;
    auto own = test::compose_text(std::string(HAL_EXAMPLES_DIR) + "/__fixpoint_test.hal", composed_script, &skeleton);
    ASSERT_TRUE(own->ok()) << own->report();
    for (const char* name : {"steps", "both_legs", "direct", "bridged"}) {
        std::optional<checked::Script> flat = own->expand(name);
        ASSERT_TRUE(flat) << name << "\n" << own->report();
        fixpoint(*flat, flat->actions.front(), skeleton, method, fixpoint_options(flat->rate, true), name, tally);
    }
    for (const std::filesystem::path& path : test::example_scripts()) {
        auto example = test::compose_file(path, &skeleton);
        ASSERT_TRUE(example->ok()) << path << "\n" << example->report();
        const checked::Script& script = *example->program.main().script;
        const std::string text = fmt::format(
            "hal 2\nrate {}\nskeleton \"{}\"\nimport \"{}\"\naction mirrored_\n  play {} mirror\nend\n"
            "action slow_\n  play {} speed 0.5\nend\n",
            script.rate, script.skeleton, path.filename().string(), script.actions.front().name,
            script.actions.front().name);
        auto c = test::compose_text(std::string(HAL_EXAMPLES_DIR) + "/__fixpoint_test.hal", text, &skeleton);
        ASSERT_TRUE(c->ok()) << c->report();
        for (const char* name : {"mirrored_", "slow_"}) {
            std::optional<checked::Script> flat = c->expand(name);
            ASSERT_TRUE(flat) << path << " " << name << "\n" << c->report();
            fixpoint(*flat, flat->actions.front(), skeleton, method, fixpoint_options(flat->rate, true),
                     path.filename().string() + " " + name, tally);
        }
    }
    expect_fixpoint(tally, std::string("composed actions, ") + std::string(method_name(method)));
}

// The analyzer's script of a capture (every DOF; `source`: hal analyze's
// defaults, or hal roundtrip's), through the fixpoint.
void corpus_fixpoint(const runtime::Motion& capture, Method method, const std::string& name, Tally& tally,
                     const analyzer::AnalyzeOptions& source = {}) {
    ASSERT_GE(capture.clip.frames, 2u) << name;
    analyzer::Analysis analysis = analyzer::analyze(capture, {}, source, {});
    const checked::Script& script = analysis.script;
    fixpoint(script, script.actions.at(0), capture.skeleton, method, fixpoint_options(script.rate), name, tally);
}

void walks_fixpoint(Method method, const analyzer::AnalyzeOptions& source = {}, const std::string& what = "") {
    Tally tally;
    for (const char* trial : corpus::walks()) corpus_fixpoint(load_walk(trial), method, trial, tally, source);
    expect_fixpoint(tally, std::string("20 CMU walks") + what + ", " + std::string(method_name(method)));
}

// Other actions and formats: the stand-ins for the paper's eight actions
// (../shared/mocap/README.md; its walk 02_01 is one of the 20 above) and a
// Bandai BVH (6 channels on every joint, centimetres, 30 fps).
void others_fixpoint(Method method) {
    const std::pair<const char*, const char*> clips[] = {
        {"cmu-amc/02/02_03.amc", "cmu-amc/02/02.asf"},    {"cmu-amc/135/135_04.amc", "cmu-amc/135/135.asf"},
        {"cmu-amc/14/14_37.amc", "cmu-amc/14/14.asf"},    {"cmu-amc/16/16_03.amc", "cmu-amc/16/16.asf"},
        {"cmu-amc/05/05_02.amc", "cmu-amc/05/05.asf"},    {"hdm05/bd/HDM_bd_squat1Reps_001_120.amc", "hdm05/bd/HDM_bd.asf"},
        {"cmu-amc/127/127_21.amc", "cmu-amc/127/127.asf"}, {"bandai-namco/dataset-1/dataset-1_walk_normal_001.bvh", ""}};
    Tally tally;
    for (const auto& [path, asf] : clips) corpus_fixpoint(load_clip(path, asf), method, path, tally);
    expect_fixpoint(tally, std::string("7 stand-ins and a Bandai walk, ") + std::string(method_name(method)));
}

TEST(Fixpoint, ExamplesSmooth) { examples(Method::smooth); }
TEST(Fixpoint, ExamplesPaper) { examples(Method::paper); }
TEST(Fixpoint, ComposedSmooth) { composed(Method::smooth); }
TEST(Fixpoint, ComposedPaper) { composed(Method::paper); }

TEST(Fixpoint, CorpusWalksSmooth) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(Method::smooth);
}

TEST(Fixpoint, CorpusWalksPaper) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(Method::paper);
}

// The scripts hal roundtrip makes (no swing rules: more and fainter atoms).
TEST(Fixpoint, CorpusWalksRoundtripAnalysisSmooth) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(Method::smooth, analyzer::paper_segmentation(), " (the paper's segmentation)");
}

TEST(Fixpoint, CorpusWalksRoundtripAnalysisPaper) {
    HAL_REQUIRE_CORPUS();
    walks_fixpoint(Method::paper, analyzer::paper_segmentation(), " (the paper's segmentation)");
}

TEST(Fixpoint, CorpusOtherActionsSmooth) {
    HAL_REQUIRE_CORPUS();
    others_fixpoint(Method::smooth);
}

TEST(Fixpoint, CorpusOtherActionsPaper) {
    HAL_REQUIRE_CORPUS();
    others_fixpoint(Method::paper);
}

}  // namespace
}  // namespace hal::compiler
