// hal roundtrip CAPTURE: analyze -> compile -> compare with the original,
// unfiltered capture (compiler/roundtrip.hpp), with hal analyze's analysis
// and options (cli/analysis_options.hpp). Prints the errors per DOF and
// overall (cli/error_report.hpp, as hal diff does), the atom rate and the
// script's size next to the file's; --script saves the script it measured.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/error_report.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/write_motion.hpp"
#include "compiler/roundtrip.hpp"
#include "cli/json_output.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct RoundtripOptions {
    std::string input, output, script, format = "text", method = "smooth", ends = "free-translations", dofs;
    LoadOptions load;
    double rate = 0;
    bool rate_given = false;
    AnalysisOptions analysis_options;
    const analyzer::AnalyzeOptions& analysis() const { return analysis_options.analysis; }
};

void print_text(const RoundtripOptions& o, const runtime::Motion& capture, const compiler::RoundTrip& r,
                std::uintmax_t file_bytes) {
    const metrics::MotionError& e = r.error;
    std::cout << fmt::format("file       {} ({} frames at {:.6g} fps, {} DOFs analysed)\n", o.input, capture.clip.frames,
                             capture.clip.rate(), e.dofs.size());
    std::cout << fmt::format("analysis   {}\n", analysis_summary(o.analysis()));
    std::cout << fmt::format("method     {}{}\n", o.method, o.method == "smooth" ? ", ends " + o.ends : "");
    std::cout << fmt::format("script     {} bytes, {:.3g}% of the file's {} bytes\n", r.script.size(),
                             100.0 * static_cast<double>(r.script.size()) / static_cast<double>(file_bytes), file_bytes);
    std::cout << fmt::format("atoms      {} ({:.3g} per DOF-second)\n", r.total_atoms, r.atoms_per_dof_second());
    print_error_text(std::cout, e, &r.atoms);
}

void print_json_report(const RoundtripOptions& o, const runtime::Motion& capture, const compiler::RoundTrip& r,
                std::uintmax_t file_bytes, const Problems& problems) {
    Json report = {{"file", o.input},
                   {"frames", capture.clip.frames},
                   {"rate", capture.clip.rate()},
                   {"method", o.method},
                   {"ends", o.ends},
                   {"cutoff", o.analysis().cutoff.per_dof ? Json("per DOF") : Json(o.analysis().lowpass.cutoff_hz)},
                   {"min_swing", o.analysis().segments.min_swing},
                   {"min_speed_swing", o.analysis().segments.min_speed_swing},
                   {"max_mean_error", o.analysis().fidelity.mean},
                   {"max_error", o.analysis().fidelity.max},
                   {"hold_speed", o.analysis().holds.speed},
                   {"script_bytes", r.script.size()},
                   {"file_bytes", file_bytes},
                   {"atoms", r.total_atoms},
                   {"atoms_per_dof_second", r.atoms_per_dof_second()}};
    add_error_json(report, r.error, &r.atoms);
    for (std::size_t i = 0; i < report["dofs"].size() && i < r.cutoffs.size(); ++i) report["dofs"][i]["cutoff"] = r.cutoffs[i];
    if (problems.count()) add_problems(report, problems.objects());  // -o could not be written
    print_json(report);
}

