// hal lsp: the language server over standard input and output (lsp/).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "lsp/server.hpp"

namespace hal::cli {
namespace {

struct LspOptions {
    bool skeleton = true;
    bool stdio = false;  // accepted for clients that pass it; stdio is the only transport
};

}  // namespace

void add_lsp_command(CLI::App& app, int& status) {
    auto options = std::make_shared<LspOptions>();
    CLI::App* sub = app.add_subcommand(
        "lsp", "Language server (LSP) for .hal files over standard input and output, for editors");
    sub->add_flag_callback("--no-skeleton", [options] { options->skeleton = false; },
                           "Do not check the tracks against the script's skeleton file");
    sub->add_flag("--stdio", options->stdio, "Talk over standard input and output (the default and only transport)");
    sub->footer("Started by an editor, not by hand: it reads JSON-RPC messages with Content-Length headers on\n"
                "standard input and answers on standard output. Diagnostics (as 'hal check', on open and on every\n"
                "change), formatting (as 'hal fmt'), hover (kinetemes, times, track names), completion, definition\n"
                "and references (action names, across imports) and document symbols; docs/editors.md says how to\n"
                "set up an editor.\n"
                "Exit status: 0 after the client's shutdown and exit, 1 when the input ends or exit comes without\n"
                "shutdown.");
    sub->callback([options, &status] {
        std::ios::sync_with_stdio(false);
        status = lsp::serve(std::cin, std::cout, lsp::ServerOptions{options->skeleton});
    });
}

}  // namespace hal::cli
