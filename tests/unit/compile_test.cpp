// compile.hpp: which track ends each CompileOptions::ends gives a track, by
// its kind and the method, and the names of the choices; holds through the
// sampler and an action's stated duration.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "compiler/compile.hpp"

namespace hal::compiler {
namespace {

// B G R Y over 10 frames each: a first B and a last Y, both of which the
// rest ends hold at rest (zero velocity at the start and at the end).
checked::Track track(checked::ChannelKind kind) {
    checked::Track t;
    t.joint = "root";
    t.channel = kind == checked::ChannelKind::rotation ? "rx" : "tx";
    t.kind = kind;
    t.initial = 1;
    t.atoms = {{Kineteme::B, 10, 2}, {Kineteme::G, 10, 3}, {Kineteme::R, 10, -4}, {Kineteme::Y, 10, -1}};
    for (const checked::Atom& a : t.atoms) t.word.push_back(a.kineteme);
    return t;
}

void expect_same(const TrackCurve& a, const TrackCurve& b) {
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    for (std::size_t k = 0; k < a.pieces.size(); ++k)
        for (int i = 0; i < 5; ++i) EXPECT_EQ(a.pieces[k].c[i], b.pieces[k].c[i]) << "piece " << k << " c" << i;
}

TrackCurve smooth(const checked::Track& t, bool free_ends) {
    SmoothOptions o;
    o.free_ends = free_ends;
    return smooth_curve(t, 100, o);
}

TEST(CompileEnds, NamesRoundTrip) {
    for (Ends e : {Ends::rest, Ends::free_translations, Ends::free}) EXPECT_EQ(ends_from_name(ends_name(e)), e);
    EXPECT_EQ(ends_name(Ends::free_translations), "free-translations");
    EXPECT_FALSE(ends_from_name("free_translations"));
    EXPECT_FALSE(ends_from_name(""));
    EXPECT_EQ(CompileOptions{}.ends, Ends::free_translations);
}

TEST(CompileEnds, SmoothMethodFreesWhatEndsSays) {
    const checked::Track rotation = track(checked::ChannelKind::rotation);
    const checked::Track translation = track(checked::ChannelKind::translation);
    CompileOptions o;
    o.method = Method::smooth;
    o.smooth.free_ends = true;  // ignored: ends decides
    o.ends = Ends::rest;
    expect_same(track_curve(rotation, 100, o), smooth(rotation, false));
    expect_same(track_curve(translation, 100, o), smooth(translation, false));
    o.ends = Ends::free_translations;
    expect_same(track_curve(rotation, 100, o), smooth(rotation, false));
    expect_same(track_curve(translation, 100, o), smooth(translation, true));
    o.ends = Ends::free;
    expect_same(track_curve(rotation, 100, o), smooth(rotation, true));
    expect_same(track_curve(translation, 100, o), smooth(translation, true));
}

TEST(CompileEnds, RestEndsStartAndStopAtRestFreeEndsNeedNot) {
    CompileOptions o;
    o.ends = Ends::rest;
    TrackCurve rest = track_curve(track(checked::ChannelKind::translation), 100, o);
    EXPECT_NEAR(rest.derivative(1, 0), 0, 1e-12);  // mean velocities are 20 to 40 a second
    EXPECT_NEAR(rest.derivative(1, rest.duration()), 0, 1e-12);
    o.ends = Ends::free;
    TrackCurve free = track_curve(track(checked::ChannelKind::translation), 100, o);
    // a natural end: no velocity condition, and the jerk optimum does not
    // put the velocity at 0 (it would, were the condition not dropped)
    EXPECT_GT(free.derivative(1, 0), 1e-3);
    EXPECT_LT(free.derivative(1, free.duration()), -1e-3);
    EXPECT_LE(total_jerk(free), total_jerk(rest));
}

TEST(CompileEnds, PaperMethodIgnoresEnds) {
    const checked::Track translation = track(checked::ChannelKind::translation);
    CompileOptions o;
    o.method = Method::paper;
    o.ends = Ends::rest;
    TrackCurve rest = track_curve(translation, 100, o);
    o.ends = Ends::free;
    expect_same(track_curve(translation, 100, o), rest);
    expect_same(rest, paper_curve(translation, 100, PaperOptions{}));
}

// ---- holds and stated durations ----------------------------------------------

// A root with a position and a rotation, one child with a rotation.
runtime::Skeleton small_skeleton() {
    runtime::Skeleton s;
    runtime::Joint root;
    root.name = "root";
    root.offset = {0.5, 1.5, -2.5};
    root.channels = {runtime::ChannelType::Xposition, runtime::ChannelType::Zrotation};
    runtime::Joint arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.offset = {0, 3, 0};
    arm.channels = {runtime::ChannelType::Xrotation};
    arm.end_site = Eigen::Vector3d(0, 2, 0);
    s.joints = {root, arm};
    return s;
}

checked::Track constant_track(const char* joint, const char* channel, double value) {
    checked::Track t;
    t.joint = joint, t.channel = channel;
    t.form = checked::TrackForm::constant;
    t.initial = value;
    return t;
}

checked::Action action_of(std::vector<checked::Track> tracks, std::optional<double> frames) {
    checked::Action a;
    a.name = "a";
    a.tracks = std::move(tracks);
    a.frames = frames;
    return a;
}

checked::Script script_of(const checked::Action& action) {
    checked::Script s;
    s.rate = 120;
    s.actions = {action};
    return s;
}

// A pose (constant tracks only) held for its stated duration: 240 frames at
// 120 fps are 2 s, so 241 frames at the script's rate (121 at 60 fps), every
// one of them the pose; with no stated duration, one frame.
TEST(CompileHold, PoseActionLastsItsStatedDuration) {
    const runtime::Skeleton skeleton = small_skeleton();
    checked::Action pose = action_of({constant_track("root", "Zrotation", 12.5), constant_track("arm", "Xrotation", -3)}, 240.0);
    checked::Script script = script_of(pose);
    EXPECT_EQ(action_seconds(pose, 120), 2);
    for (Method method : {Method::paper, Method::smooth}) {
        CompileOptions options;
        options.method = method;
        std::vector<TrackNote> notes;
        runtime::Motion m = compile_action(script, pose, skeleton, options, &notes);
        EXPECT_TRUE(notes.empty());
        ASSERT_EQ(m.clip.frames, 241u);
        EXPECT_EQ(m.clip.frame_time, 1.0 / 120);
        for (std::size_t f = 0; f < m.clip.frames; ++f) {
            EXPECT_EQ(m.clip.at(f, 0), 0.5) << f;  // root.Xposition: not driven, the offset
            EXPECT_EQ(m.clip.at(f, 1), 12.5) << f;
            EXPECT_EQ(m.clip.at(f, 2), -3) << f;
        }
        options.rate = 60;
        EXPECT_EQ(compile_action(script, pose, skeleton, options).clip.frames, 121u);
    }
    checked::Action instant = pose;
    instant.frames.reset();
    EXPECT_EQ(action_seconds(instant, 120), 0);
    EXPECT_EQ(compile_action(script_of(instant), instant, skeleton, {}).clip.frames, 1u);
}

// With quantitative tracks the duration is theirs (holds included); the
// stated one, which the checker makes agree, is not consulted.
TEST(CompileHold, StatedDurationGivesWayToTheTracks) {
    checked::Track t;
    t.joint = "arm", t.channel = "Xrotation";
    t.atoms = {{Kineteme::H, 30, 0}, {Kineteme::B, 45, 4}, {Kineteme::G, 25, 2}};
    for (const checked::Atom& a : t.atoms) t.word.push_back(a.kineteme);
    checked::Action action = action_of({constant_track("root", "Zrotation", 1), t}, 100.0);
    EXPECT_EQ(action_seconds(action, 120), 100.0 / 120);
    action.frames = 50.0;  // outside the checker's guarantee: the tracks still decide
    EXPECT_EQ(action_seconds(action, 120), 100.0 / 120);
    EXPECT_EQ(compile_action(script_of(action), action, small_skeleton(), {}).clip.frames, 101u);
}

// Holds through the sampler, unchanged: every frame inside a hold, and the
// frames at its borders, are the held value exactly; the other border frames
// are their border values; nothing is noted, nothing is NaN.
TEST(CompileHold, HoldsSampleToTheirValues) {
    checked::Track t;
    t.joint = "arm", t.channel = "Xrotation";
    t.initial = 2;
    // equal mean velocities on both sides of each inflection: the smooth
    // method's rest quartics are C¹ there too (smooth_synthesis.hpp), no note
    t.atoms = {{Kineteme::H, 30, 0},  {Kineteme::B, 20, 10}, {Kineteme::G, 20, 10}, {Kineteme::H, 40, 0},
               {Kineteme::R, 10, -3}, {Kineteme::Y, 10, -3}, {Kineteme::H, 20, 0}};
    for (const checked::Atom& a : t.atoms) t.word.push_back(a.kineteme);
    checked::Action action = action_of({t}, 150.0);
    checked::Script script = script_of(action);
    const runtime::Skeleton skeleton = small_skeleton();
    for (Method method : {Method::paper, Method::smooth})
        for (Ends ends : {Ends::rest, Ends::free}) {
            CompileOptions options;
            options.method = method, options.ends = ends;
            std::vector<TrackNote> notes;
            runtime::Motion m = compile_action(script, action, skeleton, options, &notes);
            EXPECT_TRUE(notes.empty()) << method_name(method);
            ASSERT_EQ(m.clip.frames, 151u);
            std::vector<double> x(m.clip.frames);
            for (std::size_t f = 0; f < m.clip.frames; ++f) {
                x[f] = m.clip.at(f, 2);
                ASSERT_TRUE(std::isfinite(x[f])) << f;
            }
            for (std::size_t f = 0; f <= 30; ++f) EXPECT_EQ(x[f], 2) << f;
            for (std::size_t f = 70; f <= 110; ++f) EXPECT_EQ(x[f], 22) << f;
            for (std::size_t f = 130; f <= 150; ++f) EXPECT_EQ(x[f], 16) << f;
            EXPECT_NEAR(x[50], 12, 1e-12);   // B|G
            EXPECT_NEAR(x[120], 19, 1e-12);  // R|Y
            // the moves between the holds are monotone
            for (std::size_t f = 30; f < 70; ++f) EXPECT_LT(x[f], x[f + 1]) << f;
            for (std::size_t f = 110; f < 130; ++f) EXPECT_GT(x[f], x[f + 1]) << f;
            // sample() alone gives the same frames
            std::vector<double> direct(m.clip.frames);
            sample(track_curve(t, 120, options), 120, direct.size(), direct.data(), 1);
            EXPECT_EQ(direct, x);
        }
}

}  // namespace
}  // namespace hal::compiler
