// Acceptance test "Synthetic truth": curves whose extrema and inflections are
// known analytically, sampled at 120 Hz. segment() (default options) must
// read exactly the true word, and every border must lie close to the true
// zero crossing it stands for (borders and true events matched in order):
//
//   - exact samples: within 1 frame;
//   - exact samples through lowpass() at 6 Hz (all content is at most 3 Hz):
//     within 1 frame, and no border moved by more than a frame by the filter;
//   - samples with Gaussian noise of 1/600 of the curve's range (0.05° on a
//     30° curve, optical motion capture's level), low-passed at 6 Hz, 32
//     fixed seeds: the exact word, and each border within max(1, 0.5 + 4 σt)
//     frames, where σt is the standard deviation of the crossing's time that
//     the filtered noise causes, to first order: the noise's standard
//     deviation in the difference segment() reads (d for a velocity zero, c
//     for an acceleration zero; exact for the filter, edges included, from
//     its impulse responses) divided by how fast that difference crosses
//     zero (x''/rate² per frame for d, x'''/rate³ for c). Where σt <= 1/8
//     frame that bound is 1 frame.
//     Slow inflections cannot do better: a 1 Hz sinusoid's inflection moves
//     by about half a frame (one σt) under this noise, a 3 s cubic's by 20;
//   - samples with noise at the corpus's number precision (1/100000 of the
//     range), low-passed: the exact word, every border within 1 frame.
//
// True events are the zeros of the analytic x' and x'' in the window, found
// by bisection on a fine grid, and checked against their closed forms where
// there is one (polynomials, minimum-jerk reach, the drifting sinusoid).
//
// The windows avoid the edges: no true event lies within 100 ms of a
// window's end (there the filter's edge handling and a one-sided view make
// the first and last frames unreliable). And the truth must be something
// segments.hpp does not call an artifact, with a margin: every true run lasts
// at least twice the 50 ms threshold, every velocity run moves at least twice
// min_swing of the range, every acceleration run with no velocity event
// (including a partial one at a window's end) changes the speed by at least
// 1.25 times min_speed_swing of the peak speed. All of this is asserted
// (SyntheticTruth.TheTruthIsAsStated). The textbook sin(2πt) + 0.3 sin(6πt + 1)
// fails that: its velocity has back-and-forths of 72 ms that move 2.3% of the
// range, which segments.hpp defines as artifacts, so it is not used here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "analyzer/lowpass.hpp"
#include "analyzer/segments.hpp"

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double rate = 120;
constexpr double edge_margin = 0.1;  // seconds: no true event this close to a window's end
const LowpassOptions filter{6, 0.25};

struct Analytic {
    std::string name;
    std::function<double(double)> x, v, a, j;  // x(t) and its first three derivatives, t in seconds
    double t0 = 0;                             // the window's start
    std::size_t frames = 0;                    // samples at t0 + k / rate, k < frames
    std::vector<double> closed_velocity, closed_acceleration;  // closed-form zeros in the window
    bool closed_form = false;

    double t1() const { return t0 + static_cast<double>(frames - 1) / rate; }
};

struct TrueEvent {
    double time;
    bool velocity;  // a zero of x' (else of x'')
};

std::vector<double> zeros(const std::function<double(double)>& f, double t0, double t1) {
    std::vector<double> out;
    const double step = 1e-4;
    double a = t0, fa = f(a);
    while (a < t1) {
        double b = std::min(a + step, t1), fb = f(b);
        if ((fa < 0) != (fb < 0) && fa != 0) {
            double lo = a, hi = b, flo = fa;
            for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
                double mid = (lo + hi) / 2, fm = f(mid);
                if ((fm < 0) == (flo < 0)) {
                    lo = mid;
                    flo = fm;
                } else {
                    hi = mid;
                }
            }
            out.push_back((lo + hi) / 2);
        }
        a = b;
        fa = fb;
    }
    return out;
}

