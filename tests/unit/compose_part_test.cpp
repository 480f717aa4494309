// The algebra of composition on flat parts (compose/part.hpp), exactly:
// repeat is the part written N times with equal neighbours merged, mirror
// twice is the identity, the neutral modifiers change nothing, rotate splits
// the atom it cuts keeping its kineteme and the values continuous, sequence
// merges, holds and starts DOFs by the rules and reports each problem, layer
// checks overlaps and durations. Random parts are loopable (check_loop
// clean) by construction, fixed seed.
#include "compose/part.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "compose/skeleton_facts.hpp"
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
    t.kind = t.channel.find("position") != std::string::npos ? checked::ChannelKind::translation
                                                             : checked::ChannelKind::rotation;
    t.initial = initial;
    t.atoms = std::move(atoms);
    for (const Atom& a : t.atoms) t.word.push_back(a.kineteme);
    return t;
}

Track constant(std::string joint, std::string channel, double value) {
    Track t = track(std::move(joint), std::move(channel), value, {});
    t.form = TrackForm::constant;
    return t;
}

Part part(std::vector<Track> tracks, std::optional<double> frames = std::nullopt) {
    Part p{frames, std::move(tracks)};
    for (const Track& t : p.tracks)
        if (!p.frames && t.form == TrackForm::quantitative) p.frames = t.total_frames();
    return p;
}

// Every field of a part, numbers in their shortest exact form: two dumps are
// equal exactly when the parts are.
std::string dump(const Part& p) {
    std::string s = p.frames ? fmt::format("frames {}\n", *p.frames) : "timeless\n";
    for (const Track& t : p.tracks) {
        s += fmt::format("{}.{} kind {} form {} initial {} |", t.joint, t.channel, static_cast<int>(t.kind),
                         static_cast<int>(t.form), t.initial);
        for (const Atom& a : t.atoms) s += fmt::format(" {} {} {}", to_char(a.kineteme), a.frames, a.displacement);
        s += " word ";
        for (K k : t.word) s += to_char(k);
        s += "\n";
    }
    return s;
}

double end_value(const Track& t) {
    double v = t.initial;
    for (const Atom& a : t.atoms) v += a.displacement;
    return v;
}

RestValue zero_rest() {
    return [](const Track& t) -> std::optional<double> {
        if (t.kind == checked::ChannelKind::rotation) return 0.0;
        return std::nullopt;
    };
}

// ---- random loopable parts ---------------------------------------------------

class RandomParts {
public:
    explicit RandomParts(unsigned seed) : rng_(seed) {}

    // A loopable track of `frames` (whole frames when `whole`): a word whose
    // every border, the wrap-around included, is allowed or merges (equal).
    Track cyclic(const std::string& joint, const std::string& channel, double frames, bool whole) {
        for (;;) {
            std::vector<K> word = cyclic_word();
            std::size_t n = word.size();
            if (whole && frames < static_cast<double>(n)) continue;
            std::vector<double> share(n);
            double sum = 0;
            for (double& x : share) sum += x = uniform(0.2, 1);
            std::vector<Atom> atoms;
            double used = 0;
            for (std::size_t i = 0; i < n; ++i) {
                double f = i + 1 == n ? frames - used : frames * share[i] / sum;
                if (whole) f = i + 1 == n ? frames - used : std::max(1.0, std::floor(f));
                if (whole && frames - used - f < static_cast<double>(n - i - 1)) f = 1;
                used += f;
                atoms.push_back({word[i], f, 0});
            }
            if (atoms.back().frames <= 0) continue;
            // displacements: rises and falls of random sizes, the falls scaled to close the loop
            double rise = 0, fall = 0;
            for (Atom& a : atoms) {
                if (is_hold(a.kineteme)) continue;
                a.displacement = velocity_sign(a.kineteme) * uniform(0.5, 40);
                (a.displacement > 0 ? rise : fall) -= -std::fabs(a.displacement);
            }
            for (Atom& a : atoms)
                if (a.displacement < 0) a.displacement *= rise / fall;
            return track(joint, channel, uniform(-60, 60), atoms);
        }
    }

