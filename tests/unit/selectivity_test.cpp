// measures/selectivity.hpp: edit distance, alignment, relative differences
// and dissimilarity vectors with known answers; on the corpus, subject 16's
// actions by word and subject 08's walk manners by dissimilarity
// (../shared/mocap/README.md).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "measures/selectivity.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/measures_walks.hpp"

namespace hal::measures {
namespace {

std::vector<checked::Atom> atoms(std::string_view word, std::vector<double> frames, std::vector<double> magnitudes = {}) {
    std::vector<checked::Atom> out;
    for (std::size_t i = 0; i < word.size(); ++i) {
        Kineteme k = *kineteme_from_char(word[i]);
        out.push_back({k, frames.at(i), velocity_sign(k) * (magnitudes.empty() ? 1.0 : magnitudes.at(i))});
    }
    return out;
}

PerformanceDescription performance(std::string name, double rate, std::vector<std::pair<std::string, std::vector<checked::Atom>>> dofs) {
    PerformanceDescription p;
    p.name = std::move(name);
    p.rate = rate;
    for (auto& [dof, a] : dofs) {
        p.dofs.push_back(dof);
        CycleCut c;
        c.atoms = std::move(a);
        p.cuts.push_back(std::move(c));
    }
    return p;
}

TEST(Selectivity, EditDistanceOverKinetemes) {
    EXPECT_EQ(edit_distance("BGRY", "BGRY"), 0u);
    EXPECT_EQ(edit_distance("BGRY", "BGRYBGRY"), 4u);
    EXPECT_EQ(edit_distance("BGRY", "BGBY"), 1u);
    EXPECT_EQ(edit_distance("BG", "GB"), 2u);
    EXPECT_EQ(edit_distance("", "RY"), 2u);
    EXPECT_EQ(edit_distance("RYBG", "BGRY"), 4u);
    EXPECT_EQ(edit_distance("BGRYBGRY", "BGRYBGBGRY"), 2u);
}

TEST(Selectivity, EqualWordsAlignAtomByAtom) {
    auto a = atoms("BGRYBG", {5, 9, 30, 2, 7, 40}), b = atoms("BGRYBG", {50, 1, 3, 20, 7, 4});
    std::vector<AlignedPair> p = align(a, b);
    ASSERT_EQ(p.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(p[i].a == i && p[i].b == i) << i;
}

TEST(Selectivity, AlignmentIsALongestCommonSubsequenceClosestInPhase) {
    // BG against BGRYBG (equal durations): B-G pairs (0,1), (0,5), (4,5);
    // b's phases 0.25 and 0.75 against a's 1/12 ... 11/12: (0,5) is closest
    auto a = atoms("BGRYBG", {1, 1, 1, 1, 1, 1}), b = atoms("BG", {1, 1});
    std::vector<AlignedPair> p = align(a, b);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].a, 0u);
    EXPECT_EQ(p[1].a, 5u);
    // a tie in phase (0.1 and 0.9 against 0.5) goes to the earlier atom
    auto five = atoms("BGRYB", {1, 1, 1, 1, 1});
    std::vector<AlignedPair> t = align(five, atoms("B", {1}));
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].a, 0u);
    // the length of the subsequence comes first: 4 pairs, not 2 closer ones
    std::vector<AlignedPair> l = align(atoms("BGRY", {1, 1, 1, 1}), atoms("BGBGRY", {1, 1, 1, 1, 1, 1}));
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(l[2].b, 4u);
    EXPECT_EQ(l[3].b, 5u);
    // nothing in common
    EXPECT_TRUE(align(atoms("BG", {1, 1}), atoms("RY", {1, 1})).empty());
}

TEST(Selectivity, RelativeDifferenceAndMedian) {
    EXPECT_NEAR(relative_difference(1.1, 1.0), 10, 1e-12);
    EXPECT_NEAR(relative_difference(1.0, 1.1), 10, 1e-12);  // symmetric
    EXPECT_NEAR(relative_difference(-2.0, -2.5), 25, 1e-12);
    EXPECT_EQ(relative_difference(3.0, 3.0), 0);
    EXPECT_EQ(median({3, 1, 2}), 2);
    EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
    EXPECT_TRUE(std::isnan(median({})));
}

