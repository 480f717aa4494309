// Fuzz target `halb`: any bytes as a .halb file (codec/decode.hpp), decoded
// without the CRC check (so that every other check is reachable) and with
// it. Contract:
//   - decode returns normally; a script, or an error at a byte inside the
//     file (or just past its end) with a message;
//   - with the CRC checked, it never accepts what it rejects without;
//   - a decoded script written as text (write_script) passes parse and
//     check, as decode.hpp promises;
//   - encoding it again (lossless) and decoding gives the same script.
#include <optional>
#include <span>

#include "codec/decode.hpp"
#include "codec/encode.hpp"
#include "fuzz/fuzz_support.hpp"
#include "grammar/checker.hpp"
#include "grammar/script_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    std::span<const std::uint8_t> bytes(data, size);
    codec::DecodeResult unchecked = codec::decode(bytes, {.verify_checksum = false});
    codec::DecodeResult checked_crc = codec::decode(bytes);
    for (const codec::DecodeResult* r : {&unchecked, &checked_crc})
        if (!r->script) {
            fuzz::require(!r->error.message.empty(), "a decode error has a message");
            fuzz::require(r->error.offset <= size, "a decode error is at a byte of the file",
                          std::to_string(r->error.offset) + " of " + std::to_string(size));
        }
    fuzz::require(!checked_crc.script || unchecked.script, "the CRC check never accepts more");
    if (!unchecked.script) return 0;
    std::string text = write_script(*unchecked.script);
    Diagnostics diagnostics;
    SourceFile file("decoded.hal", text);
    std::optional<checked::Script> again = parse_and_check(file, diagnostics);
    std::ostringstream report;
    for (const Diagnostic& d : diagnostics.items()) render_text(report, file, d);
    fuzz::require(again.has_value(), "a decoded script written as text checks", report.str() + text);
    codec::EncodeResult encoded = codec::encode(*unchecked.script);
    fuzz::require(encoded.bytes.has_value(), "a decoded script encodes", encoded.error);
    codec::DecodeResult redecoded = codec::decode(*encoded.bytes);
    fuzz::require(redecoded.script && codec::same_script(*redecoded.script, *unchecked.script),
                  "encode then decode gives the decoded script back", redecoded.error.message);
    return 0;
}