std::vector<TrueEvent> true_events(const Analytic& c) {
    std::vector<TrueEvent> e;
    for (double t : zeros(c.v, c.t0, c.t1())) e.push_back({t, true});
    for (double t : zeros(c.a, c.t0, c.t1())) e.push_back({t, false});
    std::sort(e.begin(), e.end(), [](const TrueEvent& p, const TrueEvent& q) { return p.time < q.time; });
    return e;
}

char state(int v, int a) { return v > 0 ? (a > 0 ? 'B' : 'G') : (a > 0 ? 'Y' : 'R'); }

std::string true_word(const Analytic& c, const std::vector<TrueEvent>& events) {
    int v = c.v(c.t0) > 0 ? 1 : -1, a = c.a(c.t0) > 0 ? 1 : -1;
    std::string w(1, state(v, a));
    for (const TrueEvent& e : events) {
        (e.velocity ? v : a) *= -1;
        w += state(v, a);
    }
    return w;
}

std::vector<double> sample(const Analytic& c) {
    std::vector<double> x(c.frames);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = c.x(c.t0 + static_cast<double>(k) / rate);
    return x;
}

double range_of(const std::vector<double>& x) {
    return *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
}

// The truth is what the header comment says it is (see the top of the file).
void check_truth(const Analytic& c, const std::vector<TrueEvent>& events) {
    const SegmentOptions defaults;
    const double t1 = c.t1();
    if (c.closed_form) {
        std::vector<double> v, a;
        for (const TrueEvent& e : events) (e.velocity ? v : a).push_back(e.time);
        ASSERT_EQ(v.size(), c.closed_velocity.size()) << c.name;
        ASSERT_EQ(a.size(), c.closed_acceleration.size()) << c.name;
        for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], c.closed_velocity[i], 1e-9) << c.name;
        for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], c.closed_acceleration[i], 1e-9) << c.name;
    }
    ASSERT_FALSE(events.empty()) << c.name;
    EXPECT_GE(events.front().time - c.t0, edge_margin) << c.name;
    EXPECT_GE(t1 - events.back().time, edge_margin) << c.name;
    for (std::size_t i = 1; i < events.size(); ++i)
        EXPECT_GE((events[i].time - events[i - 1].time) * rate, 3) << c.name << " events too close at " << events[i].time;

    const std::vector<double> x = sample(c);
    const double range = range_of(x);
    double peak_speed = 0;
    for (std::size_t k = 0; k < x.size(); ++k) peak_speed = std::max(peak_speed, std::abs(c.v(c.t0 + static_cast<double>(k) / rate)));
    const double shortest = 2 * defaults.artifact / 1000;  // seconds
    const double least_swing = 2 * defaults.min_swing * range;
    const double least_speed_change = 1.25 * defaults.min_speed_swing * peak_speed;

    // velocity runs: between velocity events and the ends
    std::vector<double> v_times = {c.t0};
    for (const TrueEvent& e : events)
        if (e.velocity) v_times.push_back(e.time);
    v_times.push_back(t1);
    for (std::size_t i = 1; i < v_times.size(); ++i) {
        double p = v_times[i - 1], q = v_times[i];
        EXPECT_GE(q - p, shortest) << c.name << " velocity run at " << p;
        EXPECT_GE(std::abs(c.x(q) - c.x(p)), least_swing) << c.name << " velocity run at " << p;
    }
    // acceleration runs: between an end or an acceleration event and the
    // next acceleration event or end, with no velocity event between (not
    // the whole window)
    for (std::size_t i = 0; i <= events.size(); ++i) {
        bool from_start = i == 0, to_end = i == events.size();
        if (from_start && to_end) continue;
        if (!from_start && events[i - 1].velocity) continue;
        if (!to_end && events[i].velocity) continue;
        double p = from_start ? c.t0 : events[i - 1].time, q = to_end ? t1 : events[i].time;
        EXPECT_GE(q - p, shortest) << c.name << " acceleration run at " << p;
        EXPECT_GE(std::abs(c.v(q) - c.v(p)), least_speed_change) << c.name << " acceleration run at " << p;
    }
}