TEST(Selectivity, DurationsScaledByElevenTenthsAreTenPercentInTime) {
    auto hip = atoms("BGRY", {30, 25, 40, 35}, {12, 8, 15, 5});
    auto knee = atoms("BGRYBGRY", {10, 12, 14, 16, 18, 20, 22, 24}, {3, 4, 5, 6, 7, 8, 9, 10});
    auto scaled = [](std::vector<checked::Atom> a) {
        for (checked::Atom& x : a) x.frames *= 1.1;
        return a;
    };
    PerformanceDescription a = performance("a", 120, {{"hip", hip}, {"knee", knee}});
    PerformanceDescription b = performance("b", 120, {{"hip", scaled(hip)}, {"knee", scaled(knee)}});
    Dissimilarity d = dissimilarity(a, b);
    ASSERT_EQ(d.segments.size(), 12u);
    EXPECT_EQ(d.unaligned, 0u);
    for (const SegmentDissimilarity& s : d.segments) {
        EXPECT_NEAR(s.time, 10, 1e-9);
        EXPECT_EQ(s.displacement, 0);
    }
    EXPECT_NEAR(d.median_time, 10, 1e-9);
    EXPECT_EQ(d.median_displacement, 0);
    EXPECT_EQ(d.segments[4].dof, "knee");
    EXPECT_EQ(d.segments[4].a, 0u);
    // the same durations at half the rate in half the frames: 0% in time
    auto halved = [](std::vector<checked::Atom> a) {
        for (checked::Atom& x : a) x.frames /= 2;
        return a;
    };
    PerformanceDescription c = performance("c", 60, {{"hip", halved(hip)}, {"knee", halved(knee)}});
    EXPECT_EQ(dissimilarity(a, c).median_time, 0);
    // displacements 0.8 times: 25%
    auto shrunk = hip;
    for (checked::Atom& x : shrunk) x.displacement *= 0.8;
    Dissimilarity s = dissimilarity(a, performance("s", 120, {{"hip", shrunk}}));
    ASSERT_EQ(s.segments.size(), 4u);  // knee absent from s: not compared
    EXPECT_NEAR(s.median_displacement, 25, 1e-9);
    EXPECT_EQ(s.median_time, 0);
}

TEST(Selectivity, UnequalWordsCompareTheirAlignedAtoms) {
    // BGRY against BGBGRY: the second B G of b pairs with a's B G... by phase
    PerformanceDescription a = performance("a", 100, {{"k", atoms("BGRY", {10, 10, 10, 10}, {2, 2, 2, 2})}});
    PerformanceDescription b = performance("b", 100, {{"k", atoms("BGBGRY", {5, 5, 10, 10, 10, 10}, {1, 1, 2, 3, 2, 2})}});
    Dissimilarity d = dissimilarity(a, b);
    ASSERT_EQ(d.segments.size(), 4u);
    EXPECT_EQ(d.unaligned, 2u);
    // a's phases 1/8 3/8 5/8 7/8; b's 0.05 0.15 0.35 0.6 0.8... of 50 frames:
    // 2.5/50, 7.5/50, 15/50, 25/50, 35/50, 45/50 = .05 .15 .3 .5 .7 .9;
    // B-G pairs (0,1) cost .075+.225 = .3, (0,3) .075+.125 = .2, (2,3) .175+.125 = .3
    EXPECT_EQ(d.segments[0].b, 0u);
    EXPECT_EQ(d.segments[1].b, 3u);
    EXPECT_NEAR(d.segments[0].time, 100, 1e-9);  // 10 against 5 frames
    EXPECT_NEAR(d.segments[1].time, 0, 1e-9);
    EXPECT_NEAR(d.segments[1].displacement, 50, 1e-9);  // 2 against 3
}

TEST(Selectivity, TableComparesEveryPair) {
    std::vector<PerformanceDescription> ps = {
        performance("walk", 120, {{"hip", atoms("BGRY", {30, 30, 30, 30})}, {"knee", atoms("BGRYBGRY", {15, 15, 15, 15, 15, 15, 15, 15})}}),
        performance("slow", 120, {{"hip", atoms("BGRY", {33, 33, 33, 33})}, {"knee", atoms("BGRYBGRY", {15, 15, 15, 15, 15, 15, 15, 15})}}),
        performance("jump", 120, {{"hip", atoms("RYBG", {30, 30, 30, 30})}}),
    };
    std::vector<std::string> dofs = {"hip", "knee"};
    SelectivityTable t = selectivity_table(ps, dofs);
    ASSERT_EQ(t.pairs.size(), 3u);
    EXPECT_EQ(t.words[2][1], "");
    EXPECT_EQ(t.pairs[0].equal_words, 2u);
    EXPECT_EQ(t.pairs[0].distance, (std::vector<std::size_t>{0, 0}));
    EXPECT_EQ(t.pairs[0].quantitative.segments.size(), 12u);
    EXPECT_NEAR(t.pairs[0].quantitative.median_time, 0, 1e-9);  // 4 hips at 10%, 8 knees at 0%
    EXPECT_EQ(t.pairs[1].a, 0u);
    EXPECT_EQ(t.pairs[1].b, 2u);
    EXPECT_EQ(t.pairs[1].equal_words, 0u);
    EXPECT_EQ(t.pairs[1].distance, (std::vector<std::size_t>{4, 8}));
    EXPECT_EQ(format_markdown(t),
              "| performance | hip | knee |\n|---|---|---|\n"
              "| walk | BGRY (4) | BGRYBGRY (8) |\n"
              "| slow | BGRY (4) | BGRYBGRY (8) |\n"
              "| jump | RYBG (4) | - (0) |\n"
              "\n| pair | equal words | edit distance per DOF | aligned segments | unaligned atoms | median time dissimilarity | "
              "median displacement dissimilarity |\n|---|---|---|---|---|---|---|\n"
              "| walk / slow | 2 of 2 | 0 0 | 12 | 0 | 0.0% | 0.0% |\n"
              "| walk / jump | 0 of 2 | 4 8 | 2 | 4 | 0.0% | 0.0% |\n"
              "| slow / jump | 0 of 2 | 4 8 | 2 | 4 | 10.0% | 0.0% |\n");
}

