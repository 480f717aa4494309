// textDocument/hover on a kineteme: its meaning (the signs of velocity and
// acceleration) and, for an atom of a quantitative track, the atom's start
// and end time (frames and seconds, at the header's rate) and value (the
// track's initial value plus the displacements before it). Read from the
// syntax tree, so it works in a file with semantic errors; a time or value
// is left out when a number before it does not read (or has an unknown unit).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"

namespace hal::lsp {

struct HoverText {
    std::string markdown;
    Span span;  // the kineteme's
};

// The hover at byte `offset` of `file` (parsed as `script`), if it is on a kineteme.
std::optional<HoverText> hover_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset);

}  // namespace hal::lsp
