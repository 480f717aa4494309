// The whole-track minimum-jerk synthesis: border equalities, sign conditions
// inside every atom, continuity at every border (or a note saying it was
// given up), optimality against closed-form references, and properties on
// thousands of random tracks.
#include "compiler/smooth_synthesis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "grammar/checker.hpp"
#include "random_script.hpp"

namespace hal::compiler {
namespace {

using K = Kineteme;
constexpr double rate = 120;
constexpr double eps = std::numeric_limits<double>::epsilon();

struct Spec {
    K kineteme;
    double frames;
    double displacement;
};

checked::Track track_of(double initial, const std::vector<Spec>& specs) {
    checked::Track t;
    t.joint = "j";
    t.channel = "Xrotation";
    t.initial = initial;
    for (const Spec& s : specs) {
        t.atoms.push_back({s.kineteme, s.frames, s.displacement});
        t.word.push_back(s.kineteme);
    }
    return t;
}

bool has_note(const std::vector<SynthesisNote>& notes, std::size_t atom, const std::string& text) {
    for (const SynthesisNote& n : notes)
        if (n.atom == atom && n.what.find(text) != std::string::npos) return true;
    return false;
}

struct Outcome {
    int c1_relaxed = 0, c2_relaxed = 0, fallbacks = 0;
    int hold_borders = 0;  // borders next to a hold (rest on both sides)
};

// The derivatives a border between two atoms sets to 0 on the moving side:
// {1} at an extremum, {2} at an inflection, {1, 2} next to a hold (rest).
std::vector<int> border_zeros(K from, K to) {
    if (is_hold(from) || is_hold(to)) return {1, 2};
    return {velocity_sign(from) != velocity_sign(to) ? 1 : 2};
}

// Everything smooth_curve promises about `curve`, with `notes` its notes.
Outcome expect_valid(const checked::Track& track, double r, const SmoothOptions& options, const TrackCurve& curve,
                     const std::vector<SynthesisNote>& notes, const std::string& context) {
    Outcome outcome;
    const auto& atoms = track.atoms;
    EXPECT_EQ(curve.pieces.size(), atoms.size()) << context;
    if (curve.pieces.size() != atoms.size()) return outcome;
    for (const SynthesisNote& n : notes) {
        bool c1 = n.what.find("(C1 relaxed)") != std::string::npos, c2 = n.what.find("(C2 relaxed)") != std::string::npos;
        // A coupling given up because a block's QP failed after the
        // propagation found it feasible is a fallback too: never expected.
        bool trouble = n.what.find("rounding trouble") != std::string::npos || n.what.find("no solution") != std::string::npos;
        outcome.c1_relaxed += c1, outcome.c2_relaxed += c2, outcome.fallbacks += trouble || (!c1 && !c2);
        EXPECT_LT(n.atom, atoms.size()) << context;
        if (n.atom >= atoms.size()) continue;
        // Nothing is ever given up at a hold or at its borders: both sides are at rest.
        EXPECT_FALSE(is_hold(atoms[n.atom].kineteme)) << context << ": " << n.what;
        EXPECT_FALSE((c1 || c2) && n.atom > 0 && is_hold(atoms[n.atom - 1].kineteme)) << context << ": " << n.what;
        if ((c1 || c2) && n.atom > 0) {
            bool extremum = velocity_sign(atoms[n.atom - 1].kineteme) != velocity_sign(atoms[n.atom].kineteme);
            EXPECT_EQ(c2, extremum) << context << ": " << n.what;
            EXPECT_GE(options.continuity, c2 ? 2 : 1) << context << ": " << n.what;
        }
    }
    double start_value = track.initial, frames_before = 0;
    for (std::size_t k = 0; k < atoms.size(); ++k) {
        const Piece& p = curve.pieces[k];
        std::string at = context + ", atom " + std::to_string(k);
        for (double c : p.c) EXPECT_TRUE(std::isfinite(c)) << at;
        double T = atoms[k].frames / r, D = atoms[k].displacement;
        EXPECT_EQ(p.duration, T) << at;
        EXPECT_DOUBLE_EQ(p.start, frames_before / r) << at;
        frames_before += atoms[k].frames;
        if (is_hold(atoms[k].kineteme)) {  // the value, exactly, and nothing else
            EXPECT_EQ(p.c[0], start_value) << at;
            for (int i = 1; i <= 4; ++i) EXPECT_EQ(p.c[i], 0) << at << " c" << i;
            if (k + 1 < atoms.size()) {
                EXPECT_EQ(curve.pieces[k + 1].value(0), start_value) << at;
            }
            outcome.hold_borders += (k > 0) + (k + 1 < atoms.size());
            continue;
        }
        double value_tol = 1e-9 * std::abs(D) + 8 * eps * (std::abs(start_value) + std::abs(D));
        EXPECT_NEAR(p.value(0), start_value, value_tol) << at;
        EXPECT_NEAR(p.value(T), start_value + D, value_tol) << at;
        double v = std::abs(D) / T, a = v / T;
        // border zeros (both derivatives next to a hold: 1e-9 of D/T and D/T²)
        if (k > 0) {
            for (int order : border_zeros(atoms[k - 1].kineteme, atoms[k].kineteme)) {
                EXPECT_LE(std::abs(p.derivative(order, 0)), 1e-9 * (order == 1 ? v : a)) << at << " start x^(" << order << ")";
            }
        }
        if (k + 1 < atoms.size()) {
            for (int order : border_zeros(atoms[k].kineteme, atoms[k + 1].kineteme)) {
                EXPECT_LE(std::abs(p.derivative(order, T)), 1e-9 * (order == 1 ? v : a)) << at << " end x^(" << order << ")";
            }
        }
        // the paper's imagined neighbours at the track's ends
        bool speeding = velocity_sign(atoms[k].kineteme) * acceleration_sign(atoms[k].kineteme) > 0;
        if (k == 0 && !options.free_ends) {
            EXPECT_LE(std::abs(p.derivative(speeding ? 1 : 2, 0)), 1e-9 * (speeding ? v : a)) << at << " track start";
        }
        if (k + 1 == atoms.size() && !options.free_ends) {
            EXPECT_LE(std::abs(p.derivative(speeding ? 2 : 1, T)), 1e-9 * (speeding ? a : v)) << at << " track end";
        }
        // signs at 100 interior points
        int vs = velocity_sign(atoms[k].kineteme), as = acceleration_sign(atoms[k].kineteme);
        int wrong = 0;
        for (int i = 1; i <= 100; ++i) {
            double tau = T * i / 101.0;
            wrong += !(vs * p.derivative(1, tau) > 0) + !(as * p.derivative(2, tau) > 0);
        }
        EXPECT_EQ(wrong, 0) << at;
        // continuity with the next atom (next to a hold: C², checked above)
        if (k + 1 < atoms.size() && !is_hold(atoms[k + 1].kineteme)) {
            const Piece& q = curve.pieces[k + 1];
            double D1 = atoms[k + 1].displacement, T1 = atoms[k + 1].frames / r;
            double v1 = std::abs(D1) / T1, a1 = v1 / T1;
            EXPECT_NEAR(p.value(T), q.value(0), 2 * value_tol + 8 * eps * std::abs(D1)) << at;
            bool extremum = velocity_sign(atoms[k].kineteme) != velocity_sign(atoms[k + 1].kineteme);
            if (!extremum && options.continuity >= 1 && !has_note(notes, k + 1, "(C1 relaxed)")) {
                EXPECT_LE(std::abs(p.derivative(1, T) - q.derivative(1, 0)), 1e-9 * std::max(v, v1)) << at << " C1";
            }
            if (extremum && options.continuity >= 2 && !has_note(notes, k + 1, "(C2 relaxed)")) {
                EXPECT_LE(std::abs(p.derivative(2, T) - q.derivative(2, 0)), 1e-9 * std::max(a, a1)) << at << " C2";
            }
        }
        start_value += D;
    }
    return outcome;
}

Outcome synthesize_and_check(const checked::Track& track, const SmoothOptions& options, const std::string& context,
                             TrackCurve* out = nullptr) {
    std::vector<SynthesisNote> notes;
    TrackCurve curve = smooth_curve(track, rate, options, &notes);
    Outcome o = expect_valid(track, rate, options, curve, notes, context);
    if (out) *out = curve;
    return o;
}

// ---- the paper-style per-atom reference (paper_synthesis.hpp's closed forms,
// recomputed here): extremum-inflection rows at α = 48/19, inflection-
// inflection rows at c = 12 × 0.4, a missing neighbour being the only one
// possible or, when there are two, the extremum.

using Shape = std::array<double, 5>;

Shape reflect(const Shape& q) {  // 1 - q(1 - u)
    static constexpr double C[5][5] = {{1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
    Shape p{};
    for (int j = 0; j <= 4; ++j) {
        double sum = 0;
        for (int i = j; i <= 4; ++i) sum += q[i] * C[i][j];
        p[j] = j % 2 == 0 ? -sum : sum;
    }
    p[0] += 1;
    return p;
}

Shape convex_row(bool extremum_start) {
    if (extremum_start) {
        double alpha = 48.0 / 19, beta = 12 - 4 * alpha;
        return {0, 0, alpha / 2, (beta - alpha) / 6, -beta / 12};
    }
    double c = 12 * 0.4;
    return {0, 1 - c / 12, 0, c / 6, -c / 12};
}

TrackCurve paper_reference(const checked::Track& track) {
    TrackCurve curve;
    double value = track.initial, frames = 0;
    const auto& atoms = track.atoms;
    for (std::size_t k = 0; k < atoms.size(); ++k) {
        K kin = atoms[k].kineteme;
        bool convex = velocity_sign(kin) * acceleration_sign(kin) > 0;
        bool start_extremum = k == 0 ? convex : velocity_sign(atoms[k - 1].kineteme) != velocity_sign(kin);
        bool end_extremum = k + 1 == atoms.size() ? !convex : velocity_sign(kin) != velocity_sign(atoms[k + 1].kineteme);
        Shape a = convex ? convex_row(start_extremum) : reflect(convex_row(end_extremum));
        Piece p;
        p.start = frames / rate;
        p.duration = atoms[k].frames / rate;
        double D = atoms[k].displacement;
        p.c = {value, D * a[1] / p.duration, D * a[2] / std::pow(p.duration, 2), D * a[3] / std::pow(p.duration, 3),
               D * a[4] / std::pow(p.duration, 4)};
        curve.pieces.push_back(p);
        value += D;
        frames += atoms[k].frames;
    }
    return curve;
}

// Whether a curve is C¹ at inflections and C² at extrema (to 1e-9).
bool smooth_at_borders(const checked::Track& track, const TrackCurve& curve) {
    for (std::size_t k = 0; k + 1 < track.atoms.size(); ++k) {
        const Piece &p = curve.pieces[k], &q = curve.pieces[k + 1];
        bool extremum = velocity_sign(track.atoms[k].kineteme) != velocity_sign(track.atoms[k + 1].kineteme);
        int order = extremum ? 2 : 1;
        double left = p.derivative(order, p.duration), right = q.derivative(order, 0);
        if (std::abs(left - right) > 1e-9 * std::max(std::abs(left), std::abs(right))) return false;
    }
    return true;
}

const K B = K::B, G = K::G, R = K::R, Y = K::Y;

// ---------------------------------------------------------------------------

// Table 1's eight (previous, current, next) cases, with neighbours of equal
// mean speed: every condition holds and nothing needs relaxing.
TEST(SmoothSynthesis, TheEightThreeAtomCases) {
    const K cases[8][3] = {{Y, B, G}, {G, B, G}, {B, G, R}, {B, G, B}, {G, R, Y}, {Y, R, Y}, {R, Y, B}, {R, Y, R}};
    for (const auto& c : cases) {
        std::vector<Spec> specs;
        for (K k : c) specs.push_back({k, 24, velocity_sign(k) * 6.0});
        checked::Track track = track_of(-5, specs);
        std::string name = {to_char(c[0]), to_char(c[1]), to_char(c[2])};
        for (int setting = 0; setting < 4; ++setting) {
            SmoothOptions options;
            options.continuity = 1 + setting % 2;
            options.free_ends = setting >= 2;
            int continuity = options.continuity;
            TrackCurve curve;
            Outcome o = synthesize_and_check(track, options, name, &curve);
            EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0)
                << name << " continuity " << continuity << (options.free_ends ? ", free ends" : "");
            // Table 1's border signs for the middle atom: where one derivative
            // is 0, the other has the kineteme's sign, clearly (margin 0.1).
            const Piece& p = curve.pieces[1];
            double T = p.duration, v = 6 / T, a = v / T;
            for (double tau : {0.0, T}) {
                K other = tau == 0 ? c[0] : c[2];
                bool extremum = velocity_sign(other) != velocity_sign(c[1]);
                if (extremum) {
                    EXPECT_GT(acceleration_sign(c[1]) * p.derivative(2, tau), 0.1 * a) << name << " at " << tau;
                } else {
                    EXPECT_GT(velocity_sign(c[1]) * p.derivative(1, tau), 0.1 * v) << name << " at " << tau;
                }
            }
        }
    }
}

// A track's ends are free: the first atom need not start from rest nor the
// last come to rest, and their signs hold up to the ends.
// By default a track's ends get the paper's imagined neighbours: it starts
// from rest before a first B (its only possible predecessors being Y and G,
// the extremum is chosen) and comes to rest after a last Y; a first G starts
// at an inflection (its only predecessor is B), a last B ends at one.
TEST(SmoothSynthesis, TrackEndsGetThePapersNeighbours) {
    TrackCurve curve;
    Outcome o = synthesize_and_check(track_of(0, {{B, 30, 10}, {G, 30, 10}, {R, 30, -10}, {Y, 30, -10}}), {}, "BGRY", &curve);
    EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0);
    EXPECT_NEAR(curve.pieces.front().derivative(1, 0), 0, 1e-12);
    EXPECT_NEAR(curve.pieces.back().derivative(1, curve.pieces.back().duration), 0, 1e-12);
    o = synthesize_and_check(track_of(0, {{G, 30, 10}, {B, 30, 10}}), {}, "GB", &curve);
    EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0);
    EXPECT_NEAR(curve.pieces.front().derivative(2, 0), 0, 1e-12);
    EXPECT_NEAR(curve.pieces.back().derivative(2, curve.pieces.back().duration), 0, 1e-12);
}

// With free_ends, the first atom need not start from rest nor the last come
// to rest, and their signs hold up to the ends.
TEST(SmoothSynthesis, FreeEndsImposeNothing) {
    checked::Track track = track_of(0, {{B, 30, 10}, {G, 30, 10}, {R, 30, -10}, {Y, 30, -10}});
    TrackCurve curve;
    SmoothOptions free;
    free.free_ends = true;
    Outcome o = synthesize_and_check(track, free, "BGRY", &curve);
    EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0);
    const Piece &first = curve.pieces.front(), &last = curve.pieces.back();
    EXPECT_GT(first.derivative(1, 0), 0.05 * 10 / first.duration);  // B: moving at the start
    EXPECT_GT(first.derivative(2, 0), 0);
    EXPECT_LT(last.derivative(1, last.duration), -0.05 * 10 / last.duration);  // Y: still moving at the end
    EXPECT_GT(last.derivative(2, last.duration), 0);
}

