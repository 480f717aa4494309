// The decoder on hostile input (fixed seeds): random bytes, every truncation
// of valid encodings, and single- and multi-bit flips of them, with and
// without the checksum check (without it, corrupt input reaches every
// other check). The decoder must never crash (the sanitizer build makes
// out-of-bounds reads and undefined behaviour fatal) and must return either
// an error or a script that passes the checker, whose holds have no
// displacement, whose transitions are all allowed and whose stated
// durations agree with its tracks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "codec/decode.hpp"
#include "codec/encode.hpp"
#include "tests/unit/codec_support.hpp"
#include "tests/unit/random_script.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::codec {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Tally {
    int errors = 0, scripts = 0;
};

void try_decode(const Bytes& b, bool checksum, Tally& tally) {
    DecodeResult r = decode(b, {checksum});
    if (!r.script) {
        ASSERT_FALSE(r.error.message.empty());
        ASSERT_LE(r.error.offset, b.size());
        ++tally.errors;
        return;
    }
    ++tally.scripts;
    ASSERT_EQ(test::checker_report(*r.script), "") << "a decoded script fails the checker";
    // what the text would not show: a hold's displacement, the stated duration of an action with tracks
    const checked::Script& s = *r.script;
    ASSERT_TRUE(s.version == 1 || s.version == 2);
    for (const checked::Action& a : s.actions) {
        ASSERT_TRUE(s.version == 2 || !a.frames);
        std::optional<double> total;
        for (const checked::Track& t : a.tracks) {
            for (std::size_t i = 0; i < t.word.size(); ++i) {
                ASSERT_TRUE(s.version == 2 || !is_hold(t.word[i]));
                if (i > 0) {
                    ASSERT_EQ(classify(t.word[i - 1], t.word[i]), Transition::allowed);
                }
            }
            for (const checked::Atom& x : t.atoms)
                if (is_hold(x.kineteme)) {
                    ASSERT_EQ(x.displacement, 0.0);
                }
            if (t.form == checked::TrackForm::quantitative && !total) total = t.total_frames();
        }
        if (a.frames && total) {
            ASSERT_LE(std::fabs(*a.frames - *total), 1e-6);
        }
    }
}

std::vector<Bytes> valid_encodings() {
    std::vector<Bytes> out;
    for (const auto& path : test::example_scripts()) {
        std::optional<checked::Script> s = test::flat_actions(*test::checked_text(test::read_text(path)));
        if (!s) continue;
        out.push_back(*encode(*s).bytes);
        EncodeOptions lossy;
        lossy.steps = {1.0, 0.5, 2.0};
        out.push_back(*encode(*s, lossy).bytes);
    }
    test::RandomScript generator(31);
    for (int i = 0; i < 4; ++i) out.push_back(*encode(*test::checked_text(generator.next())).bytes);
    return out;
}

// Notation 2: random scripts with holds and stated durations, lossless and lossy.
std::vector<Bytes> hold_encodings() {
    std::vector<Bytes> out;
    test::RandomHoldScript generator(41);
    for (int i = 0; i < 6; ++i) {
        std::optional<checked::Script> s = test::checked_text(generator.next());
        out.push_back(*encode(*s).bytes);
        EncodeOptions lossy;
        lossy.steps = {1.0, 0.5, i % 2 ? std::optional<double>{} : std::optional<double>{0.5}};
        EncodeResult r = encode(*s, lossy);
        EXPECT_TRUE(r.bytes) << r.error;
        if (r.bytes) out.push_back(*r.bytes);
    }
    return out;
}

TEST(CodecFuzz, RandomBytes) {
    std::mt19937 rng(1);
    Tally tally;
    for (int i = 0; i < 3000; ++i) {
        Bytes b(rng() % 200);
        for (auto& x : b) x = static_cast<std::uint8_t>(rng());
        if (i % 2 && b.size() >= 6) b[0] = 'H', b[1] = 'A', b[2] = 'L', b[3] = 'B', b[4] = 1, b[5] = rng() % 8;
        try_decode(b, i % 4 < 2, tally);
    }
    EXPECT_EQ(tally.scripts, 0);
}

TEST(CodecFuzz, EveryTruncation) {
    Tally tally;
    for (const Bytes& good : valid_encodings())
        for (std::size_t n = 0; n < good.size(); ++n) {
            Bytes b(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
            try_decode(b, true, tally);
            try_decode(b, false, tally);
        }
    EXPECT_EQ(tally.scripts, 0);  // a truncated file never decodes
    EXPECT_GT(tally.errors, 2000);
}

TEST(CodecFuzz, BitFlips) {
    std::mt19937 rng(2);
    Tally with_crc, without_crc;
    for (const Bytes& good : valid_encodings()) {
        for (int i = 0; i < 600; ++i) {
            Bytes b = good;
            int flips = i < 300 ? 1 : 1 + static_cast<int>(rng() % 8);
            for (int f = 0; f < flips; ++f) b[rng() % b.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
            if (b == good) continue;
            try_decode(b, true, with_crc);
            try_decode(b, false, without_crc);
        }
    }
    // CRC-32 detects every error of up to 3 bits, and any other with probability 1 - 2^-32
    EXPECT_EQ(with_crc.scripts, 0);
    EXPECT_GT(without_crc.errors, 1000);
    std::printf("bit flips without the checksum: %d rejected, %d decoded to a valid script\n", without_crc.errors,
                without_crc.scripts);
}

TEST(CodecFuzz, RandomBytesWithTheNotationFlag) {
    std::mt19937 rng(3);
    Tally tally;
    for (int i = 0; i < 3000; ++i) {
        Bytes b(7 + rng() % 200);
        for (auto& x : b) x = static_cast<std::uint8_t>(rng());
        b[0] = 'H', b[1] = 'A', b[2] = 'L', b[3] = 'B', b[4] = 1, b[5] = static_cast<std::uint8_t>(0x10 | rng() % 8);
        if (i % 2) b[6] = 2;
        try_decode(b, i % 4 < 2, tally);
    }
    EXPECT_EQ(tally.scripts, 0);
}

TEST(CodecFuzz, HoldScriptsTruncatedAndFlipped) {
    std::mt19937 rng(4);
    Tally truncated, with_crc, without_crc;
    for (const Bytes& good : hold_encodings()) {
        for (std::size_t n = 0; n < good.size(); ++n) {
            Bytes b(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
            try_decode(b, true, truncated);
            try_decode(b, false, truncated);
        }
        for (int i = 0; i < 600; ++i) {
            Bytes b = good;
            int flips = i < 300 ? 1 : 1 + static_cast<int>(rng() % 8);
            for (int f = 0; f < flips; ++f) b[rng() % b.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
            if (b == good) continue;
            try_decode(b, true, with_crc);
            try_decode(b, false, without_crc);
        }
    }
    EXPECT_EQ(truncated.scripts, 0);
    EXPECT_EQ(with_crc.scripts, 0);
    EXPECT_GT(without_crc.errors, 1000);
    EXPECT_GT(without_crc.scripts, 0);  // flips that decode still give valid scripts (checked above)
    std::printf("notation 2, bit flips without the checksum: %d rejected, %d decoded to a valid script\n",
                without_crc.errors, without_crc.scripts);
}

}  // namespace
}  // namespace hal::codec
