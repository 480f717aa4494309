// Checked script -> .halb bytes (format.hpp, docs/codec.md).
//
// Lossless by default: every track is stored at the smallest decimal
// precision (10^-p, p <= 9) at which all its values (resp. durations) are
// exact -- the integer n with n / 10^p giving back the identical double --
// or as raw IEEE doubles when there is none; the decoded script equals the
// input value for value, so it writes the same text.
//
// Lossy with a step: that quantity is quantized on the step's grid. Values
// are quantized on the borders (initial value plus the displacements so far;
// closed loop, so errors do not drift): each border goes to the nearest grid
// value, except that an atom whose rounded displacement would be zero or of
// the wrong sign is given one step in its kineteme's direction. A border
// that needed no such push is within step/2 of the original; one reached by
// f pushed atoms in a row is within step/2 + f * step, and the next border
// that needs no push is back within step/2. When every displacement is at
// least one step, no atom is pushed. Durations likewise on the border times,
// each atom at least one step, and the track's end on the action's total
// rounded to the time grid (the first quantitative track's total), so every
// track of an action keeps the same total. Holds stay holds (displacement 0,
// their border the one before them) and their durations are quantized like
// the others; a stated duration becomes the quantized tracks' total, or, for
// a pose, the nearest step (at least one).
//
// Notation 2 (script.version 2): holds and stated durations are stored, and
// the version; a notation-1 script is written exactly as before notation 2.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "codec/layout.hpp"
#include "grammar/checked.hpp"

namespace hal::codec {

struct EncodeOptions {
    Steps steps;          // lossy steps (each in [1e-6, 1e6]); none: lossless
    bool verify = true;   // decode the result, and in lossless mode compare it with the input
};

struct EncodeResult {
    std::optional<std::vector<std::uint8_t>> bytes;
    std::string error;  // when bytes is empty: a short lower-case message
};

// Contract: `script` is valid (what check() returns, or built to its rules).
// An action that plays others (layers), a notation-1 script with holds or a
// stated duration, and a version other than 1 or 2 are refused with an error.
EncodeResult encode(const checked::Script& script, const EncodeOptions& options = {});

// True when the two scripts hold the same values (doubles compared with ==).
bool same_script(const checked::Script& a, const checked::Script& b);

}  // namespace hal::codec
