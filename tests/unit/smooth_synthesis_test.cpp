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
};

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
        if ((c1 || c2) && n.atom > 0 && n.atom < atoms.size()) {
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
        double value_tol = 1e-9 * std::abs(D) + 8 * eps * (std::abs(start_value) + std::abs(D));
        EXPECT_NEAR(p.value(0), start_value, value_tol) << at;
        EXPECT_NEAR(p.value(T), start_value + D, value_tol) << at;
        double v = std::abs(D) / T, a = v / T;
        // border zeros
        if (k > 0) {
            bool extremum = velocity_sign(atoms[k - 1].kineteme) != velocity_sign(atoms[k].kineteme);
            EXPECT_LE(std::abs(p.derivative(extremum ? 1 : 2, 0)), 1e-9 * (extremum ? v : a)) << at << " start";
        }
        if (k + 1 < atoms.size()) {
            bool extremum = velocity_sign(atoms[k].kineteme) != velocity_sign(atoms[k + 1].kineteme);
            EXPECT_LE(std::abs(p.derivative(extremum ? 1 : 2, T)), 1e-9 * (extremum ? v : a)) << at << " end";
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
        // continuity with the next atom
        if (k + 1 < atoms.size()) {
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

}  // namespace
}  // namespace hal::compiler
