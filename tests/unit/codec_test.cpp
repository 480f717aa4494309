// The binary kineteme codec (codec/): the range coder, the binarization,
// the grids, exact encodings of small scripts, lossless round trips, the
// lossy modes' error bounds, and the decoder's messages.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "codec/binarization.hpp"
#include "codec/crc32.hpp"
#include "codec/decode.hpp"
#include "codec/encode.hpp"
#include "codec/grid.hpp"
#include "codec/range_coder.hpp"
#include "tests/unit/codec_support.hpp"
#include "tests/unit/random_script.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::codec {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(CodecCrc32, KnownValues) {
    std::string check = "123456789";
    EXPECT_EQ(crc32({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}), 0xCBF43926u);
    EXPECT_EQ(crc32({}), 0u);
    Bytes zeros(32, 0);
    EXPECT_EQ(crc32(zeros), 0x190A55ADu);
}

TEST(CodecRangeCoder, EmptyStreamIsFiveZeroBytes) {
    RangeEncoder e;
    EXPECT_EQ(e.finish(), Bytes(5, 0));
}

// Cost in bits of coding `bits` with one adaptive context, following the
// coder's own probability updates: the coded size cannot be below it, and
// the range coder's rounding and its 5-byte flush add at most a few bytes.
double ideal_bits(const std::vector<int>& bits) {
    Probability p;
    double cost = 0;
    for (int b : bits) {
        double zero = p.p / 2048.0;
        cost += -std::log2(b ? 1 - zero : zero);
        if (b) p.p -= p.p >> adaptation_shift;
        else p.p += (probability_one - p.p) >> adaptation_shift;
    }
    return cost;
}

TEST(CodecRangeCoder, RoundTripsKnownSequences) {
    std::mt19937 rng(7);
    for (double ones : {0.0, 0.02, 0.3, 0.5, 0.9, 1.0}) {
        std::vector<int> bits(20000);
        std::bernoulli_distribution coin(ones);
        for (int& b : bits) b = coin(rng);
        RangeEncoder e;
        Probability p;
        for (int b : bits) e.encode_bit(p, b);
        Bytes out = e.finish();
        double ideal = ideal_bits(bits);
        EXPECT_GE(out.size() * 8.0, ideal) << ones;
        EXPECT_LE(out.size(), ideal / 8 + 5 + 3) << ones;  // rounding loses < 2^-13 per decision
        ASSERT_EQ(out[0], 0);
        RangeDecoder d(out);
        Probability q;
        for (std::size_t i = 0; i < bits.size(); ++i) ASSERT_EQ(d.decode_bit(q), bits[i]) << i;
        EXPECT_TRUE(d.ok());
        EXPECT_EQ(d.consumed(), out.size());
    }
    // all-zero bits with a saturated context: 20000 decisions at >= 0.022 bits each
    // need at least 55 bytes; our adaptive context reaches that floor
    std::vector<int> zeros(20000, 0);
    RangeEncoder e;
    Probability p;
    for (int b : zeros) e.encode_bit(p, b);
    std::size_t n = e.finish().size();
    EXPECT_GE(n * 8.0, 20000 * -std::log2(2017.0 / 2048));
    EXPECT_LE(n, ideal_bits(zeros) / 8 + 8);
}

TEST(CodecRangeCoder, MixesContextsAndDirectBits) {
    RangeEncoder e;
    std::array<Probability, 3> p{};
    std::vector<std::uint64_t> words = {0, 1, 0xFFFFFFFFFFFFFFFFull, 0x8000000000000000ull, 0x0123456789ABCDEFull};
    for (int round = 0; round < 100; ++round)
        for (std::uint64_t w : words) {
            e.encode_bit(p[round % 3], static_cast<int>(w & 1));
            e.encode_direct(w, 64);
            e.encode_direct(w, 7);
        }
    Bytes out = e.finish();
    RangeDecoder d(out);
    std::array<Probability, 3> q{};
    for (int round = 0; round < 100; ++round)
        for (std::uint64_t w : words) {
            ASSERT_EQ(d.decode_bit(q[round % 3]), static_cast<int>(w & 1));
            ASSERT_EQ(d.decode_direct(64), w);
            ASSERT_EQ(d.decode_direct(7), w & 0x7F);
        }
    EXPECT_EQ(d.consumed(), out.size());
    EXPECT_TRUE(d.ok());
}

TEST(CodecRangeCoder, ReportsReadingPastTheEnd) {
    RangeDecoder short_stream(Bytes{0, 0, 0});
    EXPECT_TRUE(short_stream.overrun());
    RangeDecoder not_zero(Bytes{1, 0, 0, 0, 0});
    EXPECT_FALSE(not_zero.ok());
    RangeDecoder d(Bytes{0, 0, 0, 0, 0});
    d.decode_direct(64);  // 64 bits need 8 more bytes
    EXPECT_TRUE(d.overrun());
}

