// compile.hpp: which track ends each CompileOptions::ends gives a track, by
// its kind and the method, and the names of the choices.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hal::compiler
