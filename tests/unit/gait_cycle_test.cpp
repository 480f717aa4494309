// measures/gait_cycle.hpp: the gait cycle of a curve (a synthetic periodic
// curve with known period and phase), the cut of a track to a cycle (both
// rules), a performance's description; and on the corpus, the cycle of each
// of the 20 walks of ../shared/mocap/README.md.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "measures/gait_cycle.hpp"
#include "measures/opensim_mot.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/measures_walks.hpp"

namespace hal::measures {
namespace {

constexpr double pi = 3.14159265358979323846;

// x(t) = 20 sin(2π f t + 0.7) + 6 sin(4π f t + 1.9): a hip-like curve, one
// main swing and a second harmonic; f = 0.9 Hz at 120 Hz: 133.33 frames.
double hip_like(double frame) {
    const double t = frame / 120, f = 0.9;
    return 20 * std::sin(2 * pi * f * t + 0.7) + 6 * std::sin(4 * pi * f * t + 1.9);
}

// The frames (fractional) of the curve's extremum of one kind (sign +1:
// maxima), once per period, by a fine search of the formula over its
// first period, then repeated.
std::vector<double> true_extrema(double sign, std::size_t frames) {
    const double period = 120 / 0.9;
    double first = 0;
    for (double x = 0; x < period; x += 0.001)
        if (sign * hip_like(x) > sign * hip_like(first)) first = x;
    std::vector<double> out;
    for (double e = first; e < static_cast<double>(frames); e += period) out.push_back(e);
    return out;
}

TEST(GaitCycle, PeriodAndPhaseOfASyntheticCurveWithinOneFrame) {
    const std::size_t n = 720;  // 6 s
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = hip_like(static_cast<double>(i));
    for (CycleEvent event : {CycleEvent::maximum, CycleEvent::minimum}) {
        GaitCycleOptions o;
        o.event = event;
        std::optional<GaitCycle> c = find_gait_cycle(x, 120, o);
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->period_frames, 120 / 0.9, 1.0);
        EXPECT_NEAR(static_cast<double>(c->frames()), 120 / 0.9, 1.0);
        // the extremum of the chosen kind, once per period, and the pair of
        // successive ones nearest the middle (359.5)
        std::vector<double> truth = true_extrema(event == CycleEvent::maximum ? 1 : -1, n);
        std::vector<double> inner;
        for (double e : truth)
            if (e >= 1 && e <= static_cast<double>(n) - 2) inner.push_back(e);
        ASSERT_EQ(c->events.size(), inner.size());
        for (std::size_t i = 0; i < inner.size(); ++i) EXPECT_NEAR(static_cast<double>(c->events[i]), inner[i], 1.0);
        std::size_t best = 0;
        for (std::size_t i = 0; i + 1 < inner.size(); ++i)
            if (std::abs((inner[i] + inner[i + 1]) / 2 - 359.5) < std::abs((inner[best] + inner[best + 1]) / 2 - 359.5)) best = i;
        EXPECT_NEAR(static_cast<double>(c->begin), inner[best], 1.0);
        EXPECT_NEAR(static_cast<double>(c->end), inner[best + 1], 1.0);
    }
}

TEST(GaitCycle, SkipsACycleFarFromThePeriod) {
    // maxima (cos from 1 to 1) at the borders of cycles of 120 frames, but
    // one of 200 in the middle: [360, 560) is nearest the middle but 67%
    // longer than the period; [240, 360) is the next nearest
    const std::size_t lengths[] = {120, 120, 120, 200, 120, 120, 120};
    std::vector<double> x;
    for (std::size_t L : lengths)
        for (std::size_t k = 0; k < L; ++k) x.push_back(10 * std::cos(2 * pi * static_cast<double>(k) / static_cast<double>(L)));
    GaitCycleOptions o;
    o.event = CycleEvent::maximum;
    std::optional<GaitCycle> c = find_gait_cycle(x, 120, o);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->period_frames, 120, 6);
    EXPECT_NEAR(static_cast<double>(c->begin), 240, 1);
    EXPECT_NEAR(static_cast<double>(c->end), 360, 1);
    // a tolerance of 70% admits the long cycle, nearest the middle
    o.tolerance = 0.7;
    std::optional<GaitCycle> loose = find_gait_cycle(x, 120, o);
    ASSERT_TRUE(loose);
    EXPECT_NEAR(static_cast<double>(loose->begin), 360, 1);
    EXPECT_NEAR(static_cast<double>(loose->end), 560, 1);
}

