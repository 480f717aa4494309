// hal view INPUT... -o page.html: one self-contained web page showing the
// motions in 3D, with their scripts' atoms and curves (viewer/, docs/view.md).
// Inputs load as hal plot and hal diff load them (motion_input.hpp); with
// --roundtrip, a capture is followed by its reconstruction, computed as hal
// roundtrip does (compiler/roundtrip.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/motion_input.hpp"
#include "compiler/roundtrip.hpp"
#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "viewer/page.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct ViewOptions {
    std::vector<std::string> inputs;
    std::string output, method = "smooth", layout, up = "y", title, action;
    LoadOptions load;
    double rate = 0;
    bool rate_given = false, roundtrip = false, no_analysis = false;
};

std::string file_name(const std::string& path) { return fs::path(path).filename().string(); }

// One line per motion of the page, as hal plot describes its input.
std::string describe(const viewer::ViewMotion& m) {
    const runtime::Clip& clip = m.motion.clip;
    std::string line = fmt::format("motion   {}: {}{}, {} frame{} at {:.6g} fps, {} joints", m.path,
                                   viewer::role_name(m.role), m.method.empty() ? std::string() : fmt::format(" ({})", m.method),
                                   clip.frames, clip.frames == 1 ? "" : "s", clip.rate(), m.motion.skeleton.joints.size());
    if (m.script) {
        std::size_t atoms = 0;
        for (const checked::Action& a : m.script->actions)
            for (const checked::Track& t : a.tracks) atoms += t.atoms.size();
        line += fmt::format(", {} atoms", atoms);
    }
    if (m.error)
        line += fmt::format("; round trip: mean {:.3f} deg, max {:.3f} deg, joint positions mean {:.3g}% of the size",
                            m.error->mean_angle, m.error->max_angle,
                            m.error->height > 0 ? 100 * m.error->mean_position / m.error->height : 0.0);
    return line + "\n";
}

// The round trip's script, read back as hal roundtrip prints it, for the
// timeline: the atoms the reconstruction was compiled from.
std::optional<checked::Script> read_back(const std::string& text, const std::string& input) {
    SourceFile file(input + " (round trip)", text);
    Diagnostics diagnostics;
    return parse_and_check(file, diagnostics);
}