// A lone atom: every zero-jerk parabola through its end values qualifies;
// the tie-break picks the least acceleration, the margin: q'' = ±margin.
TEST(SmoothSynthesis, SingleAtomWithFreeEndsIsTheFlattestParabola) {
    SmoothOptions free;
    free.free_ends = true;
    for (K k : {B, G, R, Y}) {
        double D = velocity_sign(k) * 8.0, T = 40 / rate;
        checked::Track track = track_of(3, {{k, 40, D}});
        TrackCurve curve;
        Outcome o = synthesize_and_check(track, free, std::string(1, to_char(k)), &curve);
        EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0);
        double sigma = velocity_sign(k) * acceleration_sign(k);  // q'' sign
        double half = sigma * 0.1 / 2;                         // q = u + half (u² - u)
        const Piece& p = curve.pieces[0];
        EXPECT_NEAR(p.c[0], 3, 1e-12);
        EXPECT_NEAR(p.c[1] * T / D, 1 - half, 1e-6);
        EXPECT_NEAR(p.c[2] * T * T / D, half, 1e-6);
        EXPECT_NEAR(p.c[3] * T * T * T / D, 0, 1e-6);
        EXPECT_NEAR(p.c[4] * T * T * T * T / D, 0, 1e-6);
    }
}

// A lone atom between the paper's imagined neighbours (an extremum and an
// inflection) has one free parameter; its minimum-jerk value is inside the
// feasible interval: p'' = (1 - u)(α + (12 - 4α) u) with α = 48/19, the
// paper's own optimum (paper_synthesis.hpp).
TEST(SmoothSynthesis, SingleAtomIsThePapersExtremumInflectionOptimum) {
    Shape convex = convex_row(true);
    for (K k : {B, G, R, Y}) {
        double D = velocity_sign(k) * 8.0, T = 40 / rate;
        TrackCurve curve;
        Outcome o = synthesize_and_check(track_of(3, {{k, 40, D}}), {}, std::string(1, to_char(k)), &curve);
        EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0);
        bool speeding = velocity_sign(k) * acceleration_sign(k) > 0;
        Shape expected = speeding ? convex : reflect(convex);
        for (int i = 1; i <= 4; ++i)
            EXPECT_NEAR(curve.pieces[0].c[i] * std::pow(T, i) / D, expected[i], 1e-6) << to_char(k) << " a" << i;
    }
}

