// The paper's per-atom quartics (compiler/paper_synthesis.hpp): Table 1's
// equalities and signs, jerk minimal within the margin (against a brute-force
// scan that knows nothing of the closed forms), track ends, extreme scales,
// continuity, random tracks, and the guards.
#include "compiler/paper_synthesis.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

namespace hal::compiler {
namespace {

using checked::Atom;
using checked::Track;

Track track_of(double initial, const std::vector<Atom>& atoms) {
    Track t;
    t.joint = "j";
    t.channel = "Xrotation";
    t.initial = initial;
    t.atoms = atoms;
    for (const Atom& a : atoms) t.word.push_back(a.kineteme);
    return t;
}

Kineteme K(char c) { return *kineteme_from_char(c); }

// Table 1, written out: at each end, which derivative is zero (1 or 2, or 0
// for both: a rest end, next to a hold) and the sign of the other one; the
// interior signs of x' and x''.
struct Row {
    const char* context;  // previous, current, next
    int start_zero, start_sign, end_zero, end_sign, velocity, acceleration;
};
constexpr Row table1[] = {
    {"YBG", 1, +1, 2, +1, +1, +1}, {"GBG", 2, +1, 2, +1, +1, +1},
    {"BGR", 2, +1, 1, -1, +1, -1}, {"BGB", 2, +1, 2, +1, +1, -1},
    {"GRY", 1, -1, 2, -1, -1, -1}, {"YRY", 2, -1, 2, -1, -1, -1},
    {"RYB", 2, -1, 1, +1, -1, +1}, {"RYR", 2, -1, 2, -1, -1, +1},
};
// The rows next to a hold (paper_synthesis.hpp, below Table 1's line).
constexpr Row hold_rows[] = {
    {"HBG", 0, 0, 2, +1, +1, +1}, {"BGH", 2, +1, 0, 0, +1, -1},
    {"HRY", 0, 0, 2, -1, -1, -1}, {"RYH", 2, -1, 0, 0, -1, +1},
};
bool is_rest_row(const Row& r) { return r.start_zero == 0 || r.end_zero == 0; }

// The neighbour a track end stands for (paper_synthesis.hpp): before B/R the
// extremum, before G/Y the only predecessor; after G/Y the extremum, after
// B/R the only successor.
char implied_previous(char k) { return std::string("YBGR")[std::string("BGRY").find(k)]; }
char implied_next(char k) { return std::string("GRYB")[std::string("BGRY").find(k)]; }

const Row& row_of(const Track& t, std::size_t k) {
    char cur = to_char(t.atoms[k].kineteme);
    std::string context{k > 0 ? to_char(t.atoms[k - 1].kineteme) : implied_previous(cur), cur,
                        k + 1 < t.atoms.size() ? to_char(t.atoms[k + 1].kineteme) : implied_next(cur)};
    for (const Row& r : table1)
        if (context == r.context) return r;
    for (const Row& r : hold_rows)
        if (context == r.context) return r;
    ADD_FAILURE() << "no Table 1 row for " << context;
    return table1[0];
}

int sign(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

// Value tolerance: 1e-9 of the displacement, plus a few ulps of the value
// itself (no double holds start + D better than that).
double value_tolerance(double d, double x) { return 1e-9 * std::abs(d) + 1e-15 * std::abs(x); }

// The normalized shape p(u) of a piece: x = start + D p(τ/T).
std::array<double, 5> normalized(const Piece& p, double d) {
    std::array<double, 5> a{};
    double tk = 1;
    for (int i = 1; i <= 4; ++i) {
        tk *= p.duration;
        a[i] = p.c[i] * tk / d;
    }
    return a;
}

double poly_derivative(const std::array<double, 5>& a, int k, double u) {
    Piece p;
    p.c = a;
    return p.derivative(k, u);
}

double jerk(const std::array<double, 5>& a) {  // ∫₀¹ p'''² du, p''' = A + B u
    double A = 6 * a[3], B = 24 * a[4];
    return A * A + A * B + B * B / 3;
}

// The sign of derivative k just inside a border u0 (dir +1: to its right,
// -1: to its left): that of the first derivative from k on that is not zero
// there, by Taylor's formula.
int sign_near(const std::array<double, 5>& a, int k, double u0, int dir) {
    for (int j = k; j <= 4; ++j) {
        double v = poly_derivative(a, j, u0);
        if (std::abs(v) > 1e-9) return sign(v) * ((j - k) % 2 == 1 ? dir : 1);
    }
    return 0;
}

// Every condition of the row on the normalized shape (signs taken with D's):
// the border signs, and the interior signs on a grid and, exactly, next to
// each border (where a grid cannot see a root close to it).
bool meets_row(const std::array<double, 5>& a, double d, const Row& r, int points) {
    int s = sign(d);
    if (s * r.start_sign * poly_derivative(a, 3 - r.start_zero, 0) <= 0) return false;
    if (s * r.end_sign * poly_derivative(a, 3 - r.end_zero, 1) <= 0) return false;
    for (int k : {1, 2}) {
        int expected = s * (k == 1 ? r.velocity : r.acceleration);
        if (sign_near(a, k, 0, +1) != expected || sign_near(a, k, 1, -1) != expected) return false;
    }
    for (int i = 1; i <= points; ++i) {
        double u = double(i) / (points + 1);
        if (s * r.velocity * poly_derivative(a, 1, u) <= 0) return false;
        if (s * r.acceleration * poly_derivative(a, 2, u) <= 0) return false;
    }
    return true;
}

// Brute force: the quartics meeting the row's four equalities form a line
// a(t) = particular + t·null; scan t for the feasible interval (checking it is
// one interval), shrink it by the margin, and check the piece's t lies in the
// shrunk interval with a jerk no larger than any scanned t there.
void expect_least_jerk(const std::array<double, 5>& ours, double d, const Row& r, double margin) {
    Eigen::Matrix<double, 4, 5> m = Eigen::Matrix<double, 4, 5>::Zero();
    Eigen::Vector4d b(0, 1, 0, 0);
    const double fact[] = {1, 1, 2, 6, 24};
    for (int i = 0; i <= 4; ++i) {
        m(0, i) = i == 0 ? 1 : 0;
        m(1, i) = 1;
        m(2, i) = i == r.start_zero ? fact[i] : 0;
        m(3, i) = i >= r.end_zero ? fact[i] / fact[i - r.end_zero] : 0;
    }
    Eigen::FullPivLU<Eigen::Matrix<double, 4, 5>> lu(m);
    ASSERT_EQ(lu.rank(), 4);
    Eigen::Matrix<double, 5, 1> particular = lu.solve(b);
    Eigen::Matrix<double, 5, 1> null = lu.kernel().col(0);
    null /= null.cwiseAbs().maxCoeff();
    auto at = [&](double t) {
        std::array<double, 5> a{};
        for (int i = 0; i <= 4; ++i) a[i] = particular(i) + t * null(i);
        return a;
    };
    Eigen::Matrix<double, 5, 1> ours_v;
    for (int i = 0; i <= 4; ++i) ours_v(i) = ours[i];
    double t_ours = null.dot(ours_v - particular) / null.squaredNorm();
    EXPECT_LT((ours_v - particular - t_ours * null).cwiseAbs().maxCoeff(), 1e-9) << "ours breaks an equality";

    const int points = 200;
    const double h = 1e-3;
    std::optional<int> first, last;
    for (int i = -10000; i <= 10000; ++i) {
        if (!meets_row(at(i * h), d, r, points)) continue;
        if (last) {
            ASSERT_EQ(*last, i - 1) << "feasible set not an interval";
        }
        if (!first) first = i;
        last = i;
    }
    ASSERT_TRUE(first && *first > -10000 && *last < 10000) << "feasible set empty or not bounded by the scan";
    auto edge = [&](double in, double out) {  // bisect between a feasible and an infeasible t
        for (int i = 0; i < 60; ++i) {
            double mid = (in + out) / 2;
            (meets_row(at(mid), d, r, points) ? in : out) = mid;
        }
        return in;
    };
    double lo = edge(*first * h, (*first - 1) * h), hi = edge(*last * h, (*last + 1) * h);
    double w = hi - lo;
    double lo_m = lo + margin * w, hi_m = hi - margin * w;
    EXPECT_GE(t_ours, lo_m - 1e-7 * w) << r.context;
    EXPECT_LE(t_ours, hi_m + 1e-7 * w) << r.context;
    double best = INFINITY;
    for (int i = 0; i <= 10000; ++i) best = std::min(best, jerk(at(lo_m + (hi_m - lo_m) * i / 10000)));
    EXPECT_LE(jerk(ours), best * (1 + 1e-7) + 1e-12) << r.context;
}

// An end's conditions: the zero derivative (both at a rest end: |x'| and
// |x''| below 1e-9 of D/T and D/T²) and the other one's sign.
void expect_end(const Piece& p, double tau, double d, int zero, int sign, const char* context) {
    double T = p.duration;
    double scale[] = {std::abs(d), std::abs(d) / T, std::abs(d) / (T * T)};  // of x, x', x''
    for (int k : {1, 2}) {
        if (zero == 0 || zero == k) {
            EXPECT_LE(std::abs(p.derivative(k, tau)), 1e-9 * scale[k]) << context << " x^(" << k << ") at " << tau;
        } else {
            EXPECT_GT(sign * p.derivative(k, tau), 1e-6 * scale[k]) << context << " x^(" << k << ") at " << tau;
        }
    }
}

// All of an atom's conditions on the piece itself (seconds, real units).
void expect_atom(const Piece& p, double start_value, double d, const Row& r, int points = 100) {
    double T = p.duration;
    EXPECT_NEAR(p.value(0), start_value, value_tolerance(d, start_value)) << r.context;
    EXPECT_NEAR(p.value(T), start_value + d, value_tolerance(d, start_value + d)) << r.context;
    expect_end(p, 0, d, r.start_zero, r.start_sign, r.context);
    expect_end(p, T, d, r.end_zero, r.end_sign, r.context);
    for (int i = 1; i <= points; ++i) {
        double tau = T * i / (points + 1);
        ASSERT_GT(r.velocity * p.derivative(1, tau), 0) << r.context << " at " << i;
        ASSERT_GT(r.acceleration * p.derivative(2, tau), 0) << r.context << " at " << i;
    }
}

// The unique shapes next to a hold (paper_synthesis.hpp): from rest to an
// inflection p = 2u³ - u⁴, from an inflection to rest p = 2u - 2u³ + u⁴.
constexpr std::array<double, 5> from_rest{0, 0, 0, 2, -1}, to_rest{0, 2, 0, -2, 1};

// A hold's piece: its value, exactly, and nothing else.
void expect_hold(const Piece& p, double value) {
    EXPECT_EQ(p.c[0], value);
    for (int i = 1; i <= 4; ++i) EXPECT_EQ(p.c[i], 0) << "c" << i;
}

// Every atom of the track: a hold its constant piece, the others their row's
// conditions, least jerk (or, next to a hold, the unique shape), and the
// pieces' times; no notes.
void expect_track(const Track& t, double rate, const PaperOptions& options = {}) {
    std::vector<SynthesisNote> notes;
    TrackCurve curve = paper_curve(t, rate, options, &notes);
    EXPECT_TRUE(notes.empty());
    ASSERT_EQ(curve.pieces.size(), t.atoms.size());
    double value = t.initial, frames = 0;
    for (std::size_t k = 0; k < t.atoms.size(); ++k) {
        const Piece& p = curve.pieces[k];
        EXPECT_DOUBLE_EQ(p.start, frames / rate);
        EXPECT_DOUBLE_EQ(p.duration, t.atoms[k].frames / rate);
        frames += t.atoms[k].frames;
        if (is_hold(t.atoms[k].kineteme)) {
            expect_hold(p, value);
            continue;
        }
        const Row& r = row_of(t, k);
        double d = t.atoms[k].displacement;
        expect_atom(p, value, d, r);
        if (is_rest_row(r)) {
            std::array<double, 5> a = normalized(p, d), expected = r.start_zero == 0 ? from_rest : to_rest;
            for (int i = 1; i <= 4; ++i) EXPECT_NEAR(a[i], expected[i], 1e-12) << r.context << " a" << i;
        } else {
            expect_least_jerk(normalized(p, d), d, r, options.margin);
        }
        value += d;
    }
}

// One Table 1 row: the middle atom of a three-atom track.
void expect_case(const char* word) {
    double sign_of[] = {+1, +1, -1, -1};  // B G R Y
    std::vector<Atom> atoms;
    const double frames[] = {30, 17, 44}, size[] = {5, 12.5, 3};
    for (int i = 0; i < 3; ++i) {
        Kineteme k = K(word[i]);
        atoms.push_back({k, frames[i], sign_of[static_cast<int>(k)] * size[i]});
    }
    Track t = track_of(-7.25, atoms);
    std::vector<SynthesisNote> notes;
    TrackCurve curve = paper_curve(t, 120, {}, &notes);
    EXPECT_TRUE(notes.empty());
    ASSERT_EQ(curve.pieces.size(), 3u);
    const Row& r = row_of(t, 1);
    ASSERT_EQ(std::string(r.context), word);
    expect_atom(curve.pieces[1], t.initial + atoms[0].displacement, atoms[1].displacement, r);
    expect_least_jerk(normalized(curve.pieces[1], atoms[1].displacement), atoms[1].displacement, r, PaperOptions{}.margin);
}

TEST(PaperSynthesis, CaseYBG) { expect_case("YBG"); }
TEST(PaperSynthesis, CaseGBG) { expect_case("GBG"); }
TEST(PaperSynthesis, CaseBGR) { expect_case("BGR"); }
TEST(PaperSynthesis, CaseBGB) { expect_case("BGB"); }
TEST(PaperSynthesis, CaseGRY) { expect_case("GRY"); }
TEST(PaperSynthesis, CaseYRY) { expect_case("YRY"); }
TEST(PaperSynthesis, CaseRYB) { expect_case("RYB"); }
TEST(PaperSynthesis, CaseRYR) { expect_case("RYR"); }

// The closed forms, from the header's analysis: at the default margin 7/19 an
// extremum-inflection atom has p''(0) = 48/19 (its unconstrained optimum),
// an inflection-inflection one starts at (1 - margin) of its mean velocity.
TEST(PaperSynthesis, ShapesMatchTheAnalysis) {
    Track t = track_of(0, {{K('Y'), 10, -1}, {K('B'), 20, 2}, {K('G'), 10, 1}, {K('B'), 10, 1}});
    TrackCurve c = paper_curve(t, 100);
    EXPECT_NEAR(normalized(c.pieces[1], 2)[2] * 2, 48.0 / 19, 1e-12);  // p'' = 2 a2 at 0
    EXPECT_NEAR(normalized(c.pieces[3], 1)[1], 1 - 7.0 / 19, 1e-12);     // p'(0) = a1
    TrackCurve c1 = paper_curve(t, 100, {.margin = 0.1});
    EXPECT_NEAR(normalized(c1.pieces[3], 1)[1], 1 - 0.1, 1e-12);
    EXPECT_NEAR(normalized(c1.pieces[1], 2)[2] * 2, 48.0 / 19, 1e-12);  // the margin does not bind here
    TrackCurve c5 = paper_curve(t, 100, {.margin = 0.5});
    EXPECT_NEAR(normalized(c5.pieces[1], 2)[2] * 2, 2, 1e-12);  // the middle of (0, 4]
    expect_track(t, 100, {.margin = 0.1});
    expect_track(t, 100, {.margin = 0.5});
}

TEST(PaperSynthesis, FirstAtomStandsAfterItsImpliedNeighbour) {
    // B and R start from rest; G and Y start at an inflection (their only predecessor).
    for (const char* word : {"BG", "GR", "GB", "RY", "YB", "YR"}) {
        SCOPED_TRACE(word);
        Track t = track_of(3, {{K(word[0]), 25, (word[0] == 'B' || word[0] == 'G') ? 4.0 : -4.0},
                               {K(word[1]), 31, (word[1] == 'B' || word[1] == 'G') ? 6.0 : -6.0}});
        expect_track(t, 120);
        TrackCurve c = paper_curve(t, 120);
        bool rest = word[0] == 'B' || word[0] == 'R';
        EXPECT_EQ(c.pieces[0].derivative(1, 0) == 0, rest);
    }
}

TEST(PaperSynthesis, LastAtomStandsBeforeItsImpliedNeighbour) {
    // G and Y come to rest; B and R end at an inflection (their only successor).
    for (const char* word : {"BG", "GR", "GB", "RY", "YB", "YR"}) {
        SCOPED_TRACE(word);
        Track t = track_of(-3, {{K(word[0]), 19, (word[0] == 'B' || word[0] == 'G') ? 2.0 : -2.0},
                                {K(word[1]), 42, (word[1] == 'B' || word[1] == 'G') ? 9.0 : -9.0}});
        expect_track(t, 120);
        TrackCurve c = paper_curve(t, 120);
        bool rest = word[1] == 'G' || word[1] == 'Y';
        EXPECT_EQ(std::abs(c.pieces[1].derivative(1, c.pieces[1].duration)) < 1e-9 * 9 / c.pieces[1].duration, rest);
    }
}

TEST(PaperSynthesis, SingleAtomTrack) {
    for (char k : std::string("BGRY")) {
        SCOPED_TRACE(k);
        expect_track(track_of(1.5, {{K(k), 37, (k == 'B' || k == 'G') ? 20.0 : -20.0}}), 120);
    }
}

TEST(PaperSynthesis, VeryShortAtoms) {  // 1 frame at 120 fps
    Track t = track_of(10, {{K('B'), 1, 0.5}, {K('G'), 1, 0.25}, {K('R'), 1, -2}, {K('Y'), 1, -0.1},
                            {K('R'), 1, -0.3}, {K('Y'), 1, -1}, {K('B'), 1, 3}, {K('G'), 1, 1}, {K('B'), 1, 1}});
    expect_track(t, 120);
}

TEST(PaperSynthesis, VeryLongAtoms) {  // 10 s each at 120 fps
    Track t = track_of(-40, {{K('G'), 1200, 30}, {K('B'), 1200, 10}, {K('G'), 1200, 5}, {K('R'), 1200, -70},
                             {K('Y'), 1200, -2}, {K('B'), 1200, 80}});
    expect_track(t, 120);
}

TEST(PaperSynthesis, TinyDisplacements) {
    Track t = track_of(1e-9, {{K('R'), 7, -1e-9}, {K('Y'), 300, -3e-9}, {K('B'), 2, 1e-9}, {K('G'), 90, 2e-9}});
    expect_track(t, 120);
}

TEST(PaperSynthesis, HugeDisplacements) {
    Track t = track_of(-5e8, {{K('B'), 3, 1e9}, {K('G'), 500, 9e8}, {K('B'), 1, 2e8}, {K('G'), 1, 1e9},
                              {K('R'), 200, -1e9}});
    expect_track(t, 120);
}

// Values meet at every border; at extremum borders the velocity is 0 on both
// sides (C¹), at inflection borders the acceleration is; a G B G B chain of
// equal mean velocity is C¹ too, with the velocity swinging between (1 ± m)
// of its mean (paper_synthesis.hpp).
TEST(PaperSynthesis, ContinuityAcrossAtoms) {
    Track t = track_of(2, {{K('B'), 13, 4}, {K('G'), 29, 7}, {K('R'), 40, -9}, {K('Y'), 8, -1}, {K('R'), 17, -3},
                           {K('Y'), 22, -2}, {K('B'), 35, 11}});
    TrackCurve c = paper_curve(t, 60);
    for (std::size_t k = 0; k + 1 < c.pieces.size(); ++k) {
        const Piece& a = c.pieces[k];
        const Piece& b = c.pieces[k + 1];
        double d = t.atoms[k].displacement;
        EXPECT_NEAR(a.value(a.duration), b.value(0), value_tolerance(d, b.value(0)));
        EXPECT_NEAR(a.start + a.duration, b.start, 1e-12 * b.start);
        bool extremum = velocity_sign(t.atoms[k].kineteme) != velocity_sign(t.atoms[k + 1].kineteme);
        int zero = extremum ? 1 : 2;
        EXPECT_LE(std::abs(a.derivative(zero, a.duration)), 1e-9 * std::abs(d) / std::pow(a.duration, zero));
        EXPECT_LE(std::abs(b.derivative(zero, 0)), 1e-9 * std::abs(d) / std::pow(b.duration, zero));
    }
    Track chain = track_of(0, {{K('G'), 20, 2}, {K('B'), 20, 2}, {K('G'), 20, 2}, {K('B'), 20, 2}, {K('G'), 20, 2},
                               {K('B'), 20, 2}});  // no rest at either end: every atom inflection-inflection
    TrackCurve cc = paper_curve(chain, 100, {.margin = 0.3});
    double mean = 2 / 0.2;
    for (std::size_t k = 1; k + 1 < cc.pieces.size(); ++k) {
        const Piece& a = cc.pieces[k];
        double left = a.derivative(1, 0), right = a.derivative(1, a.duration);
        EXPECT_NEAR(left, cc.pieces[k - 1].derivative(1, cc.pieces[k - 1].duration), 1e-12 * mean);
        EXPECT_NEAR(right, cc.pieces[k + 1].derivative(1, 0), 1e-12 * mean);
        bool bump = chain.atoms[k].kineteme == Kineteme::B;
        EXPECT_NEAR(left, (bump ? 0.7 : 1.3) * mean, 1e-12 * mean);
        EXPECT_NEAR(right, (bump ? 1.3 : 0.7) * mean, 1e-12 * mean);
    }
}

// Random valid tracks: every atom meets its row, the values chain, nothing is
// NaN or infinite, and nothing is relaxed (the analysis says nothing can be).
TEST(PaperSynthesis, RandomTracks) {
    std::mt19937 rng(20240605);
    const int successors[4][2] = {{1, 1}, {0, 2}, {3, 3}, {2, 0}};  // B G R Y
    const double rates[] = {24, 30, 60, 120, 240, 29.97};
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int n = 0; n < 2000; ++n) {
        int k = std::uniform_int_distribution<int>(0, 3)(rng);
        std::vector<Atom> atoms;
        for (int i = std::uniform_int_distribution<int>(1, 12)(rng); i > 0; --i) {
            double size = std::pow(10.0, uniform(-6, 6));
            atoms.push_back({static_cast<Kineteme>(k), double(std::uniform_int_distribution<int>(1, 200)(rng)),
                             k < 2 ? size : -size});
            k = successors[k][std::uniform_int_distribution<int>(0, 1)(rng)];
        }
        Track t = track_of(uniform(-1000, 1000), atoms);
        double rate = rates[n % 6];
        std::vector<SynthesisNote> notes;
        TrackCurve c = paper_curve(t, rate, {}, &notes);
        ASSERT_TRUE(notes.empty()) << "track " << n << ": " << notes[0].what;
        ASSERT_EQ(c.pieces.size(), atoms.size());
        double value = t.initial;
        for (std::size_t i = 0; i < atoms.size(); ++i) {
            const Piece& p = c.pieces[i];
            SCOPED_TRACE("track " + std::to_string(n) + " atom " + std::to_string(i));
            ASSERT_TRUE(std::isfinite(p.start) && std::isfinite(p.duration));
            for (double ci : p.c) ASSERT_TRUE(std::isfinite(ci));
            expect_atom(p, value, atoms[i].displacement, row_of(t, i));
            if (::testing::Test::HasFailure()) return;
            value += atoms[i].displacement;
        }
    }
}

TEST(PaperSynthesis, ConstantTrack) {
    Track t = track_of(4.5, {});
    t.form = checked::TrackForm::constant;
    TrackCurve c = paper_curve(t, 120);
    EXPECT_TRUE(c.pieces.empty());
    EXPECT_EQ(c.value(3), 4.5);
}

// Durations far outside any motion: the quartic's coefficients leave the
// double range; the piece degrades (line, then constant), says so, and stays
// finite.
TEST(PaperSynthesis, OutOfRangeCoefficientsDegradeWithANote) {
    Track t = track_of(0, {{K('B'), 1e-78 * 120, 1e9}, {K('G'), 1e-300 * 120, 1e9}, {K('B'), 10, 1}});
    std::vector<SynthesisNote> notes;
    TrackCurve c = paper_curve(t, 120, {}, &notes);
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_EQ(notes[0].atom, 0u);
    EXPECT_NE(notes[0].what.find("straight line"), std::string::npos);
    EXPECT_EQ(notes[1].atom, 1u);
    EXPECT_NE(notes[1].what.find("held at the start value"), std::string::npos);
    for (const Piece& p : c.pieces)
        for (double ci : p.c) EXPECT_TRUE(std::isfinite(ci));
    EXPECT_NEAR(c.pieces[0].value(c.pieces[0].duration), 1e9, 1e-6);
    EXPECT_EQ(c.pieces[1].value(c.pieces[1].duration), 1e9);  // held
    EXPECT_EQ(c.pieces[2].value(0), 2e9);                     // the next atom starts where it should
    expect_atom(c.pieces[2], 2e9, 1, row_of(t, 2));
}

TEST(PaperSynthesis, RejectsWhatBreaksTheContract) {
    Track ok = track_of(0, {{K('B'), 10, 1}, {K('G'), 10, 1}});
    EXPECT_NO_THROW(paper_curve(ok, 120));
    EXPECT_THROW(paper_curve(ok, 0), std::invalid_argument);
    EXPECT_THROW(paper_curve(ok, NAN), std::invalid_argument);
    EXPECT_THROW(paper_curve(ok, 120, {.margin = 0}), std::invalid_argument);
    EXPECT_THROW(paper_curve(ok, 120, {.margin = 0.51}), std::invalid_argument);
    auto bad = [&](auto change) {
        Track t = ok;
        change(t);
        EXPECT_THROW(paper_curve(t, 120), std::invalid_argument);
    };
    bad([](Track& t) { t.atoms[1].frames = 0; });
    bad([](Track& t) { t.atoms[1].frames = INFINITY; });
    bad([](Track& t) { t.atoms[1].displacement = 0; });
    bad([](Track& t) { t.atoms[1].displacement = -1; });
    bad([](Track& t) { t.atoms[0].displacement = NAN; });
    bad([](Track& t) { t.atoms[1].kineteme = Kineteme::R; t.atoms[1].displacement = -1; });  // B->R
    bad([](Track& t) { t.atoms[1].kineteme = Kineteme::B; });                                // B B
    bad([](Track& t) { t.initial = NAN; });
    bad([](Track& t) { t.atoms.clear(); });
    bad([](Track& t) { t.form = checked::TrackForm::qualitative; });
}

// ---- holds (H: the value held, velocity and acceleration 0) ----------------

double signed_size(char k, double size) { return k == 'H' ? 0 : (k == 'B' || k == 'G') ? size : -size; }

Track word_track(double initial, const std::string& word, const std::vector<double>& frames,
                 const std::vector<double>& sizes) {
    std::vector<Atom> atoms;
    for (std::size_t i = 0; i < word.size(); ++i)
        atoms.push_back({K(word[i]), frames[i % frames.size()], signed_size(word[i], sizes[i % sizes.size()])});
    return track_of(initial, atoms);
}

// At every border the values meet exactly; at a hold's border the moving
// side has |x'| and |x''| below 1e-9 of D/T and D/T², and the hold side is 0.
void expect_hold_borders(const Track& t, const TrackCurve& c) {
    for (std::size_t k = 0; k + 1 < t.atoms.size(); ++k) {
        const Piece &a = c.pieces[k], &b = c.pieces[k + 1];
        double end = a.value(a.duration), start = b.value(0);
        EXPECT_NEAR(end, start, value_tolerance(t.atoms[k].displacement, start)) << "border " << k;
        bool left_hold = is_hold(t.atoms[k].kineteme), right_hold = is_hold(t.atoms[k + 1].kineteme);
        if (!left_hold && !right_hold) continue;
        const Piece& moving = left_hold ? b : a;
        double tau = left_hold ? 0 : a.duration, d = t.atoms[left_hold ? k + 1 : k].displacement;
        EXPECT_LE(std::abs(moving.derivative(1, tau)), 1e-9 * std::abs(d) / moving.duration) << "border " << k;
        EXPECT_LE(std::abs(moving.derivative(2, tau)), 1e-9 * std::abs(d) / (moving.duration * moving.duration))
            << "border " << k;
        const Piece& held = left_hold ? a : b;
        double held_tau = left_hold ? a.duration : 0;
        EXPECT_EQ(held.derivative(1, held_tau), 0) << "border " << k;
        EXPECT_EQ(held.derivative(2, held_tau), 0) << "border " << k;
        EXPECT_EQ(held.value(held_tau), held.c[0]) << "border " << k;
    }
}

// The rows next to a hold have no free parameter: B and R from rest are
// 2u³ - u⁴, G and Y to rest 2u - 2u³ + u⁴ (in D's units, whatever T, D and
// the margin), jerk ∫p'''² = 48; the holds are their values.
TEST(PaperSynthesis, HoldNeighboursAreTheUniqueRestQuartics) {
    Track t = word_track(3.5, "HBGHRYH", {40, 17, 29, 5, 61, 12, 8}, {1, 4, 0.5, 1, 7, 2e-3, 1});
    for (double margin : {0.1, 7.0 / 19, 0.5}) {
        SCOPED_TRACE(margin);
        TrackCurve c = paper_curve(t, 120, {.margin = margin});
        expect_track(t, 120, {.margin = margin});
        const std::array<double, 5>* expected[] = {nullptr, &from_rest, &to_rest, nullptr, &from_rest, &to_rest, nullptr};
        for (std::size_t k = 0; k < t.atoms.size(); ++k) {
            if (!expected[k]) continue;
            std::array<double, 5> a = normalized(c.pieces[k], t.atoms[k].displacement);
            for (int i = 1; i <= 4; ++i) EXPECT_NEAR(a[i], (*expected[k])[i], 1e-12) << "atom " << k << " a" << i;
            EXPECT_NEAR(jerk(a), 48, 1e-9) << "atom " << k;
        }
        expect_hold(c.pieces[0], 3.5);
        expect_hold(c.pieces[3], 3.5 + 4 + 0.5);
        expect_hold(c.pieces[6], 3.5 + 4 + 0.5 - 7 - 2e-3);
        expect_hold_borders(t, c);
    }
    // Both sides of the inflection leave at twice their mean velocity: equal
    // mean velocities make H B G H C¹ there, unequal ones do not.
    Track even = word_track(0, "HBGH", {10, 20, 40, 10}, {1, 3, 6, 1});
    TrackCurve e = paper_curve(even, 100);
    double v = 3 / 0.2;
    EXPECT_NEAR(e.pieces[1].derivative(1, e.pieces[1].duration), 2 * v, 1e-12 * v);
    EXPECT_NEAR(e.pieces[2].derivative(1, 0), 2 * v, 1e-12 * v);
}

// A hold's borders are rest on both sides; the moving neighbours keep their
// kineteme's signs at 100 interior points and meet their rows (expect_track).
TEST(PaperSynthesis, HoldBordersAreRestOnBothSides) {
    for (const char* word : {"BGHBG", "RYHRY", "YHB", "GHR", "BGHRYHBGRYH", "HRYBGH", "GRYHBGB"}) {
        SCOPED_TRACE(word);
        Track t = word_track(-12, word, {30, 7, 45, 120, 3}, {2, 0.25, 9, 1e-4, 3e3});
        expect_track(t, 120);
        TrackCurve c = paper_curve(t, 120);
        expect_hold_borders(t, c);
    }
}

// A lone hold, and holds first and last: a hold needs nothing at a track
// end, its neighbour takes the rest end at their border and the paper's
// imagined neighbour at the other.
TEST(PaperSynthesis, HoldAloneFirstAndLast) {
    for (double frames : {1.0, 240.0, 0.5}) {
        Track lone = word_track(-2.25, "H", {frames}, {0});
        std::vector<SynthesisNote> notes;
        TrackCurve c = paper_curve(lone, 120, {}, &notes);
        EXPECT_TRUE(notes.empty());
        ASSERT_EQ(c.pieces.size(), 1u);
        expect_hold(c.pieces[0], -2.25);
        EXPECT_EQ(c.pieces[0].duration, frames / 120);
        EXPECT_EQ(c.value(c.duration()), -2.25);
    }
    for (const char* word : {"HB", "HR", "GH", "YH", "HBG", "HRY", "BGH", "RYH", "HBGH", "HRYH", "YBGH", "HBGRY"}) {
        SCOPED_TRACE(word);
        Track t = word_track(1, word, {25, 14, 33}, {3, 1.5, 8});
        expect_track(t, 120);
        TrackCurve c = paper_curve(t, 120);
        expect_hold_borders(t, c);
        if (word[0] == 'H') expect_hold(c.pieces[0], 1);
    }
}

// Random legal words over B G R Y H (holds after G or Y, before B or R),
// durations of 1 to 200 frames and displacements of 1e-6 to 1e6: every
// piece finite and meeting its row, holds exact, every hold border rest on
// both sides, no note.
std::vector<Atom> random_hold_word(std::mt19937& rng) {
    const std::string successors[5] = {"G", "BRH", "Y", "RBH", "BR"};  // of B G R Y H
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int k = std::uniform_int_distribution<int>(0, 4)(rng);
    std::vector<Atom> atoms;
    for (int i = std::uniform_int_distribution<int>(1, 12)(rng); i > 0; --i) {
        char c = to_char(static_cast<Kineteme>(k));
        bool whole = std::uniform_int_distribution<int>(0, 3)(rng) > 0;
        double frames = whole ? double(std::uniform_int_distribution<int>(1, 200)(rng)) : uniform(0.25, 200);
        atoms.push_back({static_cast<Kineteme>(k), frames, signed_size(c, std::pow(10.0, uniform(-6, 6)))});
        const std::string& next = successors[k];
        k = static_cast<int>(std::string("BGRYH").find(next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(rng)]));
    }
    return atoms;
}

TEST(PaperSynthesis, RandomTracksWithHolds) {
    std::mt19937 rng(20250301);
    const double rates[] = {24, 30, 60, 120, 240, 29.97};
    int holds = 0, hold_borders = 0;
    for (int n = 0; n < 2000; ++n) {
        std::vector<Atom> atoms = random_hold_word(rng);
        Track t = track_of(std::uniform_real_distribution<double>(-1000, 1000)(rng), atoms);
        double rate = rates[n % 6];
        std::vector<SynthesisNote> notes;
        TrackCurve c = paper_curve(t, rate, {}, &notes);
        ASSERT_TRUE(notes.empty()) << "track " << n << ": " << notes[0].what;
        ASSERT_EQ(c.pieces.size(), atoms.size());
        SCOPED_TRACE("track " + std::to_string(n));
        double value = t.initial;
        for (std::size_t i = 0; i < atoms.size(); ++i) {
            const Piece& p = c.pieces[i];
            SCOPED_TRACE("atom " + std::to_string(i));
            ASSERT_TRUE(std::isfinite(p.start) && std::isfinite(p.duration));
            for (double ci : p.c) ASSERT_TRUE(std::isfinite(ci));
            if (is_hold(atoms[i].kineteme)) {
                expect_hold(p, value);
                ++holds;
            } else {
                expect_atom(p, value, atoms[i].displacement, row_of(t, i));
            }
            hold_borders += i > 0 && (is_hold(atoms[i].kineteme) || is_hold(atoms[i - 1].kineteme));
            value += atoms[i].displacement;
        }
        expect_hold_borders(t, c);
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(holds, 1000);  // the generator does make holds, and borders next to them
    EXPECT_GT(hold_borders, 1000);
}

TEST(PaperSynthesis, HoldRejectsWhatBreaksTheContract) {
    Track ok = word_track(0, "BGHB", {10}, {1});
    EXPECT_NO_THROW(paper_curve(ok, 120));
    auto bad = [&](auto change, const std::string& says) {
        Track t = ok;
        change(t);
        try {
            paper_curve(t, 120);
            ADD_FAILURE() << "accepted: " << says;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    };
    bad([](Track& t) { t.atoms[2].displacement = 1e-300; }, "atom 2: a hold's displacement must be exactly 0");
    bad([](Track& t) { t.atoms[2].displacement = -1; }, "atom 2: a hold's displacement must be exactly 0");
    bad([](Track& t) { t.atoms[2].displacement = NAN; }, "atom 2: a hold's displacement must be exactly 0");
    bad([](Track& t) { t.atoms[2].frames = 0; }, "atom 2: frames must be finite and positive");
    bad([](Track& t) { t.atoms[1] = {K('B'), 10, 1}; t.atoms[0] = {K('G'), 10, 1}; }, "atom 2: transition B->H");
    bad([](Track& t) { t.atoms[3] = {K('G'), 10, 1}; }, "atom 3: transition H->G");
    bad([](Track& t) { t.atoms[3] = {K('Y'), 10, -1}; }, "atom 3: transition H->Y");
    bad([](Track& t) { t.atoms.insert(t.atoms.begin() + 3, {K('H'), 5, 0}); }, "atom 3: transition H->H");
    Track r = word_track(0, "RHR", {10}, {1});  // R cannot stop
    EXPECT_THROW(paper_curve(r, 120), std::invalid_argument);
    Track moving = word_track(0, "YHB", {10}, {1});
    moving.atoms[1].displacement = -0.0;  // exactly 0 too
    EXPECT_NO_THROW(paper_curve(moving, 120));
}

}  // namespace
}  // namespace hal::compiler
