// Names in a script, from the syntax trees of the front end's program (the
// script and, once it checks, the scripts it imports):
//   - document symbols: each action (its name; from "action" to "end") with
//     its tracks (joint.channel) as children;
//   - an action name's definitions ("action NAME" in the script, then in
//     its imports in import order) and references (the "play NAME" and
//     "then NAME" lines of the script, and its definition in it);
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

}  // namespace hal::lsp
