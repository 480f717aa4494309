// Bridges (compose/bridge.hpp): for every end state (B, G, R, Y, rest) ×
// start state (B, G, R, Y, rest) × displacement sign (−, 0, +), at several
// scales and durations, the bridge is legal next to its neighbours and
// inside (classify), is the first shortest word that can move the DOF that
// way (checked against a brute-force search of every word), adds up to the
// displacement, has every displacement of its kineteme's sign and non-zero
// (0 for a hold), shares the transition's duration equally, and joins its
// neighbours through compose::sequence and both syntheses. bridge_word for
// every pair, the forbidden ones with their shortest legal fillers.
#include "compose/bridge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "compiler/paper_synthesis.hpp"
#include "compiler/smooth_synthesis.hpp"
#include "compose/part.hpp"
#include "tests/unit/compose_support.hpp"

namespace hal::compose {
namespace {

using K = Kineteme;
using State = std::optional<K>;  // nullopt: at rest

const State states[] = {K::B, K::G, K::R, K::Y, std::nullopt};
const K letters[] = {K::B, K::G, K::R, K::Y, K::H};

std::string name(State s) { return s ? std::string(1, to_char(*s)) : "rest"; }

std::string word_of(const std::vector<checked::Atom>& atoms) {
    std::string w;
    for (const checked::Atom& a : atoms) w += to_char(a.kineteme);
    return w;
}

bool allowed(K a, K b) { return classify(a, b) == Transition::allowed; }

// Whether `word` may stand between `from` and `to`: after rest a B, an R or
// a hold (which merges with the rest); before rest a G, a Y or a hold.
bool legal(State from, const std::string& word, State to) {
    for (std::size_t i = 0; i < word.size(); ++i) {
        K k = *kineteme_from_char(word[i]);
        if (i == 0 && !(from ? allowed(*from, k) : (is_hold(k) || allowed(K::H, k)))) return false;
        if (i > 0 && !allowed(*kineteme_from_char(word[i - 1]), k)) return false;
    }
    K last = *kineteme_from_char(word.back());
    return to ? allowed(last, *to) : (is_hold(last) || allowed(last, K::H));
}

// Whether a word can move a DOF by a displacement of sign `d`: rising atoms
// for a rise, falling ones for a fall, a single hold or both for none.
bool can_move(const std::string& word, int d) {
    bool rises = false, falls = false;
    for (char c : word) {
        int v = velocity_sign(*kineteme_from_char(c));
        rises |= v > 0, falls |= v < 0;
    }
    if (d > 0) return rises;
    if (d < 0) return falls;
    return word == "H" || (rises && falls);
}

// The specification by brute force: the first word, shortest first and
// letter by letter in the order B < G < R < Y < H, that is legal and can move.
std::string first_word(State from, State to, int d) {
    for (std::size_t length = 1; length <= 6; ++length) {
        std::vector<std::size_t> digit(length, 0);
        for (;;) {
            std::string w;
            for (std::size_t i : digit) w += to_char(letters[i]);
            if (legal(from, w, to) && can_move(w, d)) return w;
            std::size_t i = length;
            while (i > 0 && ++digit[i - 1] == 5) digit[--i] = 0;
            if (i == 0) break;
        }
    }
    return "";
}

// The velocity a state's atom has (per frame), at a scale.
double velocity(State s, double scale) {
    if (!s) return 0;
    return velocity_sign(*s) * scale * (speeds_up(*s) ? 0.6 : 0.25);
}

// A part whose DOF ends (or starts) in `s` at `value`: one atom of that
// kineteme, or a constant at rest.
Part side(State s, double value, double scale, bool ends) {
    checked::Track t;
    t.joint = "j";
    t.channel = "Xrotation";
    if (!s) {
        t.form = checked::TrackForm::constant;
        t.initial = value;
        return Part{10.0, {t}};
    }
    double d = velocity(s, scale) * 10;
    t.initial = ends ? value - d : value;
    t.atoms = {{*s, 10, d}};
    t.word = {*s};
    return Part{10.0, {t}};
}

struct Scale {
    double value, velocity;
};

TEST(ComposeBridge, EveryEndStateStartStateAndDirection) {
    // (a moving end's velocity is never 0: a checked atom's displacement is not)
    const Scale scales[] = {{7.5, 1}, {0.003, 0.0004}, {0.0004, 1}, {500, 20}, {7.5 * 3.14159265358979, 0.37}};
    const double durations[] = {48, 5, 2, 1, 7.3, 0.5};
    int cases = 0, with_holds = 0;
    std::size_t longest = 0;
    for (State from : states)
        for (State to : states)
            for (int sign : {-1, 0, 1})
                for (const Scale& scale : scales)
                    for (double frames : durations) {
                        SCOPED_TRACE(name(from) + " -> " + name(to) + " sign " + std::to_string(sign) + " scale " +
                                     std::to_string(scale.value) + " frames " + std::to_string(frames));
                        EndState a{10, from, velocity(from, scale.velocity)};
                        EndState b{10 + sign * scale.value, to, velocity(to, scale.velocity)};
                        const double d = b.value - a.value;  // what the bridge moves by
                        std::vector<checked::Atom> atoms = bridge(a, b, frames);
                        ASSERT_FALSE(atoms.empty());
                        std::string word = word_of(atoms);
                        EXPECT_TRUE(legal(from, word, to)) << word;
                        EXPECT_EQ(word, first_word(from, to, sign));
                        longest = std::max(longest, word.size());
                        // displacements: the kineteme's sign, never zero (a hold's exactly zero), adding up to d
                        double sum = 0, size = std::fabs(d);
                        for (const checked::Atom& x : atoms) {
                            if (is_hold(x.kineteme)) {
                                EXPECT_EQ(x.displacement, 0) << word;
                            } else {
                                EXPECT_GT(velocity_sign(x.kineteme) * x.displacement, 0) << word;
                            }
                            EXPECT_TRUE(std::isfinite(x.displacement));
                            sum += x.displacement;
                            size = std::max(size, std::fabs(x.displacement));
                        }
                        EXPECT_LE(std::fabs(sum - d), 1e-12 * size) << word << " sums to " << sum;
                        // durations: equal shares, whole frames when the transition is whole and long enough
                        double total = 0;
                        const double n = static_cast<double>(atoms.size());
                        const bool whole = frames == std::floor(frames) && frames >= n;
                        for (const checked::Atom& x : atoms) {
                            EXPECT_GT(x.frames, 0);
                            if (whole) {
                                EXPECT_EQ(x.frames, std::floor(x.frames));
                                EXPECT_LE(std::fabs(x.frames - frames / n), 1);
                                EXPECT_LE(x.frames, atoms.front().frames);  // the first ones get the extra frames
                            } else {
                                EXPECT_EQ(x.frames, frames / n);
                            }
                            total += x.frames;
                        }
                        if (whole) {
                            EXPECT_EQ(total, frames);
                        } else {
                            EXPECT_NEAR(total, frames, 1e-12 * frames);
                        }
                        with_holds += word.find('H') != std::string::npos;
                        ++cases;
                    }
    EXPECT_EQ(cases, 5 * 5 * 3 * 5 * 6);
    EXPECT_EQ(longest, 4u);  // B -> G falling: G R Y B
    EXPECT_GT(with_holds, 0);
}

// The bridge between real parts: a part ending in one state, the bridge, a
// part starting in the other, through compose::sequence (the transition the
// expander builds) and through both syntheses, whose contracts are the
// checker's rules.
TEST(ComposeBridge, JoinsItsNeighbours) {
    RestValue rest = [](const checked::Track&) -> std::optional<double> { return 0.0; };
    int joined = 0;
    for (State from : states)
        for (State to : states)
            for (int sign : {-1, 0, 1})
                for (double frames : {48.0, 3.0, 2.5}) {
                    SCOPED_TRACE(name(from) + " -> " + name(to) + " sign " + std::to_string(sign));
                    Part a = side(from, 10, 1, true), b = side(to, 10 + 7.5 * sign, 1, false);
                    std::optional<EndState> end = end_state(a, a.tracks[0]), start = start_state(b, b.tracks[0]);
                    ASSERT_TRUE(end && start);
                    EXPECT_EQ(end->kineteme, from);
                    EXPECT_EQ(start->kineteme, to);
                    checked::Track t = a.tracks[0];
                    t.form = checked::TrackForm::quantitative;
                    t.initial = end->value;
                    t.atoms = bridge(*end, *start, frames);
                    t.word.clear();
                    for (const checked::Atom& x : t.atoms) t.word.push_back(x.kineteme);
                    std::vector<Problem> problems;
                    std::optional<Part> ab = sequence(a, Part{frames, {t}}, rest, problems);
                    ASSERT_TRUE(ab) << problems.size();
                    std::optional<Part> abc = sequence(*ab, b, rest, problems);
                    ASSERT_TRUE(abc) << problems.size();
                    EXPECT_TRUE(problems.empty());
                    const checked::Track& whole = abc->tracks[0];
                    EXPECT_EQ(whole.total_frames(), 20 + frames);
                    EXPECT_NO_THROW(compiler::smooth_curve(whole, 120));
                    EXPECT_NO_THROW(compiler::paper_curve(whole, 120));
                    ++joined;
                }
    EXPECT_EQ(joined, 5 * 5 * 3 * 3);
}

// docs/notation.md's example: 'B 26f +15' ending one part and the next part
// starting with R 10 degrees lower get G R Y.
TEST(ComposeBridge, TheDocumentedExample) {
    std::vector<checked::Atom> atoms = bridge({0, K::B, 15.0 / 26}, {-10, K::R, -0.5}, 48);
    EXPECT_EQ(word_of(atoms), "GRY");
    EXPECT_EQ(atoms[0].frames, 16);
    EXPECT_EQ(atoms[1].frames, 16);
    EXPECT_EQ(atoms[2].frames, 16);
    EXPECT_GT(atoms[0].displacement, 0);  // up a little while decelerating
    EXPECT_NEAR(atoms[0].displacement + atoms[1].displacement + atoms[2].displacement, -10, 1e-12 * 10);
    // both at rest, no change: a single hold
    atoms = bridge({3, std::nullopt, 0}, {3, std::nullopt, 0}, 30);
    ASSERT_EQ(atoms.size(), 1u);
    EXPECT_EQ(atoms[0].kineteme, K::H);
    EXPECT_EQ(atoms[0].frames, 30);
    EXPECT_EQ(atoms[0].displacement, 0);
}

TEST(ComposeBridge, BridgeWordForEveryPair) {
    // from (rows) -> to (columns): "" where the border is allowed (or the
    // kinetemes are equal, and merge), else the shortest legal filler
    // clang-format off
    const char* expected[5][5] = {
        //        B     G     R     Y     rest
        /* B */ {"",   "",   "G",  "GR", "G"},
        /* G */ {"",   "",   "",   "R",  ""},
        /* R */ {"Y",  "YB", "",   "",   "Y"},
        /* Y */ {"",   "B",  "",   "",   ""},
        /* rest */ {"", "B",  "",   "R",  ""},
    };
    // clang-format on
    for (std::size_t i = 0; i < 5; ++i)
        for (std::size_t j = 0; j < 5; ++j) {
            State from = states[i], to = states[j];
            std::string w = bridge_word(from, to);
            EXPECT_EQ(w, expected[i][j]) << name(from) << " -> " << name(to);
            K a = from.value_or(K::H), b = to.value_or(K::H);
            Transition t = classify(a, b);
            bool fine = t == Transition::allowed || t == Transition::repeated;
            EXPECT_EQ(w.empty(), fine) << name(from) << " -> " << name(to);
            if (fine) continue;
            // the filler makes every border legal, and no shorter word does
            std::string path = std::string(1, to_char(a)) + w + to_char(b);
            for (std::size_t k = 0; k + 1 < path.size(); ++k)
                EXPECT_TRUE(allowed(*kineteme_from_char(path[k]), *kineteme_from_char(path[k + 1]))) << path;
            for (std::size_t length = 1; length < w.size(); ++length) {
                std::vector<std::size_t> digit(length, 0);
                for (;;) {
                    std::string v(1, to_char(a));
                    for (std::size_t d : digit) v += to_char(letters[d]);
                    v += to_char(b);
                    bool ok = true;
                    for (std::size_t k = 0; k + 1 < v.size(); ++k)
                        ok &= allowed(*kineteme_from_char(v[k]), *kineteme_from_char(v[k + 1]));
                    EXPECT_FALSE(ok) << v << " is shorter than " << path;
                    std::size_t x = length;
                    while (x > 0 && ++digit[x - 1] == 5) digit[--x] = 0;
                    if (x == 0) break;
                }
            }
        }
}

}  // namespace
}  // namespace hal::compose