TEST(CodecBinarization, ExpGolombRoundTripsAndCosts) {
    std::vector<std::uint64_t> values = {0, 1, 2, 3, 6, 7, 14, 15, 16, 1000, 65535, 1ull << 40, (1ull << 53) + 1,
                                         0xFFFFFFFFFFFFFFFEull};
    std::vector<std::int64_t> signed_values = {0, -1, 1, -2, 973, -36600, (1ll << 53), -(1ll << 53), (1ll << 61), -(1ll << 61)};
    RangeEncoder e;
    UIntModel m, s;
    for (std::uint64_t v : values) encode_uint(e, m, v);
    for (std::int64_t v : signed_values) encode_int(e, s, v);
    Bytes out = e.finish();
    RangeDecoder d(out);
    UIntModel m2, s2;
    for (std::uint64_t v : values) EXPECT_EQ(decode_uint(d, m2), v);
    for (std::int64_t v : signed_values) EXPECT_EQ(decode_int(d, s2), v);
    EXPECT_EQ(d.consumed(), out.size());

    // value 0 is one decision, value 1 (k = 1) three: prefix 1, 0, one tree bit
    RangeEncoder zeros;
    UIntModel z;
    for (int i = 0; i < 10000; ++i) encode_uint(zeros, z, 0);
    EXPECT_LE(zeros.finish().size(), 10000 * 0.03 / 8 + 5 + 8);  // near the 0.022-bit floor
}

TEST(CodecBinarization, RejectsAnOverlongPrefix) {
    RangeEncoder e;
    UIntModel m;
    for (int i = 0; i < 64; ++i) e.encode_bit(m.prefix[std::min(i, 23)], 1);
    Bytes out = e.finish();
    RangeDecoder d(out);
    UIntModel m2;
    EXPECT_EQ(decode_uint(d, m2), std::nullopt);
}

TEST(CodecGrid, DecimalGridsGiveTheParsedDouble) {
    Grid g = decimal_grid(3);
    EXPECT_EQ(g.value(973), 0.973);
    EXPECT_EQ(g.value(-36600), -36.6);
    EXPECT_EQ(g.exact(0.973), 973);
    EXPECT_EQ(g.exact(-22.398), -22398);
    EXPECT_EQ(g.exact(0.0005), std::nullopt);
    EXPECT_EQ(decimal_grid(9).exact(0.1 + 0.2), std::nullopt);  // 0.30000000000000004 has 17 digits
    EXPECT_EQ(decimal_grid(0).exact(1e9), 1000000000);
    EXPECT_EQ(decimal_grid(9).exact(1e9), std::nullopt);  // 1e18 steps: past 2^53

    Grid quarter = grid_for_step(0.25);
    EXPECT_EQ(quarter.decimals, 2);
    EXPECT_EQ(quarter.units, 25);
    EXPECT_EQ(quarter.value(3), 0.75);
    Grid tenth = grid_for_step(0.1);
    EXPECT_EQ(tenth.value(3), 0.3);  // not 3 * 0.1 = 0.30000000000000004
    Grid third = grid_for_step(1.0 / 3);
    EXPECT_EQ(third.decimals, -1);
    EXPECT_EQ(third.value(3), 3 * (1.0 / 3));
    EXPECT_EQ(tenth.nearest(0.35), 4);  // half away from zero (0.35 is slightly above)
    EXPECT_EQ(tenth.nearest(-0.26), -3);
}

const char* small_script =
    "hal 1\n"
    "rate 120\n"
    "meta subject \"a\"\n"
    "\n"
    "action wave\n"
    "  Arm.rx  10 | B 12f +3.5  G 8f +1  R 20f -4.5\n"
    "  Arm.ry   0 | Y 40f -2\n"
    "  Arm.tx = 1.25\n"
    "  Head.rz : GRYB\n"
    "end\n";

Bytes encoded(const checked::Script& s, const EncodeOptions& o = {}) {
    EncodeResult r = encode(s, o);
    EXPECT_TRUE(r.bytes) << r.error;
    return r.bytes.value_or(Bytes{});
}

TEST(Codec, SmallScriptHasThisExactEncoding) {
    std::optional<checked::Script> s = test::checked_text(small_script);
    ASSERT_TRUE(s);
    Bytes b = encoded(*s);
    // fixed header: 4 magic + version + flags + rate (8); counts: 1 action, 4 tracks,
    // 8 kinetemes, names size, payload size; names: skeleton "" (1), meta 1 + "subject" (8)
    // + "a" (2), action "wave" (5) + its track count (1), joints 2 + "Arm" (4) + "Head" (5),
    // channels 4 + "rx" "ry" "tx" "rz" (3 each); then the payload and the CRC (4)
    std::size_t names = 1 + 1 + 8 + 2 + 5 + 1 + 1 + 4 + 5 + 1 + 4 * 3;
    std::size_t payload = b.size() - (14 + 5 + names + 4);
    EXPECT_EQ(Bytes(b.begin(), b.begin() + 19),
              (Bytes{'H', 'A', 'L', 'B', 1, 0, 0, 0, 0, 0, 0, 0, 0x5E, 0x40, 1, 4, 8, static_cast<std::uint8_t>(names),
                     static_cast<std::uint8_t>(payload)}));
    EXPECT_EQ(names, 41u);
    EXPECT_EQ(payload, 24u);
    EXPECT_EQ(b.size(), 88u);
    std::uint32_t crc = crc32(std::span<const std::uint8_t>(b).first(b.size() - 4));
    EXPECT_EQ(b[b.size() - 4], crc & 0xFF);
    EXPECT_EQ(b.back(), crc >> 24);

    DecodeResult back = decode(b);
    ASSERT_TRUE(back.script) << back.error.message;
    EXPECT_TRUE(same_script(*back.script, *s));
    const checked::Track& arm = back.script->actions[0].tracks[0];
    EXPECT_EQ(arm.initial, 10);
    EXPECT_EQ(arm.atoms[0].frames, 12);
    EXPECT_EQ(arm.atoms[0].displacement, 3.5);
    EXPECT_EQ(arm.atoms[2].displacement, -4.5);
    EXPECT_EQ(back.script->actions[0].tracks[2].initial, 1.25);
    EXPECT_EQ(write_script(*back.script), write_script(*s));
}

