// Names in a script, from the syntax trees of the front end's program (the
// script and, once it checks, the scripts it imports):
//   - document symbols: each action (its name; from "action" to "end") with
//     its tracks (joint.channel) as children;
//   - an action name's definitions ("action NAME" in the script, then in
//     its imports in import order) and references: the "play NAME" and
//     "then NAME" lines that play that definition, in every script of the
//     programs searched (the open documents' and the files they import,
//     transitively), and the definition itself;
//   - the file an import line names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compose/program.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"

namespace hal::lsp {

struct Place {
    const SourceFile* file;
    Span span;
};

// LSP DocumentSymbol objects of the actions of `script`.
nlohmann::json document_symbols(const SourceFile& file, const ast::Script& script);

// The action name at byte `offset`: on an "action NAME" line or a played
// part's name; nullopt elsewhere (and on transition / hold).
std::optional<std::string> action_name_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset);

// On an "import PATH" line's path: the file it names (joined to `file`'s folder).
std::optional<std::string> import_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset);

std::vector<Place> definitions(const compose::Program& program, const std::string& name);
// Where the main script plays `name`, and (with `declaration`) where it defines it.
std::vector<Place> references(const compose::Program& program, const std::string& name, bool declaration);

// The module that module `m` of `program` plays `name` from: m itself when it
// defines it, else its first import (in import order) that does — the
// resolution of definitions() and of the composition (compose/program.hpp:
// a module sees its own actions and its direct imports'). nullopt when none.
std::optional<std::size_t> defining_module(const compose::Program& program, std::size_t m, const std::string& name);

// The references of the action `name` defined at `definition`, across files:
// in every module of `programs` (each file searched once, by its path, in
// the order met), the plays of `name` that resolve (defining_module) to the
// file of `definition`; with `declaration`, that file's "action NAME" too.
// A module that did not check has no imports loaded: only its own actions
// resolve there.
std::vector<Place> references(const std::vector<const compose::Program*>& programs, const Place& definition,
                              const std::string& name, bool declaration);

}  // namespace hal::lsp
