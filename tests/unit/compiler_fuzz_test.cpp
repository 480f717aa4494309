// Fixed-seed random valid scripts through the whole compiler (compile.hpp):
// both synthesis methods, sampled at random rates by compile_action and
// sample(). Whatever the input, as long as the checker would accept it:
//   - no sample is NaN or infinite, ever;
//   - a sample that falls on an atom border equals the border value (the
//     initial value plus the displacements before it) to 1e-9 of the values
//     around it, and so does each piece at both its ends;
//   - past the end, sample() holds the last value; channels no track drives
//     keep their rest value.
// Tracks are built directly (random words over the six allowed transitions,
// 1 to 300 frames an atom, whole or not, displacements from 1e-6 to 1e4 of the
// kineteme's sign, script rates from 1 to 1000 fps; default synthesis options
// or, a third of the time, any in range) and, for the text path,
// by tests/unit/random_script.hpp through the parser and checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "compiler/compile.hpp"
#include "grammar/checker.hpp"
#include "random_script.hpp"

namespace hal::compiler {
namespace {

using checked::Atom;
using checked::Track;
using runtime::ChannelType;

// A root with three positions and three rotations, one child with three
// rotations: 9 channels.
runtime::Skeleton small_skeleton() {
    runtime::Skeleton s;
    runtime::Joint root;
    root.name = "root";
    root.offset = {0.5, 1.5, -2.5};
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                     ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    runtime::Joint arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.offset = {0, 3, 0};
    arm.channels = {ChannelType::Xrotation, ChannelType::Yrotation, ChannelType::Zrotation};
    arm.end_site = Eigen::Vector3d(0, 2, 0);
    s.joints = {root, arm};
    return s;
}

struct Channel {
    const char* joint;
    const char* name;
    checked::ChannelKind kind;
};
constexpr Channel channels[] = {
    {"root", "Xposition", checked::ChannelKind::translation}, {"root", "Yposition", checked::ChannelKind::translation},
    {"root", "Zposition", checked::ChannelKind::translation}, {"root", "Zrotation", checked::ChannelKind::rotation},
    {"root", "Xrotation", checked::ChannelKind::rotation},    {"root", "Yrotation", checked::ChannelKind::rotation},
    {"arm", "Xrotation", checked::ChannelKind::rotation},     {"arm", "Yrotation", checked::ChannelKind::rotation},
    {"arm", "Zrotation", checked::ChannelKind::rotation},
};

class Generator {
public:
    explicit Generator(unsigned seed) : rng_(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    double log_uniform(double lo, double hi) { return std::pow(10.0, uniform(std::log10(lo), std::log10(hi))); }

    // A script rate: common ones, or any in [1, 1000].
    double rate() {
        static const double common[] = {1, 24, 29.97, 30, 60, 120, 1000};
        return pick(0, 2) == 0 ? common[pick(0, 6)] : uniform(1, 1000);
    }

    // Atom durations of 1 to 300 frames adding up to `total`; whole when
    // `whole` (then total is whole too).
    std::vector<double> durations(double total, bool whole) {
        std::vector<double> out;
        double left = total;
        while (left > 0) {
            double f;
            if (whole) {
                f = left <= 300 && pick(0, 3) == 0 ? left : std::floor(log_uniform(1, std::min(300.0, left) + 0.999));
            } else {
                f = log_uniform(1, std::min(300.0, left));
                if (left <= 300 && (pick(0, 3) == 0 || left - f < 1)) f = left;
                else if (left - f < 1) f = left / 2;
            }
            out.push_back(f);
            left = whole ? left - f : (f == left ? 0 : left - f);
        }
        return out;
    }

    // A valid quantitative track of these durations (or, sometimes, a constant one).
    Track track(const Channel& c, const std::vector<double>& frames) {
        Track t;
        t.joint = c.joint;
        t.channel = c.name;
        t.kind = c.kind;
        t.initial = pick(0, 3) == 0 ? 0 : (pick(0, 1) ? 1 : -1) * log_uniform(1e-3, 1e3);
        if (pick(0, 9) == 0) {
            t.form = checked::TrackForm::constant;
            return t;
        }
        static const int successors[4][2] = {{1, 1}, {0, 2}, {3, 3}, {2, 0}};  // B G R Y
        int k = pick(0, 3);
        for (double f : frames) {
            Kineteme kin = static_cast<Kineteme>(k);
            t.atoms.push_back({kin, f, velocity_sign(kin) * log_uniform(1e-6, 1e4)});
            t.word.push_back(kin);
            k = successors[k][pick(0, 1)];
        }
        return t;
    }

    // One action of 1 to 4 tracks on distinct channels of small_skeleton(),
    // all lasting `total` frames.
    checked::Action action(double total, bool whole) {
        checked::Action a;
        a.name = "a";
        std::vector<int> order(std::size(channels));
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
        std::shuffle(order.begin(), order.end(), rng_);
        int n = pick(1, 4);
        for (int i = 0; i < n; ++i) a.tracks.push_back(track(channels[order[static_cast<std::size_t>(i)]], durations(total, whole)));
        return a;
    }

    std::mt19937& rng() { return rng_; }

private:
    std::mt19937 rng_;
};

// The scale of the values around border `k` of a track (k = 0: the start,
// k = atoms: the end): the largest of the border value and the displacements
// next to it. No double holds the running sum better than a few ulps of it.
double border_scale(const Track& t, const std::vector<double>& values, std::size_t k) {
    double s = std::abs(values[k]);
    if (k > 0) s = std::max(s, std::abs(t.atoms[k - 1].displacement));
    if (k < t.atoms.size()) s = std::max(s, std::abs(t.atoms[k].displacement));
    return std::max(s, 1e-300);
}

// initial, initial + D0, initial + D0 + D1, ... (the running sum, in order)
std::vector<double> border_values(const Track& t) {
    std::vector<double> v{t.initial};
    for (const Atom& a : t.atoms) v.push_back(v.back() + a.displacement);
    return v;
}

std::vector<double> border_frames(const Track& t) {
    std::vector<double> f{0};
    for (const Atom& a : t.atoms) f.push_back(f.back() + a.frames);
    return f;
}

struct Tally {
    std::size_t tracks = 0, atoms = 0, samples = 0, borders_checked = 0;
};

void expect_finite(const runtime::Clip& clip, const std::string& what) {
    for (std::size_t i = 0; i < clip.values.size(); ++i)
        ASSERT_TRUE(std::isfinite(clip.values[i])) << what << ": sample " << i / clip.channels << " channel " << i % clip.channels
                                                   << " is " << clip.values[i];
}

// Every piece starts and ends at its border values; the curve is finite.
void expect_pieces(const Track& t, const TrackCurve& curve, const std::string& what) {
    if (t.form == checked::TrackForm::constant) {
        ASSERT_TRUE(curve.pieces.empty()) << what;
        ASSERT_EQ(curve.constant, t.initial) << what;
        return;
    }
    ASSERT_EQ(curve.pieces.size(), t.atoms.size()) << what;
    std::vector<double> v = border_values(t);
    for (std::size_t k = 0; k < curve.pieces.size(); ++k) {
        const Piece& p = curve.pieces[k];
        ASSERT_TRUE(std::isfinite(p.start) && std::isfinite(p.duration) && p.duration > 0) << what << " piece " << k;
        for (double c : p.c) ASSERT_TRUE(std::isfinite(c)) << what << " piece " << k;
        ASSERT_NEAR(p.value(0), v[k], 1e-9 * border_scale(t, v, k)) << what << " piece " << k << " start";
        ASSERT_NEAR(p.value(p.duration), v[k + 1], 1e-9 * border_scale(t, v, k + 1)) << what << " piece " << k << " end";
    }
}

void fuzz(Method method, unsigned seed, std::size_t wanted_tracks) {
    Generator g(seed);
    const runtime::Skeleton skeleton = small_skeleton();
    const std::vector<std::size_t> offsets = skeleton.channel_offsets();
    Tally tally;
    for (int n = 0; tally.tracks < wanted_tracks; ++n) {
        checked::Script script;
        script.rate = g.rate();
        bool whole = g.pick(0, 3) != 0;
        double total = whole ? std::floor(g.log_uniform(1, 6000)) : g.log_uniform(1, 6000);
        script.actions.push_back(g.action(total, whole));
        const checked::Action& action = script.actions.front();
        const std::string what = std::string(method_name(method)) + " action " + std::to_string(n);
        SCOPED_TRACE(what + " (rate " + std::to_string(script.rate) + ", " + std::to_string(total) + " frames)");

        CompileOptions options;
        options.method = method;
        if (g.pick(0, 2) == 0) {  // any options in range, a third of the time
            options.paper.margin = g.uniform(1e-3, 0.5);
            options.smooth.continuity = g.pick(0, 2);
            options.smooth.sign_points = g.pick(4, 64);
            options.smooth.margin = g.uniform(1e-3, 0.5);
            options.smooth.free_ends = g.pick(0, 1) == 1;
        }

        // Each track's curve: finite, exact at its borders; sample() past the
        // end holds the last value.
        for (const Track& t : action.tracks) {
            TrackCurve curve = track_curve(t, script.rate, options);
            expect_pieces(t, curve, what + " track " + t.joint + "." + t.channel);
            if (::testing::Test::HasFatalFailure()) return;
            double out_rate = g.uniform(1, 1000);
            std::size_t frames = static_cast<std::size_t>(std::min(4000.0, curve.duration() * out_rate)) + 1;
            std::size_t extra = static_cast<std::size_t>(g.pick(1, 20));
            std::vector<double> out((frames + extra) * 2, -7.0);
            sample(curve, out_rate, frames + extra, out.data() + 1, 2);
            std::vector<double> v = border_values(t);
            for (std::size_t f = 0; f < frames + extra; ++f) {
                ASSERT_TRUE(std::isfinite(out[2 * f + 1])) << what << " sample " << f << " at " << out_rate << " fps";
                ASSERT_EQ(out[2 * f], -7.0) << "sample() wrote outside its stride";
                if (static_cast<double>(f) / out_rate > curve.duration()) {
                    ASSERT_NEAR(out[2 * f + 1], v.back(), 1e-9 * border_scale(t, v, v.size() - 1)) << what << " past the end";
                }
            }
            tally.samples += frames + extra;
        }

        // compile_action at a random rate: every sample of every channel finite.
        options.rate = g.uniform(1, 1000);
        double seconds = action_seconds(action, script.rate);
        if (seconds * options.rate > 4000) options.rate = 4000 / seconds;
        runtime::Motion m = compile_action(script, action, skeleton, options);
        ASSERT_EQ(m.clip.frames, static_cast<std::size_t>(std::floor(seconds * options.rate + 1e-9)) + 1);
        expect_finite(m.clip, what + " at " + std::to_string(options.rate) + " fps");
        if (::testing::Test::HasFatalFailure()) return;
        tally.samples += m.clip.values.size();

        // compile_action at a whole multiple of the script's rate (whole
        // frames): every border is a sample, and equals its border value.
        if (whole) {
            int multiple = g.pick(1, 3);
            options.rate = script.rate * multiple;
            runtime::Motion b = compile_action(script, action, skeleton, options);
            bool moves = std::any_of(action.tracks.begin(), action.tracks.end(),
                                     [](const Track& t) { return t.form == checked::TrackForm::quantitative; });
            ASSERT_EQ(b.clip.frames, moves ? static_cast<std::size_t>(total) * static_cast<std::size_t>(multiple) + 1 : 1);
            expect_finite(b.clip, what + " at " + std::to_string(multiple) + " × the script's rate");
            if (::testing::Test::HasFatalFailure()) return;
            std::vector<bool> driven(b.clip.channels, false);
            for (const Track& t : action.tracks) {
                std::string error;
                std::size_t column = *column_of(skeleton, t, error);
                driven[column] = true;
                if (t.form == checked::TrackForm::constant) {
                    for (std::size_t f = 0; f < b.clip.frames; ++f) ASSERT_EQ(b.clip.at(f, column), t.initial);
                    continue;
                }
                std::vector<double> v = border_values(t), at = border_frames(t);
                for (std::size_t k = 0; k < v.size(); ++k) {
                    std::size_t f = static_cast<std::size_t>(at[k]) * static_cast<std::size_t>(multiple);
                    ASSERT_NEAR(b.clip.at(f, column), v[k], 1e-9 * border_scale(t, v, k))
                        << what << " " << t.joint << "." << t.channel << " border " << k << " (frame " << f << ")";
                    ++tally.borders_checked;
                }
            }
            for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
                for (std::size_t c = 0; c < skeleton.joints[j].channels.size(); ++c) {
                    std::size_t column = offsets[j] + c;
                    if (driven[column]) continue;
                    ChannelType type = skeleton.joints[j].channels[c];
                    double rest = runtime::is_rotation(type) ? 0 : skeleton.joints[j].offset[static_cast<int>(runtime::axis_of(type))];
                    for (std::size_t f = 0; f < b.clip.frames; ++f) ASSERT_EQ(b.clip.at(f, column), rest) << "rest value";
                }
        }
        for (const Track& t : action.tracks) {
            tally.tracks += t.form == checked::TrackForm::quantitative ? 1 : 0;
            tally.atoms += t.atoms.size();
        }
    }
    // the generator reached what it is meant to: many tracks, many borders
    EXPECT_GE(tally.tracks, wanted_tracks);
    EXPECT_GT(tally.borders_checked, 5 * wanted_tracks);
    std::printf("%zu tracks, %zu atoms, %zu borders checked, %zu samples\n", tally.tracks, tally.atoms, tally.borders_checked,
                tally.samples);
}

TEST(CompilerFuzz, PaperSamplesAreFiniteAndExactAtBorders) { fuzz(Method::paper, 20240620, 2000); }

TEST(CompilerFuzz, SmoothSamplesAreFiniteAndExactAtBorders) { fuzz(Method::smooth, 20240621, 2000); }

// The text path: random scripts (random_script.hpp) through the parser and the
// checker, every action compiled by both methods at random rates onto a
// skeleton that has every joint and channel they name. Qualitative tracks
// cannot be compiled and are left out.
TEST(CompilerFuzz, ParsedRandomScriptsCompileToFiniteSamples) {
    runtime::Skeleton skeleton;
    for (int j = 0; j < 6; ++j) {
        runtime::Joint joint;
        joint.name = "j" + std::to_string(j);
        joint.parent = j == 0 ? -1 : 0;
        joint.offset = {1.0 * j, 2, 0};
        joint.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                          ChannelType::Xrotation, ChannelType::Yrotation, ChannelType::Zrotation};
        skeleton.joints.push_back(joint);
    }
    test::RandomScript generator(20240622);
    std::mt19937 rng(7);
    std::size_t actions = 0;
    for (int n = 0; n < 300; ++n) {
        SourceFile file("r.hal", generator.next());
        Diagnostics d;
        std::optional<checked::Script> script = parse_and_check(file, d);
        ASSERT_TRUE(script) << "the generator made an invalid script:\n" << file.text();
        for (checked::Action action : script->actions) {
            std::erase_if(action.tracks, [](const Track& t) { return t.form == checked::TrackForm::qualitative; });
            for (Method method : {Method::paper, Method::smooth}) {
                CompileOptions options;
                options.method = method;
                options.rate = std::uniform_real_distribution<double>(1, 1000)(rng);
                runtime::Motion m = compile_action(*script, action, skeleton, options);
                expect_finite(m.clip, "script " + std::to_string(n) + " action " + action.name);
                if (::testing::Test::HasFatalFailure()) return;
            }
            ++actions;
        }
    }
    EXPECT_GE(actions, 300u);
}

}  // namespace
}  // namespace hal::compiler
