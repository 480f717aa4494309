// A script and the scripts it imports: each parsed and checked on its own,
// then every action name resolved, like a compiler's modules.
//
// `import "PATH"` (notation 2) reads PATH relative to the importing file's
// folder; each file is read once however often it is imported. A module
// sees its own actions and those its direct imports define (not theirs in
// turn). Problems, reported at the import line or the reference:
//   E087  an import that cannot be read, or that declares another skeleton;
//   E088  an import cycle (a.hal imports b.hal imports a.hal);
//   E089  one name for two actions (a local one and an imported one, or two
//         imports'), with a note at the other definition;
//   E085  a played action that no visible module defines ("did you mean").
// A module whose imports failed (or that has errors) resolves no further
// names, so one missing file does not cause an error per reference.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"
#include "grammar/checked.hpp"

namespace hal::compose {

struct ActionRef {
    std::size_t module = 0;
    std::size_t action = 0;
    bool operator<(const ActionRef& o) const { return module != o.module ? module < o.module : action < o.action; }
    bool operator==(const ActionRef& o) const { return module == o.module && action == o.action; }
};

struct Module {
    std::unique_ptr<SourceFile> file;       // the AST's tokens and the spans point into it
    ast::Script ast;
    std::optional<checked::Script> script;  // when it checked
    std::vector<std::size_t> imports;       // modules, in the order of the import lines
    std::map<std::string, ActionRef, std::less<>> scope;  // every name this module may play
    bool complete = false;                  // it and all its imports checked: its names resolve
};

struct Program {
    std::vector<std::unique_ptr<Module>> modules;  // [0]: the main script

    const Module& main() const { return *modules.front(); }
    const checked::Action& action(ActionRef ref) const { return modules[ref.module]->script->actions[ref.action]; }
    // The diagnostics' file for a module's spans: nullptr for the main one
    // (the file they are rendered against), else its SourceFile.
    const SourceFile* file_of(std::size_t module) const { return module == 0 ? nullptr : modules[module]->file.get(); }
};

// Reads a file's text; nullopt with `error` ("cannot read 'x': ...") on failure.
using ReadText = std::function<std::optional<std::string>(const std::string& path, std::string& error)>;

// Parses and checks `main` and, when it checks, everything it imports
// (through `read`), then fills every module's scope. Every problem goes to
// `diagnostics` (those of imported files with their file set).
Program load_program(SourceFile main, const ReadText& read, Diagnostics& diagnostics);

// The skeleton a module declares, as a path to open (relative to its file's
// folder), when it declares one.
std::optional<std::filesystem::path> declared_skeleton(const Module& module);

// Whether every played name of every action of the complete modules
// resolves (E085 for those that do not).
void resolve_names(const Program& program, Diagnostics& diagnostics);

}  // namespace hal::compose
