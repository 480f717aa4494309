// AST -> checked script. Reports every semantic problem of a parsed file
// (codes in docs/diagnostics.md) at the position tagged on its AST node.
#pragma once

#include <optional>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"
#include "grammar/checked.hpp"

namespace hal {

// Returns the checked script when `diagnostics` holds no error afterwards
// (parse errors reported earlier count too), nullopt otherwise.
std::optional<checked::Script> check(const ast::Script& script, const SourceFile& file,
                                     Diagnostics& diagnostics);

// parse() then check(): the whole front end.
std::optional<checked::Script> parse_and_check(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace hal
