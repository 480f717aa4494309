// Joins: where composition puts two parts one after another (a sequence, a
// repeat, a transition, a hold), the compiled curves are as smooth as at any
// other atom border, with both synthesis methods. Every track's curve
// (compiler::track_curve, the one compile_action samples) is evaluated on
// both sides of each border, at the join instants and elsewhere.
//
// What the mathematics guarantees, at every border, joins included (a join
// is an atom border like any other once the parts are expanded; where two
// equal kinetemes meet they merge and the join is inside one quartic, C∞):
//   both methods  the value is continuous: every piece starts at the end
//                 value of the one before (paper_synthesis.hpp,
//                 smooth_synthesis.hpp: q(0) = 0, q(1) = 1);
//   smooth        C¹ at every border but where a "(C1 relaxed)" note sits
//                 on the atom after it, C² where neither C1 nor C2 was
//                 relaxed (smooth_synthesis.hpp); at a hold's border and at
//                 an extremum (x' = 0 on both sides) C¹ always, at a hold's
//                 border and an inflection (x'' = 0 on both sides) C² always;
//   paper         C¹ at extrema and at holds' borders (x' = 0 on both
//                 sides), C² at inflections and holds' borders (x'' = 0 on
//                 both sides); at an inflection the velocity may jump, but
//                 both sides have the kineteme's sign and each is at most 2 ×
//                 its atom's mean velocity |D|/T (the rows of Table 1: 30/19,
//                 26/19, 12/19 or, next to a hold, 2), so |Δv| < 2 · max of
//                 the two mean velocities.
// "Continuous" is to 1e-9 of the scale: the values' size for values, the
// larger mean velocity |D|/T (acceleration |D|/T²) of the two atoms for
// derivatives, as in smooth_synthesis_test.cpp. The test prints the largest
// jumps at joins and elsewhere, relative to the largest velocity inside the
// atoms.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "compiler/compile.hpp"
#include "tests/unit/compose_support.hpp"