// Atoms of one frame at 120 fps and of ten seconds, alone and mixed.
TEST(SmoothSynthesis, VeryShortAndVeryLongAtoms) {
    std::vector<std::vector<Spec>> tracks = {
        {{B, 1, 0.5}},
        {{G, 1200, 40}},
        {{B, 1, 0.5}, {G, 1, 0.5}, {R, 1, -0.5}, {Y, 1, -0.5}, {B, 1, 0.5}},
        {{B, 1200, 30}, {G, 1200, 30}, {R, 1200, -30}, {Y, 1200, -30}},
        {{B, 1, 0.5}, {G, 1200, 30}, {R, 1, -0.5}, {Y, 1200, -30}, {B, 1, 0.5}},
        {{Y, 1200, -30}, {B, 1, 0.01}, {G, 1, 0.01}, {B, 1200, 50}, {G, 1, 0.01}},
    };
    for (std::size_t i = 0; i < tracks.size(); ++i)
        for (int continuity : {0, 1, 2}) {
            SmoothOptions options;
            options.continuity = continuity;
            Outcome o = synthesize_and_check(track_of(1, tracks[i]), options, "track " + std::to_string(i));
            EXPECT_EQ(o.fallbacks, 0) << i;
        }
}

// Free ends; Y B G R with equal durations, |D_Y| = |D_R| = 24/19 D_B, D_B = D_G: the
// per-atom minimum-jerk fit (Y and R parabolas, B and G the paper's
// extremum-inflection optimum, b4 = 3/19) is C² everywhere, so it is the
// whole-track optimum too, and the QP must find it.
TEST(SmoothSynthesis, FindsThePerAtomOptimumWhereThatIsC2) {
    double d = 6, T = 30 / rate;
    checked::Track track = track_of(0, {{Y, 30, -24.0 / 19 * d}, {B, 30, d}, {G, 30, d}, {R, 30, -24.0 / 19 * d}});
    TrackCurve curve;
    SmoothOptions free;
    free.free_ends = true;
    Outcome o = synthesize_and_check(track, free, "YBGR", &curve);
    EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0);
    Shape g_shape = {0, 30.0 / 19, 0, -14.0 / 19, 3.0 / 19};
    const Shape expected[4] = {{0, 2, -1, 0, 0}, reflect(g_shape), g_shape, {0, 0, 1, 0, 0}};
    for (int k = 0; k < 4; ++k) {
        double D = track.atoms[k].displacement;
        for (int i = 1; i <= 4; ++i)
            EXPECT_NEAR(curve.pieces[k].c[i] * std::pow(T, i) / D, expected[k][i], 1e-6) << "atom " << k << " a" << i;
    }
    SmoothOptions alone = free;
    alone.continuity = 0;
    TrackCurve per_atom = smooth_curve(track, rate, alone);
    EXPECT_NEAR(total_jerk(curve), total_jerk(per_atom), 1e-6 * total_jerk(per_atom));
}

