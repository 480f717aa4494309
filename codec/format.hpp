// The .halb byte format, version 1 (docs/codec.md has the full table).
// Little-endian; "varint" is unsigned LEB128 in its shortest form; a string
// is a varint length and that many bytes.
//
//   magic "HALB" | version u8 = 1 | flags u8 | notation u8 = 2 (flag 16) | rate f64
//   | rotation step f64 (flag 1) | translation step f64 (flag 2) | time step f64 (flag 4)
//   | actions varint | tracks varint | kinetemes varint | names bytes varint | payload bytes varint
//   | names: skeleton string | meta count varint, (key string, value string) each
//   | per action: name string, track count varint
//   | joint names: count varint, strings | channel names: count varint, strings
//   | payload (payload.hpp) | CRC-32 u32 of every byte before it (crc32.hpp)
//
// A step present means that quantity is lossy on that grid (grid.hpp); absent,
// it is lossless (each track carries its own decimal precision, or raw doubles).
//
// The notation flag (16) marks a script of notation version 2 (`hal 2`): the
// notation byte follows the flags, and the payload codes what notation 2 adds
// to flat scripts (holds, H, and the actions' stated durations). Without it
// the script is notation 1 and every byte is as it was before notation 2, so
// the files written before it decode as they did. Flag 8 stays unused.
#pragma once

#include <array>
#include <cstdint>

namespace hal::codec {

inline constexpr std::array<std::uint8_t, 4> magic = {'H', 'A', 'L', 'B'};
inline constexpr std::uint8_t format_version = 1;

enum Flag : std::uint8_t {
    flag_rotation_step = 1,
    flag_translation_step = 2,
    flag_time_step = 4,
    flag_notation = 16,  // a notation byte follows the flags; absent: notation 1
};
inline constexpr std::uint8_t known_flags = flag_rotation_step | flag_translation_step | flag_time_step | flag_notation;

// The notation versions a file can hold: 1 (no notation byte) and 2.
inline constexpr int max_notation = 2;

// Limits the decoder enforces before it allocates anything. One binary
// decision of the range coder costs at least 0.022 bits (range_coder.hpp), so
// a payload of L bytes holds at most 364 L decisions; a track needs at least
// one, and two kinetemes at least one (an atom two), hence the per-byte
// bounds. The absolute bounds keep memory sane (2^22 kinetemes is 100 MB of
// atoms; the largest corpus script has fewer than 40,000).
inline constexpr std::uint64_t tracks_per_payload_byte = 400;
inline constexpr std::uint64_t kinetemes_per_payload_byte = 800;
inline constexpr std::uint64_t max_actions = 1u << 16;
inline constexpr std::uint64_t max_tracks = 1u << 20;
inline constexpr std::uint64_t max_kinetemes = 1u << 22;
inline constexpr std::uint64_t max_names = 1u << 20;
inline constexpr std::uint64_t max_string_bytes = 1u << 24;
inline constexpr std::uint64_t max_file_bytes = std::uint64_t{1} << 32;
inline constexpr std::uint64_t min_payload_bytes = 5;  // the range coder's flush

// Lossy steps the encoder accepts: values in degrees or length units,
// durations in frames.
inline constexpr double min_step = 1e-6;
inline constexpr double max_step = 1e6;

}  // namespace hal::codec
