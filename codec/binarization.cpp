#include "codec/binarization.hpp"

#include <algorithm>
#include <bit>

namespace hal::codec {
namespace {

Probability& prefix_context(UIntModel& model, int i) {
    return model.prefix[static_cast<std::size_t>(std::min(i, UIntModel::prefix_contexts - 1))];
}

std::array<Probability, 1 << UIntModel::tree_bits>& tree_of(UIntModel& model, int k) {
    return model.tree[static_cast<std::size_t>(std::min(k, UIntModel::tree_classes - 1))];
}

}  // namespace

void encode_uint(RangeEncoder& coder, UIntModel& model, std::uint64_t x) {
    std::uint64_t y = x + 1;  // >= 1
    int k = std::bit_width(y) - 1;
    for (int i = 0; i < k; ++i) coder.encode_bit(prefix_context(model, i), 1);
    coder.encode_bit(prefix_context(model, k), 0);
    int modelled = std::min(k, UIntModel::tree_bits);
    auto& tree = tree_of(model, k);
    unsigned node = 1;
    for (int i = 1; i <= modelled; ++i) {
        int bit = static_cast<int>((y >> (k - i)) & 1);
        coder.encode_bit(tree[node], bit);
        node = (node << 1) | static_cast<unsigned>(bit);
    }
    int rest = k - modelled;
    if (rest > 0) coder.encode_direct(y, rest);
}

std::optional<std::uint64_t> decode_uint(RangeDecoder& coder, UIntModel& model) {
    int k = 0;
    while (coder.decode_bit(prefix_context(model, k)) == 1) {
        if (++k > 63) return std::nullopt;
        if (!coder.ok()) return std::nullopt;  // past the end: stop early
    }
    int modelled = std::min(k, UIntModel::tree_bits);
    auto& tree = tree_of(model, k);
    unsigned node = 1;
    std::uint64_t y = 1;
    for (int i = 1; i <= modelled; ++i) {
        int bit = coder.decode_bit(tree[node]);
        node = (node << 1) | static_cast<unsigned>(bit);
        y = (y << 1) | static_cast<std::uint64_t>(bit);
    }
    int rest = k - modelled;
    if (rest > 0) y = (y << rest) | coder.decode_direct(rest);
    if (y == 0) return std::nullopt;  // k = 63 with every bit set would wrap: x + 1 = 2^64
    return y - 1;
}

void encode_int(RangeEncoder& coder, UIntModel& model, std::int64_t v) {
    std::uint64_t z = v >= 0 ? static_cast<std::uint64_t>(v) << 1 : (static_cast<std::uint64_t>(-(v + 1)) << 1) | 1;
    encode_uint(coder, model, z);
}

std::optional<std::int64_t> decode_int(RangeDecoder& coder, UIntModel& model) {
    std::optional<std::uint64_t> z = decode_uint(coder, model);
    if (!z || *z >= (std::uint64_t{1} << 63)) return std::nullopt;
    std::int64_t half = static_cast<std::int64_t>(*z >> 1);
    return (*z & 1) ? -half - 1 : half;
}

void encode_symbol(RangeEncoder& coder, SymbolModel& model, int bits, unsigned symbol) {
    unsigned node = 1;
    for (int i = bits - 1; i >= 0; --i) {
        int bit = static_cast<int>((symbol >> i) & 1);
        coder.encode_bit(model[node], bit);
        node = (node << 1) | static_cast<unsigned>(bit);
    }
}

unsigned decode_symbol(RangeDecoder& coder, SymbolModel& model, int bits) {
    unsigned node = 1;
    for (int i = 0; i < bits; ++i) node = (node << 1) | static_cast<unsigned>(coder.decode_bit(model[node]));
    return node - (1u << bits);
}

}  // namespace hal::codec