// Where the paper's fit is itself C¹ at inflections and C² at extrema, it is
// a feasible point of the smooth problem, so the smooth optimum's jerk is no
// larger. (Elsewhere the paper fit's velocity jumps: an infinite jerk, not
// comparable.)
TEST(SmoothSynthesis, JerkNotAboveThePaperFitWhereThatFitIsSmooth) {
    std::vector<std::vector<Spec>> tracks = {
        {{B, 30, 9}, {G, 30, 9}, {R, 30, -9}, {Y, 30, -9}, {B, 30, 9}, {G, 30, 9}, {R, 30, -9}, {Y, 30, -9}},
        {{G, 20, 4}, {B, 20, 4}, {G, 20, 4}, {B, 20, 4}, {G, 20, 4}, {B, 20, 4}},
        {{B, 30, 5}, {G, 30, 5}},
        {{Y, 30, -5}},
    };
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        checked::Track track = track_of(0, tracks[i]);
        TrackCurve reference = paper_reference(track);
        ASSERT_TRUE(smooth_at_borders(track, reference)) << "track " << i << ": the reference must be feasible";
        for (bool free_ends : {false, true}) {
            SmoothOptions options;
            options.free_ends = free_ends;
            TrackCurve curve;
            synthesize_and_check(track, options, "track " + std::to_string(i), &curve);
            EXPECT_LE(total_jerk(curve), total_jerk(reference) * (1 + 1e-9)) << "track " << i;
        }
    }
    // The oscillation's rows are all extremum-inflection ones, where the
    // paper's parameter is the per-atom optimum: with the paper's ends, the
    // smooth problem is the per-atom one plus couplings this fit meets, so
    // the two coincide.
    checked::Track oscillation = track_of(0, tracks[0]);
    EXPECT_NEAR(total_jerk(smooth_curve(oscillation, rate)), total_jerk(paper_reference(oscillation)),
                1e-6 * total_jerk(paper_reference(oscillation)));
}

// Mean speeds 3:1 across an inflection between an extremum-inflection B and
// an inflection-extremum G: B can reach its inflection only at 4/3..2 of its
// mean speed and G leave it only at 4/3..2 of its own, so C¹ is impossible.
TEST(SmoothSynthesis, ImpossibleC1IsRelaxedAndReported) {
    checked::Track track = track_of(0, {{Y, 20, -2}, {B, 20, 2}, {G, 20, 6}, {R, 20, -6}});
    std::vector<SynthesisNote> notes;
    TrackCurve curve = smooth_curve(track, rate, {}, &notes);
    Outcome o = expect_valid(track, rate, {}, curve, notes, "YBGR 1:3");
    EXPECT_TRUE(has_note(notes, 2, "(C1 relaxed)"));
    EXPECT_EQ(o.c1_relaxed, 1);
    EXPECT_EQ(o.fallbacks, 0);
    const Piece &b = curve.pieces[1], &g = curve.pieces[2];
    EXPECT_GT(std::abs(b.derivative(1, b.duration) - g.derivative(1, 0)), 0.1 * 2 / b.duration);
}

// G ends at its maximum with |x''| ≤ 4 D_G/T², R leaves it with |x''| ≥
// margin × |D_R|/T²: with |D_R| = 100 D_G no acceleration is common, while
// C¹ (the free ends' B and Y adapt) still holds. Only C² is given up, and
// only with continuity 2.
TEST(SmoothSynthesis, ImpossibleC2IsRelaxedBeforeC1) {
    checked::Track track = track_of(0, {{B, 20, 1}, {G, 20, 1}, {R, 20, -100}, {Y, 20, -100}});
    std::vector<SynthesisNote> notes;
    TrackCurve curve = smooth_curve(track, rate, {}, &notes);
    Outcome o = expect_valid(track, rate, {}, curve, notes, "BGRY 1:100");
    EXPECT_TRUE(has_note(notes, 2, "(C2 relaxed)"));
    EXPECT_EQ(o.c2_relaxed, 1);
    EXPECT_EQ(o.c1_relaxed, 0);
    SmoothOptions c1;
    c1.continuity = 1;
    notes.clear();
    curve = smooth_curve(track, rate, c1, &notes);
    expect_valid(track, rate, c1, curve, notes, "BGRY 1:100, C1");
    EXPECT_TRUE(notes.empty());
}

std::vector<checked::Track> random_tracks(std::size_t count) {
    std::vector<checked::Track> tracks;
    test::RandomScript generator(20240611);
    while (tracks.size() < count) {
        SourceFile file("r.hal", generator.next());
        Diagnostics d;
        auto script = parse_and_check(file, d);
        if (!script) throw std::logic_error("the generator made an invalid script");
        for (const auto& action : script->actions)
            for (const auto& t : action.tracks)
                if (t.form == checked::TrackForm::quantitative && tracks.size() < count) tracks.push_back(t);
    }
    return tracks;
}

// 2,000 random valid tracks: finite, exact at the borders, signed inside,
// continuous wherever no note says otherwise, C² given up before C¹ (the C¹
// decisions do not depend on whether C² is asked for), no fallback.
TEST(SmoothSynthesis, RandomTracksKeepEveryPromise) {
    std::vector<checked::Track> tracks = random_tracks(2000);
    int c1 = 0, c2 = 0, borders = 0;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        std::string name = "random track " + std::to_string(i);
        std::vector<SynthesisNote> notes1, notes2;
        SmoothOptions one;
        one.continuity = 1;
        TrackCurve curve1 = smooth_curve(tracks[i], rate, one, &notes1);
        TrackCurve curve2 = smooth_curve(tracks[i], rate, {}, &notes2);
        Outcome o1 = expect_valid(tracks[i], rate, one, curve1, notes1, name + " (C1)");
        Outcome o2 = expect_valid(tracks[i], rate, {}, curve2, notes2, name);
        SmoothOptions free;
        free.free_ends = true;
        std::vector<SynthesisNote> notes3;
        TrackCurve curve3 = smooth_curve(tracks[i], rate, free, &notes3);
        EXPECT_EQ(expect_valid(tracks[i], rate, free, curve3, notes3, name + " (free ends)").fallbacks, 0) << name;
        EXPECT_EQ(o1.fallbacks + o2.fallbacks, 0) << name;
        EXPECT_EQ(o1.c2_relaxed, 0) << name;
        EXPECT_EQ(o1.c1_relaxed, o2.c1_relaxed) << name;
        for (const SynthesisNote& n : notes1) EXPECT_TRUE(has_note(notes2, n.atom, "(C1 relaxed)")) << name;
        c1 += o2.c1_relaxed, c2 += o2.c2_relaxed;
        borders += static_cast<int>(tracks[i].atoms.size()) - 1;
        if (::testing::Test::HasFailure()) break;
    }
    // The generator's neighbours differ in mean speed by up to 3,000 times,
    // far beyond the factor ~2 quartics can bridge, so both kinds of
    // relaxation happen often (measured: 62% of inflections, 30% of
    // extrema); still, a good part of the borders stays smooth.
    EXPECT_GT(c1, 0);
    EXPECT_GT(c2, 0);
    EXPECT_GT(borders - c1 - c2, borders / 3);
}