    // A part of several loopable tracks (and a constant one, sometimes) on
    // the humanoid's DOFs, lasting `frames`.
    Part cyclic_part(double frames, bool whole) {
        static const char* dofs[][2] = {{"LeftHip", "Xrotation"},     {"RightHip", "Xrotation"},
                                        {"LeftHip", "Zrotation"},     {"RightKnee", "Xrotation"},
                                        {"Spine", "Yrotation"},       {"Hips", "Xposition"},
                                        {"LeftShoulder", "Zrotation"}};
        Part p;
        p.frames = frames;
        for (const auto& dof : dofs) {
            int form = pick(0, 5);
            if (form == 0) continue;
            if (form == 1)
                p.tracks.push_back(constant(dof[0], dof[1], uniform(-20, 20)));
            else
                p.tracks.push_back(cyclic(dof[0], dof[1], frames, whole));
        }
        if (p.tracks.empty()) p.tracks.push_back(cyclic("Spine", "Xrotation", frames, whole));
        return p;
    }

    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

private:
    std::vector<K> cyclic_word() {
        for (;;) {
            if (pick(0, 20) == 0) return {K::H};
            std::vector<K> w{static_cast<K>(pick(0, 4))};
            int length = pick(2, 9);
            while (static_cast<int>(w.size()) < length) {
                std::vector<K> next;
                for (K k : {K::B, K::G, K::R, K::Y, K::H})
                    if (classify(w.back(), k) == Transition::allowed) next.push_back(k);
                w.push_back(next[static_cast<std::size_t>(pick(0, static_cast<int>(next.size()) - 1))]);
            }
            Transition wrap = classify(w.back(), w.front());
            bool rises = false, falls = false;
            for (K k : w) rises |= velocity_sign(k) > 0, falls |= velocity_sign(k) < 0;
            if ((wrap == Transition::allowed || wrap == Transition::repeated) && rises && falls) return w;
        }
    }

    std::mt19937 rng_;
};

// The specification of repeat: the atoms written `count` times, one after
// another, two equal neighbours merged into one atom (frames and
// displacements added, left to right, as a writer would add them).
Track written(const Track& t, std::size_t count) {
    Track r = t;
    r.atoms.clear();
    r.word.clear();
    for (std::size_t i = 0; i < count; ++i)
        for (const Atom& a : t.atoms) {
            if (!r.atoms.empty() && r.atoms.back().kineteme == a.kineteme) {
                r.atoms.back().frames += a.frames;
                r.atoms.back().displacement += a.displacement;
            } else {
                r.atoms.push_back(a);
                r.word.push_back(a.kineteme);
            }
        }
    return r;
}

// ---- repeat ----------------------------------------------------------------

TEST(ComposePart, RepeatIsThePartWrittenNTimes) {
    RandomParts random(1201);
    int merged_joins = 0;
    for (int i = 0; i < 400; ++i) {
        Part p =
            random.cyclic_part(random.pick(0, 1) ? random.pick(6, 200) : random.uniform(6, 200), random.pick(0, 1));
        std::vector<Problem> problems;
        check_loop(p, problems);
        ASSERT_TRUE(problems.empty()) << dump(p);
        std::size_t count = static_cast<std::size_t>(random.pick(1, 7));
        Part expected{*p.frames * static_cast<double>(count), {}};
        for (const Track& t : p.tracks) {
            expected.tracks.push_back(t.form == TrackForm::quantitative ? written(t, count) : t);
            merged_joins += t.form == TrackForm::quantitative && t.atoms.front().kineteme == t.atoms.back().kineteme;
        }
        Part r = repeat(p, count);
        ASSERT_EQ(dump(r), dump(expected)) << "count " << count;
        // and a repeat is a sequence of its copies: the join is the sequence's
        if (count >= 2) {
            std::optional<Part> s = sequence(repeat(p, count - 1), p, zero_rest(), problems);
            ASSERT_TRUE(s);
            EXPECT_TRUE(problems.empty());
            // the same tracks; the duration a sum of two (rounded) where repeat multiplies
            EXPECT_NEAR(*s->frames, *r.frames, 1e-12 * *r.frames);
            s->frames = r.frames;
            EXPECT_EQ(dump(*s), dump(r));
        }
    }
    EXPECT_GT(merged_joins, 20);  // the merge at the join is exercised
}

TEST(ComposePart, RepeatMergesAtTheJoin) {
    // B G R Y B: the last B and the first B merge, every copy
    Part p = part(
        {track("j", "Xrotation", 0, {{K::B, 10, 4}, {K::G, 10, 6}, {K::R, 10, -6}, {K::Y, 10, -5}, {K::B, 5, 1}})});
    Part r = repeat(p, 3);
    EXPECT_EQ(dump(r), dump(part({track("j", "Xrotation", 0,
                                        {{K::B, 10, 4},
                                         {K::G, 10, 6},
                                         {K::R, 10, -6},
                                         {K::Y, 10, -5},
                                         {K::B, 15, 5},
                                         {K::G, 10, 6},
                                         {K::R, 10, -6},
                                         {K::Y, 10, -5},
                                         {K::B, 15, 5},
                                         {K::G, 10, 6},
                                         {K::R, 10, -6},
                                         {K::Y, 10, -5},
                                         {K::B, 5, 1}})})));
    EXPECT_EQ(*r.frames, 135);
    // a hold alone: one hold three times as long
    Part h = part({track("j", "Xrotation", 7, {{K::H, 12, 0}})});
    EXPECT_EQ(dump(repeat(h, 3)), dump(part({track("j", "Xrotation", 7, {{K::H, 36, 0}})})));
    // a constant stays constant
    Part c{5.0, {constant("j", "Xrotation", 3)}};
    Part rc = repeat(c, 4);
    EXPECT_EQ(dump(rc), dump(Part{20.0, {constant("j", "Xrotation", 3)}}));
}

