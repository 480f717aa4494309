// hal roundtrip CAPTURE: analyze -> compile -> compare with the original,
// unfiltered capture (compiler/roundtrip.hpp). Prints the errors per DOF and
// overall, the atom rate and the script's size next to the file's.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/write_motion.hpp"
#include "compiler/roundtrip.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct RoundtripOptions {
    std::string input, output, format = "text", method = "smooth", dofs;
    LoadOptions load;
    double rate = 0;
    bool rate_given = false;
    analyzer::AnalyzeOptions analysis;
};

const char* kind_name(checked::ChannelKind k) { return k == checked::ChannelKind::rotation ? "rotation" : "translation"; }

void print_text(const RoundtripOptions& o, const runtime::Motion& capture, const compiler::RoundTrip& r,
                std::uintmax_t file_bytes) {
    std::cout << fmt::format("file       {} ({} frames at {:.6g} fps, {} DOFs analysed)\n", o.input, capture.clip.frames,
                             capture.clip.rate(), r.dofs.size());
    std::cout << fmt::format("method     {}\n", o.method);
    std::cout << fmt::format("script     {} bytes, {:.3g}% of the file's {} bytes\n", r.script.size(),
                             100.0 * static_cast<double>(r.script.size()) / static_cast<double>(file_bytes), file_bytes);
    std::cout << fmt::format("atoms      {} ({:.3g} per DOF-second)\n", r.atoms, r.atoms_per_dof_second());
    std::cout << fmt::format("angles     mean {:.3f} deg, max {:.3f} deg\n", r.mean_angle, r.max_angle);
    std::cout << fmt::format("positions  mean {:.4g}, max {:.4g} units ({:.3g}%, {:.3g}% of the skeleton's size {:.4g})\n",
                             r.mean_position, r.max_position, 100 * r.mean_position / r.height,
                             100 * r.max_position / r.height, r.height);
    std::size_t width = 5;
    for (const compiler::DofError& e : r.dofs) width = std::max(width, e.track.size());
    std::cout << fmt::format("{:<{}}  atoms      mean       max  unit\n", "track", width);
    for (const compiler::DofError& e : r.dofs)
        std::cout << fmt::format("{:<{}}  {:>5}  {:>8.4f}  {:>8.4f}  {}\n", e.track, width, e.atoms, e.mean, e.max,
                                 e.kind == checked::ChannelKind::rotation ? "deg" : "units");
}

void print_json(const RoundtripOptions& o, const runtime::Motion& capture, const compiler::RoundTrip& r,
                std::uintmax_t file_bytes) {
    std::cout << fmt::format(
        "{{\"file\":{},\"frames\":{},\"rate\":{},\"method\":\"{}\",\"script_bytes\":{},\"file_bytes\":{},\"atoms\":{},"
        "\"atoms_per_dof_second\":{},\"mean_angle\":{},\"max_angle\":{},\"mean_position\":{},\"max_position\":{},"
        "\"height\":{},\"dofs\":[",
        json_quote(o.input), capture.clip.frames, capture.clip.rate(), o.method, r.script.size(), file_bytes, r.atoms,
        r.atoms_per_dof_second(), r.mean_angle, r.max_angle, r.mean_position, r.max_position, r.height);
    for (std::size_t i = 0; i < r.dofs.size(); ++i) {
        const compiler::DofError& e = r.dofs[i];
        std::cout << fmt::format("{}{{\"track\":{},\"kind\":\"{}\",\"atoms\":{},\"mean\":{},\"max\":{}}}", i ? "," : "",
                                 json_quote(e.track), kind_name(e.kind), e.atoms, e.mean, e.max);
    }
    std::cout << "]}\n";
}

int run_roundtrip(RoundtripOptions& o) {
    if (o.rate_given) o.load.rate = o.rate;
    if (!o.output.empty() && format_of(o.output) != Format::bvh) {
        render_plain_error(std::cerr, fmt::format("'{}': the compiled motion is written as a .bvh file", o.output));
        return status_usage;
    }
    int status;
    std::optional<Loaded> loaded = load_motion(o.input, o.load, status);
    if (!loaded) return status;
    const runtime::Motion& capture = loaded->motion;
    if (loaded->format == Format::asf || capture.clip.frames < 2) {
        render_plain_error(std::cerr, fmt::format("'{}' has no motion to round-trip (at least 2 frames)", o.input));
        return loaded->format == Format::asf ? status_usage : status_diagnostics;
    }
    std::vector<analyzer::Dof> dofs;
    if (!o.dofs.empty()) {
        std::string error;
        std::optional<std::vector<analyzer::Dof>> selected = analyzer::select_dofs(capture.skeleton, o.dofs, error);
        if (!selected || selected->empty()) {
            render_plain_error(std::cerr, selected ? fmt::format("--dof '{}' selects no channel", o.dofs)
                                                   : fmt::format("--dof: {}", error));
            return status_usage;
        }
        dofs = std::move(*selected);
    }
    compiler::CompileOptions compile;
    compile.method = *compiler::method_from_name(o.method);
    analyzer::ScriptOrigin origin;
    origin.source = o.input;
    compiler::RoundTrip r = compiler::round_trip(capture, dofs, o.analysis, compile, origin);
    std::error_code ec;
    std::uintmax_t bytes = fs::file_size(o.input, ec);
    if (ec) bytes = 0;
    if (o.format == "json") print_json(o, capture, r, bytes);
    else print_text(o, capture, r, bytes);
    if (!o.output.empty()) return write_motion(o.output, Format::bvh, r.compiled, o.output);
    return status_ok;
}

}  // namespace

void add_roundtrip_command(CLI::App& app, int& status) {
    auto options = std::make_shared<RoundtripOptions>();
    CLI::App* sub = app.add_subcommand(
        "roundtrip", "Analyze a capture, compile the script back, and measure what survived the trip");
    sub->add_option("input", options->input, "A .bvh or .amc file")->required();
    sub->add_option("-o,--output", options->output, "Also write the compiled motion to this .bvh file");
    sub->add_option("--asf", options->load.asf, "The skeleton of an AMC input (default: the .asf beside it)");
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate to use instead of the input's (AMC: 120 by default)");
    sub->add_option("--method", options->method, "Synthesis: smooth (default) or paper")->check(CLI::IsMember({"paper", "smooth"}));
    sub->add_option("--dof", options->dofs, "DOFs to analyse (as for hal analyze; default: all)")->type_name("SELECTION");
    sub->add_option("--cutoff", options->analysis.lowpass.cutoff_hz,
                    fmt::format("The analysis's low-pass cutoff (default: {})", analyzer::LowpassOptions{}.cutoff_hz))
        ->check(CLI::PositiveNumber)
        ->type_name("HZ");
    sub->add_option("--format", options->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    sub->footer("Errors are against the original, unfiltered capture: per DOF over every frame (degrees, or length\n"
                "units for translations), and per joint position through forward kinematics.\n"
                "Exit status: 0 success, 1 the input has problems, 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_roundtrip(*options);
    });
}

}  // namespace hal::cli