TEST(Codec, ExamplesRoundTripExactly) {
    for (const auto& path : test::example_scripts()) {
        SCOPED_TRACE(path.string());
        std::optional<checked::Script> checked = test::checked_text(test::read_text(path));
        ASSERT_TRUE(checked);
        std::optional<checked::Script> s = test::flat_actions(*checked);  // the codec stores flat actions
        if (!s) continue;
        Bytes b = encoded(*s);
        DecodeResult back = decode(b);
        ASSERT_TRUE(back.script) << back.error.message;
        EXPECT_TRUE(same_script(*back.script, *s));
        EXPECT_EQ(write_script(*back.script), write_script(*s));
        // small scripts: names and meta weigh (a composed example's flat actions can be a pose or two)
        if (s->actions.size() == checked->actions.size()) {
            EXPECT_LT(b.size(), write_script(*s).size() / 2);
        }
    }
}

TEST(Codec, RandomScriptsRoundTripExactly) {
    test::RandomScript generator(2024);
    for (int i = 0; i < 300; ++i) {
        std::optional<checked::Script> s = test::checked_text(generator.next());
        ASSERT_TRUE(s);
        Bytes b = encoded(*s);
        DecodeResult back = decode(b);
        ASSERT_TRUE(back.script) << back.error.message;
        ASSERT_TRUE(same_script(*back.script, *s)) << write_script(*s);
    }
}

TEST(Codec, RawFallbackRoundTrips) {
    std::optional<checked::Script> s = test::checked_text(
        "hal 1\nrate 7\naction a\n  J.rx 0.30000000000000004 | B 0.3333333333333333s +1e-7  G 1s +123456.789012345\n"
        "  J.ry -1e9 | R 0.3333333333333333s -0.000000001  Y 7f -5\nend\n");
    ASSERT_TRUE(s);
    const checked::Track& t = s->actions[0].tracks[0];
    EXPECT_NE(t.atoms[0].frames, std::floor(t.atoms[0].frames));
    Bytes b = encoded(*s);
    DecodeResult back = decode(b);
    ASSERT_TRUE(back.script) << back.error.message;
    EXPECT_TRUE(same_script(*back.script, *s));
    EXPECT_EQ(back.script->actions[0].tracks[0].initial, 0.1 + 0.2);
    EXPECT_EQ(back.script->actions[0].tracks[0].atoms[0].frames, t.atoms[0].frames);
}

// ---- notation 2: holds and stated durations ------------------------------

const char* hold_script =
    "hal 2\n"
    "rate 120\n"
    "\n"
    "action squat\n"
    "  duration 60f\n"
    "  Knee.rx  0 | B 10f +20  G 10f +20  H 20f  R 10f -20  Y 10f -20\n"
    "  Knee.ry : GHBG\n"
    "end\n"
    "\n"
    "action stand\n"
    "  duration 0.5s\n"
    "  Arm.rz = 80\n"
    "end\n";

TEST(CodecHolds, SmallScriptHasThisExactEncoding) {
    std::optional<checked::Script> s = test::checked_text(hold_script);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->version, 2);
    Bytes b = encoded(*s);
    // magic, format version 1, flags 0x10 (notation), notation byte 2, rate 120; counts: 2 actions,
    // 3 tracks, 9 kinetemes, names size, payload size; names: skeleton "" (1), meta 0 (1),
    // "squat" (6) + 2 tracks, "stand" (6) + 1 track, joints 2 + "Knee" (5) + "Arm" (4),
    // channels 3 + "rx" "ry" "rz" (3 each)
    std::size_t names = 1 + 1 + 6 + 1 + 6 + 1 + 1 + 5 + 4 + 1 + 3 * 3;
    std::size_t payload = b.size() - (15 + 5 + names + 4);
    EXPECT_EQ(Bytes(b.begin(), b.begin() + 20),
              (Bytes{'H', 'A', 'L', 'B', 1, 0x10, 2, 0, 0, 0, 0, 0, 0, 0x5E, 0x40, 2, 3, 9,
                     static_cast<std::uint8_t>(names), static_cast<std::uint8_t>(payload)}));
    EXPECT_EQ(names, 36u);
    EXPECT_EQ(payload, 24u);
    EXPECT_EQ(b.size(), 84u);

    DecodeResult back = decode(b);
    ASSERT_TRUE(back.script) << back.error.message;
    EXPECT_TRUE(same_script(*back.script, *s));
    EXPECT_EQ(back.script->version, 2);
    const checked::Track& knee = back.script->actions[0].tracks[0];
    ASSERT_EQ(knee.atoms.size(), 5u);
    EXPECT_EQ(knee.atoms[2].kineteme, Kineteme::H);
    EXPECT_EQ(knee.atoms[2].frames, 20);
    EXPECT_EQ(knee.atoms[2].displacement, 0);
    EXPECT_EQ(back.script->actions[0].tracks[1].word,
              (std::vector<Kineteme>{Kineteme::G, Kineteme::H, Kineteme::B, Kineteme::G}));
    EXPECT_EQ(back.script->actions[0].frames, std::optional<double>(60));
    EXPECT_EQ(back.script->actions[1].frames, std::optional<double>(60));
    EXPECT_EQ(write_script(*back.script), write_script(*s));
}