// ---- mirror ----------------------------------------------------------------

TEST(ComposePart, MirrorTwiceIsTheIdentityExactly) {
    runtime::Skeleton skeleton = test::humanoid_skeleton();
    Diagnostics d;
    SkeletonFacts facts = skeleton_facts(&skeleton, nullptr, true, d);
    ASSERT_TRUE(facts.mirror) << facts.no_mirror;
    RandomParts random(77);
    int changed = 0;
    for (int i = 0; i < 400; ++i) {
        Part p = random.cyclic_part(random.uniform(6, 200), false);
        // a part whose DOFs' images are distinct from the others: drop a
        // track whose image is another track of the part
        std::vector<Problem> problems;
        std::optional<Part> once = mirror(p, facts.mirror, problems);
        if (!once) {
            ASSERT_FALSE(problems.empty());
            for (const Problem& x : problems) EXPECT_EQ(x.kind, Problem::Kind::no_mirror);
            continue;
        }
        std::optional<Part> twice = mirror(*once, facts.mirror, problems);
        ASSERT_TRUE(twice) << dump(*once);
        EXPECT_TRUE(problems.empty());
        EXPECT_EQ(dump(*twice), dump(p));
        changed += dump(*once) != dump(p);
    }
    EXPECT_GT(changed, 300);
}

TEST(ComposePart, MirrorMapsNamesValuesAndKinetemes) {
    runtime::Skeleton skeleton = test::humanoid_skeleton();
    Diagnostics d;
    SkeletonFacts facts = skeleton_facts(&skeleton, nullptr, true, d);
    ASSERT_TRUE(facts.mirror);
    Part p =
        part({track("LeftHip", "Xrotation", -30, {{K::B, 26, 15}, {K::G, 40, 25}, {K::R, 26, -22}, {K::Y, 40, -18}}),
              track("LeftHip", "Zrotation", 2, {{K::R, 66, -3}, {K::Y, 66, -1}, {K::B, 0.5, 4}}),
              track("Hips", "Xposition", 1.5, {{K::G, 132.5, 2}}), constant("Spine", "Yrotation", 4)});
    std::vector<Problem> problems;
    std::optional<Part> m = mirror(p, facts.mirror, problems);
    ASSERT_TRUE(m);
    // Xrotation keeps its sign; Zrotation, Yrotation and Xposition flip (B↔R, G↔Y)
    EXPECT_EQ(dump(*m),
              dump(part({track("RightHip", "Xrotation", -30,
                               {{K::B, 26, 15}, {K::G, 40, 25}, {K::R, 26, -22}, {K::Y, 40, -18}}),
                         track("RightHip", "Zrotation", -2, {{K::B, 66, 3}, {K::G, 66, 1}, {K::R, 0.5, -4}}),
                         track("Hips", "Xposition", -1.5, {{K::Y, 132.5, -2}}), constant("Spine", "Yrotation", -4)})));
}

TEST(ComposePart, MirrorProblems) {
    MirrorRules rules = [](const Track& t, std::string& why) -> std::optional<MirrorRule> {
        if (t.joint == "Tail") {
            why = "no such joint";
            return std::nullopt;
        }
        return MirrorRule{"Image", t.channel, -1, 0};  // everything onto one joint
    };
    Part p = part({track("A", "Xrotation", 0, {{K::B, 4, 1}, {K::G, 4, 1}}), track("B", "Xrotation", 0, {{K::B, 8, 1}}),
                   track("Tail", "Xrotation", 0, {{K::R, 8, -1}})});
    std::vector<Problem> problems;
    EXPECT_FALSE(mirror(p, rules, problems));
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::no_mirror);
    EXPECT_EQ(problems[0].dof, "B.Xrotation");
    EXPECT_EQ(problems[0].why, "its image Image.Xrotation is also the image of A.Xrotation");
    EXPECT_EQ(problems[1].kind, Problem::Kind::no_mirror);
    EXPECT_EQ(problems[1].dof, "Tail.Xrotation");
    EXPECT_EQ(problems[1].why, "no such joint");
}

// ---- the neutral modifiers ---------------------------------------------------

TEST(ComposePart, NeutralOperationsChangeNothing) {
    RandomParts random(5);
    for (int i = 0; i < 300; ++i) {
        Part p =
            random.cyclic_part(random.pick(0, 1) ? random.pick(6, 200) : random.uniform(6, 200), random.pick(0, 1));
        std::string before = dump(p);
        EXPECT_EQ(dump(rotate(p, 0)), before);
        EXPECT_EQ(dump(scale_time(p, 1)), before);
        std::vector<Problem> problems;
        std::optional<Part> a = scale_amplitude(p, 1, {}, problems);
        ASSERT_TRUE(a);
        EXPECT_EQ(dump(*a), before);
        std::optional<Part> named = scale_amplitude(p, 1, {dof_name(p.tracks.front())}, problems);
        ASSERT_TRUE(named);
        EXPECT_EQ(dump(*named), before);
        EXPECT_TRUE(problems.empty());
        EXPECT_EQ(dump(repeat(p, 1)), before);
    }
    Part pose{std::nullopt, {constant("j", "Xrotation", 3)}};
    EXPECT_EQ(dump(scale_time(pose, 1)), dump(pose));
    EXPECT_EQ(dump(scale_time(pose, 2.5)), dump(pose));  // timeless stays timeless
}

