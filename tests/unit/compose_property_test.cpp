// Composition on random valid scripts (fixed seed): random cyclic actions on
// a small symmetric skeleton, played with random repeats, mirrors, phases,
// speeds, durations and amplitudes (on all tracks or some), in sequences
// joined directly, by transitions and by holds, in layers (nested, with
// poses and own constant tracks). For every composed action:
//   - it expands (the generator writes only valid compositions);
//   - its expansion written with write_script (grammar/script_writer.hpp)
//     passes parse + check with no diagnostic;
//   - it reads back to the same atoms (durations not whole written in
//     seconds: to rounding, grammar/script_writer.hpp) and, as a flat
//     script, expands to itself: written again, the same text as the script
//     read;
//   - it compiles with both methods to samples that are all finite.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "compiler/compile.hpp"
#include "grammar/checker.hpp"
#include "grammar/script_writer.hpp"
#include "runtime/mirror.hpp"
#include "tests/unit/compose_support.hpp"

namespace hal {
namespace {

using runtime::ChannelType;

// A small figure: a root with six channels, a spine, two arms and two legs
// of two bones each, symmetric about x = 0 (left at +X).
runtime::Skeleton small_skeleton() {
    runtime::Skeleton s;
    auto add = [&](std::string name, int parent, Eigen::Vector3d offset, std::vector<ChannelType> channels,
                   bool end = false) {
        runtime::Joint j;
        j.name = std::move(name);
        j.parent = parent;
        j.offset = offset;
        j.channels = std::move(channels);
        j.rotation_order = *runtime::RotationOrder::from_name("ZXY");
        if (end) j.end_site = Eigen::Vector3d(offset.normalized() * 2);
        s.joints.push_back(j);
        return static_cast<int>(s.joints.size()) - 1;
    };
    const std::vector<ChannelType> rot = {ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    int hips = add("Hips", -1, {0, 10, 0},
                   {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition, ChannelType::Zrotation,
                    ChannelType::Xrotation, ChannelType::Yrotation});
    int spine = add("Spine", hips, {0, 3, 0}, rot);
    for (double side : {1.0, -1.0}) {
        std::string prefix = side > 0 ? "Left" : "Right";
        int arm = add(prefix + "Arm", spine, {2 * side, 2, 0}, rot);
        add(prefix + "Forearm", arm, {3 * side, 0, 0}, rot, true);
        int leg = add(prefix + "Leg", hips, {side, -1, 0}, rot);
        add(prefix + "Shin", leg, {0, -4, 0}, rot, true);
    }
    return s;
}

// DOF groups; mirror exchanges 1 and 2, 3 and 4.
const std::vector<std::vector<std::string>> groups = {
    {"Spine.Xrotation", "Spine.Yrotation", "Hips.Yposition", "Hips.Xposition", "Hips.Zrotation"},
    {"LeftArm.Zrotation", "LeftArm.Xrotation", "LeftForearm.Yrotation"},
    {"RightArm.Zrotation", "RightArm.Xrotation", "RightForearm.Yrotation"},
    {"LeftLeg.Xrotation", "LeftLeg.Zrotation", "LeftShin.Xrotation"},
    {"RightLeg.Xrotation", "RightLeg.Zrotation", "RightShin.Xrotation"},
};
int mirrored_group(int g) { return g == 0 ? 0 : g % 2 == 1 ? g + 1 : g - 1; }

std::string dof_key(const checked::Track& t) { return t.joint + "." + t.channel; }

std::string mirrored_name(const std::string& dof) {
    if (dof.rfind("Left", 0) == 0) return "Right" + dof.substr(4);
    if (dof.rfind("Right", 0) == 0) return "Left" + dof.substr(5);
    return dof;
}

// What the generator knows about an action's value.
struct Value {
    std::string name;
    std::set<int> groups;           // DOF groups it moves
    std::vector<std::string> dofs;  // its tracks' names
    bool loops = false;             // repeat and phase may apply
    bool timed = false;             // lasts (a pose without duration does not)
};

class Generator {
public:
    explicit Generator(unsigned seed) : rng_(seed) {}

    struct Script {
        std::string text;
        std::vector<std::string> composed;  // the actions to expand
    };

    Script next() {
        values_.clear();
        body_.clear();
        Script out;
        int bases = pick(2, 5);
        for (int i = 0; i < bases; ++i) base(fmt::format("c{}", i));
        if (coin()) pose(fmt::format("p{}", 0), coin());
        int composed = pick(2, 6);
        for (int i = 0; i < composed; ++i) {
            std::string name = fmt::format("m{}", i);
            if (compose(name)) out.composed.push_back(name);
        }
        out.text = "hal 2\nrate 120\nskeleton \"small.bvh\"\n" + body_;
        return out;
    }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool coin() { return pick(0, 1) == 1; }
    template <class T>
    const T& one_of(const std::vector<T>& v) {
        return v[static_cast<std::size_t>(pick(0, static_cast<int>(v.size()) - 1))];
    }

    // A loopable word: every border allowed, the wrap-around allowed or
    // merging, rises and falls both.
    std::vector<Kineteme> cyclic_word(int longest) {
        for (;;) {
            std::vector<Kineteme> w{static_cast<Kineteme>(pick(0, coin() ? 4 : 3))};
            int length = pick(2, longest);
            while (static_cast<int>(w.size()) < length) {
                std::vector<Kineteme> next;
                for (Kineteme k : {Kineteme::B, Kineteme::G, Kineteme::R, Kineteme::Y, Kineteme::H})
                    if (classify(w.back(), k) == Transition::allowed && (k != Kineteme::H || pick(0, 3) == 0))
                        next.push_back(k);
                w.push_back(one_of(next));
            }
            Transition wrap = classify(w.back(), w.front());
            bool rises = false, falls = false;
            for (Kineteme k : w) rises |= velocity_sign(k) > 0, falls |= velocity_sign(k) < 0;
            if ((wrap == Transition::allowed || wrap == Transition::repeated) && rises && falls) return w;
        }
    }

    // A cyclic track of `frames` whole frames, integer values: the falls add
    // up to the rises exactly.
    std::string cyclic_track(const std::string& dof, int frames) {
        std::vector<Kineteme> w = cyclic_word(std::min(9, frames));
        std::vector<int> length(w.size(), 1);
        for (int left = frames - static_cast<int>(w.size()); left > 0; --left)
            ++length[static_cast<std::size_t>(pick(0, static_cast<int>(w.size()) - 1))];
        std::vector<int> up, down;
        for (Kineteme k : w)
            if (velocity_sign(k) > 0)
                up.push_back(pick(1, 12));
            else if (velocity_sign(k) < 0)
                down.push_back(0);
        int total = 0;
        for (int u : up) total += u;
        if (total < static_cast<int>(down.size()))
            up[0] += static_cast<int>(down.size()) - total, total = static_cast<int>(down.size());
        for (int& d : down) d = 1;
        for (int left = total - static_cast<int>(down.size()); left > 0; --left)
            ++down[static_cast<std::size_t>(pick(0, static_cast<int>(down.size()) - 1))];
        std::string s = fmt::format("  {} {} |", dof, pick(-40, 40));
        std::size_t u = 0, d = 0;
        for (std::size_t i = 0; i < w.size(); ++i) {
            int v = velocity_sign(w[i]);
            if (v == 0)
                s += fmt::format("  H {}f", length[i]);
            else
                s += fmt::format("  {} {}f {}{}", to_char(w[i]), length[i], v > 0 ? "+" : "-",
                                 v > 0 ? up[u++] : down[d++]);
        }
        return s + "\n";
    }

    void base(const std::string& name) {
        Value v;
        v.name = name;
        int g = pick(0, 4);
        v.groups = {g};
        v.loops = v.timed = true;
        int frames = pick(12, 90);
        std::string s = "\naction " + name + "\n";
        for (const std::string& dof : groups[static_cast<std::size_t>(g)]) {
            if (pick(0, 3) == 0 && !v.dofs.empty()) continue;
            if (pick(0, 6) == 0 && !v.dofs.empty())
                s += fmt::format("  {} = {}\n", dof, pick(-20, 20));
            else
                s += cyclic_track(dof, frames);
            v.dofs.push_back(dof);
        }
        body_ += s + "end\n";
        values_.push_back(v);
    }

    void pose(const std::string& name, bool with_duration) {
        Value v;
        v.name = name;
        int g = pick(0, 4);
        v.groups = {g};
        v.loops = true;
        v.timed = with_duration;
        std::string s = "\naction " + name + "\n";
        if (with_duration) s += fmt::format("  duration {}f\n", pick(6, 40));
        for (const std::string& dof : groups[static_cast<std::size_t>(g)]) {
            v.dofs.push_back(dof);
            s += fmt::format("  {} = {}\n", dof, pick(-20, 20));
        }
        body_ += s + "end\n";
        values_.push_back(v);
    }

    // Modifiers for a part `v`, applied to the returned value's bookkeeping.
    // `free_only`: no mirror or phase (they move where the part starts).
    std::string modifiers(Value& v, bool free_only, int count) {
        std::string s;
        for (int i = 0; i < count; ++i) {
            int kind = pick(0, 5);
            if (free_only && (kind == 1 || kind == 2)) kind = 3;
            if (!v.timed && kind != 1 && kind != 5) kind = 4;  // a pose: give it a duration first
            switch (kind) {
                case 0:
                    if (!v.loops) break;
                    s += fmt::format(" repeat {}", pick(1, 3));
                    break;
                case 1:
                    s += " mirror";
                    for (std::string& d : v.dofs) d = mirrored_name(d);
                    {
                        std::set<int> g;
                        for (int x : v.groups) g.insert(mirrored_group(x));
                        v.groups = g;
                    }
                    break;
                case 2:
                    if (!v.loops) break;
                    s += one_of(std::vector<std::string>{" phase 0", " phase 0.25", " phase 0.5", " phase 0.3"});
                    break;
                case 3:
                    s += one_of(std::vector<std::string>{" speed 2", " speed 0.75", " speed 1.25", " speed 1"});
                    break;
                case 4:
                    s += one_of(std::vector<std::string>{" duration 0.5s", " duration 40f", " duration 250ms"});
                    v.timed = true;
                    break;
                case 5:
                    if (coin())
                        s += one_of(std::vector<std::string>{" amplitude 0.5", " amplitude 2", " amplitude 1.25"});
                    else
                        s += fmt::format(" amplitude {} on {}", one_of(std::vector<std::string>{"0.5", "1.5"}),
                                         one_of(v.dofs));
                    break;
            }
        }
        return s;
    }

    const Value& any_value(bool timed) {
        for (;;) {
            const Value& v = one_of(values_);
            if (!timed || v.timed || pick(0, 1)) return v;
        }
    }

    bool compose(const std::string& name) {
        Value out;
        out.name = name;
        std::string s = "\naction " + name + "\n";
        int form = pick(0, 3);
        if (form == 0) {  // one part, modified
            Value v = any_value(false);
            s += "  play " + v.name + modifiers(v, false, pick(1, 4)) + "\n";
            out = v;
            out.name = name;
        } else if (form == 1) {  // a sequence: direct joins of one part, transitions, holds
            out.loops = false;
            out.timed = true;
            int parts = pick(2, 4);
            std::string previous;  // the last part as played, without its free modifiers
            bool previous_loops = false;
            std::vector<std::string> previous_dofs;
            for (int i = 0; i < parts; ++i) {
                int join = i == 0 ? -1 : pick(0, 2);
                if (join == 0 && !previous_loops) join = 1;
                if (join == 0) {  // directly: the same part again (it ends where it starts), modified freely
                    Value again = values_.front();
                    again.dofs = previous_dofs;
                    again.timed = true;
                    s += "  then " + previous + modifiers(again, true, pick(0, 2)) + "\n";
                    continue;
                }
                Value v = any_value(true);
                if (!v.timed) v = values_.front();  // a base cycle
                previous = v.name + modifiers(v, false, pick(0, 2));
                previous_loops = v.loops;
                previous_dofs = v.dofs;
                if (join >= 1) {
                    s += fmt::format("  then transition {}\n",
                                     one_of(std::vector<std::string>{"0.25s", "30f", "100ms", "7f"}));
                    if (join == 2)
                        s += fmt::format("  then hold {}\n  then transition 0.2s\n",
                                         one_of(std::vector<std::string>{"0.1s", "12f"}));
                }
                s += (i == 0 ? "  play " : "  then ") + previous + "\n";
                for (int g : v.groups) out.groups.insert(g);
                for (const std::string& d : v.dofs) out.dofs.push_back(d);
            }
            if (coin()) s += "  then transition 0.3s\n";  // to the rest pose
        } else {                                          // layers on disjoint DOFs, all lasting one duration
            out.loops = true;
            out.timed = true;
            std::string duration = one_of(std::vector<std::string>{"1s", "90f", "0.75s"});
            int layers = pick(2, 3), made = 0;
            for (int i = 0; i < layers * 4 && made < layers; ++i) {
                Value v = any_value(false);
                std::string mods = modifiers(v, false, pick(0, 2));
                bool overlap = false;
                for (int g : v.groups) overlap |= out.groups.count(g) > 0;
                if (overlap) continue;
                s += "  play " + v.name + mods + " duration " + duration + "\n";
                for (int g : v.groups) out.groups.insert(g);
                for (const std::string& d : v.dofs) out.dofs.push_back(d);
                out.loops &= v.loops;
                ++made;
            }
            if (made == 0) return false;
            // the action's own constant tracks: one more (timeless) layer
            for (int g = 0; g < 5; ++g)
                if (!out.groups.count(g) && coin()) {
                    s += fmt::format("  {} = {}\n", groups[static_cast<std::size_t>(g)].front(), pick(-10, 10));
                    out.dofs.push_back(groups[static_cast<std::size_t>(g)].front());
                    out.groups.insert(g);
                    break;
                }
        }
        body_ += s + "end\n";
        values_.push_back(out);
        return true;
    }

    std::mt19937 rng_;
    std::vector<Value> values_;
    std::string body_;
};

bool finite(const runtime::Clip& clip) {
    return std::all_of(clip.values.begin(), clip.values.end(), [](double v) { return std::isfinite(v); });
}

TEST(ComposeProperty, RandomCompositions) {
    const runtime::Skeleton skeleton = small_skeleton();
    {
        std::string error;
        ASSERT_TRUE(runtime::mirror_map(skeleton, {}, error)) << error;
    }
    Generator generator(20261214);
    std::size_t scripts = 0, actions = 0, atoms = 0, compiles = 0, with_holds = 0, not_whole = 0, rewritten = 0;
    for (int i = 0; i < 300; ++i) {
        Generator::Script script = generator.next();
        SCOPED_TRACE(script.text);
        auto c = test::compose_text("/virtual/random.hal", script.text, &skeleton);
        ASSERT_TRUE(c->ok()) << c->report();
        ++scripts;
        for (const std::string& name : script.composed) {
            SCOPED_TRACE(name);
            std::optional<checked::Script> flat = c->expand(name);
            ASSERT_TRUE(flat) << c->report();
            ++actions;
            const checked::Action& action = flat->actions.front();
            bool holds = false, whole = true;
            for (const checked::Track& t : action.tracks)
                for (const checked::Atom& a : t.atoms) {
                    ++atoms;
                    holds |= is_hold(a.kineteme);
                    whole &= a.frames == std::floor(a.frames);
                }
            with_holds += holds;
            not_whole += !whole;
            // written, it reads back with no diagnostic, to the same atoms
            // (durations in seconds, where not whole frames, to rounding) ...
            const std::string text = write_script(*flat);
            SourceFile file("/virtual/flat.hal", text);
            Diagnostics d;
            std::optional<checked::Script> read = parse_and_check(file, d);
            ASSERT_TRUE(read && d.size() == 0) << text;
            const checked::Action& back = read->actions.front();
            ASSERT_EQ(back.tracks.size(), action.tracks.size());
            for (std::size_t t = 0; t < back.tracks.size(); ++t) {
                const checked::Track &x = action.tracks[t], &y = back.tracks[t];
                EXPECT_EQ(dof_key(y), dof_key(x));
                EXPECT_EQ(y.initial, x.initial);
                ASSERT_EQ(y.atoms.size(), x.atoms.size()) << dof_key(x);
                for (std::size_t a = 0; a < x.atoms.size(); ++a) {
                    EXPECT_EQ(y.atoms[a].kineteme, x.atoms[a].kineteme);
                    EXPECT_EQ(y.atoms[a].displacement, x.atoms[a].displacement);
                    EXPECT_NEAR(y.atoms[a].frames, x.atoms[a].frames, 4e-16 * x.atoms[a].frames);
                }
            }
            // ... which, as a flat script, expands to itself
            const std::string read_text = write_script(*read);
            rewritten += read_text != text;  // a duration in seconds read back as a whole number of frames
            auto again = test::compose_text("/virtual/flat.hal", text, &skeleton);
            ASSERT_TRUE(again->ok()) << again->report();
            std::optional<checked::Script> flat_again = again->expand();
            ASSERT_TRUE(flat_again) << again->report();
            EXPECT_EQ(write_script(*flat_again), read_text);
            // it compiles, with both methods, to finite samples
            for (compiler::Method method : {compiler::Method::smooth, compiler::Method::paper}) {
                compiler::CompileOptions options;
                options.method = method;
                runtime::Motion m = compiler::compile_action(*flat, action, skeleton, options);
                EXPECT_GE(m.clip.frames, 1u);
                EXPECT_TRUE(finite(m.clip)) << compiler::method_name(method) << "\n" << text;
                ++compiles;
            }
        }
    }
    std::printf(
        "  %zu scripts, %zu composed actions expanded (%zu with holds, %zu with fractional frames), "
        "%zu atoms, %zu compilations; %zu expansions written differently once read back (a duration a "
        "rounding off whole frames, written in seconds, reads back whole)\n",
        scripts, actions, with_holds, not_whole, atoms, compiles, rewritten);
    EXPECT_EQ(scripts, 300u);
    EXPECT_GT(actions, 900u);
    EXPECT_GT(with_holds, 100u);
    EXPECT_GT(not_whole, 100u);
}

}  // namespace
}  // namespace hal