namespace hal {
namespace {

const char* const script = R"(hal 2
rate 120
skeleton "skeletons/humanoid.bvh"

action steps
  play left_leg repeat 4
end

action both_legs
  play left_leg repeat 3
  play left_leg mirror phase 0.5 repeat 3
end

action direct
  play left_leg
  then left_leg speed 1.5
  then left_leg amplitude 0.5
  then left_leg phase 0 duration 100f
end

action bridged
  play left_leg
  then transition 0.4s
  then raise_arm
  then hold 0.25s
  then transition 0.3s
  then left_leg mirror
  then transition 0.5s
end

action left_leg
  LeftHip.Xrotation  -30 | B 26f +15  G 40f +25  R 26f -22  Y 40f -18
  LeftKnee.Xrotation   5 | B 53f +30  G 13f +10  R 33f -30  Y 33f -10
  LeftAnkle.Xrotation  0 | B  4f  +3  G  7f  +3  R 22f  -9  Y 33f  -7  B 10f +13
                         | G  8f +12  R 10f  -9  Y 22f  -8  B 16f  +2
end

action raise_arm
  RightShoulder.Zrotation  0 | R 30f -40  Y 30f -40
  RightElbow.Yrotation     0 | B 30f +20  G 30f +25
end
)";

// Each composed action and the durations (frames) of the parts it joins, in
// order: the joins are at their partial sums.
struct Case {
    const char* action;
    std::vector<double> parts;
};
const Case cases[] = {
    {"steps", {132, 132, 132, 132}},
    {"both_legs", {132, 132, 132}},
    {"direct", {132, 88, 132, 100}},
    {"bridged", {132, 48, 60, 30, 36, 132, 60}},
};

struct Jumps {
    std::size_t joins = 0, merged = 0, borders = 0, relaxed_c1 = 0, relaxed_c2 = 0;
    double join_dv = 0, other_dv = 0, join_da = 0, other_da = 0;  // relative to the largest |x'| inside atoms
    double largest_v = 0;
};

bool has_note(const std::vector<compiler::SynthesisNote>& notes, std::size_t atom, const char* what) {
    for (const compiler::SynthesisNote& n : notes)
        if (n.atom == atom && n.what.find(what) != std::string::npos) return true;
    return false;
}

void check_borders(const checked::Track& track, double rate, compiler::Method method, const std::vector<double>& joins,
                   const std::string& context, Jumps& jumps) {
    compiler::CompileOptions options;
    options.method = method;
    std::vector<compiler::SynthesisNote> notes;
    compiler::TrackCurve curve = compiler::track_curve(track, rate, options, &notes);
    if (track.form != checked::TrackForm::quantitative) return;
    ASSERT_EQ(curve.pieces.size(), track.atoms.size()) << context;
    double size = std::fabs(track.initial);
    for (const checked::Atom& a : track.atoms) size += std::fabs(a.displacement);
    double local_v = 0;
    for (const compiler::Piece& p : curve.pieces)
        for (int i = 0; i <= 16; ++i) local_v = std::max(local_v, std::fabs(p.derivative(1, p.duration * i / 16)));
    jumps.largest_v = std::max(jumps.largest_v, local_v);
    std::vector<bool> is_join(curve.pieces.size(), false);
    for (double frames : joins) {
        double t = frames / rate;
        bool found = false;
        for (std::size_t k = 1; k < curve.pieces.size(); ++k)
            if (std::fabs(curve.pieces[k].start - t) <= 1e-9) is_join[k] = found = true;
        ++(found ? jumps.joins : jumps.merged);
    }
    for (std::size_t k = 1; k < curve.pieces.size(); ++k) {
        const compiler::Piece& p = curve.pieces[k - 1];
        const compiler::Piece& q = curve.pieces[k];
        const checked::Atom& left = track.atoms[k - 1];
        const checked::Atom& right = track.atoms[k];
        std::string at = fmt::format("{} border {} ({}|{}) at {}f{}", context, k, to_char(left.kineteme),
                                     to_char(right.kineteme), q.start * rate, is_join[k] ? ", a join" : "");
        auto mean_v = [&](const checked::Atom& a) { return std::fabs(a.displacement) / (a.frames / rate); };
        auto mean_a = [&](const checked::Atom& a) { return std::fabs(a.displacement) / std::pow(a.frames / rate, 2); };
        const double v = std::max(mean_v(left), mean_v(right)), a = std::max(mean_a(left), mean_a(right));
        const double dx = std::fabs(p.value(p.duration) - q.value(0));
        const double dv = std::fabs(p.derivative(1, p.duration) - q.derivative(1, 0));
        const double da = std::fabs(p.derivative(2, p.duration) - q.derivative(2, 0));
        ++jumps.borders;
        EXPECT_LE(dx, 1e-9 * size) << at;
        const bool hold = is_hold(left.kineteme) || is_hold(right.kineteme);
        const bool extremum = !hold && velocity_sign(left.kineteme) != velocity_sign(right.kineteme);
        const bool inflection = !hold && !extremum;
        if (method == compiler::Method::smooth) {
            bool c1 = has_note(notes, k, "(C1 relaxed)"), c2 = has_note(notes, k, "(C2 relaxed)");
            jumps.relaxed_c1 += c1, jumps.relaxed_c2 += c2;
            if (!c1 || extremum || hold) {
                EXPECT_LE(dv, 1e-9 * v) << at;
            }
            if ((!c1 && !c2) || inflection || hold) {
                EXPECT_LE(da, 1e-9 * a) << at;
            }
        } else {
            if (extremum || hold) {
                EXPECT_LE(dv, 1e-9 * v) << at;
            }
            if (inflection) {
                EXPECT_LT(dv, 2 * v) << at;
                EXPECT_GT(velocity_sign(left.kineteme) * p.derivative(1, p.duration), 0) << at;
                EXPECT_GT(velocity_sign(right.kineteme) * q.derivative(1, 0), 0) << at;
            }
            if (inflection || hold) {
                EXPECT_LE(da, 1e-9 * a) << at;
            }
        }
        double& worst_v = is_join[k] ? jumps.join_dv : jumps.other_dv;
        double& worst_a = is_join[k] ? jumps.join_da : jumps.other_da;
        worst_v = std::max(worst_v, dv);
        worst_a = std::max(worst_a, da / rate);  // per frame: a velocity change over one frame
    }
}

void joins(compiler::Method method) {
    runtime::Skeleton skeleton = test::humanoid_skeleton();
    auto c = test::compose_text(std::string(HAL_EXAMPLES_DIR) + "/__joins_test.hal", script, &skeleton);
    ASSERT_TRUE(c->ok()) << c->report();
    Jumps total;
    for (const Case& k : cases) {
        std::optional<checked::Script> flat = c->expand(k.action);
        ASSERT_TRUE(flat) << c->report();
        const checked::Action& action = flat->actions.front();
        std::vector<double> at(k.parts.size() - 1);
        std::partial_sum(k.parts.begin(), k.parts.end() - 1, at.begin());
        EXPECT_NEAR(compiler::action_seconds(action, flat->rate) * flat->rate,
                    std::accumulate(k.parts.begin(), k.parts.end(), 0.0), 1e-9)
            << k.action;
        Jumps jumps;
        for (const checked::Track& t : action.tracks) check_borders(t, flat->rate, method, at, k.action, jumps);
        std::printf(
            "  %-6s %-9s %3zu borders, %2zu at joins (+%zu joins inside a merged atom)%s: largest |dv| at joins "
            "%.3g, elsewhere %.3g; |da|/rate %.3g and %.3g (of the largest |v| %.4g per s)\n",
            std::string(compiler::method_name(method)).c_str(), k.action, jumps.borders, jumps.joins, jumps.merged,
            method == compiler::Method::smooth
                ? fmt::format(", {} C1 and {} C2 couplings relaxed", jumps.relaxed_c1, jumps.relaxed_c2).c_str()
                : "",
            jumps.join_dv / jumps.largest_v, jumps.other_dv / jumps.largest_v, jumps.join_da / jumps.largest_v,
            jumps.other_da / jumps.largest_v, jumps.largest_v);
        total.joins += jumps.joins;
    }
    EXPECT_GT(total.joins, 20u);  // the joins are borders: the test measures something
}

TEST(ComposeJoins, Smooth) { joins(compiler::Method::smooth); }
TEST(ComposeJoins, Paper) { joins(compiler::Method::paper); }

}  // namespace
}  // namespace hal