// Every problem goes to `problems`, naming the input (with --format=json,
// the caller prints them as check --format=json prints a file, unless the
// report was printed: `printed`, with them in it).
int run_roundtrip(RoundtripOptions& o, Problems& problems, bool& printed) {
    auto fail = [&](const std::string& message) { problems.error(message, o.input); };
    if (std::string problem = finish_analysis_options(o.analysis_options); !problem.empty()) {
        fail(problem);
        return status_usage;
    }
    if (o.rate_given) {
        if (std::string problem = rate_problem(o.rate); !problem.empty()) {
            fail(problem);
            return status_usage;
        }
        o.load.rate = o.rate;
    }
    std::optional<Format> target;
    if (!o.output.empty()) {
        target = format_of(o.output);
        if (target != Format::bvh && target != Format::amc) {
            fail(fmt::format("'{}': the compiled motion must be a .bvh or .amc file", o.output));
            return status_usage;
        }
    }
    if (!o.script.empty() && fs::path(o.script).extension() != ".hal") {
        fail(fmt::format("'{}': the script must be a .hal file", o.script));
        return status_usage;
    }
    int status;
    std::optional<Loaded> loaded = load_motion(o.input, o.load, status, problems);
    if (!loaded) return status;
    const runtime::Motion& capture = loaded->motion;
    if (loaded->format == Format::asf || capture.clip.frames < 2) {
        fail(fmt::format("'{}' has no motion to round-trip (at least 2 frames)", o.input));
        return loaded->format == Format::asf ? status_usage : status_diagnostics;
    }
    if (target == Format::amc && loaded->format != Format::amc) {
        fail(fmt::format("'{}': AMC output needs an ASF skeleton: this capture is a BVH", o.output));
        return status_usage;
    }
    if (std::string problem = cutoff_problem(o.analysis().lowpass.cutoff_hz, capture.clip.rate(), o.input);
        !problem.empty()) {
        fail(problem);
        return status_usage;
    }
    std::vector<analyzer::Dof> dofs;
    if (!o.dofs.empty()) {
        std::string error;
        std::optional<std::vector<analyzer::Dof>> selected = analyzer::select_dofs(capture.skeleton, o.dofs, error);
        if (!selected || selected->empty()) {
            fail(selected ? fmt::format("--dof '{}' selects no channel", o.dofs)
                                                   : fmt::format("--dof: {}", error));
            return status_usage;
        }
        dofs = std::move(*selected);
    }
    compiler::CompileOptions compile;
    compile.method = *compiler::method_from_name(o.method);
    compile.ends = *compiler::ends_from_name(o.ends);
    // the script hal analyze would write to the same place
    const std::string skeleton = loaded->format == Format::amc ? loaded->skeleton_path : o.input;
    analyzer::ScriptOrigin origin;
    origin.action = action_name(o.input);
    origin.source = o.input;
    origin.skeleton = path_reference(skeleton, fs::path(o.script).parent_path());  // no --script: the current folder
    compiler::RoundTrip r = compiler::round_trip(capture, dofs, o.analysis(), compile, origin);
    std::error_code ec;
    std::uintmax_t bytes = fs::file_size(o.input, ec);
    if (ec) bytes = 0;
    int written = status_ok;
    if (!o.script.empty()) {
        std::string error;
        if (!write_file_atomically(o.script, r.script, error)) {
            fail(error);
            written = status_usage;
        }
    }
    if (target && written == status_ok)
        written = write_motion(o.output, *target, r.compiled, o.output,
                               *target == Format::amc ? loaded->skeleton_path : std::string{}, problems);
    if (o.format == "json") print_json_report(o, capture, r, bytes, problems);
    else print_text(o, capture, r, bytes);
    printed = true;
    return written;
}

}  // namespace

void add_roundtrip_command(CLI::App& app, int& status) {
    auto options = std::make_shared<RoundtripOptions>();
    CLI::App* sub = app.add_subcommand(
        "roundtrip", "Analyze a capture, compile the script back, and measure what survived the trip");
    sub->add_option("input", options->input, "A .bvh or .amc file")->required()->type_name("FILE");
    sub->add_option("-o,--output", options->output,
                    "Also write the compiled motion to this .bvh file, or .amc for an AMC capture (with its ASF)")
        ->type_name("FILE");
    sub->add_option("--script", options->script, "Also write the script it measured to this .hal file")
        ->type_name("FILE");
    sub->add_option("--asf", options->load.asf, "The skeleton of an AMC input (default: the .asf beside it)")->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate to use instead of the input's (AMC: 120 by default)")->type_name("FPS");
    sub->add_option("--method", options->method, "Synthesis: smooth (default) or paper")->check(CLI::IsMember({"paper", "smooth"}));
    sub->add_option("--dof", options->dofs, "DOFs to analyse (as for hal analyze; default: all)")->type_name("SELECTION");
    sub->add_option("--ends", options->ends,
                    "Smooth synthesis's track ends: free-translations (default), rest or free")
        ->check(CLI::IsMember({"rest", "free-translations", "free"}));
    add_analysis_options(sub, options->analysis_options);
    sub->add_option("--format", options->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    sub->footer(
        "The analysis is hal analyze's, with the same options and defaults: the script --script saves is the one\n"
        "'hal analyze' writes and the one measured here (its skeleton line relative to the script's folder).\n"
        "Errors are against the original, unfiltered capture: per DOF over every frame (degrees, or length\n"
        "units for translations), and per joint position through forward kinematics.\n"
        "Exit status: 0 success, 1 the input has problems, 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        Problems problems(std::cerr, options->format == "json");
        bool printed = false;
        status = run_roundtrip(*options, problems, printed);
        // --format=json: the JSON carries every error, as check's does
        if (problems.json() && problems.count() && !printed) print_json(file_problems_json(options->input, problems.objects()));
    });
}

}  // namespace hal::cli
