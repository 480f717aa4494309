// hal encode SCRIPT -o OUT.halb: a script to the binary kineteme codec
// (codec/encode.hpp, docs/codec.md). Lossless by default; --value-step,
// --translation-step and --time-step quantize (lossy).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/script_front_end.hpp"
#include "codec/encode.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {
namespace {

struct EncodeCommandOptions {
    std::string script, output;
    double value_step = 0, translation_step = 0, time_step = 0;  // 0: lossless
    bool skeleton = true;
};

int run_encode(const EncodeCommandOptions& o) {
    std::optional<SourceFile> source = read_source(o.script);
    if (!source) return status_usage;
    FrontEnd front = run_front_end(std::move(*source), o.skeleton, false);
    if (!front.script()) return report_diagnostics(front);
    for (const checked::Action& action : front.script()->actions)
        if (!action.is_flat()) {
            render_plain_error(std::cerr, fmt::format("{}: action '{}' plays other actions: the codec stores flat scripts "
                                                      "(write one with 'hal expand')",
                                                      front.file().path(), action.name));
            return status_diagnostics;
        }
    codec::EncodeOptions options;
    if (o.value_step > 0) options.steps.rotation = o.value_step;
    if (o.translation_step > 0) options.steps.translation = o.translation_step;
    if (o.time_step > 0) options.steps.time = o.time_step;
    codec::EncodeResult result = codec::encode(*front.script(), options);
    if (!result.bytes) {
        render_plain_error(std::cerr, fmt::format("{}: {}", front.file().path(), result.error));
        return status_diagnostics;
    }
    std::string bytes(result.bytes->begin(), result.bytes->end());
    if (o.output == "-") {
        std::cout << bytes << std::flush;
        return std::cout ? status_ok : status_usage;
    }
    std::string error;
    if (!write_file_atomically(o.output, bytes, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

}  // namespace

void add_encode_command(CLI::App& app, int& status) {
    auto options = std::make_shared<EncodeCommandOptions>();
    CLI::App* sub = app.add_subcommand("encode", "Encode a script in the binary kineteme codec (.halb), lossless unless steps are given");
    sub->add_option("script", options->script, "The .hal script ('-' reads standard input)")->required()->type_name("FILE");
    sub->add_option("-o,--output", options->output, "The .halb file to write ('-': standard output)")->required()->type_name("FILE");
    sub->add_option("--value-step", options->value_step,
                    "Lossy: quantize rotation values (initial values, borders, constants) to this step, in degrees")
        ->check(CLI::Range(1e-6, 1e6))
        ->type_name("DEG");
    sub->add_option("--translation-step", options->translation_step,
                    "Lossy: quantize translation values to this step, in the skeleton's length units")
        ->check(CLI::Range(1e-6, 1e6))
        ->type_name("UNITS");
    sub->add_option("--time-step", options->time_step, "Lossy: quantize atom borders in time to this step, in frames")
        ->check(CLI::Range(1e-6, 1e6))
        ->type_name("FRAMES");
    sub->add_flag_callback("--no-skeleton", [options] { options->skeleton = false; },
                           "Do not check the tracks against the script's skeleton file");
    sub->footer("The script must check (as with 'hal check'). Without steps the encoding is exact: 'hal decode'\n"
                "gives back the same values, not the same text: comments, blank lines and layout are not kept.\n"
                "With steps, every value stays on its kineteme's side and the\n"
                "decoded script still checks (docs/codec.md). The output is written whole or not at all.\n"
                "Exit status: 0 success, 1 the script has problems (reported file:line:col) or cannot be\n"
                "encoded with these steps, 2 usage or I/O error.");
    sub->callback([options, &status] { status = run_encode(*options); });
}

}  // namespace hal::cli
