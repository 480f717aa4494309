// A periodic flat script as one cycle and its repetition (compose/cycles.hpp),
// on synthetic tracks whose every value is known: identical cycles become one
// cycle action repeated, and expanding the written text gives back the very
// atoms; a cycle with another word is written out; a DOF that travels or
// does not repeat stays flat; joins are continuous, so the text checks and
// expands to the action's exact length; too few cycles is refused.
#include "compose/cycles.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grammar/script_writer.hpp"
#include "tests/unit/compose_support.hpp"

namespace hal::compose {
namespace {

using K = Kineteme;
using checked::Atom;
using checked::Track;
using checked::TrackForm;

Track track(std::string joint, std::string channel, double initial, std::vector<Atom> atoms) {
    Track t;
    t.joint = std::move(joint);
    t.channel = std::move(channel);
    t.kind = t.channel[0] == 't' ? checked::ChannelKind::translation : checked::ChannelKind::rotation;
    t.initial = initial;
    t.atoms = std::move(atoms);
    for (const Atom& a : t.atoms) t.word.push_back(a.kineteme);
    return t;
}

// `atoms` appended `count` times.
void append(std::vector<Atom>& out, const std::vector<Atom>& atoms, int count = 1) {
    for (int i = 0; i < count; ++i) out.insert(out.end(), atoms.begin(), atoms.end());
}

checked::Script script_of(std::vector<Track> tracks, std::string name = "walk") {
    checked::Script s;
    s.rate = 120;
    checked::Action a;
    a.name = std::move(name);
    a.tracks = std::move(tracks);
    s.actions.push_back(std::move(a));
    return s;
}

// A hip: the lead-in R Y from -5 down to -30, then cycles B G R Y of 120
// frames each between the minima, then a tail B G. Its borders are on the
// boundaries 30, 150, 270, ...
const std::vector<Atom> hip_cycle = {{K::B, 30, 25}, {K::G, 30, 25}, {K::R, 30, -25}, {K::Y, 30, -25}};
Track hip(int cycles, std::string joint = "lfemur") {
    std::vector<Atom> atoms = {{K::R, 15, -10}, {K::Y, 15, -15}};
    append(atoms, hip_cycle, cycles);
    append(atoms, {{K::B, 20, 15}, {K::G, 10, 5}});
    return track(std::move(joint), "rx", -5, atoms);
}

// A knee turning 20 frames before and after each boundary: its G is cut in
// two halves of +10 at every boundary.
Track knee(int cycles) {
    std::vector<Atom> atoms = {{K::B, 10, 5}};
    append(atoms, {{K::G, 40, 20}, {K::R, 40, -30}, {K::Y, 20, -10}, {K::B, 20, 20}}, cycles);
    append(atoms, {{K::G, 40, 20}, {K::R, 10, -5}});
    return track("ltibia", "rx", 5, atoms);
}

std::vector<double> boundaries(int cycles) {
    std::vector<double> b;
    for (int i = 0; i <= cycles; ++i) b.push_back(30 + 120.0 * i);
    return b;
}

// The text written, read back (parse, check, compose) and expanded.
checked::Script expanded(const CycleScript& c) {
    std::string text = write_script(c.script);
    auto composed = test::compose_text("cycles.hal", text, nullptr);
    EXPECT_TRUE(composed->ok()) << composed->report() << text;
    std::optional<checked::Script> flat = composed->expand();
    EXPECT_TRUE(flat) << composed->report() << text;
    return flat ? *flat : checked::Script{};
}

const Track* find(const checked::Action& a, const std::string& joint, const std::string& channel) {
    for (const Track& t : a.tracks)
        if (t.joint == joint && t.channel == channel) return &t;
    return nullptr;
}

void expect_same_atoms(const Track& want, const Track& got) {
    EXPECT_EQ(got.form, want.form);
    EXPECT_NEAR(got.initial, want.initial, 1e-9);
    ASSERT_EQ(got.atoms.size(), want.atoms.size()) << dof_name(want);
    for (std::size_t k = 0; k < want.atoms.size(); ++k) {
        EXPECT_EQ(got.atoms[k].kineteme, want.atoms[k].kineteme) << dof_name(want) << " atom " << k;
        EXPECT_NEAR(got.atoms[k].frames, want.atoms[k].frames, 1e-9) << dof_name(want) << " atom " << k;
        EXPECT_NEAR(got.atoms[k].displacement, want.atoms[k].displacement, 1e-9) << dof_name(want) << " atom " << k;
    }
}

double end_value(const Track& t) {
    double v = t.initial;
    for (const Atom& a : t.atoms) v += a.displacement;
    return v;
}

const checked::Action* action_named(const checked::Script& s, const std::string& name) {
    for (const checked::Action& a : s.actions)
        if (a.name == name) return &a;
    return nullptr;
}

std::string plays(const checked::Action& main) {
    std::string out;
    for (const checked::Layer& layer : main.layers)
        for (const checked::Played& p : layer.parts) {
            out += (out.empty() ? "" : " | ") + p.name;
            for (const checked::Modifier& m : p.modifiers)
                out += fmt::format(" {}{:g}", m.kind == checked::Modifier::Kind::repeat ? "repeat " : "duration ", m.value);
        }
    return out;
}

TEST(CycleScript, IdenticalCyclesAreOneCycleRepeatedAndExpandToTheSameAtoms) {
    checked::Script flat = script_of({hip(4), knee(4)});
    std::string why;
    std::optional<CycleScript> c = cycle_script(flat, boundaries(4), {}, why);
    ASSERT_TRUE(c) << why;
    EXPECT_EQ(c->cycles, 4u);
    EXPECT_EQ(c->regular, 4u);
    EXPECT_TRUE(c->differing.empty());
    EXPECT_EQ(c->cycle_frames, 120);
    EXPECT_EQ(c->cyclic_dofs(), 2u);
    EXPECT_EQ(c->dofs[0].word, "BGRY");
    EXPECT_EQ(c->dofs[1].word, "GRYBG");  // the G cut at both ends; repeated, the two halves merge
    ASSERT_EQ(c->script.actions.size(), 4u);
    EXPECT_EQ(c->script.version, 2);
    const checked::Action& main = c->script.actions[0];
    EXPECT_EQ(main.name, "walk");
    EXPECT_TRUE(main.tracks.empty());
    EXPECT_EQ(plays(main), "lead_in | cycle repeat 4 | tail");
    const checked::Action* cycle = action_named(c->script, "cycle");
    ASSERT_TRUE(cycle);
    const Track* knee_cycle = find(*cycle, "ltibia", "rx");
    ASSERT_TRUE(knee_cycle);
    expect_same_atoms(track("ltibia", "rx", 20, {{K::G, 20, 10}, {K::R, 40, -30}, {K::Y, 20, -10}, {K::B, 20, 20}, {K::G, 20, 10}}),
                      *knee_cycle);

    checked::Script back = expanded(*c);
    ASSERT_EQ(back.actions.size(), 1u);
    for (const Track& t : flat.actions[0].tracks) {
        const Track* got = find(back.actions[0], t.joint, t.channel);
        ASSERT_TRUE(got) << dof_name(t);
        expect_same_atoms(t, *got);
    }
}

TEST(CycleScript, ACycleWithAnotherWordIsWrittenOut) {
    // six cycles; in the third the hips' rise has a second inflection (B G B G instead of B G)
    auto odd_hip = [](std::string joint) {
        std::vector<Atom> atoms = {{K::R, 15, -10}, {K::Y, 15, -15}};
        append(atoms, hip_cycle, 2);
        append(atoms, {{K::B, 15, 10}, {K::G, 15, 10}, {K::B, 15, 10}, {K::G, 15, 20}, {K::R, 30, -25}, {K::Y, 30, -25}});
        append(atoms, hip_cycle, 3);
        append(atoms, {{K::B, 20, 15}, {K::G, 10, 5}});
        return track(std::move(joint), "rx", -5, atoms);
    };
    checked::Script flat = script_of({odd_hip("lfemur"), odd_hip("rfemur"), odd_hip("lhumerus"), knee(6)});
    std::string why;
    std::optional<CycleScript> c = cycle_script(flat, boundaries(6), {}, why);
    ASSERT_TRUE(c) << why;
    EXPECT_EQ(c->regular, 5u);
    EXPECT_EQ(c->differing, std::vector<std::size_t>{2});
    EXPECT_EQ(c->cyclic_dofs(), 4u);
    EXPECT_EQ(c->dofs[0].matching, 5u);
    EXPECT_EQ(plays(c->script.actions[0]), "lead_in | cycle repeat 2 | cycle_3 | cycle repeat 3 | tail");
    const checked::Action* third = action_named(c->script, "cycle_3");
    ASSERT_TRUE(third);
    const Track* written = find(*third, "lfemur", "rx");
    ASSERT_TRUE(written);
    expect_same_atoms(track("lfemur", "rx", -30, {{K::B, 15, 10}, {K::G, 15, 10}, {K::B, 15, 10}, {K::G, 15, 20},
                                                  {K::R, 30, -25}, {K::Y, 30, -25}}),
                      *written);
    checked::Script back = expanded(*c);
    ASSERT_EQ(back.actions.size(), 1u);
    for (const Track& t : flat.actions[0].tracks) {
        const Track* got = find(back.actions[0], t.joint, t.channel);
        ASSERT_TRUE(got) << dof_name(t);
        expect_same_atoms(t, *got);
    }
}

TEST(CycleScript, TravellingAndNonRepeatingDofsStayFlat) {
    // forward travel: one rise over the whole clip; a sideways sway that moves on by 20 a cycle;
    // a DOF whose every cycle has another word
    Track forward = track("root", "tz", 0, {{K::B, 200, 30}, {K::G, 340, 50}});
    std::vector<Atom> sway = {{K::R, 15, -5}, {K::Y, 15, -5}};
    append(sway, {{K::B, 30, 20}, {K::G, 30, 20}, {K::R, 30, -10}, {K::Y, 30, -10}}, 4);
    append(sway, {{K::B, 20, 10}, {K::G, 10, 5}});
    Track drifting = track("root", "tx", 0, sway);
    std::vector<Atom> odd = {{K::R, 15, -2.5}, {K::Y, 15, -2.5}};  // cycles of 1, 2, 3 and 5 oscillations
    for (int waves : {1, 2, 3, 5}) {
        double f = 30.0 / waves;
        append(odd, {{K::B, f, 2.5}, {K::G, f, 2.5}, {K::R, f, -2.5}, {K::Y, f, -2.5}}, waves);
    }
    append(odd, {{K::B, 20, 2.5}, {K::G, 10, 2.5}});
    Track noisy = track("head", "rz", 0, odd);
    Track held{"head", "rx", checked::ChannelKind::rotation, TrackForm::constant, 3, {}, {}};
    ASSERT_EQ(noisy.total_frames(), 540);
    checked::Script flat = script_of({forward, drifting, hip(4), noisy, held});
    std::string why;
    std::optional<CycleScript> c = cycle_script(flat, boundaries(4), {}, why);
    ASSERT_TRUE(c) << why;
    EXPECT_EQ(c->dofs[0].kind, CycleDofKind::cannot_loop);  // its cycles rise only
    EXPECT_EQ(c->dofs[1].kind, CycleDofKind::travels);
    EXPECT_EQ(c->dofs[2].kind, CycleDofKind::cyclic);
    EXPECT_EQ(c->dofs[3].kind, CycleDofKind::no_repeat);
    EXPECT_EQ(c->dofs[4].kind, CycleDofKind::constant);
    const checked::Action& main = c->script.actions[0];
    ASSERT_EQ(main.tracks.size(), 4u);  // its own tracks: everything but the hip, as they were
    for (const Track& t : main.tracks) {
        const Track* original = find(flat.actions[0], t.joint, t.channel);
        ASSERT_TRUE(original);
        expect_same_atoms(*original, t);
    }
    checked::Script back = expanded(*c);
    ASSERT_EQ(back.actions.size(), 1u);
    EXPECT_EQ(back.actions[0].tracks.size(), 5u);
}

TEST(CycleScript, JoinsAreContinuousWhenTheCyclesDiffer) {
    // cycles of the same word but of different sizes and lengths: the regular
    // cycles meet at the representative's start value, the lead-in keeps the
    // first value and the tail the last one
    std::vector<Atom> atoms = {{K::R, 15, -10}, {K::Y, 15, -15}};
    const double rise[] = {25, 28, 22, 26}, length[] = {30, 33, 28, 31}, net[] = {0.5, -0.3, 0.4, -0.2};
    for (int i = 0; i < 4; ++i)
        append(atoms, {{K::B, length[i], rise[i]}, {K::G, 30, rise[i]}, {K::R, 30, -rise[i] - 1},
                       {K::Y, 30, -rise[i] + 1 + net[i]}});
    append(atoms, {{K::B, 20, 15}, {K::G, 10, 5}});
    Track hip_track = track("lfemur", "rx", -5, atoms);
    std::vector<double> bounds = {30};
    for (double l : length) bounds.push_back(bounds.back() + l + 90);
    checked::Script flat = script_of({hip_track, track("ltibia", "rx", 0, hip_track.atoms)});
    std::string why;
    std::optional<CycleScript> c = cycle_script(flat, bounds, {}, why);
    ASSERT_TRUE(c) << why;
    EXPECT_EQ(c->regular, 4u);
    EXPECT_EQ(c->cycle_frames, 121);  // the mean, 120.5 frames, rounded
    const checked::Action* cycle = action_named(c->script, "cycle");
    ASSERT_TRUE(cycle);
    const Track* rep = find(*cycle, "lfemur", "rx");
    ASSERT_TRUE(rep);
    EXPECT_NEAR(end_value(*rep), rep->initial, 1e-9);  // the loop closes
    for (const Atom& a : rep->atoms) EXPECT_GT(a.displacement * velocity_sign(a.kineteme), 0);
    checked::Script back = expanded(*c);
    ASSERT_EQ(back.actions.size(), 1u);
    const Track* got = find(back.actions[0], "lfemur", "rx");
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->total_frames(), hip_track.total_frames(), frame_tolerance);
    EXPECT_NEAR(got->initial, -5, 1e-9);
    EXPECT_NEAR(end_value(*got), end_value(hip_track), 1e-9);
    EXPECT_EQ(got->word, hip_track.word);
}

TEST(CycleScript, PartsAreNamedApartFromTheMainAction) {
    std::string why;
    std::optional<CycleScript> c = cycle_script(script_of({hip(3), knee(3)}, "cycle"), boundaries(3), {}, why);
    ASSERT_TRUE(c) << why;
    std::vector<std::string> names;
    for (const checked::Action& a : c->script.actions) names.push_back(a.name);
    EXPECT_EQ(names, (std::vector<std::string>{"cycle", "cycle_lead_in", "cycle_cycle", "cycle_tail"}));
    EXPECT_EQ(expanded(*c).actions.size(), 1u);
}

TEST(CycleScript, NeedsTwoCyclesAndOrderedBoundaries) {
    checked::Script flat = script_of({hip(4)});
    std::string why;
    std::vector<double> two = {30, 150};
    EXPECT_FALSE(cycle_script(flat, two, {}, why));
    EXPECT_EQ(why, "2 cycle boundaries found: at least 3 are needed (two cycles)");
    std::vector<double> backwards = {30, 270, 150};
    EXPECT_FALSE(cycle_script(flat, backwards, {}, why));
    EXPECT_EQ(why, "the cycle boundaries must increase within the action's 540 frames");
    std::vector<double> beyond = {30, 150, 600};
    EXPECT_FALSE(cycle_script(flat, beyond, {}, why));
    // nothing repeats: every DOF travels
    EXPECT_FALSE(cycle_script(script_of({track("root", "tz", 0, {{K::B, 540, 80}})}), boundaries(4), {}, why));
    EXPECT_EQ(why, "no DOF can be written as a cycle: none repeats its word in two of the 4 cycles, loops and stays in "
                   "place");
}

}  // namespace
}  // namespace hal::compose