TEST(ComposePart, ScalingTimeAndAmplitude) {
    Part p = part(
        {track("a", "Xrotation", 10, {{K::B, 10, 4}, {K::G, 20, 6}}), track("b", "Yrotation", -1, {{K::R, 30, -2}})});
    EXPECT_EQ(dump(scale_time(p, 0.5)), dump(part({track("a", "Xrotation", 10, {{K::B, 5, 4}, {K::G, 10, 6}}),
                                                   track("b", "Yrotation", -1, {{K::R, 15, -2}})})));
    std::vector<Problem> problems;
    std::optional<Part> a = scale_amplitude(p, 2, {"b.yrotation"}, problems);  // the channel's case is ignored
    ASSERT_TRUE(a);
    EXPECT_EQ(dump(*a), dump(part({track("a", "Xrotation", 10, {{K::B, 10, 4}, {K::G, 20, 6}}),
                                   track("b", "Yrotation", -1, {{K::R, 30, -4}})})));
    EXPECT_FALSE(scale_amplitude(p, 2, {"a.Xrotation", "c.Zrotation"}, problems));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::not_in_part);
    EXPECT_EQ(problems[0].dof, "c.Zrotation");
}

// ---- rotate ----------------------------------------------------------------

TEST(ComposePart, RotateSplitsTheAtomItCuts) {
    Part p = part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}, {K::R, 10, -5}, {K::Y, 10, -5}}),
                   constant("k", "Xrotation", 2)});
    // 15 frames in: half-way through the G
    EXPECT_EQ(dump(rotate(p, 15)),
              dump(part({track("j", "Xrotation", 7.5,
                               {{K::G, 5, 2.5}, {K::R, 10, -5}, {K::Y, 10, -5}, {K::B, 10, 5}, {K::G, 5, 2.5}}),
                         constant("k", "Xrotation", 2)})));
    // on a border: no split
    EXPECT_EQ(dump(rotate(p, 20)),
              dump(part({track("j", "Xrotation", 10, {{K::R, 10, -5}, {K::Y, 10, -5}, {K::B, 10, 5}, {K::G, 10, 5}}),
                         constant("k", "Xrotation", 2)})));
    // the cut's halves rounded to 12 significant digits: one third of 1
    Part q = part({track("j", "Xrotation", 0, {{K::B, 3, 1}, {K::G, 3, 1}, {K::R, 6, -2}})});
    Part r = rotate(q, 1);
    ASSERT_EQ(r.tracks[0].atoms.size(), 4u);
    EXPECT_EQ(r.tracks[0].atoms[0].displacement, 0.666666666667);
    EXPECT_EQ(r.tracks[0].atoms[3].displacement, 0.333333333333);
    EXPECT_EQ(r.tracks[0].initial, 0.333333333333);
    // a cut where the word's first and last kinetemes are equal merges them
    Part m = part(
        {track("j", "Xrotation", 0, {{K::B, 10, 4}, {K::G, 10, 6}, {K::R, 10, -6}, {K::Y, 10, -5}, {K::B, 5, 1}})});
    EXPECT_EQ(
        dump(rotate(m, 20)),
        dump(part({track("j", "Xrotation", 10, {{K::R, 10, -6}, {K::Y, 10, -5}, {K::B, 15, 5}, {K::G, 10, 6}})})));
}