// The standard deviation, per unit of noise σ, of the noise in d[k] and c[k]
// (segments.hpp) of lowpass(x + noise): lowpass() is linear, so the
// filtered noise at frame k is Σ_i h[k][i] n_i with h[.][i] = lowpass(e_i),
// and its variance σ² Σ_i h[k][i]², edges included.
struct NoiseProfile {
    std::vector<double> d, c;  // c[0] unused
};

NoiseProfile noise_profile(std::size_t n) {
    std::vector<std::vector<double>> h(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> e(n, 0.0);
        e[i] = 1;
        h[i] = lowpass(e, rate, filter);
    }
    NoiseProfile p{std::vector<double>(n - 1, 0.0), std::vector<double>(n - 1, 0.0)};
    for (std::size_t k = 0; k + 1 < n; ++k) {
        double vd = 0, vc = 0;
        for (std::size_t i = 0; i < n; ++i) {
            double dk = h[i][k + 1] - h[i][k];
            vd += dk * dk;
            if (k > 0) {
                double ck = dk - (h[i][k] - h[i][k - 1]);
                vc += ck * ck;
            }
        }
        p.d[k] = std::sqrt(vd);
        p.c[k] = std::sqrt(vc);
    }
    return p;
}

// The noise's σ of the crossing time of event e, in frames (see the top),
// from the largest noise of the differences next to it.
double sigma_t(const Analytic& c, const NoiseProfile& p, const TrueEvent& e, double sigma) {
    const double at = (e.time - c.t0) * rate;
    const auto first = static_cast<std::size_t>(std::max(1.0, std::floor(at) - 1));
    const auto last = std::min(static_cast<std::size_t>(std::ceil(at) + 1), p.d.size() - 1);
    double noise = 0;
    for (std::size_t k = first; k <= last; ++k) noise = std::max(noise, e.velocity ? p.d[k] : p.c[k]);
    if (e.velocity) return sigma * noise / (std::abs(c.a(e.time)) / (rate * rate));
    return sigma * noise / (std::abs(c.j(e.time)) / (rate * rate * rate));
}

struct Reading {
    std::string word;
    std::vector<double> errors;  // frames between each border and its true event
};

Reading read(const std::vector<double>& x, const Analytic& c, const std::vector<TrueEvent>& events) {
    std::vector<Segment> s = segment(x, rate);
    Reading r;
    for (const Segment& g : s) r.word += to_char(g.kineteme);
    if (s.size() == events.size() + 1)
        for (std::size_t i = 0; i < events.size(); ++i)
            r.errors.push_back(std::abs(static_cast<double>(s[i].end) - (events[i].time - c.t0) * rate));
    return r;
}

// ---- the families ------------------------------------------------------------

// A sum of sinusoids: A (sin ω1 t + r sin(ω2 t + φ)).
Analytic sines(std::string name, double A, double f1, double r, double f2, double phase, double t0, std::size_t frames) {
    const double w1 = 2 * pi * f1, w2 = 2 * pi * f2;
    Analytic c;
    c.name = std::move(name);
    c.x = [=](double t) { return A * (std::sin(w1 * t) + r * std::sin(w2 * t + phase)); };
    c.v = [=](double t) { return A * (w1 * std::cos(w1 * t) + r * w2 * std::cos(w2 * t + phase)); };
    c.a = [=](double t) { return -A * (w1 * w1 * std::sin(w1 * t) + r * w2 * w2 * std::sin(w2 * t + phase)); };
    c.j = [=](double t) { return -A * (std::pow(w1, 3) * std::cos(w1 * t) + r * std::pow(w2, 3) * std::cos(w2 * t + phase)); };
    c.t0 = t0;
    c.frames = frames;
    return c;
}

// 1 Hz and 1.5 Hz, 3 s: G R Y B three times.
Analytic slow_sines() { return sines("12 (sin 2πt + 0.3 sin(3πt + 0.5))", 12, 1, 0.3, 1.5, 0.5, 0, 361); }