TEST(CodecHolds, NotationOneFilesAreUnchanged) {
    // a notation-1 script has no notation byte and the payload of before: the 88 bytes above
    checked::Script s = *test::checked_text(small_script);
    Bytes one = encoded(s);
    ASSERT_EQ(one.size(), 88u);
    EXPECT_EQ(one[5], 0);
    // the same script as notation 2 (no holds, no durations): the notation byte; the payload's
    // two more decisions ("no holds", and "no stated duration" for its one action) fit in its 24 bytes
    s.version = 2;
    Bytes two = encoded(s);
    EXPECT_EQ(two.size(), 89u);
    EXPECT_EQ(two[5], 0x10);
    EXPECT_EQ(two[6], 2);
    DecodeResult back = decode(two);
    ASSERT_TRUE(back.script) << back.error.message;
    EXPECT_TRUE(same_script(*back.script, s));
    EXPECT_EQ(write_script(*back.script).substr(0, 6), "hal 2\n");
}

TEST(CodecHolds, LanguageCasesRoundTripExactly) {
    for (const char* name : {"v2_holds.hal", "v2_durations.hal", "v2_reads_version_1.hal"}) {
        SCOPED_TRACE(name);
        std::optional<checked::Script> checked =
            test::checked_text(test::read_text(std::filesystem::path(HAL_EXAMPLES_DIR) / ".." / "tests" / "lang" / name));
        ASSERT_TRUE(checked);
        std::optional<checked::Script> s = test::flat_actions(*checked);
        ASSERT_TRUE(s);
        Bytes b = encoded(*s);
        DecodeResult back = decode(b);
        ASSERT_TRUE(back.script) << back.error.message;
        EXPECT_TRUE(same_script(*back.script, *s));
        EXPECT_EQ(write_script(*back.script), write_script(*s));
    }
}

TEST(CodecHolds, RandomScriptsRoundTripExactly) {
    test::RandomHoldScript generator(12);
    int holds = 0, stated = 0, poses = 0;
    for (int i = 0; i < 300; ++i) {
        std::string text = generator.next();
        std::optional<checked::Script> s = test::checked_text(text);
        ASSERT_TRUE(s);
        Bytes b = encoded(*s);
        DecodeResult back = decode(b);
        ASSERT_TRUE(back.script) << back.error.message;
        ASSERT_TRUE(same_script(*back.script, *s)) << text;
        ASSERT_EQ(write_script(*back.script), write_script(*s)) << text;
        for (const checked::Action& a : s->actions) {
            stated += a.frames.has_value();
            bool timed = false;
            for (const checked::Track& t : a.tracks) {
                holds += static_cast<int>(std::count(t.word.begin(), t.word.end(), Kineteme::H));
                timed |= t.form == checked::TrackForm::quantitative;
            }
            poses += a.frames && !timed;
        }
    }
    EXPECT_GT(holds, 500);  // the cases are exercised
    EXPECT_GT(stated, 50);
    EXPECT_GT(poses, 20);
}

TEST(CodecHolds, RawDurationsAndValuesRoundTrip) {
    // a hold and a pose between frames (raw doubles), a stated duration that is not quite the
    // tracks' total (within E080's tolerance: coded on its own)
    checked::Script s;
    s.version = 2;
    s.rate = 7;
    checked::Track t{"J", "rx", checked::ChannelKind::rotation, checked::TrackForm::quantitative, 0.1 + 0.2, {}, {}};
    t.atoms = {{Kineteme::H, 1.0 / 3, 0}, {Kineteme::B, 2, 1e-7}, {Kineteme::G, 1, 0.1 + 0.2}, {Kineteme::H, 5, 0}};
    t.word = {Kineteme::H, Kineteme::B, Kineteme::G, Kineteme::H};
    checked::Action timed{"timed", {t}};
    timed.frames = t.total_frames() + 5e-7;
    checked::Track c{"K", "tx", checked::ChannelKind::translation, checked::TrackForm::constant, -2.5, {}, {}};
    checked::Action pose{"pose", {c}};
    pose.frames = 10.0 / 3;
    s.actions = {timed, pose};
    ASSERT_EQ(test::checker_report(s), "");
    Bytes b = encoded(s);
    DecodeResult back = decode(b);
    ASSERT_TRUE(back.script) << back.error.message;
    EXPECT_TRUE(same_script(*back.script, s));
    EXPECT_EQ(back.script->actions[0].frames, timed.frames);
    EXPECT_EQ(back.script->actions[1].frames, 10.0 / 3);
    EXPECT_EQ(back.script->actions[0].tracks[0].atoms[0].frames, 1.0 / 3);
}

