// hal compile SCRIPT -o OUT.bvh|OUT.amc: make a script move. The script's
// skeleton (a BVH, or an ASF for AMC output too) gets a clip of the action's
// curves, one quartic per atom (compiler/compile.hpp), sampled at the
// script's rate or --rate.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/script_front_end.hpp"
#include "cli/write_motion.hpp"
#include "compiler/compile.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {
namespace {

struct CompileCommandOptions {
    std::string script, output, action, method = "smooth", ends = "free-translations";
    double rate = 0;
};

int run_compile(const CompileCommandOptions& o) {
    std::optional<Format> target = format_of(o.output);
    if (target != Format::bvh && target != Format::amc) {
        render_plain_error(std::cerr, fmt::format("'{}': the output must be a .bvh or .amc file", o.output));
        return status_usage;
    }
    std::optional<compiler::Method> method = compiler::method_from_name(o.method);
    std::optional<SourceFile> source = read_source(o.script);
    if (!source) return status_usage;
    FrontEnd front = run_front_end(std::move(*source), true, false);
    std::optional<std::filesystem::path> skeleton_path = declared_skeleton(front.ast(), front.file());
    if (front.script() && !skeleton_path) {
        render_plain_error(std::cerr, fmt::format("'{}' declares no skeleton: the compiler needs one (a 'skeleton' line)",
                                                  o.script));
        return status_diagnostics;
    }
    int status;
    std::optional<checked::Script> script = compilable_script(front, o.script, o.action, status);
    if (!script) return status;

    std::optional<Loaded> skeleton = load_motion(skeleton_path->string(), {}, status);
    if (!skeleton) return status;
    if (*target == Format::amc && skeleton->format == Format::bvh) {
        render_plain_error(std::cerr, "AMC output needs an ASF skeleton: this script's skeleton is a BVH");
        return status_usage;
    }
    compiler::CompileOptions options;
    options.method = *method;
    options.ends = *compiler::ends_from_name(o.ends);
    options.rate = o.rate;
    runtime::Motion motion = compiler::compile_action(*script, script->actions.front(), skeleton->motion.skeleton, options);
    return write_motion(o.output, *target, motion, o.output);
}

}  // namespace

void add_compile_command(CLI::App& app, int& status) {
    auto options = std::make_shared<CompileCommandOptions>();
    CLI::App* sub = app.add_subcommand("compile", "Compile a script to motion: its skeleton moved by its curves (BVH, or AMC)");
    sub->add_option("script", options->script, "The .hal script ('-' reads standard input)")->required();
    sub->add_option("-o,--output", options->output, "The .bvh or .amc file to write (format from the extension)")->required();
    sub->add_option("--method", options->method, "Synthesis: smooth (whole track, C2; default) or paper (one quartic per atom)")
        ->check(CLI::IsMember({"paper", "smooth"}));
    sub->add_option("--ends", options->ends,
                    "Smooth synthesis's track ends: free-translations (default; translation tracks need not start or\n"
                    "end at rest), rest (every track starts from rest and comes to rest, as the paper's synthesis) or\n"
                    "free (no track needs to)")
        ->check(CLI::IsMember({"rest", "free-translations", "free"}));
    sub->add_option("--rate", options->rate, "Frame rate of the output (default: the script's)")
        ->check(CLI::PositiveNumber)
        ->type_name("FPS");
    sub->add_option("--action", options->action, "The action to compile (default: the first); what it plays is expanded\n"
                                                  "first (what 'hal expand' prints)")
        ->type_name("NAME");
    sub->footer("The script must check, with its skeleton ('skeleton' line, relative to the script): a BVH, or an\n"
                "ASF (then .amc output works too). DOFs the action does not name keep their rest value.\n"
                "The output is written whole or not at all.\n"
                "Exit status: 0 success, 1 the script has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, &status] { status = run_compile(*options); });
}

}  // namespace hal::cli
