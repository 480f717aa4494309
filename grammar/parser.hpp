// Text -> AST. Parses a whole .hal file line by line, reporting every syntax
// and structure problem (E001, E014-E017, E020) and recovering at the next
// line, so one run shows all of them.
#pragma once

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"

namespace hal {

// The returned Script holds every line that parsed; lines with errors are
// left out. It views `file`'s text: keep `file` alive while it is used.
ast::Script parse(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace hal
