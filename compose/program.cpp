#include "compose/program.hpp"

#include <fmt/format.h>

#include <system_error>

#include "diagnostics/closest_name.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/skeleton_check.hpp"

namespace hal::compose {
namespace {

namespace fs = std::filesystem;

// A path's identity: canonical when it exists, else lexically normal.
std::string identity(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    return (ec ? path.lexically_normal() : canonical).string();
}

class Loader {
public:
    Loader(const ReadText& read, Diagnostics& diagnostics) : read_(read), diagnostics_(diagnostics) {}

    Program run(SourceFile main) {
        add(std::move(main));
        if (program_.modules[0]->script) {
            std::vector<std::size_t> stack{0};
            load_imports(0, stack);
        }
        for (std::size_t m = 0; m < program_.modules.size(); ++m) fill_scope(m);
        return std::move(program_);
    }

private:
    // Parses and checks a file into a new module; its diagnostics go out with
    // their file (none for the main module).
    std::size_t add(SourceFile source) {
        auto module = std::make_unique<Module>();
        module->file = std::make_unique<SourceFile>(std::move(source));
        Diagnostics own;
        module->ast = parse(*module->file, own);
        module->script = check(module->ast, *module->file, own);
        std::size_t index = program_.modules.size();
        for (Diagnostic d : own.items()) {
            if (index > 0) d.file = module->file.get();
            diagnostics_.add(std::move(d));
        }
        paths_.push_back(identity(module->file->path()));
        program_.modules.push_back(std::move(module));
        return index;
    }

    Diagnostic& error(std::size_t module, const char* code, Span span, std::string message) {
        Diagnostic& d = diagnostics_.error(code, span, std::move(message));
        d.file = program_.file_of(module);
        return d;
    }

    void load_imports(std::size_t m, std::vector<std::size_t>& stack) {
        const checked::Script& script = *program_.modules[m]->script;
        fs::path folder = fs::path(program_.modules[m]->file->path()).parent_path();
        bool failed = false;
        for (const checked::Import& import : script.imports) {
            fs::path path = fs::path(import.path).is_absolute() || program_.modules[m]->file->path() == "<stdin>"
                                ? fs::path(import.path)
                                : folder / import.path;
            std::string id = identity(path);
            auto known = std::find(paths_.begin(), paths_.end(), id);
            if (known != paths_.end()) {
                std::size_t target = static_cast<std::size_t>(known - paths_.begin());
                auto on_stack = std::find(stack.begin(), stack.end(), target);
                if (on_stack != stack.end()) {
                    std::string chain;
                    for (auto it = on_stack; it != stack.end(); ++it)
                        chain += fs::path(program_.modules[*it]->file->path()).filename().string() + " \u2192 ";
                    chain += fs::path(program_.modules[target]->file->path()).filename().string();
                    error(m, "E088", import.span, fmt::format("import cycle: {}", chain))
                        .notes.push_back({"a script cannot import itself, directly or through others", std::nullopt});
                    failed = true;
                    continue;
                }
                program_.modules[m]->imports.push_back(target);
                continue;
            }
            std::string why;
            std::optional<std::string> text = read_(path.string(), why);
            if (!text) {
                error(m, "E087", import.span, fmt::format("cannot import '{}': {}", import.path, reason(why)));
                failed = true;
                continue;
            }
            std::size_t target = add(SourceFile(path.string(), std::move(*text)));
            program_.modules[m]->imports.push_back(target);
            if (!program_.modules[target]->script) {
                failed = true;
                continue;
            }
            if (!same_skeleton(m, target)) {
                std::optional<fs::path> theirs = declared_skeleton(*program_.modules[target]);
                std::optional<fs::path> ours = declared_skeleton(*program_.modules[m]);
                error(m, "E087", import.span,
                      fmt::format("cannot import '{}': it declares skeleton '{}', {}", import.path,
                                  program_.modules[target]->script->skeleton,
                                  ours ? "not this script's" : "and this script none"))
                    .notes.push_back({fmt::format("both scripts must move one skeleton: it names '{}'{}",
                                                  theirs->lexically_normal().generic_string(),
                                                  ours ? ", this script '" + ours->lexically_normal().generic_string() + "'"
                                                       : std::string()),
                                      std::nullopt});
                failed = true;
                continue;
            }
            stack.push_back(target);
            load_imports(target, stack);
            stack.pop_back();
        }
        if (failed) failed_.push_back(m);
    }

