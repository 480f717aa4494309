// The paper's first baseline: online piecewise-linear simplification. "Each
// segment grows incrementally until the average error is higher than some
// threshold" (the paper, "Experiments on Compression and Decompression").
//
// From a key at frame s, the segment's end e moves on one frame at a time;
// the average over frames s..e of |line from (s, x[s]) to (e, x[e]) − x| is
// computed for each e; at the first e where it exceeds `threshold`, e − 1
// becomes a key and the next segment starts there. The last frame is always
// a key. Online: each decision uses only the frames up to e.
#pragma once

#include <span>

#include "compression/keyed_curve.hpp"

namespace hal::compression {

// Contract: at least one value, threshold ≥ 0 and finite. The keys hold the
// curve's own values at their frames.
KeyedCurve simplify_online(std::span<const double> values, double threshold);

// The bytes of a clip's DOFs stored this way: a 16-byte header (magic,
// version, frames, DOFs, rate), then per DOF its key count (4 bytes) and per
// key its distance in frames from the previous key (2 bytes; clips of up to
// 65,535 frames) and its value (float32, 4 bytes): 16 + Σ (4 + 6·keys).
std::size_t piecewise_linear_bytes(std::span<const KeyedCurve> dofs);

}  // namespace hal::compression