// More constraints, more jerk: the per-atom fit (continuity 0), C¹ and C²
// solve nested problems (the same sign constraints, more couplings), so
// their jerks are ordered, up to the tie-break's 1e-8.
TEST(SmoothSynthesis, JerkGrowsWithContinuity) {
    std::vector<checked::Track> tracks = random_tracks(300);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        double jerk[3], scale = 0;
        for (const auto& a : tracks[i].atoms) scale += a.displacement * a.displacement / std::pow(a.frames / rate, 5);
        for (int c = 0; c < 3; ++c) {
            SmoothOptions options;
            options.continuity = c;
            jerk[c] = total_jerk(smooth_curve(tracks[i], rate, options));
        }
        EXPECT_LE(jerk[0], jerk[1] + 1e-6 * (jerk[1] + scale)) << "track " << i;
        EXPECT_LE(jerk[1], jerk[2] + 1e-6 * (jerk[2] + scale)) << "track " << i;
    }
}

// Wide ranges: durations from 1e-4 to 1e4 frames, displacements from 1e-6
// to 1e6, up to 60 atoms. Nothing breaks, nothing is NaN.
TEST(SmoothSynthesis, RandomTracksOverWideRanges) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> exponent(-1, 1);
    const K next[4][2] = {{G, G}, {B, R}, {Y, Y}, {R, B}};  // successors of B, G, R, Y
    for (int trial = 0; trial < 300; ++trial) {
        int n = std::uniform_int_distribution<int>(1, 60)(rng);
        K k = static_cast<K>(std::uniform_int_distribution<int>(0, 3)(rng));
        std::vector<Spec> specs;
        for (int i = 0; i < n; ++i) {
            specs.push_back({k, std::pow(10.0, 4 * exponent(rng)), velocity_sign(k) * std::pow(10.0, 6 * exponent(rng))});
            k = next[static_cast<int>(k)][std::uniform_int_distribution<int>(0, 1)(rng)];
        }
        SmoothOptions options;
        options.free_ends = trial % 2 == 1;
        Outcome o = synthesize_and_check(track_of(1e3 * exponent(rng), specs), options, "wide track " + std::to_string(trial));
        EXPECT_EQ(o.fallbacks, 0) << trial;
        if (::testing::Test::HasFailure()) break;
    }
}

// Durations whose coefficients leave the double range: the paper's straight
// line, a note, and the neighbours are still synthesized.
TEST(SmoothSynthesis, UnrepresentableAtomsBecomeLines) {
    checked::Track track = track_of(0, {{B, 20, 1}, {G, 1e-200, 1e9}, {R, 20, -5}});
    std::vector<SynthesisNote> notes;
    TrackCurve curve = smooth_curve(track, rate, {}, &notes);
    ASSERT_EQ(curve.pieces.size(), 3u);
    for (const Piece& p : curve.pieces)
        for (double c : p.c) EXPECT_TRUE(std::isfinite(c));
    EXPECT_TRUE(has_note(notes, 1, "straight line"));
    EXPECT_EQ(curve.pieces[1].c[2], 0);
    EXPECT_NEAR(curve.pieces[2].value(0), 1e9 + 1, 1e-6);
}

TEST(SmoothSynthesis, ConstantTrackHasNoPieces) {
    checked::Track track;
    track.form = checked::TrackForm::constant;
    track.initial = 2.5;
    TrackCurve curve = smooth_curve(track, rate);
    EXPECT_TRUE(curve.pieces.empty());
    EXPECT_EQ(curve.value(1.0), 2.5);
}

TEST(SmoothSynthesis, RejectsWhatTheContractExcludes) {
    checked::Track good = track_of(0, {{B, 10, 1}, {G, 10, 1}});
    auto with = [](auto change) {
        SmoothOptions o;
        change(o);
        return o;
    };
    EXPECT_THROW(smooth_curve(good, 0), std::invalid_argument);
    EXPECT_THROW(smooth_curve(good, rate, with([](SmoothOptions& o) { o.continuity = 3; })), std::invalid_argument);
    EXPECT_THROW(smooth_curve(good, rate, with([](SmoothOptions& o) { o.sign_points = 3; })), std::invalid_argument);
    EXPECT_THROW(smooth_curve(good, rate, with([](SmoothOptions& o) { o.margin = 0; })), std::invalid_argument);
    EXPECT_THROW(smooth_curve(good, rate, with([](SmoothOptions& o) { o.margin = 0.6; })), std::invalid_argument);
    EXPECT_THROW(smooth_curve(track_of(0, {{B, 10, -1}}), rate), std::invalid_argument);
    EXPECT_THROW(smooth_curve(track_of(0, {{B, 10, 1}, {Y, 10, -1}}), rate), std::invalid_argument);
    EXPECT_THROW(smooth_curve(track_of(0, {{B, 0, 1}}), rate), std::invalid_argument);
    checked::Track qualitative;
    qualitative.form = checked::TrackForm::qualitative;
    qualitative.word = {B, G};
    EXPECT_THROW(smooth_curve(qualitative, rate), std::invalid_argument);
}

// The fixed quartics behind the fallback meet their own conditions with the
// divided sign quantities at least 0.5 (so any allowed margin).
TEST(SmoothSynthesis, FallbackShapesMeetTheirConditions) {
    const AtomEnd ends[3] = {AtomEnd::free, AtomEnd::extremum, AtomEnd::inflection};
    for (K k : {B, G, R, Y})
        for (AtomEnd s : ends)
            for (AtomEnd e : ends) {
                bool speeding = velocity_sign(k) * acceleration_sign(k) > 0;
                if ((speeding && e == AtomEnd::extremum) || (!speeding && s == AtomEnd::extremum)) {
                    EXPECT_THROW(fallback_shape(k, s, e), std::invalid_argument);
                    continue;
                }
                Shape a = fallback_shape(k, s, e);
                Piece p;
                p.duration = 1;
                p.c = a;
                std::string name = std::string(1, to_char(k)) + " " + std::to_string(static_cast<int>(s)) + "-" +
                                   std::to_string(static_cast<int>(e));
                EXPECT_NEAR(p.value(0), 0, 1e-15) << name;
                EXPECT_NEAR(p.value(1), 1, 1e-15) << name;
                auto zero_order = [](AtomEnd end) { return end == AtomEnd::extremum ? 1 : 2; };
                if (s != AtomEnd::free) {
                    EXPECT_NEAR(p.derivative(zero_order(s), 0), 0, 1e-15) << name;
                }
                if (e != AtomEnd::free) {
                    EXPECT_NEAR(p.derivative(zero_order(e), 1), 0, 1e-15) << name;
                }
                double sigma = speeding ? 1 : -1;
                for (int i = 1; i <= 100; ++i) {
                    double u = i / 101.0;
                    double qv = p.derivative(1, u), qa = sigma * p.derivative(2, u);
                    if (s == AtomEnd::extremum) qv /= u;
                    if (e == AtomEnd::extremum) qv /= 1 - u;
                    if (s == AtomEnd::inflection) qa /= u;
                    if (e == AtomEnd::inflection) qa /= 1 - u;
                    EXPECT_GE(qv, 0.5 - 1e-12) << name << " u " << u;
                    EXPECT_GE(qa, 0.5 - 1e-12) << name << " u " << u;
                }
            }
}

