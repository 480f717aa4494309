// measures/reproducibility.hpp: the measure on descriptions with known
// answers, the table over performances; on the corpus, the table over the
// 20 walks of ../shared/mocap/README.md (every DOF), and the OpenSim gait
// file's clinical DOFs next to the walks' most common words.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <tuple>

#include "measures/opensim_mot.hpp"
#include "measures/reproducibility.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/measures_walks.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::measures {
namespace {

CycleCut cut_of(std::string_view word) {
    CycleCut c;
    for (char ch : word) {
        Kineteme k = *kineteme_from_char(ch);
        c.atoms.push_back({k, 10, velocity_sign(k) * 1.0});
    }
    return c;
}

TEST(Reproducibility, IdenticalDescriptionsGiveOne) {
    std::vector<std::string> words(7, "BGRYBGRY");
    DofReproducibility r = reproducibility(words);
    EXPECT_EQ(r.word, "BGRYBGRY");
    EXPECT_EQ(r.count, 7u);
    EXPECT_EQ(r.performers, 7u);
    EXPECT_EQ(r.fraction, 1.0);
    EXPECT_EQ(r.distinct, 1u);
    EXPECT_FALSE(r.tie);
}

TEST(Reproducibility, KOfNEqualGivesKOverN) {
    for (std::size_t n = 2; n <= 9; ++n)
        for (std::size_t k = n / 2 + 1; k <= n; ++k) {  // k > n/2: the k are the most common
            std::vector<std::string> words(k, "RYBG");
            for (std::size_t i = k; i < n; ++i) words.push_back(std::string(i - k + 1, 'B') + "GRY");  // all different
            DofReproducibility r = reproducibility(words);
            EXPECT_EQ(r.word, "RYBG");
            EXPECT_EQ(r.count, k);
            EXPECT_DOUBLE_EQ(r.fraction, static_cast<double>(k) / static_cast<double>(n));
            EXPECT_EQ(r.distinct, 1 + n - k);
        }
}

TEST(Reproducibility, TiesReportTheFirstWordInKinetemeOrder) {
    std::vector<std::string> words = {"RYBG", "GRYB", "RYBG", "GRYB", "BGRY"};
    DofReproducibility r = reproducibility(words);
    EXPECT_EQ(r.word, "GRYB");
    EXPECT_EQ(r.count, 2u);
    EXPECT_DOUBLE_EQ(r.fraction, 0.4);
    EXPECT_TRUE(r.tie);
    std::reverse(words.begin(), words.end());
    EXPECT_EQ(reproducibility(words).word, "GRYB");  // whatever the order
    // a constant track's empty description counts like any other
    std::vector<std::string> constant = {"", "", "BG"};
    EXPECT_EQ(reproducibility(constant).word, "");
    EXPECT_EQ(reproducibility(constant).count, 2u);
    EXPECT_EQ(reproducibility(std::vector<std::string>{}).fraction, 0.0);
}

TEST(Reproducibility, RotationsAgreeOnlyUpToRotation) {
    std::vector<std::string> words = {"RYBG", "BGRY", "GRYB", "RYBG", "BGBGRY"};
    DofReproducibility cut = reproducibility(words, Phase::as_cut);
    EXPECT_EQ(cut.word, "RYBG");
    EXPECT_EQ(cut.count, 2u);
    DofReproducibility any = reproducibility(words, Phase::any_rotation);
    EXPECT_EQ(any.word, "BGRY");
    EXPECT_EQ(any.count, 4u);
    EXPECT_DOUBLE_EQ(any.fraction, 0.8);
    // a rotation of the whole word, not of its period: BGRYBGRY is not BGRY
    std::vector<std::string> knee = {"BGRYBGRY", "RYBGRYBG", "BGRY"};
    EXPECT_EQ(reproducibility(knee, Phase::any_rotation).count, 2u);
}

TEST(Reproducibility, TableOverPerformances) {
    auto performance = [](std::string name, std::vector<std::pair<std::string, std::string>> dofs) {
        PerformanceDescription p;
        p.name = std::move(name);
        p.rate = 120;
        for (auto& [dof, word] : dofs) {
            p.dofs.push_back(dof);
            p.cuts.push_back(cut_of(word));
        }
        return p;
    };
    std::vector<PerformanceDescription> ps = {
        performance("a", {{"hip", "BGRY"}, {"knee", "BGRYBGRY"}}),
        performance("b", {{"hip", "BGRY"}, {"knee", "RYBGRYBG"}}),
        performance("c", {{"hip", "BGRY"}}),  // no knee
        performance("d", {{"knee", "BGRYBGRY"}, {"hip", "BGR"}}),
    };
    ps[1].cuts[0].partial = true;
    ReproducibilityTable t = reproducibility_table(ps);
    EXPECT_EQ(t.performers, (std::vector<std::string>{"a", "b", "c", "d"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].dof, "hip");
    EXPECT_EQ(t.rows[0].as_cut.count, 3u);
    EXPECT_EQ(t.rows[0].as_cut.performers, 4u);
    EXPECT_EQ(t.rows[0].others, (std::vector<std::string>{"d BGR"}));
    EXPECT_EQ(t.rows[0].partial, 1u);
    EXPECT_EQ(t.rows[1].dof, "knee");
    EXPECT_EQ(t.rows[1].as_cut.performers, 3u);  // c has no knee
    EXPECT_EQ(t.rows[1].as_cut.count, 2u);
    EXPECT_EQ(t.rows[1].any_rotation.count, 3u);
    EXPECT_EQ(format_markdown(t),
              "4 performers: a, b, c, d\n\n"
              "| DOF | most common cycle word | performers | reproducibility | up to rotation | reproducibility up to "
              "rotation | the others |\n"
              "|---|---|---|---|---|---|---|\n"
              "| hip | BGRY | 3 of 4 | 0.750 | BGRY (3 of 4) | 0.750 | d BGR |\n"
              "| knee | BGRYBGRY | 2 of 3 | 0.667 | BGRYBGRY (3 of 3) | 1.000 | b RYBGRYBG |\n");
}

// ---- corpus ----------------------------------------------------------------

const ReproducibilityTable& walks_table() {
    static const ReproducibilityTable table = [] {
        std::vector<runtime::Motion> motions;
        for (const char* trial : corpus::walks()) motions.push_back(test::load_amc_trial(trial));
        std::vector<NamedMotion> named;
        for (std::size_t i = 0; i < motions.size(); ++i) named.push_back({corpus::walks()[i], &motions[i]});
        std::vector<std::string> problems;
        ReproducibilityTable t = measure_reproducibility(named, {}, problems);
        EXPECT_EQ(problems, std::vector<std::string>{});
        return t;
    }();
    return table;
}

const ReproducibilityRow* row_of(const ReproducibilityTable& t, std::string_view dof) {
    for (const ReproducibilityRow& r : t.rows)
        if (r.dof == dof) return &r;
    return nullptr;
}

TEST(ReproducibilityCorpus, TwentyWalksEveryDof) {
    HAL_REQUIRE_CORPUS();
    const ReproducibilityTable& t = walks_table();
    std::printf("%s", format_markdown(t).c_str());
    ASSERT_EQ(t.performers.size(), 20u);
    ASSERT_EQ(t.rows.size(), 62u);  // every DOF of the CMU ASF skeletons
    for (const ReproducibilityRow& r : t.rows) {
        EXPECT_EQ(r.as_cut.performers, 20u) << r.dof;
        EXPECT_GT(r.as_cut.fraction, 0) << r.dof;
        EXPECT_LE(r.as_cut.fraction, 1) << r.dof;
        EXPECT_GE(r.any_rotation.count, r.as_cut.count) << r.dof;  // rotation only merges descriptions
    }
}

TEST(ReproducibilityCorpus, TwentyWalksFlexion) {
    HAL_REQUIRE_CORPUS();
    const ReproducibilityTable& t = walks_table();
    std::string out = "| DOF | most common cycle word | reproducibility | up to rotation |\n|---|---|---|---|\n";
    for (const char* dof : {"lfemur.rx", "rfemur.rx", "ltibia.rx", "rtibia.rx", "lfoot.rx", "rfoot.rx"}) {
        const ReproducibilityRow* r = row_of(t, dof);
        ASSERT_TRUE(r) << dof;
        out += fmt::format("| {} | {} | {} of 20 ({:.2f}) | {} of 20 ({:.2f}) |\n", dof, r->as_cut.word, r->as_cut.count,
                           r->as_cut.fraction, r->any_rotation.count, r->any_rotation.fraction);
    }
    std::printf("%s", out.c_str());
    // the hip is cut at its own events, and after a flexion maximum (a
    // minimum of rx) comes B: every left hip starts BG.. and is the cycle
    EXPECT_EQ(row_of(t, "lfemur.rx")->as_cut.word, "BGRY");
    // the measurement docs/reproducibility_selectivity.md reports: a change
    // of the analyzer or of the cycle's cut that moves it must update the page
    const std::tuple<const char*, const char*, std::size_t, std::size_t> measured[] = {
        {"lfemur.rx", "BGRY", 20, 20},    {"rfemur.rx", "RYBG", 18, 19},    {"ltibia.rx", "BGRYBGRY", 11, 15},
        {"rtibia.rx", "BGRYBGRY", 13, 14}, {"lfoot.rx", "BGRYBGRY", 9, 14}, {"rfoot.rx", "BGRYBGRY", 10, 15}};
    for (auto [dof, word, count, rotated] : measured) {
        EXPECT_EQ(row_of(t, dof)->as_cut.word, word) << dof;
        EXPECT_EQ(row_of(t, dof)->as_cut.count, count) << dof;
        EXPECT_EQ(row_of(t, dof)->any_rotation.count, rotated) << dof;
    }
}

// B <-> R, G <-> Y: the word of the negated curve (OpenSim flexes hips and
// dorsiflexes ankles positive, bends knees negative; CMU the other way
// round on each: measured with forward kinematics, docs/reproducibility_selectivity.md)
std::string negated(std::string_view w) {
    std::string out;
    for (char c : w) out += c == 'B' ? 'R' : c == 'R' ? 'B' : c == 'G' ? 'Y' : 'G';
    return out;
}

TEST(ReproducibilityCorpus, OpenSimClinicalDofs) {
    HAL_REQUIRE_CORPUS();
    std::filesystem::path path = test::corpus_dir() / "gait" / "opensim-gait2354" / "subject01_walk1_ik.mot";
    Diagnostics d;
    std::optional<MotTable> table = read_mot(SourceFile(path.string(), test::read_text(path)), d);
    ASSERT_TRUE(table);
    runtime::Motion m = mot_motion(*table);
    DescribeOptions o;
    o.cycle_dof = "hip_flexion_l.Xrotation";
    o.cycle.event = CycleEvent::maximum;  // OpenSim flexes positive
    std::string error;
    std::optional<PerformanceDescription> p = describe(m, "opensim", o, error);
    ASSERT_TRUE(p) << error;
    const std::pair<const char*, const char*> pairs[] = {{"hip_flexion_l", "lfemur.rx"}, {"hip_flexion_r", "rfemur.rx"},
                                                         {"knee_angle_l", "ltibia.rx"},  {"knee_angle_r", "rtibia.rx"},
                                                         {"ankle_angle_l", "lfoot.rx"},  {"ankle_angle_r", "rfoot.rx"}};
    const ReproducibilityTable& walks = walks_table();
    std::string out = fmt::format("OpenSim cycle [{}, {}) of {} frames at {:.3f} Hz (period {:.1f} frames)\n\n",
                                  p->cycle->begin, p->cycle->end, m.clip.frames, m.clip.rate(), p->cycle->period_frames);
    out += "| OpenSim DOF | its cycle word | negated (CMU's sign) | CMU DOF | CMU most common | equal | with it: reproducibility of 21 |\n"
           "|---|---|---|---|---|---|---|\n";
    for (auto [clinical, cmu] : pairs) {
        int i = p->find(std::string(clinical) + ".Xrotation");
        ASSERT_GE(i, 0) << clinical;
        std::string w = p->cuts[static_cast<std::size_t>(i)].word();
        const ReproducibilityRow* r = row_of(walks, cmu);
        ASSERT_TRUE(r);
        bool same = negated(w) == r->as_cut.word;
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {} of 21 ({:.3f}) |\n", clinical, w, negated(w), cmu, r->as_cut.word,
                           same ? "yes" : "no", r->as_cut.count + (same ? 1 : 0),
                           static_cast<double>(r->as_cut.count + (same ? 1 : 0)) / 21);
    }
    std::printf("%s", out.c_str());
    // the hip is cut at its own maxima, the cycle's: R first, then Y B G
    EXPECT_EQ(p->cuts[static_cast<std::size_t>(p->find("hip_flexion_l.Xrotation"))].word().substr(0, 1), "R");
    EXPECT_EQ(p->cuts[static_cast<std::size_t>(p->find("hip_flexion_l.Xrotation"))].begin, p->cycle->begin);
}

}  // namespace
}  // namespace hal::measures