// On random loopable parts and offsets: every rotated track lasts as long,
// closes its loop, is a rotation of the word (the cut atom in two, or the
// ends merged), and every border value of the rotation is the original's
// value at that instant — the one inside the cut atom its share in
// proportion to time.
TEST(ComposePart, RotateKeepsKinetemesAndValuesContinuous) {
    RandomParts random(99);
    int splits = 0;
    for (int i = 0; i < 400; ++i) {
        double frames = random.pick(0, 1) ? random.pick(6, 200) : random.uniform(6, 200);
        Part p = random.cyclic_part(frames, random.pick(0, 1));
        double offset = random.pick(0, 3) == 0 ? std::floor(random.uniform(0, frames)) : random.uniform(0, frames);
        Part r = rotate(p, offset);
        ASSERT_EQ(r.tracks.size(), p.tracks.size());
        EXPECT_EQ(r.frames, p.frames);
        for (std::size_t k = 0; k < p.tracks.size(); ++k) {
            const Track& a = p.tracks[k];
            const Track& b = r.tracks[k];
            SCOPED_TRACE(dump(p) + fmt::format("offset {}\n", offset) + dump(r));
            EXPECT_EQ(dof_name(b), dof_name(a));
            if (a.form == TrackForm::constant) {
                EXPECT_EQ(b.form, TrackForm::constant);
                EXPECT_EQ(b.initial, a.initial);
                continue;
            }
            // rounding: of the sums (1e-12 of the values' size), and of the
            // cut's two halves to 12 significant digits, each within ½·10⁻¹¹
            // of itself, so together within 10⁻¹¹ of the cut atom
            double scale = std::fabs(a.initial), largest = 0;
            for (const Atom& x : a.atoms)
                scale += std::fabs(x.displacement), largest = std::max(largest, std::fabs(x.displacement));
            const double tolerance = 1e-12 * scale + 1e-11 * largest;
            EXPECT_NEAR(b.total_frames(), a.total_frames(), 1e-12 * frames);
            EXPECT_NEAR(end_value(b), b.initial, tolerance);
            // the original's value at time t (mod its length), linear inside an atom
            auto value_at = [&](double t) {
                t = std::fmod(t, a.total_frames());
                double start = 0, v = a.initial;
                for (const Atom& x : a.atoms) {
                    if (t < start + x.frames - 1e-9) return v + x.displacement * (t - start) / x.frames;
                    start += x.frames;
                    v += x.displacement;
                }
                return v;
            };
            // the original's kineteme at time t, just after it
            auto kineteme_at = [&](double t) {
                t = std::fmod(t, a.total_frames());
                double start = 0;
                for (const Atom& x : a.atoms) {
                    if (t < start + x.frames - 1e-9) return x.kineteme;
                    start += x.frames;
                }
                return a.atoms.front().kineteme;
            };
            EXPECT_NEAR(b.initial, value_at(offset), tolerance);
            double t = offset, v = b.initial;
            for (std::size_t n = 0; n < b.atoms.size(); ++n) {
                const Atom& x = b.atoms[n];
                EXPECT_EQ(x.kineteme, kineteme_at(t + x.frames / 2)) << "atom " << n;
                EXPECT_EQ(b.word[n], x.kineteme);
                EXPECT_TRUE(is_hold(x.kineteme) ? x.displacement == 0 : velocity_sign(x.kineteme) * x.displacement > 0);
                if (n > 0) {
                    Transition border = classify(b.atoms[n - 1].kineteme, x.kineteme);
                    EXPECT_EQ(border, Transition::allowed) << "atom " << n;
                }
                t += x.frames;
                v += x.displacement;
                EXPECT_NEAR(v, value_at(t), tolerance) << "after atom " << n;
            }
            splits += b.atoms.size() > a.atoms.size();
        }
    }
    EXPECT_GT(splits, 200);
}

// ---- sequence --------------------------------------------------------------

TEST(ComposePart, SequenceMergesEqualKinetemes) {
    Part a = part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}})});
    Part b = part({track("j", "Xrotation", 10, {{K::G, 10, 3}, {K::R, 10, -6}, {K::Y, 10, -7}})});
    std::vector<Problem> problems;
    std::optional<Part> s = sequence(a, b, zero_rest(), problems);
    ASSERT_TRUE(s);
    EXPECT_TRUE(problems.empty());
    EXPECT_EQ(dump(*s),
              dump(part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 20, 8}, {K::R, 10, -6}, {K::Y, 10, -7}})})));
    // an allowed border stays a border
    Part c = part({track("j", "Xrotation", 10, {{K::R, 10, -4}})});
    s = sequence(a, c, zero_rest(), problems);
    ASSERT_TRUE(s);
    EXPECT_EQ(dump(*s), dump(part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}, {K::R, 10, -4}})})));
}

TEST(ComposePart, SequenceHoldsWhatTheNextPartLacks) {
    Part a =
        part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}}),
              track("k", "Yrotation", 1, {{K::B, 5, 1}, {K::G, 10, 2}, {K::H, 5, 0}}), constant("c", "Zrotation", 4)});
    Part b = part({track("j", "Xrotation", 10, {{K::R, 12, -10}})});
    std::vector<Problem> problems;
    std::optional<Part> s = sequence(a, b, zero_rest(), problems);
    ASSERT_TRUE(s);
    EXPECT_TRUE(problems.empty());
    // k has come to rest at 4 with a hold, which the 12 frames of b extend
    // (H H merge); c keeps its value, a hold now that it is timed
    EXPECT_EQ(dump(*s), dump(part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}, {K::R, 12, -10}}),
                                   track("k", "Yrotation", 1, {{K::B, 5, 1}, {K::G, 10, 2}, {K::H, 17, 0}}),
                                   track("c", "Zrotation", 4, {{K::H, 32, 0}})})));
}

