// .halb bytes -> checked script, validating everything: magic, version,
// flags, the notation byte, every count against the bytes left and the limits of format.hpp,
// every string (identifiers where the notation wants them, no line breaks,
// known channels, no duplicates), the payload's structure, every value's
// range and sign, the tracks' common duration, stated durations against the
// tracks, and the CRC-32. Whatever it returns passes the checker once written
// as text (write_script); holds have a displacement of 0 and every
// transition is allowed (the format cannot say otherwise).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "grammar/checked.hpp"

namespace hal::codec {

struct DecodeError {
    std::size_t offset = 0;  // byte of the file where the problem is (inside the payload: the coder's position)
    std::string message;     // short, lower case
};

struct DecodeOptions {
    bool verify_checksum = true;  // false: skip the CRC (the fuzz test uses it to reach every other check)
};

struct DecodeResult {
    std::optional<checked::Script> script;
    DecodeError error;  // when script is empty
};

DecodeResult decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {});

}  // namespace hal::codec