    // "cannot read 'x': No such file" -> "No such file" (the import names the file)
    static std::string reason(const std::string& why) {
        std::size_t colon = why.find("': ");
        return colon == std::string::npos ? why : why.substr(colon + 3);
    }

    bool same_skeleton(std::size_t importer, std::size_t imported) const {
        std::optional<fs::path> theirs = declared_skeleton(*program_.modules[imported]);
        if (!theirs) return true;
        std::optional<fs::path> ours = declared_skeleton(*program_.modules[importer]);
        return ours && identity(*ours) == identity(*theirs);
    }

    bool complete(std::size_t m, std::vector<std::size_t>& seen) const {
        if (!program_.modules[m]->script) return false;
        if (std::find(failed_.begin(), failed_.end(), m) != failed_.end()) return false;
        if (std::find(seen.begin(), seen.end(), m) != seen.end()) return true;
        seen.push_back(m);
        for (std::size_t i : program_.modules[m]->imports)
            if (!complete(i, seen)) return false;
        return true;
    }

    void fill_scope(std::size_t m) {
        Module& module = *program_.modules[m];
        std::vector<std::size_t> seen;
        module.complete = complete(m, seen);
        if (!module.script) return;
        const auto& actions = module.script->actions;
        for (std::size_t a = 0; a < actions.size(); ++a) module.scope.emplace(actions[a].name, ActionRef{m, a});
        for (std::size_t i = 0; i < module.imports.size(); ++i) {
            std::size_t target = module.imports[i];
            if (!program_.modules[target]->script) continue;
            const auto& theirs = program_.modules[target]->script->actions;
            for (std::size_t a = 0; a < theirs.size(); ++a) {
                auto [it, fresh] = module.scope.emplace(theirs[a].name, ActionRef{target, a});
                if (fresh || it->second == ActionRef{target, a}) continue;
                const checked::Action& other = program_.action(it->second);
                Diagnostic& d = error(m, "E089", module.script->imports[i].span,
                                      fmt::format("'{}' imports action '{}', which is already defined",
                                                  module.script->imports[i].path, theirs[a].name));
                d.notes.push_back({"defined here", other.span, program_.modules[it->second.module]->file.get()});
                d.notes.push_back({"and imported from here", theirs[a].span, program_.modules[target]->file.get()});
                module.complete = false;
            }
        }
    }

    const ReadText& read_;
    Diagnostics& diagnostics_;
    Program program_;
    std::vector<std::string> paths_;   // per module: its path's identity
    std::vector<std::size_t> failed_;  // modules with an import that failed
};

}  // namespace

Program load_program(SourceFile main, const ReadText& read, Diagnostics& diagnostics) {
    return Loader(read, diagnostics).run(std::move(main));
}

std::optional<std::filesystem::path> declared_skeleton(const Module& module) {
    const ast::SkeletonLine* line = skeleton_line(module.ast);
    if (!line) return std::nullopt;
    std::filesystem::path path = ast::unquote(line->path);
    if (path.is_relative() && module.file->path() != "<stdin>")
        path = std::filesystem::path(module.file->path()).parent_path() / path;
    return path;
}

void resolve_names(const Program& program, Diagnostics& diagnostics) {
    for (std::size_t m = 0; m < program.modules.size(); ++m) {
        const Module& module = *program.modules[m];
        if (!module.complete) continue;
        std::vector<std::string> names;
        for (const auto& [name, ref] : module.scope) names.push_back(name);
        for (const checked::Action& action : module.script->actions)
            for (const checked::Layer& layer : action.layers)
                for (const checked::Played& part : layer.parts) {
                    if (part.kind != checked::Played::Kind::action || module.scope.count(part.name)) continue;
                    Diagnostic& d = diagnostics.error("E085", part.span, fmt::format("unknown action '{}'", part.name));
                    d.file = program.file_of(m);
                    if (auto guess = closest_name(part.name, names))
                        d.notes.push_back({fmt::format("did you mean '{}'?", *guess), std::nullopt});
                    else if (module.imports.empty())
                        d.notes.push_back({"an action is defined in this file, or in one it imports ('import \"FILE\"')",
                                           std::nullopt});
                }
    }
}

}  // namespace hal::compose