TEST(ComposePart, SequenceStartsWhatTheFirstPartLacksFromRest) {
    Part a = part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}})});
    Part b =
        part({track("j", "Xrotation", 10, {{K::R, 12, -10}}), track("k", "Yrotation", 0, {{K::B, 6, 2}, {K::G, 6, 3}}),
              track("p", "Yposition", 90, {{K::R, 12, -3}})});
    RestValue rest = [](const Track& t) -> std::optional<double> {
        if (t.joint == "p") return 90.0;  // a translation's rest: its offset, from the skeleton
        return 0.0;
    };
    std::vector<Problem> problems;
    std::optional<Part> s = sequence(a, b, rest, problems);
    ASSERT_TRUE(s) << problems.size();
    EXPECT_EQ(dump(*s), dump(part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}, {K::R, 12, -10}}),
                                   track("k", "Yrotation", 0, {{K::H, 20, 0}, {K::B, 6, 2}, {K::G, 6, 3}}),
                                   track("p", "Yposition", 90, {{K::H, 20, 0}, {K::R, 12, -3}})})));
    // with no rest value known, the DOF's first value stands for the time before it
    RestValue unknown = [](const Track&) -> std::optional<double> { return std::nullopt; };
    s = sequence(a, b, unknown, problems);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->tracks[2].initial, 90);
    EXPECT_EQ(s->tracks[1].initial, 0);
    // a rest value elsewhere than where b starts: a jump from rest
    RestValue high = [](const Track&) -> std::optional<double> { return 1.0; };
    EXPECT_FALSE(sequence(a, b, high, problems));
    ASSERT_EQ(problems.size(), 2u);  // j is continuous (10 = 10); k and p start elsewhere than 1
    EXPECT_EQ(problems[0].kind, Problem::Kind::value_jump);
    EXPECT_EQ(problems[0].dof, "k.Yrotation");
    EXPECT_EQ(problems[0].left_value, 1);
    EXPECT_EQ(problems[0].right_value, 0);
    EXPECT_FALSE(problems[0].left);  // at rest
    EXPECT_EQ(problems[0].right, K::B);
    EXPECT_EQ(problems[1].dof, "p.Yposition");
    EXPECT_EQ(problems[1].right_value, 90);
}

TEST(ComposePart, SequenceConstantsJoin) {
    Part a{10.0, {constant("c", "Xrotation", 2), constant("d", "Xrotation", 2)}};
    Part b{5.0, {constant("c", "Xrotation", 2), track("d", "Xrotation", 2, {{K::B, 5, 1}})}};
    std::vector<Problem> problems;
    std::optional<Part> s = sequence(a, b, zero_rest(), problems);
    ASSERT_TRUE(s);
    EXPECT_EQ(
        dump(*s),
        dump(Part{15.0, {constant("c", "Xrotation", 2), track("d", "Xrotation", 2, {{K::H, 10, 0}, {K::B, 5, 1}})}}));
}

// Every problem sequence and check_loop report, with the values and
// kinetemes they carry.
TEST(ComposePart, SequenceReportsEachProblemKind) {
    std::vector<Problem> problems;
    auto one = [&](const Part& a, const Part& b) {
        problems.clear();
        EXPECT_FALSE(sequence(a, b, zero_rest(), problems));
        EXPECT_EQ(problems.size(), 1u);
        return problems.empty() ? Problem{} : problems.front();
    };
    Part a = part({track("j", "Xrotation", 0, {{K::B, 10, 5}, {K::G, 10, 5}})});  // ends at 10 with G
    // value_jump
    Problem p = one(a, part({track("j", "Xrotation", 12, {{K::R, 10, -2}})}));
    EXPECT_EQ(p.kind, Problem::Kind::value_jump);
    EXPECT_EQ(p.dof, "j.Xrotation");
    EXPECT_EQ(p.left_value, 10);
    EXPECT_EQ(p.right_value, 12);
    EXPECT_EQ(p.left, K::G);
    EXPECT_EQ(p.right, K::R);
    // within value_tolerance it is continuous
    problems.clear();
    EXPECT_TRUE(sequence(a, part({track("j", "Xrotation", 10 + 0.9e-6, {{K::R, 10, -2}})}), zero_rest(), problems));
    // bad_transition: G -> Y flips both signs
    p = one(a, part({track("j", "Xrotation", 10, {{K::Y, 10, -2}})}));
    EXPECT_EQ(p.kind, Problem::Kind::bad_transition);
    EXPECT_EQ(p.left, K::G);
    EXPECT_EQ(p.right, K::Y);
    // cannot_hold: b does not mention a DOF that a leaves moving (B)
    Part moving = part({track("j", "Xrotation", 0, {{K::G, 10, 5}, {K::B, 10, 5}})});
    p = one(moving, part({track("k", "Xrotation", 0, {{K::B, 10, 2}})}));
    EXPECT_EQ(p.kind, Problem::Kind::cannot_hold);
    EXPECT_EQ(p.dof, "j.Xrotation");
    EXPECT_EQ(p.left, K::B);
    EXPECT_FALSE(p.right);
    // cannot_start: b starts with G a DOF that a does not mention (at rest, 0)
    Part starts_decelerating =
        part({track("j", "Xrotation", 10, {{K::R, 10, -2}}), track("k", "Xrotation", 0, {{K::G, 10, 2}})});
    p = one(a, starts_decelerating);
    EXPECT_EQ(p.kind, Problem::Kind::cannot_start);
    EXPECT_EQ(p.dof, "k.Xrotation");
    EXPECT_FALSE(p.left);
    EXPECT_EQ(p.right, K::G);
    // ... or that a holds (H), or keeps constant
    p = one(part({track("j", "Xrotation", 0, {{K::B, 5, 5}, {K::G, 5, 5}, {K::H, 5, 0}})}),
            part({track("j", "Xrotation", 10, {{K::Y, 5, -5}})}));
    EXPECT_EQ(p.kind, Problem::Kind::cannot_start);
    EXPECT_FALSE(p.left);
    EXPECT_EQ(p.right, K::Y);
    p = one(Part{5.0, {constant("j", "Xrotation", 10)}}, part({track("j", "Xrotation", 10, {{K::G, 5, 5}})}));
    EXPECT_EQ(p.kind, Problem::Kind::cannot_start);
    EXPECT_EQ(p.right, K::G);
    // several DOFs: one problem each, and no part
    problems.clear();
    EXPECT_FALSE(sequence(moving, starts_decelerating, zero_rest(), problems));
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::bad_transition);  // j: B -> R
    EXPECT_EQ(problems[1].kind, Problem::Kind::cannot_start);    // k
}