// 2 Hz and 3 Hz, from 0.195 s to 2.503 s (the window leaves out the extremum
// at 0.08 s and the inflection at 2.55 s, too near its ends).
Analytic fast_sines() { return sines("12 (sin 4πt + 0.3 sin(6πt + 1))", 12, 2, 0.3, 3, 1, 0.195, 278); }

// Rising with three hesitations a second: x = 10 t + a sin 6πt with
// a = 0.85·10 / 6π, x' = 10 (1 + 0.85 cos 6πt) > 0, inflections at k/6 s:
// G B G B ..., acceleration runs with no velocity event. The window starts
// 20 ms after the inflection at 0 and ends 137 ms after the one at 2 s, so
// that its partial first and last runs change the speed by most of a run's
// change (0.85 of the peak speed).
Analytic hesitations() {
    const double w = 6 * pi, a = 0.85 * 10 / w;
    Analytic c;
    c.name = "10t + 0.451 sin 6πt";
    c.x = [=](double t) { return 10 * t + a * std::sin(w * t); };
    c.v = [=](double t) { return 10 + a * w * std::cos(w * t); };
    c.a = [=](double t) { return -a * w * w * std::sin(w * t); };
    c.j = [=](double t) { return -a * w * w * w * std::cos(w * t); };
    c.t0 = 0.02;
    c.frames = 255;  // to 2.137 s
    c.closed_form = true;
    for (int k = 1; k <= 12; ++k) c.closed_acceleration.push_back(k / 6.0);
    return c;
}

// x' = 3A (t - 0.8)(t - 2.2), x'' = 3A (2t - 3): G R Y B on [0, 3].
Analytic cubic() {
    const double A = 12.8;  // range 2.34 A ≈ 30
    Analytic c;
    c.name = "cubic";
    c.x = [=](double t) { return A * (t * t * t - 4.5 * t * t + 5.28 * t); };
    c.v = [=](double t) { return 3 * A * (t - 0.8) * (t - 2.2); };
    c.a = [=](double t) { return A * (6 * t - 9); };
    c.j = [=](double) { return 6 * A; };
    c.frames = 361;
    c.closed_form = true;
    c.closed_velocity = {0.8, 2.2};
    c.closed_acceleration = {1.5};
    return c;
}

// x' = 4A (t - 0.5)(t - 1.5)(t - 2.5), x'' = A (12t² - 36t + 23), zero at
// 1.5 ± 1/√3: Y B G R Y B on [0, 3].
Analytic quartic() {
    const double A = 19.2;  // range 1.5625 A = 30
    Analytic c;
    c.name = "quartic";
    c.x = [=](double t) { return A * (std::pow(t, 4) - 6 * std::pow(t, 3) + 11.5 * t * t - 7.5 * t); };
    c.v = [=](double t) { return 4 * A * (t - 0.5) * (t - 1.5) * (t - 2.5); };
    c.a = [=](double t) { return A * (12 * t * t - 36 * t + 23); };
    c.j = [=](double t) { return A * (24 * t - 36); };
    c.frames = 361;
    c.closed_form = true;
    c.closed_velocity = {0.5, 1.5, 2.5};
    c.closed_acceleration = {1.5 - 1 / std::sqrt(3.0), 1.5 + 1 / std::sqrt(3.0)};
    return c;
}

