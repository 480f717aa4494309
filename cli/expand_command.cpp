// hal expand SCRIPT: the flat script the compiler takes — every played part
// expanded, repeated, mirrored, phased, scaled and layered into one action
// of plain tracks (compose/expand.hpp) — as text.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/script_front_end.hpp"
#include "diagnostics/render.hpp"
#include "grammar/script_writer.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct ExpandOptions {
    std::string script, output = "-", action;
};

// The skeleton path as seen from the folder `output` is written in, when it
// is relative and not the script's own folder.
std::string rebased(const std::string& skeleton, const std::string& script, const std::string& output) {
    if (skeleton.empty() || output == "-" || script == "-" || fs::path(skeleton).is_absolute()) return skeleton;
    std::error_code ec;
    fs::path target = fs::weakly_canonical(fs::path(script).parent_path() / skeleton, ec);
    fs::path folder = fs::weakly_canonical(fs::absolute(output, ec).parent_path(), ec);
    if (ec) return skeleton;
    fs::path relative = target.lexically_relative(folder);
    // a path that would climb to the root is written absolute
    std::size_t up = 0, depth = 0;
    for (const fs::path& part : relative) up += part == "..";
    for (const fs::path& part : folder.relative_path()) depth += !part.empty();
    if (relative.empty() || up >= depth) return target.generic_string();
    return relative.generic_string();
}

int run_expand(const ExpandOptions& o) {
    std::optional<SourceFile> source = read_source(o.script);
    if (!source) return status_usage;
    FrontEnd front = run_front_end(std::move(*source), true, false);
    int status;
    std::optional<checked::Script> flat = compilable_script(front, o.script, o.action, status);
    if (!flat) return status;
    flat->skeleton = rebased(flat->skeleton, o.script, o.output);
    std::string text = write_script(*flat);
    if (o.output == "-") {
        std::cout << text << std::flush;
        return std::cout ? status_ok : status_usage;
    }
    std::string error;
    if (!write_file_atomically(o.output, text, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

}  // namespace

void add_expand_command(CLI::App& app, int& status) {
    auto options = std::make_shared<ExpandOptions>();
    CLI::App* sub = app.add_subcommand(
        "expand", "Print the flat script the compiler takes: every played part expanded into plain tracks");
    sub->add_option("script", options->script, "The .hal script ('-' reads standard input)")->required()->type_name("FILE");
    sub->add_option("-o,--output", options->output, "The .hal file to write (default: standard output)")->type_name("FILE");
    sub->add_option("--action", options->action, "The action to expand (default: the first)")->type_name("NAME");
    sub->footer("The script is checked as 'hal compile' checks it (with its skeleton and imports). The output is one\n"
                "action of quantitative and constant tracks: 'hal compile' of it gives the same motion as of the\n"
                "script. A flat action is printed as it is (in canonical form).\n"
                "Exit status: 0 success, 1 the script has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, &status] { status = run_expand(*options); });
}

}  // namespace hal::cli
