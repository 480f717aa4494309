// A script file through the whole front end: parse, check, and check its
// tracks against the skeleton it declares. Shared by `hal check` and
// `hal compile`.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"
#include "grammar/checked.hpp"

namespace hal::cli {

struct FrontEnd {
    std::unique_ptr<SourceFile> file;       // the AST's tokens point into it
    ast::Script ast;
    std::optional<checked::Script> script;  // when the checker accepted it
    Diagnostics diagnostics;                // of every step
};

// Runs the front end on `file`; with `with_skeleton`, reads the declared
// skeleton (relative to the script's folder) and checks the tracks against it.
FrontEnd run_front_end(SourceFile file, bool with_skeleton);

// The skeleton a script declares, as a path to open (relative to the
// script's folder), when it declares one.
std::optional<std::filesystem::path> declared_skeleton(const ast::Script& script, const SourceFile& file);

}  // namespace hal::cli
