// Capture glitches (analyzer/glitches.hpp): one-frame spikes found, sized
// and repaired; real movements left alone; the subject-16 thumb flip.
#include "analyzer/glitches.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "analyzer/analyze.hpp"
#include "corpus/corpus.hpp"
#include "tests/unit/corpus.hpp"

namespace hal::analyzer {
namespace {

std::vector<double> ramp(std::size_t n) {
    std::vector<double> x;
    for (std::size_t k = 0; k < n; ++k) x.push_back(0.5 * static_cast<double>(k));
    return x;
}

TEST(Glitches, OneFrameSpikeIsFoundSizedAndRepaired) {
    std::vector<double> x = ramp(20), clean = x;
    x[7] += 100;
    std::vector<Glitch> g = repair_glitches(x, 30);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].frame, 7u);
    EXPECT_EQ(g[0].size, 100);  // 103.5 - (3 + 4) / 2
    EXPECT_EQ(x, clean);        // the mean of the neighbours is the ramp's own value
}

TEST(Glitches, RealMovementsAreNotGlitches) {
    std::vector<double> step = ramp(20);
    for (std::size_t k = 10; k < 20; ++k) step[k] += 50;  // jumps and stays
    std::vector<double> two = ramp(20);
    two[7] += 100, two[8] += 100;  // two frames away
    std::vector<double> small = ramp(20);
    small[7] += 29;  // below the threshold
    std::vector<double> lopsided = ramp(20);
    lopsided[7] += 100, lopsided[8] += 60;  // back out by less than it went in: lands 60 away
    for (std::vector<double>* x : {&step, &two, &small, &lopsided}) {
        std::vector<double> before = *x;
        EXPECT_TRUE(repair_glitches(*x, 30).empty());
        EXPECT_EQ(*x, before);
    }
}

// CMU 16_07: lthumb.rz leaves by 152° for frame 258 and comes back (lhand.rz
// by 45° in the same frame); the default analysis reports both, the words
// preset does not look.
TEST(GlitchesCorpus, Cmu16_07ThumbFlip) {
    HAL_REQUIRE_CORPUS();
    std::optional<runtime::Motion> m = corpus::load_cmu_trial("16_07");
    ASSERT_TRUE(m);
    Analysis a = analyze(*m, {}, default_analysis(), {});
    ASSERT_EQ(a.glitches.size(), 2u);
    const checked::Action& action = a.script.actions.at(0);
    std::vector<std::string> found;
    for (const Analysis::DofGlitch& g : a.glitches)
        found.push_back(action.tracks[g.track].joint + "." + action.tracks[g.track].channel + " " +
                        std::to_string(g.glitch.frame) + " " + std::to_string(static_cast<int>(g.glitch.size)));
    EXPECT_EQ(found, (std::vector<std::string>{"lhand.rz 258 44", "lthumb.rz 258 -151"}));
    EXPECT_TRUE(analyze(*m, {}, words_analysis(), {}).glitches.empty());
}

}  // namespace
}  // namespace hal::analyzer
