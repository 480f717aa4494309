// JSON-RPC framing over a byte stream, as LSP frames it: header lines
// ("Content-Length: N", optionally "Content-Type: ..."), each ended by CRLF,
// a blank line, then exactly N bytes of JSON.
#pragma once

#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace hal::lsp {

enum class ReadStatus {
    message,     // `body` holds one message's bytes
    end,         // the stream ended (before a header started, or in the middle of one)
    bad_header,  // a header block without a usable Content-Length: skipped
};

// Reads one framed message from `in` into `body`. A bare LF ends a header
// line too. A body longer than 256 MiB is a bad header (and is skipped).
ReadStatus read_message(std::istream& in, std::string& body);

// Writes `body` framed, and flushes.
void write_message(std::ostream& out, std::string_view body);

}  // namespace hal::lsp