// ---- corpus ----------------------------------------------------------------

TEST(SelectivityCorpus, Subject16ActionsByWord) {
    HAL_REQUIRE_CORPUS();
    // ../shared/mocap/README.md: 16_33 slow walk (and stop), 16_15 walk,
    // 16_56 run/jog, 16_01 jump, 16_03 high jump. Walks and the run: one
    // cycle (the run's clip, 169 frames, is under three times 0.6 s: its
    // period is searched from 0.4 s); the jumps have none: the whole clip.
    const std::pair<const char*, const char*> actions[] = {
        {"16_33", "slow walk"}, {"16_15", "walk"}, {"16_56", "run"}, {"16_01", "jump"}, {"16_03", "high jump"}};
    std::vector<PerformanceDescription> ps;
    std::vector<std::string> dofs = {"lfemur.rx", "rfemur.rx", "ltibia.rx", "rtibia.rx"};
    for (auto [trial, action] : actions) {
        runtime::Motion m = test::load_amc_trial(trial);
        DescribeOptions o;
        o.dofs = "lfemur.rx,rfemur.rx,ltibia.rx,rtibia.rx";
        if (std::string_view(action).find("jump") != std::string_view::npos) o.cycle_dof.clear();
        if (std::string_view(action) == "run") o.cycle.shortest = 0.4, o.cycle.longest = 1.2;  // a short clip of short strides
        std::string error;
        std::optional<PerformanceDescription> p = describe(m, std::string(trial) + " " + action, o, error);
        ASSERT_TRUE(p) << trial << ": " << error;
        ps.push_back(std::move(*p));
    }
    SelectivityTable t = selectivity_table(ps, dofs);
    std::printf("%s", format_markdown(t).c_str());
    // the paper's claim, measured: walk, run and jump differ in structure
    // (some DOF's word), the manners of one action need not
    for (const PairComparison& c : t.pairs) {
        bool same_action = (c.a == 0 && c.b == 1) || (c.a == 3 && c.b == 4);
        if (!same_action) EXPECT_LT(c.equal_words, dofs.size()) << t.performances[c.a] << " / " << t.performances[c.b];
    }
}

TEST(SelectivityCorpus, Subject08WalkMannersDissimilarity) {
    HAL_REQUIRE_CORPUS();
    // ../shared/mocap/README.md: subject 08 as BVH, 08_04 slow walk, 08_01
    // walk, 08_05 walk with stride, 08_07 walk with exaggerated stride; one
    // cycle each, from the left hip's flexion maximum (lThigh.Xrotation,
    // which flexes negative like the ASF's lfemur.rx)
    const std::pair<const char*, const char*> manners[] = {
        {"08_04", "slow walk"}, {"08_01", "walk"}, {"08_05", "walk with stride"}, {"08_07", "exaggerated stride"}};
    std::vector<std::string> dofs = {"lThigh.Xrotation", "rThigh.Xrotation", "lShin.Xrotation", "rShin.Xrotation"};
    std::vector<PerformanceDescription> ps;
    for (auto [trial, manner] : manners) {
        runtime::Motion m = test::load_daz_bvh_trial(trial);
        DescribeOptions o;
        o.dofs = "lThigh.Xrotation,rThigh.Xrotation,lShin.Xrotation,rShin.Xrotation";
        o.cycle_dof = "lThigh.Xrotation";
        std::string error;
        std::optional<PerformanceDescription> p = describe(m, std::string(trial) + " " + manner, o, error);
        ASSERT_TRUE(p) << trial << ": " << error;
        ps.push_back(std::move(*p));
    }
    SelectivityTable t = selectivity_table(ps, dofs);
    std::printf("%s", format_markdown(t).c_str());
    ASSERT_EQ(t.pairs.size(), 6u);
    // measured (docs/reproducibility_selectivity.md): walk and walk with
    // stride have the paper's 24 segments, equal words, all aligned
    EXPECT_EQ(t.pairs[3].equal_words, 4u);
    EXPECT_EQ(t.pairs[3].quantitative.segments.size(), 24u);
    for (const PairComparison& c : t.pairs) {
        const Dissimilarity& d = c.quantitative;
        ASSERT_FALSE(d.segments.empty());
        EXPECT_GE(d.median_time, 0);
        EXPECT_GE(d.median_displacement, 0);
        if (c.equal_words == dofs.size()) EXPECT_EQ(d.unaligned, 0u);
    }
}

}  // namespace
}  // namespace hal::measures
