#include "codec/range_coder.hpp"

namespace hal::codec {
namespace {

constexpr std::uint32_t top = 1u << 24;  // renormalize when the range falls below 2^24

}  // namespace

// The interval [low, low + range) narrows with every decision: a 0 keeps the
// lower part, of size range * p / 2048, a 1 the upper part.
void RangeEncoder::encode_bit(Probability& probability, int bit) {
    std::uint32_t bound = (range_ >> probability_bits) * probability.p;
    if (bit == 0) {
        range_ = bound;
        probability.p += (probability_one - probability.p) >> adaptation_shift;
    } else {
        low_ += bound;
        range_ -= bound;
        probability.p -= probability.p >> adaptation_shift;
    }
    while (range_ < top) {
        range_ <<= 8;
        shift_low();
    }
}

void RangeEncoder::encode_direct(std::uint64_t value, int count) {
    for (int i = count - 1; i >= 0; --i) {
        range_ >>= 1;
        if ((value >> i) & 1) low_ += range_;
        while (range_ < top) {
            range_ <<= 8;
            shift_low();
        }
    }
}

// Moves the top byte of `low` out. A byte is held back (cache) while the bytes
// after it are 0xFF, because a later carry out of `low` would still change it.
void RangeEncoder::shift_low() {
    if (static_cast<std::uint32_t>(low_) < 0xFF000000u || (low_ >> 32) != 0) {
        std::uint8_t carry = static_cast<std::uint8_t>(low_ >> 32);
        std::uint8_t byte = cache_;
        do {
            out_.push_back(static_cast<std::uint8_t>(byte + carry));
            byte = 0xFF;
        } while (--cache_size_ != 0);
        cache_ = static_cast<std::uint8_t>(low_ >> 24);
    }
    ++cache_size_;
    low_ = (low_ & 0x00FFFFFFu) << 8;
}

std::vector<std::uint8_t> RangeEncoder::finish() {
    for (int i = 0; i < 5; ++i) shift_low();
    return std::move(out_);
}

RangeDecoder::RangeDecoder(std::span<const std::uint8_t> bytes) : bytes_(bytes) {
    started_ = next_byte() == 0;
    for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next_byte();
}

std::uint8_t RangeDecoder::next_byte() {
    if (position_ >= bytes_.size()) {
        overrun_ = true;
        return 0;
    }
    return bytes_[position_++];
}

void RangeDecoder::normalize() {
    while (range_ < top) {
        range_ <<= 8;
        code_ = (code_ << 8) | next_byte();
    }
}

int RangeDecoder::decode_bit(Probability& probability) {
    std::uint32_t bound = (range_ >> probability_bits) * probability.p;
    int bit;
    if (code_ < bound) {
        range_ = bound;
        probability.p += (probability_one - probability.p) >> adaptation_shift;
        bit = 0;
    } else {
        code_ -= bound;
        range_ -= bound;
        probability.p -= probability.p >> adaptation_shift;
        bit = 1;
    }
    normalize();
    return bit;
}

std::uint64_t RangeDecoder::decode_direct(int count) {
    std::uint64_t value = 0;
    for (int i = 0; i < count; ++i) {
        range_ >>= 1;
        int bit = code_ >= range_;
        if (bit) code_ -= range_;
        value = (value << 1) | static_cast<std::uint64_t>(bit);
        normalize();
    }
    return value;
}

}  // namespace hal::codec