// With the largest margin, 0.5, every atom alone (continuity 0) is still
// feasible: the fixed quartics' Bernstein coefficients reach 0.5, so the QP
// always has a solution and no fallback is ever needed.
TEST(SmoothSynthesis, EveryAtomAloneIsFeasibleAtTheLargestMargin) {
    SmoothOptions options;
    options.continuity = 0;
    options.margin = 0.5;
    options.sign_points = 4;  // the most conservative control polygon
    for (const checked::Track& track : random_tracks(300))
        for (bool free_ends : {false, true}) {
            options.free_ends = free_ends;
            std::vector<SynthesisNote> notes;
            TrackCurve curve = smooth_curve(track, rate, options, &notes);
            EXPECT_TRUE(notes.empty()) << notes.front().what;
            expect_valid(track, rate, options, curve, notes, "margin 0.5");
            if (::testing::Test::HasFailure()) return;
        }
}

TEST(SmoothSynthesis, TotalJerkOfKnownPolynomials) {
    TrackCurve curve;
    Piece p;
    p.duration = 2;
    p.c = {5, 1, 1, 1, 0};  // x''' = 6: 36 × 2
    curve.pieces.push_back(p);
    p.start = 2;
    p.duration = 1;
    p.c = {0, 0, 0, 0, 1};  // x''' = 24 τ: 576 / 3
    curve.pieces.push_back(p);
    EXPECT_DOUBLE_EQ(total_jerk(curve), 72 + 192);
}

// ---- holds (H: the value held, velocity and acceleration 0) ----------------

const K H = K::H;

double signed_size(K k, double size) { return is_hold(k) ? 0 : velocity_sign(k) * size; }

checked::Track word_track(double initial, const std::string& word, const std::vector<double>& frames,
                          const std::vector<double>& sizes) {
    std::vector<Spec> specs;
    for (std::size_t i = 0; i < word.size(); ++i) {
        K k = *kineteme_from_char(word[i]);
        specs.push_back({k, frames[i % frames.size()], signed_size(k, sizes[i % sizes.size()])});
    }
    return track_of(initial, specs);
}

// The normalized coefficients of piece k: x = s + D q(τ/T).
Shape normalized(const TrackCurve& curve, const checked::Track& track, std::size_t k) {
    const Piece& p = curve.pieces[k];
    Shape a{};
    for (int i = 1; i <= 4; ++i) a[i] = p.c[i] * std::pow(p.duration, i) / track.atoms[k].displacement;
    return a;
}

// From rest to an inflection the quartic is unique, 2u³ - u⁴; from an
// inflection to rest, 2u - 2u³ + u⁴ (R and Y alike, D < 0).
constexpr Shape from_rest{0, 0, 0, 2, -1}, to_rest{0, 2, 0, -2, 1};

void expect_shape(const Shape& a, const Shape& expected, double tolerance, const std::string& context) {
    for (int i = 1; i <= 4; ++i) EXPECT_NEAR(a[i], expected[i], tolerance) << context << " a" << i;
}

// The atoms next to a hold with an inflection at their other end have
// nothing free: the unique rest quartics, in every option. Across their
// inflection both leave at twice their mean velocity, so H B G H is C¹ there
// when D/T agree and gives the C¹ coupling up (noted on G, not at a hold
// border) when they do not.
TEST(SmoothSynthesis, HoldNeighboursAreTheUniqueRestQuartics) {
    for (int continuity = 0; continuity <= 2; ++continuity)
        for (bool free_ends : {false, true}) {
            SmoothOptions options;
            options.continuity = continuity, options.free_ends = free_ends;
            std::string name = "continuity " + std::to_string(continuity) + (free_ends ? ", free ends" : "");
            checked::Track even = word_track(2, "HBGHRYH", {30, 20, 40, 9, 10, 30, 12}, {1, 3, 6, 1, 2, 6, 1});
            std::vector<SynthesisNote> notes;
            TrackCurve curve = smooth_curve(even, rate, options, &notes);
            Outcome o = expect_valid(even, rate, options, curve, notes, name);
            EXPECT_TRUE(notes.empty()) << name << ": " << notes.front().what;
            EXPECT_EQ(o.hold_borders, 4);  // H|B, G|H, H|R, Y|H
            const Shape* expected[] = {nullptr, &from_rest, &to_rest, nullptr, &from_rest, &to_rest, nullptr};
            for (std::size_t k = 0; k < even.atoms.size(); ++k)
                if (expected[k]) expect_shape(normalized(curve, even, k), *expected[k], 1e-12, name + " atom " + std::to_string(k));
            double v = 3 / (20 / rate);
            EXPECT_NEAR(curve.pieces[1].derivative(1, curve.pieces[1].duration), 2 * v, 1e-12 * v) << name;
            EXPECT_NEAR(curve.pieces[2].derivative(1, 0), 2 * v, 1e-12 * v) << name;

            checked::Track uneven = word_track(2, "HBGH", {30, 20, 20, 9}, {1, 3, 6, 1});
            notes.clear();
            curve = smooth_curve(uneven, rate, options, &notes);
            o = expect_valid(uneven, rate, options, curve, notes, name + " uneven");
            EXPECT_EQ(o.c1_relaxed, continuity >= 1 ? 1 : 0) << name;
            EXPECT_EQ(notes.size(), continuity >= 1 ? 1u : 0u) << name;
            if (continuity >= 1) {
                EXPECT_TRUE(has_note(notes, 2, "(C1 relaxed)")) << name;
            }
            expect_shape(normalized(curve, uneven, 1), from_rest, 1e-12, name + " uneven B");
            expect_shape(normalized(curve, uneven, 2), to_rest, 1e-12, name + " uneven G");
        }
}

// Next to a hold with a free track end at the other side, one parameter is
// left: q = a₃u³ + a₄u⁴, a₃ + a₄ = 1, jerk 84a₃² - 240a₃ + 192, least at
// a₃ = 10/7 (inside the signs: q'/u² = 3a₃ + 4a₄u ≥ 18/7, q''/u ≥ 24/7).
// With the paper's ends it is the rest-inflection quartic again.
TEST(SmoothSynthesis, HoldNextToAFreeEndIsTheMinimumJerkQuartic) {
    SmoothOptions free;
    free.free_ends = true;
    const Shape optimum{0, 0, 0, 10.0 / 7, -3.0 / 7};
    for (const char* word : {"HB", "HR", "GH", "YH"}) {
        checked::Track track = word_track(-4, word, {50, 36}, {7.5});
        bool hold_first = word[0] == 'H';
        std::size_t k = hold_first ? 1 : 0;
        TrackCurve curve;
        Outcome o = synthesize_and_check(track, free, std::string(word) + " free", &curve);
        EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0) << word;
        // the tie-break (1e-8 of the acceleration energy) moves it by less than 1e-6
        expect_shape(normalized(curve, track, k), hold_first ? optimum : reflect(optimum), 1e-6, std::string(word) + " free");
        o = synthesize_and_check(track, {}, word, &curve);
        EXPECT_EQ(o.c1_relaxed + o.c2_relaxed + o.fallbacks, 0) << word;
        expect_shape(normalized(curve, track, k), hold_first ? from_rest : to_rest, 1e-12, word);
    }
}