TEST(ComposePart, CheckLoopReportsEachProblemKind) {
    std::vector<Problem> problems;
    // closed and allowed (Y -> B), equal ends (B ... B), a hold, a constant: clean
    check_loop(
        part({track("a", "Xrotation", 0, {{K::B, 5, 5}, {K::G, 5, 5}, {K::R, 5, -5}, {K::Y, 5, -5}}),
              track("b", "Xrotation", 0, {{K::B, 5, 2}, {K::G, 5, 5}, {K::R, 5, -5}, {K::Y, 3, -5}, {K::B, 2, 3}}),
              track("c", "Xrotation", 0, {{K::B, 5, 2}, {K::G, 5, 5}, {K::H, 2, 0}, {K::R, 5, -5}, {K::Y, 3, -2}}),
              constant("d", "Xrotation", 1)}),
        problems);
    EXPECT_TRUE(problems.empty());
    // open: ends at 3, starts at 0
    check_loop(part({track("a", "Xrotation", 0, {{K::B, 5, 5}, {K::G, 5, 5}, {K::R, 5, -5}, {K::Y, 5, -2}})}),
               problems);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::loop_open);
    EXPECT_EQ(problems[0].left_value, 3);
    EXPECT_EQ(problems[0].right_value, 0);
    // closed, but R -> B is forbidden
    problems.clear();
    check_loop(part({track("a", "Xrotation", 0, {{K::B, 5, 5}, {K::G, 5, 5}, {K::R, 5, -10}})}), problems);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::bad_transition);
    EXPECT_EQ(problems[0].left, K::R);
    EXPECT_EQ(problems[0].right, K::B);
    // closed, a hold after a B is forbidden (B cannot stop): H first, B last
    problems.clear();
    check_loop(part({track("a", "Xrotation", 0, {{K::H, 5, 0}, {K::R, 5, -5}, {K::Y, 5, -5}, {K::B, 5, 10}})}),
               problems);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::bad_transition);
    EXPECT_EQ(problems[0].left, K::B);
    EXPECT_FALSE(problems[0].right);  // at rest
}

// ---- layer -----------------------------------------------------------------

TEST(ComposePart, LayersPlayAtOnce) {
    Part legs = part({track("a", "Xrotation", 0, {{K::B, 10, 1}, {K::G, 10, 1}})});
    Part arms = part({track("b", "Xrotation", 0, {{K::R, 20, -1}})});
    Part pose{std::nullopt, {constant("c", "Xrotation", 5)}};
    std::vector<Problem> problems;
    std::optional<Part> l = layer({pose, legs, arms}, problems);
    ASSERT_TRUE(l);
    EXPECT_TRUE(problems.empty());
    EXPECT_EQ(dump(*l), dump(Part{20.0, {pose.tracks[0], legs.tracks[0], arms.tracks[0]}}));
    // only poses: timeless
    l = layer({pose, Part{std::nullopt, {constant("d", "Xrotation", 1)}}}, problems);
    ASSERT_TRUE(l);
    EXPECT_FALSE(l->frames);
    // within frame_tolerance the durations agree
    EXPECT_TRUE(layer({legs, scale_time(arms, 1 + 0.4e-7)}, problems));
    EXPECT_TRUE(problems.empty());
}