TEST(CodecHolds, EncoderRefusesWhatItCannotStore) {
    checked::Script s = *test::checked_text(hold_script);
    s.version = 1;
    EXPECT_EQ(encode(s).error, "action 'squat' states its duration: that needs notation version 2");
    s.actions[0].frames.reset();
    EXPECT_EQ(encode(s).error, "track Knee.rx holds (H): that needs notation version 2");
    s = *test::checked_text(hold_script);
    s.version = 3;
    EXPECT_EQ(encode(s).error, "notation version 3 cannot be stored");
    s.version = 2;
    s.actions[1].layers.push_back({});
    EXPECT_EQ(encode(s).error, "action 'stand' plays other actions: the codec stores flat scripts");
}

// ---- lossy -------------------------------------------------------------

struct Borders {
    std::vector<double> values, times;
    double magnitude = 0;  // |initial| + sum |displacement|: what any partial sum can reach
};

Borders borders_of(const checked::Track& t) {
    Borders b;
    double v = t.initial, time = 0;
    b.magnitude = std::fabs(v);
    b.values.push_back(v);
    b.times.push_back(0);
    for (const checked::Atom& a : t.atoms) {
        v += a.displacement, time += a.frames;
        b.magnitude += std::fabs(a.displacement);
        b.values.push_back(v);
        b.times.push_back(time);
    }
    return b;
}

// A random valid script whose atoms all move at least `min_move` and last at
// least `min_frames` frames (whole), `tracks` tracks of `total` frames.
checked::Script script_with_large_atoms(std::mt19937& rng, double min_move, int min_frames, int tracks, int total) {
    checked::Script s;
    s.rate = 120;
    checked::Action a{"a", {}};
    std::uniform_real_distribution<double> move(min_move, 6 * min_move), start(-90, 90);
    for (int j = 0; j < tracks; ++j) {
        checked::Track t;
        t.joint = fmt::format("J{}", j);
        t.channel = j % 2 ? "Xposition" : "Xrotation";
        t.kind = j % 2 ? checked::ChannelKind::translation : checked::ChannelKind::rotation;
        t.initial = std::round(start(rng) * 1000) / 1000;
        Kineteme k = static_cast<Kineteme>(rng() % 4);
        int left = total;
        while (left > 0) {
            int frames = left < 2 * min_frames ? left : min_frames + static_cast<int>(rng() % static_cast<unsigned>(left - 2 * min_frames + 1));
            frames = std::min(frames, left);
            if (left - frames < min_frames) frames = left;
            left -= frames;
            double d = std::round(move(rng) * 1000) / 1000 * velocity_sign(k);
            t.atoms.push_back({k, static_cast<double>(frames), d});
            t.word.push_back(k);
            bool turn = rng() % 2;
            k = k == Kineteme::B ? Kineteme::G
              : k == Kineteme::R ? Kineteme::Y
              : k == Kineteme::G ? (turn ? Kineteme::R : Kineteme::B)
                                 : (turn ? Kineteme::B : Kineteme::R);
        }
        a.tracks.push_back(std::move(t));
    }
    s.actions.push_back(std::move(a));
    return s;
}

TEST(CodecLossy, LargeAtomsKeepEveryBorderWithinHalfAStep) {
    std::mt19937 rng(11);
    for (double step : {0.1, 0.5, 1.0, 2.5}) {
        for (int time_step : {1, 2, 5}) {
            SCOPED_TRACE(testing::Message() << "step " << step << " time step " << time_step);
            // each |displacement| >= 1.01 step and duration >= 2 time steps + 1 frame:
            // then no atom needs a push (encode.hpp) and every border is within step / 2
            checked::Script s = script_with_large_atoms(rng, 1.01 * step, 2 * time_step + 1, 6, 120 * time_step);
            EncodeOptions o;
            o.steps = {step, step, static_cast<double>(time_step)};
            Bytes b = encoded(s, o);
            DecodeResult back = decode(b);
            ASSERT_TRUE(back.script) << back.error.message;
            EXPECT_EQ(test::checker_report(*back.script), "");
            for (std::size_t j = 0; j < s.actions[0].tracks.size(); ++j) {
                const checked::Track &x = s.actions[0].tracks[j], &y = back.script->actions[0].tracks[j];
                ASSERT_EQ(x.word, y.word);
                Borders bx = borders_of(x), by = borders_of(y);
                // float slack: each partial sum is off by at most k ulps of the largest magnitude
                for (std::size_t k = 0; k < bx.values.size(); ++k) {
                    double slack = 2.0 * static_cast<double>(k + 1) * DBL_EPSILON * std::max(bx.magnitude, by.magnitude);
                    EXPECT_LE(std::fabs(by.values[k] - bx.values[k]), step / 2 + slack) << j << " border " << k;
                    EXPECT_LE(std::fabs(by.times[k] - bx.times[k]), time_step / 2.0) << j << " border " << k;
                }
                for (const checked::Atom& a : y.atoms) {
                    EXPECT_EQ(std::fmod(a.frames, time_step), 0.0);
                    double steps = a.displacement / step;
                    EXPECT_NEAR(steps, std::round(steps), 1e-9);
                }
            }
        }
    }
}