// A minimum-jerk reach of 30° in T seconds: x = A (10τ³ − 15τ⁴ + 6τ⁵),
// τ = t/T; x' = 30 A τ²(1 − τ)² / T vanishes only at the ends, x'' =
// 60 A τ(1 − τ)(1 − 2τ) / T² at τ = 1/2. Those velocity zeros are the
// reach's ends: the window leaves out its first and last 7%, where the
// motion has barely started or nearly stopped (a capture's noise decides the
// sign of the velocity there; at τ = 0.07 the speed is still 10 times the
// noise of d), so the word is B G.
Analytic minimum_jerk(double T) {
    const double A = 30;
    Analytic c;
    c.name = "minimum jerk, T = " + std::to_string(T).substr(0, 3) + " s";
    c.x = [=](double t) {
        double u = t / T;
        return A * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5));
    };
    c.v = [=](double t) {
        double u = t / T;
        return 30 * A * u * u * (1 - u) * (1 - u) / T;
    };
    c.a = [=](double t) {
        double u = t / T;
        return 60 * A * u * (1 - u) * (1 - 2 * u) / (T * T);
    };
    c.j = [=](double t) {
        double u = t / T;
        return 60 * A * (1 - 6 * u + 6 * u * u) / (T * T * T);
    };
    c.t0 = 0.07 * T;
    c.frames = static_cast<std::size_t>(std::llround(0.86 * T * rate)) + 1;
    c.closed_form = true;
    c.closed_acceleration = {T / 2};
    return c;
}

std::vector<Analytic> families() {
    return {slow_sines(), fast_sines(), hesitations(), cubic(), quartic(), minimum_jerk(1), minimum_jerk(0.5)};
}

// ---- the tests --------------------------------------------------------------------

TEST(SyntheticTruth, TheTruthIsAsStated) {
    for (const Analytic& c : families()) {
        std::vector<TrueEvent> e = true_events(c);
        check_truth(c, e);
        // the derivatives are those of x (no typo in any)
        const double h = 1e-5;
        for (double t = c.t0 + 0.01; t < c.t1(); t += 0.1) {
            EXPECT_NEAR((c.x(t + h) - c.x(t - h)) / (2 * h), c.v(t), 1e-4 * (1 + std::abs(c.v(t)))) << c.name << " " << t;
            EXPECT_NEAR((c.v(t + h) - c.v(t - h)) / (2 * h), c.a(t), 1e-4 * (1 + std::abs(c.a(t)))) << c.name << " " << t;
            EXPECT_NEAR((c.a(t + h) - c.a(t - h)) / (2 * h), c.j(t), 1e-4 * (1 + std::abs(c.j(t)))) << c.name << " " << t;
        }
    }
    EXPECT_EQ(true_word(slow_sines(), true_events(slow_sines())), "GRYBGRYBGRYB");
    EXPECT_EQ(true_word(fast_sines(), true_events(fast_sines())), "YBGRYBGRYBGRYBGRYB");
    EXPECT_EQ(true_word(hesitations(), true_events(hesitations())), "GBGBGBGBGBGBG");
    EXPECT_EQ(true_word(cubic(), true_events(cubic())), "GRYB");
    EXPECT_EQ(true_word(quartic(), true_events(quartic())), "YBGRYB");
    EXPECT_EQ(true_word(minimum_jerk(1), true_events(minimum_jerk(1))), "BG");
}

double worst(const std::vector<double>& errors) { return errors.empty() ? 0 : *std::max_element(errors.begin(), errors.end()); }

TEST(SyntheticTruth, ExactSamples) {
    for (const Analytic& c : families()) {
        std::vector<TrueEvent> e = true_events(c);
        Reading r = read(sample(c), c, e);
        EXPECT_EQ(r.word, true_word(c, e)) << c.name;
        for (std::size_t i = 0; i < r.errors.size(); ++i) EXPECT_LE(r.errors[i], 1.0) << c.name << " event " << i;
        std::printf("[ synthetic ] %-36s exact     %-18s worst border error %.3f frames\n", c.name.c_str(),
                    r.word.c_str(), worst(r.errors));
    }
}