TEST(GaitCycle, NoCycleWithoutAPeriod) {
    std::vector<double> line(600);
    for (std::size_t i = 0; i < line.size(); ++i) line[i] = 0.1 * static_cast<double>(i);
    EXPECT_FALSE(find_gait_cycle(line, 120));
    std::vector<double> short_sine(200);  // under 3 × 0.6 s at 120 Hz
    for (std::size_t i = 0; i < short_sine.size(); ++i) short_sine[i] = std::sin(2 * pi * static_cast<double>(i) / 100);
    EXPECT_FALSE(find_gait_cycle(short_sine, 120));
}

checked::Track track(std::string_view word, std::initializer_list<double> frames) {
    checked::Track t;
    auto f = frames.begin();
    for (char c : word) {
        Kineteme k = *kineteme_from_char(c);
        t.atoms.push_back({k, *f++, velocity_sign(k) * 1.0});
        t.word.push_back(k);
    }
    return t;
}

TEST(GaitCycle, CutRules) {
    // borders 0 10 30 60 80 90 110 140 160 170; velocity events (G|R, Y|B)
    // at 30, 80, 110, 160; middles 5 20 45 70 85 100 125 150 165
    checked::Track t = track("BGRYBGRYB", {10, 20, 30, 20, 10, 20, 30, 20, 10});
    CycleCut m = cycle_cut(t, 15, 100, CutRule::middle);
    EXPECT_EQ(m.word(), "GRYB");  // middles 20 45 70 85
    EXPECT_EQ(m.begin, 10u);
    EXPECT_EQ(m.end, 90u);
    EXPECT_FALSE(m.partial);
    CycleCut e = cycle_cut(t, 15, 100, CutRule::own_extrema);
    // from the event nearest 15 (30) to the one nearest 30 + 85 = 115 (110)
    EXPECT_EQ(e.word(), "RYBG");
    EXPECT_EQ(e.begin, 30u);
    EXPECT_EQ(e.end, 110u);
    ASSERT_EQ(e.atoms.size(), 4u);
    EXPECT_EQ(e.atoms[0].frames, 30);
    // a tie (30 + 65 = 95 is 15 from 80 and from 110) goes to the earlier event
    EXPECT_EQ(cycle_cut(t, 15, 80, CutRule::own_extrema).word(), "RY");
    // the end follows the DOF's own start, not the cycle's end: 30 + 50 = 80
    EXPECT_EQ(cycle_cut(t, 20, 70, CutRule::own_extrema).word(), "RY");
    // the two nearest events coincide: the middle rule; the clip's first atom: partial
    CycleCut p = cycle_cut(t, 0, 12, CutRule::own_extrema);  // 30 nearest 0, and nearest 30 + 12
    EXPECT_EQ(p.word(), "B");
    EXPECT_TRUE(p.partial);
    EXPECT_TRUE(cycle_cut(t, 150, 170, CutRule::middle).partial);  // middles 150, 165: the last atom
    // a track with one velocity event: the middle rule
    EXPECT_EQ(cycle_cut(track("BGRY", {10, 10, 10, 10}), 5, 35, CutRule::own_extrema).word(), "BGR");  // middles 5 15 25
    // a constant track has no atom
    checked::Track still;
    still.form = checked::TrackForm::constant;
    EXPECT_TRUE(cycle_cut(still, 0, 10).atoms.empty());
}

// hip = 20 cos(2π f t), knee = 15 cos(2π f t − 1): the knee turns 1 rad
// (0.16 cycle) after the hip; `still` is constant. f = 0.9 Hz at 60 Hz.
runtime::Motion three_columns() {
    MotTable table;
    table.frame_time = 1.0 / 60;
    table.columns = {{"hip", false, {}}, {"knee", false, {}}, {"still", false, {}}};
    for (std::size_t i = 0; i < 300; ++i) {
        double t = static_cast<double>(i) / 60;
        table.times.push_back(t);
        table.columns[0].values.push_back(20 * std::cos(2 * pi * 0.9 * t));
        table.columns[1].values.push_back(15 * std::cos(2 * pi * 0.9 * t - 1));
        table.columns[2].values.push_back(3);
    }
    return mot_motion(table);
}

