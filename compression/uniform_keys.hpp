// The paper's second baseline, uniform sampling with quantization, and the
// one a user would pick today, the same keys with cubic interpolation.
//
// Keys at frames 0, spacing, 2·spacing, … and the last frame; each DOF's key
// values quantized to `bits` bits over the DOF's own range [lo, hi] (of its
// key values): q = round((x − lo) / step), step = (hi − lo) / (2^bits − 1),
// decoded as lo + q·step, so each key is off by at most step / 2. 0 bits:
// no quantization (the values kept as float32, as a file would store them).
#pragma once

#include <span>

#include "compression/keyed_curve.hpp"

namespace hal::compression {

struct UniformKeys {
    std::size_t spacing = 4;  // frames between keys, ≥ 1
    int bits = 12;            // 1 to 24, or 0: float32 values
};

// The keys as the decoder sees them (quantized, or rounded to float32).
// Contract: at least one value, all finite; options in range.
KeyedCurve uniform_keys(std::span<const double> values, const UniformKeys& options);

// The number of keys of a curve of `frames` frames: ceil((frames − 1) /
// spacing) + 1.
std::size_t uniform_key_count(std::size_t frames, std::size_t spacing);

// The bytes of `dofs` curves of `frames` frames stored this way: a 16-byte
// header (magic, version, frames, DOFs, rate) and 3 bytes of options
// (spacing, bits); per DOF lo and hi (float32 each, 8 bytes) unless bits is
// 0; then every key value of every DOF in `bits` bits, packed (or 4 bytes
// each when bits is 0), rounded up to whole bytes.
std::size_t uniform_keys_bytes(std::size_t dofs, std::size_t frames, const UniformKeys& options);

}  // namespace hal::compression
