// AST -> canonical text (what `hal fmt` prints). Canonical form: header
// lines as "keyword value"; in an action, tracks indented two spaces and laid
// out as a table: names padded to one column, then "   INITIAL |",
// " = VALUE" or " : WORD", with initial and constant values, durations and
// displacements right-aligned to the widest of the action, one space inside
// an atom and two between atoms, continuation lines with their '|' under the
// head line's; trailing comments two spaces after the code; runs of blank
// lines folded to one, none at the start or end of the file or of an action.
// Numbers, units and comments are kept exactly as written, and so are the
// line breaks inside a track.
//
// Contract: format(parse(format(x))) == format(x) for every x that parses.
#pragma once

#include <string>

#include "grammar/ast.hpp"

namespace hal {

std::string format(const ast::Script& script);

}  // namespace hal