TEST(CodecLossy, SmallAtomsArePushedAndTheErrorIsBounded) {
    // analyzer-like scripts at 3 decimals with many atoms below the step
    test::RandomScript generator(99);
    int pushed = 0, borders = 0;
    for (int i = 0; i < 200; ++i) {
        std::optional<checked::Script> s = test::checked_text(generator.next());
        ASSERT_TRUE(s);
        for (double step : {0.5, 4.0}) {
            EncodeOptions o;
            o.steps = {step, step, std::nullopt};
            EncodeResult r = encode(*s, o);
            ASSERT_TRUE(r.bytes) << r.error;
            DecodeResult back = decode(*r.bytes);
            ASSERT_TRUE(back.script) << back.error.message;
            ASSERT_EQ(test::checker_report(*back.script), "");
            Grid g = grid_for_step(step);
            for (std::size_t a = 0; a < s->actions.size(); ++a)
                for (std::size_t j = 0; j < s->actions[a].tracks.size(); ++j) {
                    const checked::Track &x = s->actions[a].tracks[j], &y = back.script->actions[a].tracks[j];
                    if (x.form != checked::TrackForm::quantitative) continue;
                    Borders bx = borders_of(x), by = borders_of(y);
                    std::int64_t q = *g.nearest(x.initial);
                    int run = 0;  // pushed atoms in a row
                    for (std::size_t k = 1; k < bx.values.size(); ++k) {
                        std::int64_t rounded = *g.nearest(bx.values[k]);
                        int sign = velocity_sign(x.atoms[k - 1].kineteme);
                        bool push = sign > 0 ? rounded <= q : rounded >= q;
                        std::int64_t expected = push ? q + sign : rounded;
                        run = push ? run + 1 : 0;
                        pushed += push, ++borders;
                        double slack = 2.0 * static_cast<double>(k + 1) * DBL_EPSILON * std::max(bx.magnitude, by.magnitude) + 1e-12;
                        EXPECT_NEAR(y.atoms[k - 1].displacement, g.value(expected - q), 1e-12);
                        EXPECT_LE(std::fabs(by.values[k] - bx.values[k]), step / 2 + run * step + slack);
                        q = expected;
                    }
                    EXPECT_EQ(x.atoms.size(), y.atoms.size());
                    for (std::size_t k = 0; k < x.atoms.size(); ++k) EXPECT_EQ(x.atoms[k].frames, y.atoms[k].frames);
                }
        }
    }
    EXPECT_GT(pushed, 100);  // the case is exercised
    EXPECT_LT(pushed, borders);
}

TEST(CodecLossy, CoarseTimeStepsKeepTotalsAndAtomsAtLeastOneStep) {
    test::RandomScript generator(5);
    int refused = 0;
    for (int i = 0; i < 200; ++i) {
        std::optional<checked::Script> s = test::checked_text(generator.next());
        ASSERT_TRUE(s);
        EncodeOptions o;
        o.steps.time = 3;
        EncodeResult r = encode(*s, o);
        if (!r.bytes) {
            EXPECT_NE(r.error.find("time step 3 too coarse"), std::string::npos) << r.error;
            ++refused;
            continue;
        }
        DecodeResult back = decode(*r.bytes);
        ASSERT_TRUE(back.script) << back.error.message;
        ASSERT_EQ(test::checker_report(*back.script), "");
        for (std::size_t a = 0; a < s->actions.size(); ++a) {
            std::optional<double> total;
            for (const checked::Track& t : back.script->actions[a].tracks) {
                if (t.form != checked::TrackForm::quantitative) continue;
                for (const checked::Atom& x : t.atoms) EXPECT_GE(x.frames, 3);
                if (!total) total = t.total_frames();
                EXPECT_EQ(t.total_frames(), *total);
            }
            // the total is the original's rounded to the step
            for (const checked::Track& t : s->actions[a].tracks)
                if (t.form == checked::TrackForm::quantitative) {
                    EXPECT_LE(std::fabs(*total - t.total_frames()), 1.5 + 1e-6);
                    break;
                }
        }
    }
    EXPECT_GT(refused, 0);
    EXPECT_LT(refused, 200);
}

