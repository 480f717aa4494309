// Gait words: on the walks of the 20 CMU subjects listed in
// ../shared/mocap/README.md, analysed with the default options, the hip and
// knee flexion-extension words (lfemur/rfemur/ltibia/rtibia rx) repeat once
// per gait cycle (analyzer/cyclic_word.hpp: the walk's cycle from the
// autocorrelation of the left hip curve). The counts are the
// measurement docs/analyzer.md reports; a change of the analyzer that moves
// them must update the document.
#include <gtest/gtest.h>

#include <map>

#include "analyzer/analyze.hpp"
#include "analyzer/cyclic_word.hpp"
#include "runtime/acclaim.hpp"
#include "corpus/corpus.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::analyzer {
namespace {

runtime::Motion load_walk(const std::string& trial) {
    std::string subject = trial.substr(0, trial.find('_'));
    std::filesystem::path dir = test::corpus_dir() / "cmu-amc" / subject;
    Diagnostics d;
    auto skeleton = runtime::read_asf(SourceFile("asf", test::read_text(dir / (subject + ".asf"))), d);
    EXPECT_TRUE(skeleton) << trial;
    auto clip = runtime::read_amc(SourceFile("amc", test::read_text(dir / (trial + ".amc"))), *skeleton, d);
    EXPECT_TRUE(clip) << trial;
    return {*skeleton, *clip};
}

struct GaitWords {
    std::map<std::string, std::string> unit;  // "02_01 lfemur" -> cycle unit
    std::map<std::string, bool> repeats;
};

GaitWords gait_words() {
    GaitWords g;
    for (const char* trial : corpus::walks()) {
        runtime::Motion m = load_walk(trial);
        std::string error;
        std::optional<std::vector<Dof>> dofs = select_dofs(m.skeleton, "lfemur.rx,ltibia.rx,rfemur.rx,rtibia.rx", error);
        EXPECT_TRUE(dofs) << error;
        Analysis a = analyze(m, *dofs, {}, {});
        std::vector<Curve> curves = curves_of(m, *dofs);
        double cycle = cycle_seconds(curves.at(0).values, m.clip.rate());  // the left hip's
        EXPECT_GT(cycle, 0) << trial;
        for (const checked::Track& t : a.script.actions.at(0).tracks) {
            Repetition r = repetition(t, m.clip.rate(), cycle);
            std::string key = std::string(trial) + " " + t.joint;
            g.unit[key] = r.unit;
            g.repeats[key] = r.repeats;
        }
    }
    return g;
}

TEST(GaitWords, HipAndKneeRepeatOncePerCycle) {
    HAL_REQUIRE_CORPUS();
    GaitWords g = gait_words();
    ASSERT_EQ(g.unit.size(), 80u);
    std::map<std::string, int> knee, hip;
    std::vector<std::string> not_repeating;
    for (const auto& [key, unit] : g.unit) {
        if (!g.repeats[key]) not_repeating.push_back(key);
        if (key.ends_with("tibia")) ++knee[unit];
        else ++hip[unit];
    }
    EXPECT_EQ(not_repeating, std::vector<std::string>{});
    // the most common units are the paper's Fig. 6 words (its hip RYBG is
    // the same cycle as BGRY, entered at another phase)
    // of the 40 hips, 39 are BGRY (46_01's right hip has a second, smaller
    // swing in each stride); of the 40 knees, 38 are BGRYBGRY (the left knees
    // of 06_01 and 16_15 add a third small wave)
    EXPECT_EQ(hip["BGRY"], 39);
    EXPECT_EQ(hip["BGRYBGRY"], 1);
    EXPECT_EQ(knee["BGRYBGRY"], 38);
    EXPECT_EQ(knee["BGRYBGRYBGRY"], 2);
    EXPECT_EQ(g.unit["46_01 rfemur"], "BGRYBGRY");
    EXPECT_EQ(g.unit["06_01 ltibia"], "BGRYBGRYBGRY");
    EXPECT_EQ(g.unit["16_15 ltibia"], "BGRYBGRYBGRY");
}

}  // namespace
}  // namespace hal::analyzer