int run_view(ViewOptions& o) {
    if (!viewer::has_three()) {
        render_plain_error(std::cerr, "this hal was built without three.js, which hal view inlines into its pages: install it "
                                      "with 'bash .ci/install-deps' and configure the build again (docs/view.md)");
        return status_usage;
    }
    std::string ext = fs::path(o.output).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".html" && ext != ".htm") {
        render_plain_error(std::cerr, fmt::format("'{}': hal view writes a web page, a .html file", o.output));
        return status_usage;
    }
    if (o.rate_given) {
        if (std::string problem = rate_problem(o.rate); !problem.empty()) {
            render_plain_error(std::cerr, problem);
            return status_usage;
        }
        o.load.rate = o.rate;
    }
    const bool any_capture = std::any_of(o.inputs.begin(), o.inputs.end(), [](const std::string& path) {
        std::string e = fs::path(path).extension().string();
        std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return e != ".hal";
    });
    if ((o.roundtrip || o.no_analysis) && !any_capture) {
        render_plain_error(std::cerr, fmt::format("{} is for captures (.bvh, .amc): every input is a script",
                                                  o.roundtrip ? "--roundtrip" : "--no-analysis"));
        return status_usage;
    }
    MotionInputOptions in;
    in.load = o.load;
    in.compile.method = *compiler::method_from_name(o.method);
    in.analyse = !o.roundtrip && !o.no_analysis;
    in.action = o.action;

    std::vector<viewer::ViewMotion> motions;
    for (const std::string& path : o.inputs) {
        int status = status_ok;
        std::optional<MotionInput> input = load_motion_input(path, in, status);
        if (!input) return status;
        if (input->motion.clip.frames == 0) {
            render_plain_error(std::cerr, fmt::format("'{}' has no frames to show", path));
            return status_diagnostics;
        }
        viewer::ViewMotion shown;
        shown.name = file_name(path);
        shown.path = path;
        if (input->is_script) {
            shown.role = viewer::Role::script;
            shown.method = o.method;
            shown.script = std::move(input->script);
            shown.motion = std::move(input->motion);
            motions.push_back(std::move(shown));
            continue;
        }
        shown.role = viewer::Role::capture;
        shown.script = std::move(input->script);  // its analysis, unless --roundtrip or --no-analysis
        if (!o.roundtrip) {
            shown.motion = std::move(input->motion);
            motions.push_back(std::move(shown));
            continue;
        }
        if (input->motion.clip.frames < 2) {
            render_plain_error(std::cerr, fmt::format("'{}' has no motion to round-trip (at least 2 frames)", path));
            return status_diagnostics;
        }
        analyzer::ScriptOrigin origin;
        origin.source = path;
        compiler::RoundTrip r =
            compiler::round_trip(input->motion, {}, analyzer::default_analysis(), in.compile, origin);
        viewer::ViewMotion rebuilt;
        rebuilt.name = shown.name;
        rebuilt.path = path + " (round trip)";
        rebuilt.role = viewer::Role::reconstruction;
        rebuilt.method = o.method;
        rebuilt.script = read_back(r.script, path);
        rebuilt.reference = static_cast<int>(motions.size());
        rebuilt.error = r.error;
        rebuilt.motion = std::move(r.compiled);
        shown.motion = std::move(input->motion);
        motions.push_back(std::move(shown));
        motions.push_back(std::move(rebuilt));
    }

    viewer::PageOptions page;
    page.title = o.title;
    page.up = o.up == "z" ? viewer::Up::z : viewer::Up::y;
    // a capture and its reconstruction share a skeleton and a place: overlaid by default
    std::string layout = o.layout.empty() ? (o.roundtrip ? "overlay" : "side") : o.layout;
    page.layout = layout == "overlay" ? viewer::Layout::overlay : viewer::Layout::side;
    std::string error;
    const std::string html = viewer::render_page(motions, page);
    if (!write_file_atomically(o.output, html, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    std::string summary;
    for (const viewer::ViewMotion& m : motions) summary += describe(m);
    std::cout << summary << fmt::format("page     {} ({:.1f} MB, three.js {})\n", o.output, html.size() / 1e6,
                                        viewer::three_version());
    return status_ok;
}

}  // namespace

void add_view_command(CLI::App& app, int& status) {
    auto options = std::make_shared<ViewOptions>();
    CLI::App* sub = app.add_subcommand("view", "Write a web page showing motions in 3D, with their scripts' atoms and curves");
    sub->add_option("inputs", options->inputs, "Scripts (.hal, compiled as hal compile does) and captures (.bvh, .amc)")
        ->required();
    sub->add_option("-o,--output", options->output, "The page to write (.html): one file, opens offline")->required()->type_name("FILE");
    sub->add_flag("--roundtrip", options->roundtrip,
                  "Follow each capture with its reconstruction (analysed and compiled back as hal roundtrip does), "
                  "with the round trip's errors");
    sub->add_flag("--no-analysis", options->no_analysis, "Show captures without analysing them (no timeline)");
    sub->add_option("--layout", options->layout, "side (side by side; the default) or overlay (--roundtrip's default)")
        ->check(CLI::IsMember({"side", "overlay"}));
    sub->add_option("--up", options->up, "The files' up axis: y (default: BVH's and ASF's convention) or z")
        ->check(CLI::IsMember({"y", "z"}));
    sub->add_option("--method", options->method, "Synthesis of scripts and reconstructions: smooth (default) or paper")
        ->check(CLI::IsMember({"paper", "smooth"}));
    sub->add_option("--action", options->action, "The action of scripts to show (default: each script's first)")->type_name("NAME");
    sub->add_option("--asf", options->load.asf, "The skeleton of AMC inputs (default: the .asf beside each)")->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate of captures instead of the file's (AMC: 120 by default)")->type_name("FPS");
    sub->add_option("--title", options->title, "The page's title (default: the files' names)");
    sub->footer("Captures are analysed with hal analyze's defaults for their timeline (unless --no-analysis);\n"
                "with --roundtrip the timeline is the script the reconstruction was compiled from.\n"
                "The page needs no server and no network: three.js and the data are inside it (docs/view.md).\n"
                "Exit status: 0 success, 1 an input has problems, 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_view(*options);
    });
}

}  // namespace hal::cli
