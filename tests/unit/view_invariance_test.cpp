// States per viewpoint, the view-invariance measure and compactness
// (measures/view_invariance.hpp, measures/compactness.hpp) on cases whose
// answers follow from the definitions.
#include "measures/view_invariance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measures/compactness.hpp"

namespace hal::measures {
namespace {

constexpr double pi = std::numbers::pi;

ViewFunction function_of(std::vector<double> values) {
    ViewFunction f;
    f.degenerate.assign(values.size(), false);
    f.values = std::move(values);
    return f;
}

// sin over `periods` whole periods of 1 s, at 120 Hz: frames 0..120·periods.
std::vector<double> sine(int periods, double sign = 1) {
    std::vector<double> x;
    for (int k = 0; k <= 120 * periods; ++k) x.push_back(sign * std::sin(2 * pi * k / 120.0));
    return x;
}

// Four views, five instants (four-state), measured. Columns are instants:
// 3 of 4 agree; all differ; 2 and 2; 2 of the 3 views with a state agree
// (the fourth has none); no view has a state.
Cvi measured_four_by_five() {
    Cvi c;
    c.system = StateSystem::four;
    c.views = 4;
    c.frames = 5;
    const std::int8_t n = no_state;
    std::vector<std::vector<std::int8_t>> rows = {{0, 0, 0, 2, n}, {0, 1, 0, 2, n}, {0, 2, 1, 1, n}, {1, 3, 1, n, n}};
    for (const auto& r : rows) c.states.insert(c.states.end(), r.begin(), r.end());
    measure_invariance(c);
    return c;
}

TEST(ViewInvariance, KnownFractionsOfAStateMatrix) {
    Cvi c = measured_four_by_five();
    EXPECT_EQ(c.invariance[0], 0.75);
    EXPECT_EQ(c.invariance[1], 0.25);
    EXPECT_EQ(c.invariance[2], 0.5);
    EXPECT_EQ(c.invariance[3], 2.0 / 3);
    EXPECT_TRUE(std::isnan(c.invariance[4]));
    EXPECT_EQ(c.counted, (std::vector<std::size_t>{4, 4, 4, 3, 0}));
    EXPECT_DOUBLE_EQ(c.mean_invariance, (0.75 + 0.25 + 0.5 + 2.0 / 3) / 4);  // the empty instant left out
}

TEST(ViewInvariance, AllViewsCountedAViewWithoutStateDisagrees) {
    Cvi c = measured_four_by_five();
    EXPECT_EQ(c.invariance_all_views, (std::vector<double>{0.75, 0.25, 0.5, 0.5, 0}));
    EXPECT_DOUBLE_EQ(c.mean_invariance_all_views, (0.75 + 0.25 + 0.5 + 0.5 + 0) / 5);  // every instant counted
    EXPECT_EQ(c.invariance[3], 2.0 / 3);  // the other reading: the view without a state left out
}

TEST(ViewInvariance, AllViewsCountedEqualsTheMeasureWhenEveryViewHasAState) {
    Cvi c;
    c.system = StateSystem::two;
    c.views = 3;
    c.frames = 3;
    c.states = {0, 1, 0, 0, 1, 1, 1, 1, 0};
    measure_invariance(c);
    EXPECT_EQ(c.invariance_all_views, c.invariance);
    EXPECT_EQ(c.mean_invariance_all_views, c.mean_invariance);
    Cvi none;
    measure_invariance(none);
    EXPECT_TRUE(std::isnan(none.mean_invariance_all_views));
}

TEST(Compactness, SineHasEightSegmentsInTwoPeriods) {
    // sin from 0 over two periods: G R Y B G R Y B (extrema and inflections
    // every quarter period, 30 frames, far above the 50 ms artifact length);
    // rising/falling: G | RY | BG | RY | B, five runs. Two whole periods are
    // an exact harmonic of the low-pass's odd extension: kept.
    std::vector<ViewFunction> views = {function_of(sine(2))};
    Cvi four = cvi(views, 120, StateSystem::four), two = cvi(views, 120, StateSystem::two);
    EXPECT_EQ(four.compactness, std::vector<std::size_t>{8});
    EXPECT_EQ(two.compactness, std::vector<std::size_t>{5});
    EXPECT_EQ(four.mean_compactness, 8);
    EXPECT_EQ(two.mean_compactness, 5);
    // states inside each quarter: G, R, Y, B (0..3 = B, G, R, Y)
    EXPECT_EQ(four.state(0, 15), 1);
    EXPECT_EQ(four.state(0, 45), 2);
    EXPECT_EQ(four.state(0, 75), 3);
    EXPECT_EQ(four.state(0, 105), 0);
    EXPECT_EQ(two.state(0, 15), 0);
    EXPECT_EQ(two.state(0, 45), 1);
    EXPECT_EQ(two.state(0, 105), 0);
}

TEST(ViewInvariance, IdenticalFunctionsGiveOne) {
    std::vector<double> x;
    for (int k = 0; k < 400; ++k) x.push_back(std::sin(k / 17.0) + 0.4 * std::sin(k / 5.3) + 0.001 * k);
    std::vector<ViewFunction> views(6, function_of(x));
    for (StateSystem system : {StateSystem::two, StateSystem::four}) {
        Cvi c = cvi(views, 120, system);
        EXPECT_EQ(c.mean_invariance, 1);
        for (std::size_t k = 0; k < c.frames; ++k) {
            EXPECT_EQ(c.invariance[k], 1) << k;
            EXPECT_EQ(c.counted[k], 6u);
        }
        EXPECT_GT(c.compactness[0], 2u);
        for (std::size_t v = 1; v < 6; ++v) EXPECT_EQ(c.compactness[v], c.compactness[0]);
    }
}

TEST(ViewInvariance, ThreeOfFourAgree) {
    // the fourth view sees the mirror image: its velocity and acceleration
    // signs are the opposite ones at every frame (B<->R, G<->Y), so 3 of 4
    // agree everywhere in both systems
    std::vector<ViewFunction> views = {function_of(sine(3)), function_of(sine(3)), function_of(sine(3)),
                                       function_of(sine(3, -1))};
    for (StateSystem system : {StateSystem::two, StateSystem::four}) {
        Cvi c = cvi(views, 120, system);
        EXPECT_EQ(c.mean_invariance, 0.75);
        for (std::size_t k = 0; k < c.frames; ++k) {
            EXPECT_EQ(c.invariance[k], 0.75) << k;
            std::int8_t s = c.state(0, k), mirror = c.state(3, k);
            EXPECT_EQ(mirror, system == StateSystem::two ? 1 - s : (s + 2) % 4) << k;
        }
    }
}

TEST(ViewInvariance, DegenerateFramesAreLeftOut) {
    // view 3 is degenerate at frames 40..50 (phases 120°..150°, inside one
    // falling, decelerating segment R) and holds garbage there. Bridged by
    // the chord of a concave arc, its curve keeps the signs of the others
    // (unfiltered here, so that nothing spreads): every instant has
    // invariance 1, over 3 views at 40..50.
    std::vector<double> garbage = sine(2);
    for (int k = 40; k <= 50; ++k) garbage[k] = 1e6 * ((k % 2) ? 1 : -1);
    ViewFunction bad = function_of(garbage);
    for (int k = 40; k <= 50; ++k) bad.degenerate[k] = true;
    std::vector<ViewFunction> views = {function_of(sine(2)), function_of(sine(2)), function_of(sine(2)), bad};
    ViewInvarianceOptions o;
    o.lowpass = std::nullopt;
    Cvi c = cvi(views, 120, StateSystem::four, o);
    for (std::size_t k = 0; k < c.frames; ++k) {
        EXPECT_EQ(c.invariance[k], 1) << k;
        EXPECT_EQ(c.counted[k], k >= 40 && k <= 50 ? 3u : 4u) << k;
        EXPECT_EQ(c.state(3, k), k >= 40 && k <= 50 ? no_state : c.state(0, k)) << k;
    }
    EXPECT_EQ(c.compactness, (std::vector<std::size_t>{8, 8, 8, 8}));
    // the same garbage, not marked, changes the fourth view's states
    views[3].degenerate.assign(views[3].values.size(), false);
    Cvi d = cvi(views, 120, StateSystem::four, o);
    EXPECT_LT(d.mean_invariance, 1);
    EXPECT_NE(d.compactness[3], 8u);
}

TEST(ViewInvariance, ViewsWithoutStates) {
    // a constant view has no segments: no states, compactness 0, out of the
    // means; instants where no view has a state are NaN and out of the mean
    ViewFunction a = function_of(sine(2));
    for (int k = 0; k < 10; ++k) a.degenerate[k] = true;
    std::vector<ViewFunction> views = {a, function_of(std::vector<double>(241, 3.5))};
    Cvi c = cvi(views, 120, StateSystem::two);
    EXPECT_EQ(c.compactness, (std::vector<std::size_t>{5, 0}));
    EXPECT_EQ(c.mean_compactness, 5);
    for (std::size_t k = 0; k < c.frames; ++k) {
        EXPECT_EQ(c.state(1, k), no_state);
        if (k < 10) {
            EXPECT_TRUE(std::isnan(c.invariance[k])) << k;
        } else {
            EXPECT_EQ(c.invariance[k], 1) << k;
        }
    }
    EXPECT_EQ(c.mean_invariance, 1);
    // rounding-sized wiggles are a constant too
    std::vector<double> wiggle(241, 3.5);
    for (std::size_t k = 0; k < wiggle.size(); k += 2) wiggle[k] += 3.5 * 1e-12;
    Cvi w = cvi(std::vector<ViewFunction>{function_of(wiggle)}, 120, StateSystem::four);
    EXPECT_EQ(w.compactness, std::vector<std::size_t>{0});
    std::vector<ViewFunction> none = {function_of(std::vector<double>(50, 1))};
    Cvi e = cvi(none, 120, StateSystem::four);
    EXPECT_TRUE(std::isnan(e.mean_invariance));
    EXPECT_TRUE(std::isnan(e.mean_compactness));
}

TEST(ViewInvariance, PointOscillatingOnTheRingsAxisLooksTheSameFromEveryCamera) {
    // a point moving up and down through the target, on the ring's axis: by
    // the ring's symmetry every camera sees the same image, so the measure is
    // 1 at every instant, in both systems
    std::vector<Trajectory> t(1);
    for (int k = 0; k <= 360; ++k) {
        double s = k / 120.0;
        t[0].push_back({0.2, 1 + 0.3 * std::sin(2 * pi * s) + 0.1 * std::sin(2 * pi * 2.5 * s), -0.7});
    }
    CameraRingOptions o;
    o.count = 8;
    CameraRing ring = camera_ring(t, o);
    std::vector<ViewFunction> views;
    for (const Camera& c : ring.cameras) views.push_back(external_function(c, t[0], 120));
    for (StateSystem system : {StateSystem::two, StateSystem::four}) {
        Cvi c = cvi(views, 120, system);
        EXPECT_EQ(c.mean_invariance, 1);
        EXPECT_GT(c.compactness[0], 2u);
        for (std::size_t v = 1; v < c.views; ++v) EXPECT_EQ(c.compactness[v], c.compactness[0]);
    }
}

TEST(Compactness, SegmentsPerTrackOfAnAction) {
    checked::Action a;
    auto track = [](const char* joint, checked::TrackForm form, std::vector<Kineteme> word) {
        checked::Track t;
        t.joint = joint;
        t.channel = "rx";
        t.form = form;
        t.word = std::move(word);
        return t;
    };
    using enum Kineteme;
    a.tracks.push_back(track("lfemur", checked::TrackForm::quantitative, {B, G, R}));
    a.tracks.push_back(track("root", checked::TrackForm::constant, {}));
    a.tracks.push_back(track("ltibia", checked::TrackForm::qualitative, {B, G, R, Y, B}));
    Compactness c = compactness(a);
    ASSERT_EQ(c.dofs.size(), 3u);
    EXPECT_EQ(c.dofs[0].segments, 3u);
    EXPECT_EQ(c.dofs[1].segments, 0u);
    EXPECT_EQ(c.dofs[2].segments, 5u);
    EXPECT_EQ(c.dofs[2].joint, "ltibia");
    EXPECT_EQ(c.total, 8u);
    EXPECT_EQ(c.mean, 4);
    EXPECT_TRUE(std::isnan(compactness(checked::Action{}).mean));
}

}  // namespace
}  // namespace hal::measures
