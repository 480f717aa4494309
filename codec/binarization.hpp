// Integers as binary decisions for the range coder (range_coder.hpp).
//
// An unsigned integer x is coded as Exp-Golomb of order 0 with adaptive
// contexts: k = floor(log2(x + 1)) as k ones and a zero (the prefix; decision
// i has its own probability, i capped at 23), then the k bits of
// x + 1 - 2^k below its leading one (the suffix): the first up to 4 of them
// through a binary tree of probabilities chosen by k (capped at 15) and the
// bits seen so far, the rest as direct bits. Small values cost few bits and
// the contexts learn which magnitudes are common; low bits of large values,
// which are noise, cost one bit each. x may be up to 2^64 - 2.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "codec/range_coder.hpp"

namespace hal::codec {

struct UIntModel {
    static constexpr int prefix_contexts = 24;
    static constexpr int tree_classes = 16;
    static constexpr int tree_bits = 4;
    std::array<Probability, prefix_contexts> prefix{};
    std::array<std::array<Probability, 1 << tree_bits>, tree_classes> tree{};
};

void encode_uint(RangeEncoder& coder, UIntModel& model, std::uint64_t x);
// nullopt when the prefix is longer than 63 ones (no such value exists).
std::optional<std::uint64_t> decode_uint(RangeDecoder& coder, UIntModel& model);

// Signed integers through the zigzag map 0, -1, 1, -2, ... -> 0, 1, 2, 3, ...
// |v| must be below 2^62.
void encode_int(RangeEncoder& coder, UIntModel& model, std::int64_t v);
std::optional<std::int64_t> decode_int(RangeDecoder& coder, UIntModel& model);

// A symbol of `bits` bits (bits <= 8) through a binary tree of 2^bits - 1
// probabilities (the tree holds 256 for any width up to 8).
using SymbolModel = std::array<Probability, 256>;
void encode_symbol(RangeEncoder& coder, SymbolModel& model, int bits, unsigned symbol);
unsigned decode_symbol(RangeDecoder& coder, SymbolModel& model, int bits);

}  // namespace hal::codec
