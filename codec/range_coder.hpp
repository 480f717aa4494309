// An adaptive binary range coder in the style of LZMA's (Igor Pavlov's
// design, written here from its description): 32-bit range, 11-bit
// probabilities, adaptation shift 5, carry propagation through a cached byte.
//
// Every binary decision is coded with a Probability, the estimate (out of
// 2048) that the bit is 0; coding the bit moves the estimate 1/32 of the way
// towards what was seen, so contexts learn their statistics as they go and
// the encoder and decoder stay in step by updating alike. A probability stays
// within [31, 2017] / 2048, so one decision costs at least
// -log2(2017/2048) = 0.022 bits: a payload of L bytes holds at most
// 364 L decisions (decode.cpp's count limits rest on this).
// Direct bits (probability 1/2, no adaptation) code raw payloads such as the
// low bits of large integers and IEEE doubles.
//
// The encoder's output is exactly what the decoder reads: finish() writes
// 5 bytes, the first byte of a stream is always 0, and a decoder that has
// decoded every decision has consumed every byte (consumed() == size).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hal::codec {

constexpr int probability_bits = 11;
constexpr std::uint16_t probability_one = 1u << probability_bits;  // 2048
constexpr int adaptation_shift = 5;

// The estimate that the next bit is 0, out of 2048; starts at 1/2.
struct Probability {
    std::uint16_t p = probability_one / 2;
};

class RangeEncoder {
public:
    void encode_bit(Probability& probability, int bit);
    // The low `count` bits of `value` (count <= 64), most significant first.
    void encode_direct(std::uint64_t value, int count);
    // Flushes the coder; returns the coded bytes. Call once, at the end.
    std::vector<std::uint8_t> finish();

private:
    void shift_low();
    std::uint64_t low_ = 0;
    std::uint32_t range_ = 0xFFFFFFFFu;
    std::uint8_t cache_ = 0;
    std::uint64_t cache_size_ = 1;
    std::vector<std::uint8_t> out_;
};

class RangeDecoder {
public:
    // Reads the first 5 bytes. Check ok() afterwards: a stream shorter than
    // 5 bytes, or whose first byte is not 0, is corrupt.
    explicit RangeDecoder(std::span<const std::uint8_t> bytes);

    int decode_bit(Probability& probability);
    std::uint64_t decode_direct(int count);

    // False once the decoder needed a byte past the end of the stream (it
    // then reads zeros) or the stream did not start with a 0 byte.
    bool ok() const { return !overrun_ && started_; }
    bool overrun() const { return overrun_; }
    std::size_t consumed() const { return position_; }  // bytes read so far

private:
    std::uint8_t next_byte();
    void normalize();
    std::span<const std::uint8_t> bytes_;
    std::size_t position_ = 0;
    std::uint32_t range_ = 0xFFFFFFFFu;
    std::uint32_t code_ = 0;
    bool overrun_ = false;
    bool started_ = true;
};

}  // namespace hal::codec