TEST(CodecLossy, HoldsStayHoldsAndDurationsAreQuantized) {
    test::RandomHoldScript generator(77);
    int holds = 0, pushed = 0, poses = 0, refused = 0;
    for (int i = 0; i < 200; ++i) {
        std::optional<checked::Script> s = test::checked_text(generator.next());
        ASSERT_TRUE(s);
        for (auto [step, time_step] : {std::pair{0.5, std::optional<double>{}}, std::pair{4.0, std::optional<double>{2}},
                                       std::pair{1.0, std::optional<double>{0.5}}}) {
            SCOPED_TRACE(testing::Message() << write_script(*s) << "step " << step << " time step " << time_step.value_or(0));
            EncodeOptions o;
            o.steps = {step, step, time_step};
            EncodeResult r = encode(*s, o);
            if (!r.bytes) {
                EXPECT_NE(r.error.find("too coarse"), std::string::npos) << r.error;
                ++refused;
                continue;
            }
            DecodeResult back = decode(*r.bytes);
            ASSERT_TRUE(back.script) << back.error.message;
            ASSERT_EQ(test::checker_report(*back.script), "");
            EXPECT_EQ(back.script->version, 2);
            Grid g = grid_for_step(step);
            for (std::size_t a = 0; a < s->actions.size(); ++a) {
                const checked::Action &xa = s->actions[a], &ya = back.script->actions[a];
                std::optional<double> total;  // of the decoded action's first quantitative track
                for (std::size_t j = 0; j < xa.tracks.size(); ++j) {
                    const checked::Track &x = xa.tracks[j], &y = ya.tracks[j];
                    ASSERT_EQ(x.word, y.word);  // holds stay holds, and nothing else becomes one
                    if (x.form != checked::TrackForm::quantitative) continue;
                    ASSERT_EQ(x.atoms.size(), y.atoms.size());
                    if (!total) total = y.total_frames();
                    EXPECT_EQ(y.total_frames(), *total);
                    // the closed loop of CodecLossy.SmallAtomsArePushedAndTheErrorIsBounded, where a
                    // hold keeps its border (the one before it) and so its error
                    Borders bx = borders_of(x), by = borders_of(y);
                    std::int64_t q = *g.nearest(x.initial);
                    int run = 0;
                    for (std::size_t k = 1; k < bx.values.size(); ++k) {
                        const checked::Atom& atom = y.atoms[k - 1];
                        if (is_hold(atom.kineteme)) {
                            EXPECT_EQ(atom.displacement, 0.0);
                            EXPECT_EQ(by.values[k], by.values[k - 1]);
                            ++holds;
                        } else {
                            std::int64_t rounded = *g.nearest(bx.values[k]);
                            int sign = velocity_sign(atom.kineteme);
                            bool push = sign > 0 ? rounded <= q : rounded >= q;
                            std::int64_t expected = push ? q + sign : rounded;
                            run = push ? run + 1 : 0;
                            pushed += push;
                            EXPECT_NEAR(atom.displacement, g.value(expected - q), 1e-12);
                            q = expected;
                        }
                        double slack = 2.0 * static_cast<double>(k + 1) * DBL_EPSILON * std::max(bx.magnitude, by.magnitude) + 1e-12;
                        EXPECT_LE(std::fabs(by.values[k] - bx.values[k]), step / 2 + run * step + slack) << "border " << k;
                        if (time_step) {
                            EXPECT_GE(atom.frames, *time_step);
                            double steps = atom.frames / *time_step;
                            EXPECT_EQ(steps, std::round(steps));
                        } else {
                            EXPECT_EQ(atom.frames, x.atoms[k - 1].frames);
                        }
                    }
                }
                ASSERT_EQ(xa.frames.has_value(), ya.frames.has_value());
                if (!xa.frames) continue;
                if (total) {
                    EXPECT_EQ(*ya.frames, *total);  // the quantized tracks' total
                } else if (time_step) {             // a pose: the nearest step, at least one
                    ++poses;
                    double steps = *ya.frames / *time_step;
                    EXPECT_EQ(steps, std::round(steps));
                    EXPECT_TRUE(std::fabs(*ya.frames - *xa.frames) <= *time_step / 2 || *ya.frames == *time_step)
                        << *xa.frames << " -> " << *ya.frames;
                } else {
                    EXPECT_EQ(*ya.frames, *xa.frames);
                }
            }
        }
    }
    EXPECT_GT(holds, 1000);  // the cases are exercised
    EXPECT_GT(pushed, 100);
    EXPECT_GT(poses, 10);
    EXPECT_LT(refused, 200);
}

TEST(CodecLossy, RefusesBadSteps) {
    checked::Script s = *test::checked_text(small_script);
    EncodeOptions o;
    o.steps.rotation = 0;
    EXPECT_EQ(encode(s, o).error, "value step must be from 1e-06 to 1e+06");
    o.steps.rotation = std::nullopt;
    o.steps.time = 20;  // 40 frames are 2 steps
    EXPECT_EQ(encode(s, o).error, "track Arm.rx: time step 20 too coarse: 3 atoms in 2 steps");
}

// ---- decoder messages ----------------------------------------------------