TEST(ComposePart, LayerProblems) {
    Part legs = part({track("a", "Xrotation", 0, {{K::B, 10, 1}, {K::G, 10, 1}})});
    Part longer = part({track("b", "Xrotation", 0, {{K::R, 30, -1}})});
    Part again = part({track("a", "xrotation", 0, {{K::R, 20, -1}})});  // a.Xrotation, another case
    Part pose{std::nullopt, {constant("c", "Xrotation", 5)}};
    std::vector<Problem> problems;
    EXPECT_FALSE(layer({pose, legs, longer, again}, problems));
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].kind, Problem::Kind::layer_duration);
    EXPECT_EQ(problems[0].left_index, 1u);  // the first timed layer is the reference
    EXPECT_EQ(problems[0].right_index, 2u);
    EXPECT_EQ(problems[0].left_value, 20);
    EXPECT_EQ(problems[0].right_value, 30);
    EXPECT_EQ(problems[1].kind, Problem::Kind::layer_overlap);
    EXPECT_EQ(problems[1].dof, "a.xrotation");
    EXPECT_EQ(problems[1].left_index, 1u);
    EXPECT_EQ(problems[1].right_index, 3u);
}

// ---- end and start states ---------------------------------------------------

TEST(ComposePart, EndAndStartStates) {
    Part p = part({track("a", "Xrotation", 1, {{K::B, 10, 2}, {K::G, 4, 6}}), constant("c", "Xrotation", 5),
                   track("h", "Xrotation", 0, {{K::H, 4, 0}, {K::R, 10, -5}})});
    std::optional<EndState> e = end_state(p, p.tracks[0]);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->value, 9);
    EXPECT_EQ(e->kineteme, K::G);
    EXPECT_EQ(e->velocity, 1.5);
    e = start_state(p, p.tracks[0]);
    EXPECT_EQ(e->value, 1);
    EXPECT_EQ(e->kineteme, K::B);
    EXPECT_EQ(e->velocity, 0.2);
    e = end_state(p, p.tracks[1]);
    EXPECT_EQ(e->value, 5);
    EXPECT_FALSE(e->kineteme);
    EXPECT_EQ(e->velocity, 0);
    e = start_state(p, p.tracks[2]);
    EXPECT_EQ(e->value, 0);
    EXPECT_FALSE(e->kineteme);  // a hold is at rest
    EXPECT_EQ(e->velocity, 0);
    EXPECT_FALSE(end_state(p, constant("z", "Xrotation", 0)));
}

// ---- through the expander: the neutral modifiers, phase and time problems ---

TEST(ComposeExpand, NeutralModifiersChangeNothing) {
    runtime::Skeleton skeleton = test::humanoid_skeleton();
    const std::string text = R"(hal 2
rate 120
skeleton "skeletons/humanoid.bvh"
action plain
  play cycle
end
action neutral
  play cycle phase 0 speed 1 amplitude 1 repeat 1 amplitude 1 on LeftHip.Xrotation duration 60f
end
action twice_mirrored
  play cycle mirror mirror
end
action cycle
  LeftHip.Xrotation   -30 | B 13f +15  G 17f +25  R 13f -22  Y 17f -18
  LeftHip.Zrotation     2 | R 15f -2   Y 15f -1   B 15f +1   G 15f +2
  Hips.Xposition        1 | B 20f +1   G 20f +1   R 10f -1   Y 10f -1
end
)";
    auto c = test::compose_text("/virtual/neutral.hal", text, &skeleton);
    ASSERT_TRUE(c->ok()) << c->report();
    std::optional<checked::Script> cycle = c->expand("cycle"), plain = c->expand("plain"),
                                   neutral = c->expand("neutral"), twice = c->expand("twice_mirrored");
    ASSERT_TRUE(cycle && plain && neutral && twice) << c->report();
    Part base = part_of(cycle->actions[0]);
    EXPECT_EQ(dump(part_of(plain->actions[0])), dump(base));
    EXPECT_EQ(dump(part_of(neutral->actions[0])), dump(base));
    EXPECT_EQ(dump(part_of(twice->actions[0])), dump(base));
}

TEST(ComposeExpand, PhaseAndTimeProblems) {
    const std::string text = R"(hal 2
rate 120
action late
  play cycle phase 60f
end
action timeless
  play pose repeat 2
end
action cycle
  j.Xrotation   0 | B 30f +1  G 30f +1  R 30f -1  Y 30f -1
end
action pose
  j.Yrotation = 1
end
)";
    auto c = test::compose_text("/virtual/problems.hal", text, nullptr);
    ASSERT_TRUE(c->ok()) << c->report();
    EXPECT_TRUE(c->expand("late"));  // 60 of 120 frames: fine
    std::string late = text;
    late.replace(late.find("phase 60f"), 9, "phase 1s");  // 120 frames: the end
    c = test::compose_text("/virtual/problems.hal", late, nullptr);
    EXPECT_FALSE(c->expand("late"));
    EXPECT_EQ(test::codes_at(*c->program.main().file, c->diagnostics), (std::vector<std::string>{"4:14 E099"}));
    c = test::compose_text("/virtual/problems.hal", text, nullptr);
    EXPECT_FALSE(c->expand("timeless"));
    EXPECT_EQ(test::codes_at(*c->program.main().file, c->diagnostics), (std::vector<std::string>{"7:13 E097"}));
}

}  // namespace
}  // namespace hal::compose
