#include "lsp/server.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "cli/io.hpp"
#include "cli/script_front_end.hpp"
#include "cli/skeleton_channels.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"
#include "lsp/completion.hpp"
#include "lsp/hover.hpp"
#include "lsp/publish.hpp"
#include "lsp/symbols.hpp"
#include "lsp/transport.hpp"
#include "lsp/uri.hpp"

namespace hal::lsp {
namespace {

using json = nlohmann::json;

// JSON-RPC and LSP error codes
constexpr int parse_error = -32700, invalid_request = -32600, method_not_found = -32601, invalid_params = -32602,
              internal_error = -32603, server_not_initialized = -32002;

// LSP's messages nest a few levels; deeper ones are refused before parsing.
constexpr std::size_t max_nesting = 256;

// The deepest nesting of arrays and objects in JSON text (strings skipped).
std::size_t nesting(std::string_view text) {
    std::size_t depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

// A request that fails with a JSON-RPC error of its own.
struct RequestError {
    int code;
    std::string message;
};

Position position_from(const json& p) {
    return {p.at("line").get<std::uint32_t>(), p.at("character").get<std::uint32_t>()};
}

Range range_from(const json& r) { return {position_from(r.at("start")), position_from(r.at("end"))}; }

std::string path_for(const std::string& uri) { return path_of_uri(uri).value_or(uri); }

}  // namespace

Server::Server(std::ostream& out, ServerOptions options) : out_(out), options_(options) {}

void Server::handle(std::string_view body) {
    if (nesting(body) > max_nesting) {  // copying or walking it would exhaust the stack
        reply_error(nullptr, invalid_request, fmt::format("the message nests deeper than {} levels", max_nesting));
        return;
    }
    json message;
    try {
        message = json::parse(body);
    } catch (const json::exception& e) {
        reply_error(nullptr, parse_error, "the message is not json");
        return;
    }
    try {
        dispatch(message);
    } catch (const std::exception& e) {
        // dispatch answers requests itself; this is a last resort
        log(fmt::format("hal lsp: internal error: {}", e.what()));
    }
}

void Server::dispatch(const json& message) {
    if (!message.is_object()) {
        reply_error(nullptr, invalid_request, "a message must be a json object");
        return;
    }
    auto method_it = message.find("method");
    auto id_it = message.find("id");
    bool has_id = id_it != message.end() && (id_it->is_number_integer() || id_it->is_string());
    if (method_it == message.end() || !method_it->is_string()) {
        if (message.contains("result") || message.contains("error")) return;  // a reply to us: we send no requests
        reply_error(has_id ? *id_it : json(nullptr), invalid_request, "a message needs a method");
        return;
    }
    const std::string method = method_it->get<std::string>();
    static const json no_params = json::object();
    auto params_it = message.find("params");
    const json& params = params_it != message.end() ? *params_it : no_params;
    if (!has_id) {
        if (id_it != message.end()) {
            reply_error(nullptr, invalid_request, "an id must be a number or a string");
            return;
        }
        try {
            notification(method, params);
        } catch (const std::exception& e) {
            log(fmt::format("hal lsp: {} failed: {}", method, e.what()));
        }
        return;
    }
    const json id = *id_it;
    try {
        json result = request(method, params);
        reply(id, std::move(result));
    } catch (const RequestError& e) {
        reply_error(id, e.code, e.message);
    } catch (const json::exception& e) {
        reply_error(id, invalid_params, fmt::format("bad parameters for {}: {}", method, e.what()));
    } catch (const std::exception& e) {
        reply_error(id, internal_error, fmt::format("{} failed: {}", method, e.what()));
    }
}

json Server::request(const std::string& method, const json& params) {
    if (method == "initialize") {
        if (initialized_) throw RequestError{invalid_request, "initialize was already received"};
        initialized_ = true;
        return {{"capabilities",
                 {{"positionEncoding", "utf-16"},
                  {"textDocumentSync", {{"openClose", true}, {"change", 2}}},  // incremental
                  {"documentFormattingProvider", true},
                  {"hoverProvider", true},
                  {"documentSymbolProvider", true},
                  {"definitionProvider", true},
                  {"referencesProvider", true},
                  {"completionProvider", {{"triggerCharacters", {".", " ", "|", ":"}}}}}},
                {"serverInfo", {{"name", "hal"}, {"version", "0.1"}}}};
    }
    if (!initialized_) throw RequestError{server_not_initialized, "initialize first"};
    if (shutdown_) throw RequestError{invalid_request, "the server is shutting down"};
    if (method == "shutdown") {
        shutdown_ = true;
        return nullptr;
    }
    if (method == "textDocument/formatting") return formatting(params);
    if (method == "textDocument/completion") return completion(params);
    if (method == "textDocument/hover") return hover(params);
    if (method == "textDocument/documentSymbol") return symbols(params);
    if (method == "textDocument/definition") return names(params, true);
    if (method == "textDocument/references") return names(params, false);
    throw RequestError{method_not_found, fmt::format("unknown method '{}'", method)};
}

void Server::notification(const std::string& method, const json& params) {
    if (method == "exit") {
        exited_ = true;
        return;
    }
    if (!initialized_ || shutdown_) return;
    if (method == "textDocument/didOpen") {
        const json& doc = params.at("textDocument");
        std::string uri = doc.at("uri").get<std::string>();
        documents_.open(uri, doc.value("version", std::int64_t{0}), doc.at("text").get<std::string>());
        check(uri);
        check_importers(uri);
    } else if (method == "textDocument/didChange") {
        const json& doc = params.at("textDocument");
        std::string uri = doc.at("uri").get<std::string>();
        if (!documents_.find(uri)) return;
        for (const json& change : params.at("contentChanges")) {
            if (change.contains("range"))
                documents_.edit(uri, range_from(change.at("range")), change.at("text").get<std::string>());
            else
                documents_.replace(uri, 0, change.at("text").get<std::string>());
        }
        documents_.set_version(uri, doc.value("version", std::int64_t{0}));
        check(uri);
        check_importers(uri);
    } else if (method == "textDocument/didClose") {
        std::string uri = params.at("textDocument").at("uri").get<std::string>();
        documents_.close(uri);
        clear(uri);
        check_importers(uri);  // they read it from disk now
    }
    // initialized, $/cancelRequest, workspace/didChangeConfiguration, ...: nothing to do
}

void Server::check(const std::string& uri) {
    const Document* doc = documents_.find(uri);
    if (!doc) return;
    compose::ReadText read = [this](const std::string& path, std::string& error) -> std::optional<std::string> {
        std::string wanted = uri_of_path(path);
        for (const auto& [open_uri, open] : documents_.all())
            if (open_uri == wanted || uri_of_path(path_for(open_uri)) == wanted) return open.text;
        return cli::read_file(path, error);
    };
    auto shared = std::make_shared<cli::FrontEnd>(
        cli::run_front_end(SourceFile(path_for(uri), doc->text), options_.with_skeleton, true, read));
    const cli::FrontEnd& front = *shared;
    std::map<std::string, json> found = lsp_diagnostics(front, uri);

    Analysis analysis;
    analysis.front = shared;
    if (front.skeleton) analysis.skeleton = cli::channels_of(*front.skeleton);
    for (const auto& module : front.program.modules)
        for (const ast::Item& item : module->ast.items)
            if (const ast::Action* a = std::get_if<ast::Action>(&item); a && !a->open.name.empty())
                analysis.actions.emplace_back(a->open.name);
    for (auto& [target, list] : found) {
        json params = {{"uri", target}, {"diagnostics", std::move(list)}};
        if (target == uri) params["version"] = doc->version;
        else if (documents_.find(target)) continue;  // an open import is checked on its own
        else analysis.other_uris.insert(target);
        notify("textDocument/publishDiagnostics", std::move(params));
    }
    for (const std::string& old : analyses_[uri].other_uris)
        if (!analysis.other_uris.count(old) && !documents_.find(old))
            notify("textDocument/publishDiagnostics", {{"uri", old}, {"diagnostics", json::array()}});
    analyses_[uri] = std::move(analysis);
}

void Server::check_importers(const std::string& uri) {
    std::string changed = uri_of_path(path_for(uri));
    std::vector<std::string> importers;
    for (const auto& [other, analysis] : analyses_) {
        if (other == uri || !analysis.front || !documents_.find(other)) continue;
        const compose::Program& program = analysis.front->program;
        for (std::size_t m = 1; m < program.modules.size(); ++m)
            if (uri_of_path(program.modules[m]->file->path()) == changed) {
                importers.push_back(other);
                break;
            }
    }
    for (const std::string& other : importers) check(other);
}

void Server::clear(const std::string& uri) {
    auto it = analyses_.find(uri);
    if (it != analyses_.end()) {
        for (const std::string& other : it->second.other_uris)
            if (!documents_.find(other))
                notify("textDocument/publishDiagnostics", {{"uri", other}, {"diagnostics", json::array()}});
        analyses_.erase(it);
    }
    notify("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}});
}

json Server::formatting(const json& params) {
    std::string uri = params.at("textDocument").at("uri").get<std::string>();
    const Document* doc = documents_.find(uri);
    if (!doc) throw RequestError{invalid_params, fmt::format("'{}' is not open", uri)};
    SourceFile file(path_for(uri), doc->text);
    Diagnostics diagnostics;
    ast::Script script = parse(file, diagnostics);
    if (diagnostics.has_errors()) return nullptr;  // hal fmt refuses it too
    std::string formatted = format(script);
    if (formatted == doc->text) return json::array();
    Range whole{{0, 0}, position_at(doc->text, doc->text.size())};
    return json::array({{{"range", to_json(whole)}, {"newText", std::move(formatted)}}});
}

json Server::completion(const json& params) {
    std::string uri = params.at("textDocument").at("uri").get<std::string>();
    const Document* doc = documents_.find(uri);
    if (!doc) throw RequestError{invalid_params, fmt::format("'{}' is not open", uri)};
    Position at = position_from(params.at("position"));
    auto it = analyses_.find(uri);
    const SkeletonChannels* skeleton = it != analyses_.end() && it->second.skeleton ? &*it->second.skeleton : nullptr;
    static const std::vector<std::string> none;
    const std::vector<std::string>& actions = it != analyses_.end() ? it->second.actions : none;
    return {{"isIncomplete", false}, {"items", completion_items(doc->text, at, skeleton, actions)}};
}

json Server::hover(const json& params) {
    std::string uri = params.at("textDocument").at("uri").get<std::string>();
    const Document* doc = documents_.find(uri);
    if (!doc) throw RequestError{invalid_params, fmt::format("'{}' is not open", uri)};
    std::size_t offset = offset_at(doc->text, position_from(params.at("position")));
    SourceFile file(path_for(uri), doc->text);
    Diagnostics diagnostics;
    ast::Script script = parse(file, diagnostics);
    auto it = analyses_.find(uri);
    const runtime::Skeleton* skeleton =
        it != analyses_.end() && it->second.front && it->second.front->skeleton ? &*it->second.front->skeleton : nullptr;
    std::optional<HoverText> found = hover_at(file, script, static_cast<std::uint32_t>(offset), skeleton);
    if (!found) return nullptr;
    return {{"contents", {{"kind", "markdown"}, {"value", found->markdown}}},
            {"range", to_json(range_of(file, found->span))}};
}

const Server::Analysis& Server::analysis_of(const std::string& uri) const {
    auto it = analyses_.find(uri);
    if (!documents_.find(uri) || it == analyses_.end() || !it->second.front)
        throw RequestError{invalid_params, fmt::format("'{}' is not open", uri)};
    return it->second;
}

json Server::symbols(const json& params) {
    const cli::FrontEnd& front = *analysis_of(params.at("textDocument").at("uri").get<std::string>()).front;
    return document_symbols(front.file(), front.ast());
}

json Server::names(const json& params, bool definition) {
    std::string uri = params.at("textDocument").at("uri").get<std::string>();
    const cli::FrontEnd& front = *analysis_of(uri).front;
    std::size_t offset = offset_at(front.file().text(), position_from(params.at("position")));
    std::optional<std::string> name = action_name_at(front.file(), front.ast(), static_cast<std::uint32_t>(offset));
    if (!name && definition)
        if (std::optional<std::string> path = import_at(front.file(), front.ast(), static_cast<std::uint32_t>(offset)))
            return json::array({{{"uri", uri_of_path(*path)}, {"range", to_json(Range{})}}});
    if (!name) return nullptr;
    bool declaration = !definition && params.value("context", json::object()).value("includeDeclaration", false);
    std::vector<Place> places = definitions(front.program, *name);
    if (!definition) {
        if (places.empty()) {  // not defined where it is visible: the plays of this script
            places = references(front.program, *name, declaration);
        } else {  // this document's program first, then the other open documents'
            std::vector<const compose::Program*> programs{&front.program};
            for (const auto& [other, analysis] : analyses_)
                if (other != uri && analysis.front && documents_.find(other)) programs.push_back(&analysis.front->program);
            places = references(programs, places.front(), *name, declaration);
        }
    }
    // an open document's URI for its file (as the client named it), else the file's
    std::map<std::string, std::string> open_uris;
    for (const auto& [open_uri, doc] : documents_.all()) open_uris.emplace(uri_of_path(path_for(open_uri)), open_uri);
    std::vector<std::pair<std::string, Range>> found;
    for (const Place& p : places) {
        std::string file_uri = p.file == &front.file() ? uri : uri_of_path(p.file->path());
        if (auto it = open_uris.find(file_uri); it != open_uris.end()) file_uri = it->second;
        found.emplace_back(std::move(file_uri), range_of(*p.file, p.span));
    }
    if (!definition)  // by file, then place
        std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
            return std::tie(a.first, a.second.start.line, a.second.start.character) <
                   std::tie(b.first, b.second.start.line, b.second.start.character);
        });
    json out = json::array();
    for (const auto& [file_uri, range] : found) out.push_back({{"uri", file_uri}, {"range", to_json(range)}});
    return out;
}

void Server::send(const json& message) {
    write_message(out_, message.dump(-1, ' ', false, json::error_handler_t::replace));
}

void Server::reply(const json& id, json result) {
    send({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
}

void Server::reply_error(const json& id, int code, const std::string& message) {
    send({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

void Server::notify(const std::string& method, json params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
}

void Server::log(const std::string& message) { notify("window/logMessage", {{"type", 1}, {"message", message}}); }

int serve(std::istream& in, std::ostream& out, ServerOptions options) {
    Server server(out, options);
    std::string body;
    while (!server.exited()) {
        ReadStatus status = read_message(in, body);
        if (status == ReadStatus::end) break;
        if (status == ReadStatus::bad_header) continue;
        server.handle(body);
    }
    return server.exit_code();  // after exit, or at the end of the stream
}

}  // namespace hal::lsp