// A hold splits the track: what comes after it is solved as if the track
// started there with that hold (and what comes before, as if it ended with
// it), to the last bits.
TEST(SmoothSynthesis, HoldSplitsTheTrackIntoIndependentBlocks) {
    const std::string word = "BGRYBGHBGRYRY";
    const std::vector<double> frames{30, 17, 44, 12, 25, 31, 40, 22, 19, 60, 8, 33, 27};
    const std::vector<double> sizes{5, 12.5, 3, 0.5, 2, 9, 1, 4, 1.5, 30, 0.25, 2, 7};
    checked::Track whole = word_track(-1.5, word, frames, sizes);
    const std::size_t hold = word.find('H');
    double value = whole.initial;
    for (std::size_t k = 0; k < hold; ++k) value += whole.atoms[k].displacement;
    checked::Track before = whole, after = whole;
    before.atoms.assign(whole.atoms.begin(), whole.atoms.begin() + static_cast<std::ptrdiff_t>(hold) + 1);
    after.atoms.assign(whole.atoms.begin() + static_cast<std::ptrdiff_t>(hold), whole.atoms.end());
    after.initial = value;
    for (bool free_ends : {false, true}) {
        SmoothOptions options;
        options.free_ends = free_ends;
        std::vector<SynthesisNote> n_whole, n_before, n_after;
        TrackCurve c_whole = smooth_curve(whole, rate, options, &n_whole);
        TrackCurve c_before = smooth_curve(before, rate, options, &n_before);
        TrackCurve c_after = smooth_curve(after, rate, options, &n_after);
        expect_valid(whole, rate, options, c_whole, n_whole, "whole");
        EXPECT_EQ(n_whole.size(), n_before.size() + n_after.size());
        for (std::size_t k = 0; k < whole.atoms.size(); ++k) {
            const Piece& p = c_whole.pieces[k];
            const Piece& q = k <= hold ? c_before.pieces[k] : c_after.pieces[k - hold];
            for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(p.c[i], q.c[i]) << "atom " << k << " c" << i;
        }
        for (const SynthesisNote& n : n_after) EXPECT_TRUE(has_note(n_whole, n.atom + hold, n.what)) << n.what;
        for (const SynthesisNote& n : n_before) EXPECT_TRUE(has_note(n_whole, n.atom, n.what)) << n.what;
    }
}

// A lone hold, and holds first and last, in every option: a hold needs
// nothing at a track end; no note anywhere.
TEST(SmoothSynthesis, HoldAloneFirstAndLast) {
    for (int continuity = 0; continuity <= 2; ++continuity)
        for (bool free_ends : {false, true}) {
            SmoothOptions options;
            options.continuity = continuity, options.free_ends = free_ends;
            std::string name = "continuity " + std::to_string(continuity) + (free_ends ? ", free ends" : "");
            for (double frames : {1.0, 240.0, 0.25}) {
                std::vector<SynthesisNote> notes;
                TrackCurve curve = smooth_curve(word_track(7.75, "H", {frames}, {0}), rate, options, &notes);
                EXPECT_TRUE(notes.empty()) << name;
                ASSERT_EQ(curve.pieces.size(), 1u);
                EXPECT_EQ(curve.pieces[0].duration, frames / rate);
                EXPECT_EQ(curve.pieces[0].c, (Shape{7.75, 0, 0, 0, 0})) << name;
            }
            for (const char* word : {"HB", "HR", "GH", "YH", "HBG", "HRY", "BGH", "RYH", "HBGH", "HRYH", "YBGH",
                                     "HBGRY", "HRYBGRYH", "GHRYH"}) {
                checked::Track track = word_track(1, word, {25, 14, 33, 40}, {3, 1.5, 8});
                std::vector<SynthesisNote> notes;
                TrackCurve curve = smooth_curve(track, rate, options, &notes);
                Outcome o = expect_valid(track, rate, options, curve, notes, std::string(word) + ", " + name);
                EXPECT_EQ(o.fallbacks, 0) << word << ", " << name;
                EXPECT_GT(o.hold_borders, 0) << word;
            }
        }
}

// Random legal words over B G R Y H (holds after G or Y, before B or R),
// 1 to 200 frames an atom (whole or not), displacements from 1e-3 to 1e3,
// at the default options, C¹ only and free ends: finite, exact at every
// border, signed inside, rest on both sides of every hold border, C¹ / C²
// at every other border unless a note gives it up, no note at or after a
// hold's border, no fallback.
std::vector<Spec> random_hold_word(std::mt19937& rng) {
    const std::string successors[5] = {"G", "BRH", "Y", "RBH", "BR"};  // of B G R Y H
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int k = std::uniform_int_distribution<int>(0, 4)(rng);
    std::vector<Spec> specs;
    for (int i = std::uniform_int_distribution<int>(1, 14)(rng); i > 0; --i) {
        bool whole = std::uniform_int_distribution<int>(0, 3)(rng) > 0;
        double frames = whole ? double(std::uniform_int_distribution<int>(1, 200)(rng)) : uniform(0.25, 200);
        specs.push_back({static_cast<K>(k), frames, signed_size(static_cast<K>(k), std::pow(10.0, uniform(-3, 3)))});
        const std::string& next = successors[k];
        k = static_cast<int>(std::string("BGRYH").find(next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(rng)]));
    }
    return specs;
}

TEST(SmoothSynthesis, RandomTracksWithHolds) {
    std::mt19937 rng(20250302);
    int hold_borders = 0, relaxed = 0, borders = 0;
    for (int n = 0; n < 2000; ++n) {
        checked::Track track = track_of(std::uniform_real_distribution<double>(-100, 100)(rng), random_hold_word(rng));
        std::string name = "random hold track " + std::to_string(n);
        for (int setting = 0; setting < 3; ++setting) {
            SmoothOptions options;
            if (setting == 1) options.continuity = 1;
            if (setting == 2) options.free_ends = true;
            std::vector<SynthesisNote> notes;
            TrackCurve curve = smooth_curve(track, rate, options, &notes);
            Outcome o = expect_valid(track, rate, options, curve, notes, name + " setting " + std::to_string(setting));
            EXPECT_EQ(o.fallbacks, 0) << name;
            if (setting == 0) {
                hold_borders += o.hold_borders, relaxed += o.c1_relaxed + o.c2_relaxed;
                borders += static_cast<int>(track.atoms.size()) - 1;
            }
        }
        if (::testing::Test::HasFailure()) break;
    }
    EXPECT_GT(hold_borders, 2000);  // the generator makes holds and borders next to them
    EXPECT_LT(relaxed, borders - hold_borders);
}

