// The coded payload: every track of every action, through the range coder
// with adaptive contexts (docs/codec.md, "payload"). Names and counts of
// actions come from the plain part of the file; the payload holds, per
// track, its name references, form, precisions, values, kinetemes and
// durations.
//
// Kinetemes: a track's first kineteme is 2 bits; after B the next can only be
// G and after R only Y (no bit at all), after G it is B or R and after Y it is
// R or B: one adaptive bit. Notation 2 (script.notation 2): one bit says
// whether the script has holds; if so, one bit before the first kineteme and
// one after each G or Y say "a hold", and after a hold one bit says B or R. A
// hold has no displacement coded. After each action's tracks, its stated
// duration: none, the first quantitative track's total, or coded. Durations and displacement magnitudes are
// adaptive Exp-Golomb (binarization.hpp) in contexts chosen by the kineteme,
// the channel kind and the magnitude of the track's previous atom; the sign
// of a displacement is the kineteme's. A track whose durations add up to the
// same whole number of steps as an earlier track of its action (same grid)
// says so in one bit, and its atom count is then implied.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "codec/layout.hpp"

namespace hal::codec {

// Contract: `script` is consistent (indices within the tables, tables in
// order of first use, counts and signs as layout.hpp says).
std::vector<std::uint8_t> encode_payload(const CodedScript& script);

struct PayloadError {
    std::size_t offset;  // within the payload: the coder's read position
    std::string message;
};

// Decodes the tracks of `script.actions` (their names and track counts
// already set: tracks.size() is the count). `kinetemes` is the header's
// count of kinetemes (atoms and word letters), which the payload must match.
// Checks the structure: table indices, precisions, counts, durations within
// an implied total, integer sizes, that every byte is used; not the values'
// ranges (decode.cpp does that).
std::optional<PayloadError> decode_payload(std::span<const std::uint8_t> bytes, std::uint64_t kinetemes,
                                           CodedScript& script);

}  // namespace hal::codec