TEST(SyntheticTruth, ExactSamplesLowpassed) {
    for (const Analytic& c : families()) {
        std::vector<TrueEvent> e = true_events(c);
        std::vector<double> x = sample(c), filtered = lowpass(x, rate, filter);
        Reading r = read(filtered, c, e);
        EXPECT_EQ(r.word, true_word(c, e)) << c.name;
        for (std::size_t i = 0; i < r.errors.size(); ++i) EXPECT_LE(r.errors[i], 1.0) << c.name << " event " << i;
        // the filter moves no border by more than a frame
        std::vector<Segment> before = segment(x, rate), after = segment(filtered, rate);
        ASSERT_EQ(before.size(), after.size()) << c.name;
        for (std::size_t i = 0; i < before.size(); ++i) {
            EXPECT_EQ(before[i].kineteme, after[i].kineteme) << c.name << " " << i;
            EXPECT_LE(std::abs(static_cast<double>(before[i].end) - static_cast<double>(after[i].end)), 1.0)
                << c.name << " border " << i;
        }
        std::printf("[ synthetic ] %-36s lowpassed %-18s worst border error %.3f frames\n", c.name.c_str(),
                    r.word.c_str(), worst(r.errors));
    }
}

// With noise, after the filter: the exact word for every seed, and every
// border within its bound. (The filter's edges carry more noise — the last
// difference of a filtered curve about 6.5 times an inner one's — which is
// why runs cut by an end of the clip are judged by their length alone:
// segments.hpp.)
// Noise of range / `fraction`, 32 seeds; returns the worst border error over
// every family and seed.
double noisy_run(double fraction, const char* label) {
    double worst_all = 0;
    for (const Analytic& c : families()) {
        std::vector<TrueEvent> e = true_events(c);
        std::vector<double> x = sample(c);
        const double sigma = range_of(x) / fraction;
        const NoiseProfile profile = noise_profile(x.size());
        std::vector<double> bound(e.size());
        double largest_sigma_t = 0;
        for (std::size_t i = 0; i < e.size(); ++i) {
            double s = sigma_t(c, profile, e[i], sigma);
            largest_sigma_t = std::max(largest_sigma_t, s);
            bound[i] = std::max(1.0, 0.5 + 4 * s);
        }
        double worst_v = 0, worst_a = 0, worst_within_1 = 0;  // the last: events whose bound is 1 frame
        double worst_ratio = 0;                                // error / bound
        for (unsigned seed = 1; seed <= 32; ++seed) {
            std::mt19937 rng(seed);
            std::normal_distribution<double> noise(0, sigma);
            std::vector<double> noisy = x;
            for (double& v : noisy) v += noise(rng);
            Reading r = read(lowpass(noisy, rate, filter), c, e);
            EXPECT_EQ(r.word, true_word(c, e)) << c.name << " seed " << seed;
            for (std::size_t i = 0; i < r.errors.size(); ++i) {
                EXPECT_LE(r.errors[i], bound[i]) << c.name << " seed " << seed << " event " << i << " at "
                                                 << e[i].time << " s";
                (e[i].velocity ? worst_v : worst_a) = std::max(e[i].velocity ? worst_v : worst_a, r.errors[i]);
                worst_ratio = std::max(worst_ratio, r.errors[i] / bound[i]);
                if (bound[i] == 1.0) worst_within_1 = std::max(worst_within_1, r.errors[i]);
                worst_all = std::max(worst_all, r.errors[i]);
            }
        }
        std::printf("[ synthetic ] %s %-36s noisy σ=%.5f  worst error: velocity zeros %.3f, acceleration zeros %.3f "
                    "frames (largest σt %.2f; where the bound is 1 frame: %.3f; error/bound at most %.2f)\n",
                    label, c.name.c_str(), sigma, worst_v, worst_a, largest_sigma_t, worst_within_1, worst_ratio);
    }
    return worst_all;
}

TEST(SyntheticTruth, NoisySamplesLowpassed) { noisy_run(600, "0.05° on 30°"); }

// Noise at the corpus's number precision (CMU AMC writes 6 significant
// digits: 0.0001° steps on a curve of tens of degrees), 1/100000 of the
// range: every σt is under 1/8 frame, so every border of every family is
// within 1 frame, and the words are exact.
TEST(SyntheticTruth, NoisySamplesAtCorpusPrecisionAreWithinAFrame) {
    EXPECT_LE(noisy_run(100000, "precision"), 1.0);
}

}  // namespace
}  // namespace hal::analyzer