TEST(GaitCycle, DescribeCutsEveryDofToTheCycle) {
    runtime::Motion m = three_columns();
    DescribeOptions o;
    o.cycle_dof = "hip.Xrotation";
    o.cycle.event = CycleEvent::maximum;
    std::string error;
    std::optional<PerformanceDescription> p = describe(m, "synthetic", o, error);
    ASSERT_TRUE(p) << error;
    ASSERT_TRUE(p->cycle);
    EXPECT_NEAR(static_cast<double>(p->cycle->frames()), 60 / 0.9, 1.0);
    EXPECT_EQ(p->rate, 60);
    EXPECT_EQ(p->dofs, (std::vector<std::string>{"hip.Xrotation", "knee.Xrotation", "still.Xrotation"}));
    // the hip, from its maximum: falls (R Y), rises (B G); its borders are the cycle's
    EXPECT_EQ(p->cuts[0].word(), "RYBG");
    EXPECT_EQ(p->cuts[0].begin, p->cycle->begin);
    EXPECT_EQ(p->cuts[0].end, p->cycle->end);
    // the knee from its own maximum, 0.16 cycle (about 11 frames) later
    EXPECT_EQ(p->cuts[1].word(), "RYBG");
    EXPECT_NEAR(static_cast<double>(p->cuts[1].begin), static_cast<double>(p->cycle->begin) + 60 / 0.9 / (2 * pi), 1.0);
    EXPECT_EQ(p->cuts[2].word(), "");
    // by the middle rule, the knee's rise that ends after the hip's maximum comes first
    o.cut = CutRule::middle;
    std::optional<PerformanceDescription> q = describe(m, "synthetic", o, error);
    ASSERT_TRUE(q) << error;
    EXPECT_EQ(q->cuts[0].word(), "RYBG");
    EXPECT_EQ(q->cuts[1].word(), "GRYB");
    // no cycle: the whole clip
    o.cycle_dof.clear();
    std::optional<PerformanceDescription> w = describe(m, "synthetic", o, error);
    ASSERT_TRUE(w) << error;
    EXPECT_FALSE(w->cycle);
    EXPECT_TRUE(w->cuts[0].partial);
    EXPECT_EQ(w->cuts[0].begin, 0u);
    EXPECT_EQ(w->cuts[0].end, 299u);
}

TEST(GaitCycle, DescribeReportsBadNames) {
    runtime::Motion m = three_columns();
    std::string error;
    DescribeOptions o;
    o.cycle_dof = "elbow";
    EXPECT_FALSE(describe(m, "x", o, error));
    EXPECT_NE(error.find("elbow"), std::string::npos) << error;
    EXPECT_FALSE(find_gait_cycle(m, "hip,knee", {}, error));
    EXPECT_EQ(error, "'hip,knee' selects 2 DOFs, not one");
    o.cycle_dof = "still";  // constant: no period
    EXPECT_FALSE(describe(m, "x", o, error));
    EXPECT_EQ(error, "no gait cycle found on still.Xrotation");  // as the skeleton spells the DOF
    o.cycle_dof = "hip";  // a joint: all its channels, here one
    EXPECT_TRUE(describe(m, "x", o, error)) << error;
}

TEST(GaitCycleCorpus, EveryWalkHasACycleBetweenHipFlexionMaxima) {
    HAL_REQUIRE_CORPUS();
    std::string table = "| walk | frames | period (frames) | cycle | length / period |\n|---|---|---|---|---|\n";
    for (const char* trial : corpus::walks()) {
        runtime::Motion m = test::load_amc_trial(trial);
        DescribeOptions o;
        o.dofs = "lfemur.rx";
        std::string error;
        std::optional<PerformanceDescription> p = describe(m, trial, o, error);
        ASSERT_TRUE(p) << trial << ": " << error;
        const GaitCycle& c = *p->cycle;
        EXPECT_LE(std::abs(static_cast<double>(c.frames()) - c.period_frames), 0.25 * c.period_frames) << trial;
        // measured: the hip's own track turns exactly at the events (the
        // same filter; it need not, where a small stroke near the extremum
        // is cancelled and leaves the other of two close minima)
        EXPECT_EQ(p->cuts[0].begin, c.begin) << trial;
        EXPECT_EQ(p->cuts[0].end, c.end) << trial;
        // after a minimum of lfemur.rx (flexion maximum) the hip extends: B first
        EXPECT_EQ(p->cuts[0].word().substr(0, 1), "B") << trial;
        table += fmt::format("| {} | {} | {:.0f} | [{}, {}) | {:.3f} |\n", trial, m.clip.frames, c.period_frames, c.begin, c.end,
                             static_cast<double>(c.frames()) / c.period_frames);
    }
    std::printf("%s", table.c_str());
}

}  // namespace
}  // namespace hal::measures
