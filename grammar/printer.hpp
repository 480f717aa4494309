// AST -> canonical text (what `hal fmt` prints). Canonical form: header
// lines as "keyword value", tracks indented two spaces with their names
// padded to one column per action, one space inside an atom and two between
// atoms, continuation lines indented four spaces, trailing comments two spaces
// after the code, runs of blank lines folded to one, none at the start or end
// of the file or of an action. Numbers, units and comments are kept exactly
// as written. Line breaks inside a track are the writer's and are kept.
//
// Contract: format(parse(format(x))) == format(x) for every x that parses.
#pragma once

#include <string>

#include "grammar/ast.hpp"

namespace hal {

std::string format(const ast::Script& script);

}  // namespace hal
