// The language server (hal lsp): JSON-RPC messages in, replies and
// notifications out, over framed streams (transport.hpp).
//
// It answers initialize, shutdown, textDocument/formatting (hal fmt of the
// whole document; null when it does not parse), textDocument/completion
// (completion.hpp), textDocument/hover (hover.hpp), textDocument/documentSymbol,
// definition and references (symbols.hpp: action names; references are
// searched in the programs of every open document, so an importer's plays
// count); it takes the notifications initialized, exit,
// textDocument/didOpen, didChange (full and incremental) and didClose. On
// every open and change it checks the document exactly as hal check does
// (cli/script_front_end.hpp: imports — read from the open documents first,
// then the disk — skeleton checks, composition) and publishes the
// diagnostics (publish.hpp); on close it clears them. The open documents that
// imported a document (at their last check) are checked again when it is
// opened, changed or closed.
//
// Contract: handle() never throws and the server never stops answering: a
// message that is not JSON gets a ParseError reply (id null), one nested
// deeper than 256 levels InvalidRequest (id null), a request it
// does not know MethodNotFound, a request whose handling fails
// InternalError; unknown notifications are ignored, and a notification
// whose handling fails is logged (window/logMessage) and dropped.
#pragma once

#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/script_front_end.hpp"
#include "grammar/skeleton_check.hpp"
#include "lsp/documents.hpp"

namespace hal::lsp {

struct ServerOptions {
    bool with_skeleton = true;  // check tracks against the declared skeleton (hal check's default)
};

class Server {
public:
    explicit Server(std::ostream& out, ServerOptions options = {});

    // One message's body (JSON text).
    void handle(std::string_view body);

    bool exited() const { return exited_; }
    // After exit: 0 when shutdown came first, else 1.
    int exit_code() const { return shutdown_ ? 0 : 1; }

private:
    struct Analysis {  // what the last check of a document found
        std::optional<SkeletonChannels> skeleton;
        std::vector<std::string> actions;
        std::set<std::string> other_uris;  // imported files it published diagnostics to
        std::shared_ptr<const cli::FrontEnd> front;  // of the document's current text
    };

    void dispatch(const nlohmann::json& message);
    nlohmann::json request(const std::string& method, const nlohmann::json& params);
    void notification(const std::string& method, const nlohmann::json& params);

    void check(const std::string& uri);
    // Checks again the open documents whose last check read `uri` as an import.
    void check_importers(const std::string& uri);
    void clear(const std::string& uri);
    nlohmann::json formatting(const nlohmann::json& params);
    nlohmann::json completion(const nlohmann::json& params);
    nlohmann::json hover(const nlohmann::json& params);
    nlohmann::json symbols(const nlohmann::json& params);
    nlohmann::json names(const nlohmann::json& params, bool definition);  // definition or references
    const Analysis& analysis_of(const std::string& uri) const;  // throws InvalidParams when not open

    void send(const nlohmann::json& message);
    void reply(const nlohmann::json& id, nlohmann::json result);
    void reply_error(const nlohmann::json& id, int code, const std::string& message);
    void notify(const std::string& method, nlohmann::json params);
    void log(const std::string& message);

    std::ostream& out_;
    ServerOptions options_;
    Documents documents_;
    std::map<std::string, Analysis> analyses_;
    bool initialized_ = false, shutdown_ = false, exited_ = false;
};

// Reads framed messages from `in` until exit or the end of the stream, and
// answers on `out`. Returns the exit status: 0 after shutdown and exit, else 1.
int serve(std::istream& in, std::ostream& out, ServerOptions options = {});

}  // namespace hal::lsp