TEST(CodecDecode, ReportsWhereAndWhat) {
    checked::Script s = *test::checked_text(small_script);
    Bytes good = encoded(s);
    ASSERT_EQ(good.size(), 88u);
    auto error_of = [](const Bytes& b, bool checksum = true) {
        DecodeResult r = decode(b, {checksum});
        EXPECT_FALSE(r.script);
        return std::to_string(r.error.offset) + ": " + r.error.message;
    };
    EXPECT_EQ(error_of(Bytes{}), "0: not a hal binary script (no HALB signature)");
    Bytes b = good;
    b[4] = 2;
    EXPECT_EQ(error_of(b), "4: unsupported format version 2 (this hal reads version 1)");
    b = good;
    b[5] = 8;
    EXPECT_EQ(error_of(b), "5: unknown flags 0x08");
    b = good;
    b[13] = 0xC0;  // rate -2
    EXPECT_EQ(error_of(b), "6: frame rate must be above 0 and at most 1e6");
    b = good;
    b.resize(10);
    EXPECT_EQ(error_of(b), "6: file ends inside the header");
    b = good;
    b.resize(b.size() - 1);
    EXPECT_EQ(error_of(b), "87: truncated: the header announces 88 bytes, the file has 87");
    b = good;
    b.push_back(0);
    EXPECT_EQ(error_of(b), "88: 1 byte after the checksum");
    b = good;
    b[16] = 9;  // 9 kinetemes announced, the payload holds 8
    EXPECT_EQ(error_of(b), "84: fewer kinetemes than the header counts");
    b = good;
    std::size_t key = 19 + 1 + 1 + 1;  // names: skeleton "", meta count, key length
    ASSERT_EQ(std::string(b.begin() + static_cast<std::ptrdiff_t>(key), b.begin() + static_cast<std::ptrdiff_t>(key) + 7), "subject");
    b[key] = 'S';  // same structure: only the checksum can tell
    EXPECT_EQ(error_of(b), fmt::format("84: checksum mismatch: stored {:08x}, computed {:08x}",
                                       crc32(std::span(good).first(84)), crc32(std::span(b).first(84))));
    b[key] = ' ';
    EXPECT_EQ(error_of(b, false), fmt::format("{}: metadata key ' ubject' is not an identifier", key - 1));
}

TEST(CodecDecode, NotationTwoErrors) {
    checked::Script s = *test::checked_text(hold_script);
    Bytes good = encoded(s);
    ASSERT_EQ(good.size(), 84u);
    auto error_of = [](Bytes b, bool checksum = true) {
        if (b.size() > 20) {  // a whole file: a new checksum, so that the error is the one planted
            std::uint32_t crc = crc32(std::span<const std::uint8_t>(b).first(b.size() - 4));
            for (int i = 0; i < 4; ++i) b[b.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
        }
        DecodeResult r = decode(b, {checksum});
        EXPECT_FALSE(r.script);
        return std::to_string(r.error.offset) + ": " + r.error.message;
    };
    Bytes b = good;
    b[6] = 3;
    EXPECT_EQ(error_of(b), "6: unsupported notation version 3 (this hal reads versions 1 and 2)");
    b[6] = 0;
    EXPECT_EQ(error_of(b), "6: unsupported notation version 0 (this hal reads versions 1 and 2)");
    b[6] = 1;
    EXPECT_EQ(error_of(b), "6: notation version 1 is stored without the notation flag");
    b = good;
    b.resize(6);
    EXPECT_EQ(error_of(b, false), "6: file ends inside the header");
    // a notation-1 file with the flag set: its rate's first byte is read as the notation
    Bytes one = encoded(*test::checked_text(small_script));
    one[5] = 0x10;
    EXPECT_EQ(error_of(one), "6: unsupported notation version 0 (this hal reads versions 1 and 2)");

    // a stated duration the tracks do not last: the coder's position after the action
    EncodeOptions unverified;
    unverified.verify = false;
    checked::Script wrong = s;
    wrong.actions[0].frames = 50;  // the tracks last 60
    EXPECT_EQ(error_of(*encode(wrong, unverified).bytes),
              "77: the duration of action 'squat' is 50 frames, but its tracks last 60");
    EXPECT_EQ(encode(wrong).error, "the encoding does not decode (byte 77: the duration of action 'squat' is 50 "
                                   "frames, but its tracks last 60)");
    wrong.actions[0].frames = 60 + 2e-6;  // beyond E080's tolerance of 1e-6 frame
    EXPECT_EQ(error_of(*encode(wrong, unverified).bytes),
              "82: the duration of action 'squat' is 60.000002 frames, but its tracks last 60");
    wrong = s;
    wrong.actions[1].frames = std::nan("");  // a raw double
    EXPECT_EQ(error_of(*encode(wrong, unverified).bytes), "87: action 'stand': duration not positive");
    wrong.actions[1].frames = 2e9;
    EXPECT_EQ(error_of(*encode(wrong, unverified).bytes), "86: action 'stand': duration out of range");
    wrong.actions[1].frames = 1e-9 * 120 / 2;  // 0.5e-9 s: above DBL_MIN, written 5e-10s
    DecodeResult tiny = decode(*encode(wrong, unverified).bytes);
    ASSERT_TRUE(tiny.script) << tiny.error.message;
    EXPECT_EQ(test::checker_report(*tiny.script), "");

    // a hold's displacement is not stored: it decodes to 0, whatever the script said
    wrong = s;
    wrong.actions[0].tracks[0].atoms[2].displacement = 5;
    DecodeResult held = decode(*encode(wrong, unverified).bytes);
    ASSERT_TRUE(held.script);
    EXPECT_EQ(held.script->actions[0].tracks[0].atoms[2].displacement, 0);
    EXPECT_EQ(encode(wrong).error, "internal error: the lossless encoding decodes to a different script");
}

}  // namespace
}  // namespace hal::codec
