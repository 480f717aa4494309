// hal analyze --cycles on the 20 walks of the corpus (docs/analyzer.md,
// "Cycles"): every walk with two gait cycles or more gets a cycles script
// that checks and expands to exactly the clip's length, on the clip's own
// skeleton; the three walks with one gait cycle between flexion maxima are
// refused, saying so; and over the walks the script's size and round-trip
// error stay within the medians measured by tools/cycles_table.cpp.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "grammar/script_writer.hpp"
#include "measures/cycle_script.hpp"
#include "metrics/motion_error.hpp"
#include "tests/unit/compose_support.hpp"
#include "tests/unit/corpus.hpp"

namespace hal {
namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double mean_angle_error(const runtime::Motion& capture, const checked::Script& flat) {
    compiler::CompileOptions options;
    options.rate = capture.clip.rate();
    runtime::Motion compiled = compiler::compile_action(flat, flat.actions.front(), capture.skeleton, options);
    std::vector<analyzer::Curve> curves = analyzer::curves_of(capture, analyzer::all_dofs(capture.skeleton));
    return metrics::motion_error(capture, curves, compiled.clip).mean_angle;
}

TEST(CyclesCorpus, EveryWalkWithTwoCyclesChecksAndExpandsToTheClip) {
    HAL_REQUIRE_CORPUS();
    analyzer::AnalyzeOptions analysis;  // hal analyze's
    analysis.holds.speed = analyzer::default_hold_speed;
    const std::set<std::string> one_cycle = {"07_01", "08_01", "35_01"};
    std::vector<double> byte_ratio, atom_ratio, flat_error, cycle_error;
    for (const char* walk : corpus::walks()) {
        SCOPED_TRACE(walk);
        std::optional<runtime::Motion> motion = corpus::load_cmu_trial(walk);
        ASSERT_TRUE(motion);
        analyzer::Analysis a = analyzer::analyze(*motion, {}, analysis, {fmt::format("clip_{}", walk)});
        std::string error;
        measures::CyclesProblem problem;
        std::optional<measures::Cycles> c = measures::cycles_of(*motion, a.script, analysis, {}, error, problem);
        if (one_cycle.count(walk)) {
            EXPECT_FALSE(c);
            EXPECT_EQ(problem, measures::CyclesProblem::no_cycles);
            EXPECT_EQ(error, "2 minima of lfemur.rx: a repetition needs two cycles, three minima");
            continue;
        }
        ASSERT_TRUE(c) << error;
        EXPECT_GE(c->cycles.cycles, 2u);
        EXPECT_GE(c->cycles.cyclic_dofs(), 1u);
        // the text, read back through the front end as hal check and hal expand read it
        auto composed = test::compose_text(fmt::format("{}.hal", walk), c->text, &motion->skeleton);
        ASSERT_TRUE(composed->ok()) << composed->report();
        std::optional<checked::Script> flat = composed->expand();
        ASSERT_TRUE(flat) << composed->report();
        ASSERT_EQ(flat->actions.size(), 1u);
        const double frames = static_cast<double>(motion->clip.frames - 1);
        std::size_t tracks = 0;
        for (const checked::Track& t : flat->actions[0].tracks) {
            std::string why;
            EXPECT_TRUE(compiler::column_of(motion->skeleton, t, why)) << why;
            if (t.form == checked::TrackForm::quantitative) EXPECT_NEAR(t.total_frames(), frames, 1e-6) << compose::dof_name(t);
            ++tracks;
        }
        EXPECT_EQ(tracks, a.script.actions[0].tracks.size());
        std::size_t flat_atoms = 0, cycle_atoms = 0;
        for (const checked::Track& t : a.script.actions[0].tracks) flat_atoms += t.atoms.size();
        for (const checked::Action& x : c->cycles.script.actions)
            for (const checked::Track& t : x.tracks) cycle_atoms += t.atoms.size();
        byte_ratio.push_back(static_cast<double>(c->text.size()) / static_cast<double>(write_script(a.script).size()));
        atom_ratio.push_back(static_cast<double>(cycle_atoms) / static_cast<double>(flat_atoms));
        flat_error.push_back(mean_angle_error(*motion, a.script));
        cycle_error.push_back(mean_angle_error(*motion, *flat));
    }
    ASSERT_EQ(byte_ratio.size(), 17u);
    // the medians of docs/analyzer.md's table ("Cycles"), as bounds
    EXPECT_LT(median(byte_ratio), 0.97);
    EXPECT_LT(median(atom_ratio), 0.96);
    EXPECT_LT(median(cycle_error), 0.80);                      // degrees, mean over rotation DOFs and frames
    EXPECT_LT(median(cycle_error) - median(flat_error), 0.15);  // what the repetition costs
    std::cout << fmt::format("median bytes cycles / flat {:.3f}, atoms {:.3f}, mean angle error {:.3f} -> {:.3f} deg\n",
                             median(byte_ratio), median(atom_ratio), median(flat_error), median(cycle_error));
}

}  // namespace
}  // namespace hal
