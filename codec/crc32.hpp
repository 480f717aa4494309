// CRC-32 as in zlib, PNG and Ethernet (reflected polynomial 0xEDB88320,
// initial value and final xor 0xFFFFFFFF): crc32("123456789") = 0xCBF43926.
// Written here (a table of 256 words) rather than linking zlib for one
// function: the codec needs nothing else from it.
#pragma once

#include <cstdint>
#include <span>

namespace hal::codec {

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace hal::codec