// Wide ranges with holds: durations from 1e-4 to 1e4 frames, displacements
// from 1e-6 to 1e6, up to 60 atoms. Nothing breaks, nothing is NaN, every
// hold border is rest on both sides.
TEST(SmoothSynthesis, HoldTracksOverWideRanges) {
    std::mt19937 rng(100);
    std::uniform_real_distribution<double> exponent(-1, 1);
    const std::string successors[5] = {"G", "BRH", "Y", "RBH", "BR"};  // of B G R Y H
    for (int trial = 0; trial < 300; ++trial) {
        int n = std::uniform_int_distribution<int>(1, 60)(rng);
        int k = std::uniform_int_distribution<int>(0, 4)(rng);
        std::vector<Spec> specs;
        for (int i = 0; i < n; ++i) {
            specs.push_back({static_cast<K>(k), std::pow(10.0, 4 * exponent(rng)),
                             signed_size(static_cast<K>(k), std::pow(10.0, 6 * exponent(rng)))});
            const std::string& next = successors[k];
            k = static_cast<int>(std::string("BGRYH").find(next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(rng)]));
        }
        SmoothOptions options;
        options.free_ends = trial % 2 == 1;
        Outcome o = synthesize_and_check(track_of(1e3 * exponent(rng), specs), options, "wide hold track " + std::to_string(trial));
        EXPECT_EQ(o.fallbacks, 0) << trial;
        if (::testing::Test::HasFailure()) break;
    }
}

// With the largest margin and the coarsest control polygon every atom
// alone next to a hold is still feasible (the rest quartics' divided
// velocity is ≥ 2 and acceleration 12; u³'s 3 and 6), so no note at all.
TEST(SmoothSynthesis, HoldNeighboursFeasibleAtTheLargestMargin) {
    std::mt19937 rng(7);
    SmoothOptions options;
    options.continuity = 0;
    options.margin = 0.5;
    options.sign_points = 4;
    for (int n = 0; n < 300; ++n) {
        checked::Track track = track_of(0, random_hold_word(rng));
        for (bool free_ends : {false, true}) {
            options.free_ends = free_ends;
            std::vector<SynthesisNote> notes;
            TrackCurve curve = smooth_curve(track, rate, options, &notes);
            EXPECT_TRUE(notes.empty()) << notes.front().what;
            expect_valid(track, rate, options, curve, notes, "margin 0.5, hold track " + std::to_string(n));
            if (::testing::Test::HasFailure()) return;
        }
    }
}

// The fixed quartics for ends at rest: q(0) = 0, q(1) = 1, q' and q'' zero at
// the rest end, and the divided quantities (q' by u² or (1-u)² there, q'' by
// u or 1-u) at least 0.5; a hold has none, and a rest end where the kind
// cannot have one is refused.
TEST(SmoothSynthesis, HoldFallbackShapesMeetTheirConditions) {
    for (K k : {B, G, R, Y}) {
        bool speeding = speeds_up(k);
        for (AtomEnd other : {AtomEnd::free, AtomEnd::inflection}) {
            AtomEnd s = speeding ? AtomEnd::rest : other, e = speeding ? other : AtomEnd::rest;
            Shape a = fallback_shape(k, s, e);
            Piece p;
            p.duration = 1;
            p.c = a;
            std::string name = std::string(1, to_char(k)) + " " + std::to_string(static_cast<int>(s)) + "-" +
                               std::to_string(static_cast<int>(e));
            EXPECT_NEAR(p.value(0), 0, 1e-15) << name;
            EXPECT_NEAR(p.value(1), 1, 1e-15) << name;
            double rest_u = speeding ? 0 : 1, other_u = 1 - rest_u;
            EXPECT_NEAR(p.derivative(1, rest_u), 0, 1e-15) << name;
            EXPECT_NEAR(p.derivative(2, rest_u), 0, 1e-15) << name;
            if (other == AtomEnd::inflection) {
                EXPECT_NEAR(p.derivative(2, other_u), 0, 1e-15) << name;
            }
            double sigma = speeding ? 1 : -1;
            for (int i = 1; i <= 100; ++i) {
                double u = i / 101.0, w = speeding ? u : 1 - u;  // w: the distance to the rest end
                double qv = p.derivative(1, u) / (w * w), qa = sigma * p.derivative(2, u) / w;
                if (other == AtomEnd::inflection) qa /= 1 - w;
                EXPECT_GE(qv, 0.5 - 1e-12) << name << " u " << u;
                EXPECT_GE(qa, 0.5 - 1e-12) << name << " u " << u;
            }
        }
        if (speeding) {
            EXPECT_THROW(fallback_shape(k, AtomEnd::inflection, AtomEnd::rest), std::invalid_argument);
        } else {
            EXPECT_THROW(fallback_shape(k, AtomEnd::rest, AtomEnd::inflection), std::invalid_argument);
        }
    }
    EXPECT_THROW(fallback_shape(H, AtomEnd::rest, AtomEnd::rest), std::invalid_argument);
}

TEST(SmoothSynthesis, HoldRejectsWhatTheContractExcludes) {
    checked::Track ok = word_track(0, "BGHB", {10}, {1});
    EXPECT_NO_THROW(smooth_curve(ok, rate));
    auto bad = [&](auto change, const std::string& says) {
        checked::Track t = ok;
        change(t);
        try {
            smooth_curve(t, rate);
            ADD_FAILURE() << "accepted: " << says;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    };
    bad([](checked::Track& t) { t.atoms[2].displacement = 1e-300; }, "atom 2: a hold's displacement must be exactly 0");
    bad([](checked::Track& t) { t.atoms[2].displacement = -1; }, "atom 2: a hold's displacement must be exactly 0");
    bad([](checked::Track& t) { t.atoms[2].displacement = NAN; }, "atom 2: a hold's displacement must be exactly 0");
    bad([](checked::Track& t) { t.atoms[2].frames = 0; }, "atom 2: frames must be finite and positive");
    bad([](checked::Track& t) { t.atoms[1] = {B, 10, 1}; t.atoms[0] = {G, 10, 1}; }, "atom 2: transition B->H");
    bad([](checked::Track& t) { t.atoms[3] = {G, 10, 1}; }, "atom 3: transition H->G");
    bad([](checked::Track& t) { t.atoms[3] = {Y, 10, -1}; }, "atom 3: transition H->Y");
    bad([](checked::Track& t) { t.atoms.insert(t.atoms.begin() + 3, {H, 5, 0}); }, "atom 3: transition H->H");
    EXPECT_THROW(smooth_curve(word_track(0, "RHR", {10}, {1}), rate), std::invalid_argument);  // R cannot stop
    checked::Track signed_zero = word_track(0, "YHB", {10}, {1});
    signed_zero.atoms[1].displacement = -0.0;  // exactly 0 too
    EXPECT_NO_THROW(smooth_curve(signed_zero, rate));
}

}  // namespace
}  // namespace hal::compiler
