// hal decode IN.halb [-o OUT.hal]: the binary kineteme codec back to a
// script (codec/decode.hpp), written in canonical form.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "codec/decode.hpp"
#include "diagnostics/render.hpp"
#include "grammar/script_writer.hpp"

namespace hal::cli {
namespace {

struct DecodeCommandOptions {
    std::string input, output;
};

int run_decode(const DecodeCommandOptions& o) {
    std::string error;
    std::optional<std::string> bytes = read_file(o.input, error);
    if (!bytes) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes->data());
    codec::DecodeResult result = codec::decode({data, bytes->size()});
    if (!result.script) {
        std::cerr << fmt::format("{}: byte {}: error: {}\n", o.input == "-" ? "<stdin>" : o.input,
                                 result.error.offset, result.error.message);
        return status_diagnostics;
    }
    std::string text = write_script(*result.script);
    if (o.output.empty() || o.output == "-") {
        std::cout << text << std::flush;
        return std::cout ? status_ok : status_usage;
    }
    if (!write_file_atomically(o.output, text, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

}  // namespace

void add_decode_command(CLI::App& app, int& status) {
    auto options = std::make_shared<DecodeCommandOptions>();
    CLI::App* sub = app.add_subcommand("decode", "Decode a binary kineteme codec file (.halb) back to a script");
    sub->add_option("input", options->input, "The .halb file ('-' reads standard input)")->required()->type_name("FILE");
    sub->add_option("-o,--output", options->output, "The .hal script to write (default: standard output)")->type_name("FILE");
    sub->footer("Every part of the file is checked (signature, version, counts, names, kinetemes, values,\n"
                "checksum); a corrupt or truncated file is reported as FILE: byte N: error: MESSAGE and\n"
                "nothing is written. The output is written whole or not at all.\n"
                "Exit status: 0 success, 1 the file is corrupt, 2 usage or I/O error.");
    sub->callback([options, &status] { status = run_decode(*options); });
}

}  // namespace hal::cli
