#include "lsp/symbols.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "lsp/publish.hpp"
#include "lsp/uri.hpp"

namespace hal::lsp {
namespace {

constexpr int symbol_function = 12, symbol_field = 8;

bool on(const SourceFile& file, ast::Text text, std::uint32_t offset) {
    if (text.empty()) return false;
    Span s = file.span_of(text);
    return offset >= s.begin && offset <= s.end;
}

// A play line's part is an action (not "transition D" or "hold D").
bool plays_action(const ast::PlayLine& play) { return !play.name.empty() && play.duration.number.empty(); }

}  // namespace

nlohmann::json document_symbols(const SourceFile& file, const ast::Script& script) {
    nlohmann::json out = nlohmann::json::array();
    for (const ast::Item& item : script.items) {
        const auto* action = std::get_if<ast::Action>(&item);
        if (!action || action->open.name.empty()) continue;
        nlohmann::json children = nlohmann::json::array();
        std::uint32_t last = file.span_of(action->open.name).end;
        for (const ast::ActionItem& entry : action->items) {
            const auto* track = std::get_if<ast::Track>(&entry);
            if (!track) continue;
            const ast::TrackName& name = track->head.name;
            Span span{file.span_of(name.joint).begin, file.span_of(name.channel).end};
            last = std::max(last, span.end);
            nlohmann::json range = to_json(range_of(file, span));
            children.push_back({{"name", fmt::format("{}.{}", name.joint, name.channel)},
                                {"kind", symbol_field},
                                {"range", range},
                                {"selectionRange", range}});
        }
        Span whole{file.span_of(action->open.keyword).begin,
                   action->end ? file.span_of(action->end->keyword).end : last};
        out.push_back({{"name", std::string(action->open.name)},
                       {"kind", symbol_function},
                       {"range", to_json(range_of(file, whole))},
                       {"selectionRange", to_json(range_of(file, file.span_of(action->open.name)))},
                       {"children", std::move(children)}});
    }
    return out;
}

std::optional<std::string> action_name_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset) {
    for (const ast::Item& item : script.items) {
        const auto* action = std::get_if<ast::Action>(&item);
        if (!action) continue;
        if (on(file, action->open.name, offset)) return std::string(action->open.name);
        for (const ast::ActionItem& entry : action->items)
            if (const auto* play = std::get_if<ast::PlayLine>(&entry); play && plays_action(*play) && on(file, play->name, offset))
                return std::string(play->name);
    }
    return std::nullopt;
}

std::optional<std::string> import_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset) {
    for (const ast::Item& item : script.items)
        if (const auto* line = std::get_if<ast::ImportLine>(&item); line && on(file, line->path, offset)) {
            std::filesystem::path path = ast::unquote(line->path);
            if (path.is_relative()) path = std::filesystem::path(file.path()).parent_path() / path;
            return path.lexically_normal().string();
        }
    return std::nullopt;
}

namespace {

void definitions_in(const compose::Module& module, const std::string& name, std::vector<Place>& out) {
    for (const ast::Item& item : module.ast.items)
        if (const auto* action = std::get_if<ast::Action>(&item); action && action->open.name == name)
            out.push_back({module.file.get(), module.file->span_of(action->open.name)});
}

}  // namespace

std::vector<Place> definitions(const compose::Program& program, const std::string& name) {
    std::vector<Place> out;
    definitions_in(program.main(), name, out);
    for (std::size_t m : program.main().imports)
        if (m < program.modules.size()) definitions_in(*program.modules[m], name, out);
    return out;
}

std::optional<std::size_t> defining_module(const compose::Program& program, std::size_t m, const std::string& name) {
    auto defines = [&](std::size_t k) {
        for (const ast::Item& item : program.modules[k]->ast.items)
            if (const auto* action = std::get_if<ast::Action>(&item); action && action->open.name == name) return true;
        return false;
    };
    if (m >= program.modules.size()) return std::nullopt;
    if (defines(m)) return m;
    for (std::size_t k : program.modules[m]->imports)
        if (k < program.modules.size() && defines(k)) return k;
    return std::nullopt;
}

std::vector<Place> references(const std::vector<const compose::Program*>& programs, const Place& definition,
                              const std::string& name, bool declaration) {
    const std::string defining = uri_of_path(definition.file->path());
    std::set<std::string> seen;  // files already searched
    std::vector<Place> out;
    for (const compose::Program* program : programs)
        for (std::size_t m = 0; m < program->modules.size(); ++m) {
            const compose::Module& module = *program->modules[m];
            std::string here = uri_of_path(module.file->path());
            if (!seen.insert(here).second) continue;
            std::optional<std::size_t> d = defining_module(*program, m, name);
            if (!d || uri_of_path(program->modules[*d]->file->path()) != defining) continue;
            for (const ast::Item& item : module.ast.items) {
                const auto* action = std::get_if<ast::Action>(&item);
                if (!action) continue;
                if (declaration && *d == m && action->open.name == name)
                    out.push_back({module.file.get(), module.file->span_of(action->open.name)});
                for (const ast::ActionItem& entry : action->items)
                    if (const auto* play = std::get_if<ast::PlayLine>(&entry); play && plays_action(*play) && play->name == name)
                        out.push_back({module.file.get(), module.file->span_of(play->name)});
            }
        }
    return out;
}

std::vector<Place> references(const compose::Program& program, const std::string& name, bool declaration) {
    const compose::Module& main = program.main();
    std::vector<Place> out;
    for (const ast::Item& item : main.ast.items) {
        const auto* action = std::get_if<ast::Action>(&item);
        if (!action) continue;
        if (declaration && action->open.name == name) out.push_back({main.file.get(), main.file->span_of(action->open.name)});
        for (const ast::ActionItem& entry : action->items)
            if (const auto* play = std::get_if<ast::PlayLine>(&entry); play && plays_action(*play) && play->name == name)
                out.push_back({main.file.get(), main.file->span_of(play->name)});
    }
    return out;
}

}  // namespace hal::lsp
