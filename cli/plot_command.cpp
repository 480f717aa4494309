// hal plot INPUT --track NAME... -o FIG.svg|png: the curves of chosen tracks
// over time, their atoms coloured by kineteme (figures/track_plot.hpp). A
// script is compiled in memory as hal compile does and its curves are drawn
// with its atoms; a capture is analysed as hal analyze does, and its
// filtered curve (the analyzer's low-pass) is drawn with the atoms found on
// it, the raw curve beside it. Prints what it drew (each track's atoms,
// borders and values); the figure is written whole or not at all.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "analyzer/curves.hpp"
#include "analyzer/lowpass.hpp"
#include "cli/commands.hpp"
#include "cli/figure_output.hpp"
#include "cli/load_motion.hpp"
#include "cli/motion_input.hpp"
#include "compiler/compile.hpp"
#include "diagnostics/render.hpp"
#include "figures/track_plot.hpp"
#include "plot/canvas.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

// At most this many panels in one figure.
constexpr std::size_t max_tracks = 24;
constexpr double max_width = 4000, max_height = 8000;

struct PlotCommandOptions {
    std::string input, output, action, method = "smooth", ends = "free-translations";
    std::vector<std::string> tracks;
    LoadOptions load;
    double rate = 0;
    double width = 900, height = 0;  // points; height 0: figures::track_plot_default_height
    // given on the command line (script-only and capture-only options are checked against the input)
    bool action_given = false, method_given = false, ends_given = false, asf_given = false, rate_given = false,
         height_given = false;
};

bool is_script(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".hal";
}

// What is wrong with the options before any input is read; empty when nothing.
std::string check_options(const PlotCommandOptions& o) {
    if (!(std::isfinite(o.width) && o.width >= figures::track_plot_min_width && o.width <= max_width))
        return fmt::format("--width must be from {:g} to {:g} points", figures::track_plot_min_width, max_width);
    if (o.height_given && !(std::isfinite(o.height) && o.height > 0 && o.height <= max_height))
        return fmt::format("--height must be above 0 and at most {:g} points", max_height);
    if (o.rate_given)
        if (std::string problem = rate_problem(o.rate); !problem.empty()) return problem;
    if (is_script(o.input)) {
        if (o.asf_given) return fmt::format("--asf is for an .amc capture: '{}' is a script", o.input);
    } else {
        const char* given = o.action_given ? "--action" : o.method_given ? "--method" : o.ends_given ? "--ends" : nullptr;
        if (given) return fmt::format("{} is for a .hal script: '{}' is a capture", given, o.input);
        if (o.asf_given && format_of(o.input) != Format::amc)
            return fmt::format("--asf is for an .amc capture: '{}' is not one", o.input);
    }
    return {};
}

// The DOFs the --track values name, in the order written (a joint's or a
// group's channels in the skeleton's order), each once; nullopt after
// reporting.
std::optional<std::vector<analyzer::Dof>> selected_dofs(const PlotCommandOptions& o, const runtime::Skeleton& skeleton) {
    std::vector<analyzer::Dof> dofs;
    for (const std::string& value : o.tracks) {
        std::string error;
        // the whole value first (its empty items are errors), then item by item, in the order written
        if (!analyzer::select_dofs(skeleton, value, error)) {
            render_plain_error(std::cerr, fmt::format("--track: {}", error));
            return std::nullopt;
        }
        for (std::size_t at = 0; at <= value.size();) {
            const std::size_t comma = std::min(value.find(',', at), value.size());
            const std::string item = value.substr(at, comma - at);
            at = comma + 1;
            std::optional<std::vector<analyzer::Dof>> some = analyzer::select_dofs(skeleton, item, error);
            if (!some || some->empty()) {
                render_plain_error(std::cerr, some ? fmt::format("--track '{}' selects no channel of '{}'", item, o.input)
                                                   : fmt::format("--track: {}", error));
                return std::nullopt;
            }
            for (analyzer::Dof& d : *some)
                if (std::none_of(dofs.begin(), dofs.end(), [&](const analyzer::Dof& e) { return e.column == d.column; }))
                    dofs.push_back(std::move(d));
        }
    }
    if (dofs.size() > max_tracks) {
        render_plain_error(std::cerr, fmt::format("--track selects {} channels: a plot shows at most {} (name fewer)",
                                                  dofs.size(), max_tracks));
        return std::nullopt;
    }
    return dofs;
}

std::vector<double> column(const runtime::Clip& clip, std::size_t c) {
    std::vector<double> values(clip.frames);
    for (std::size_t f = 0; f < clip.frames; ++f) values[f] = clip.at(f, c);
    return values;
}

// The track of `script`'s (only) action that drives `dof`, if any.
const checked::Track* track_of(const checked::Script& script, const runtime::Skeleton& skeleton, const analyzer::Dof& dof) {
    for (const checked::Track& t : script.actions.front().tracks) {
        std::string error;
        if (std::optional<std::size_t> c = compiler::column_of(skeleton, t, error); c && *c == dof.column) return &t;
    }
    return nullptr;
}

std::string seconds_text(double s) { return fmt::format("{:.6g}", s); }

// One line of the summary: what the panel shows.
std::string describe(const figures::TrackPanel& p) {
    if (!p.track) return fmt::format("track    {}: not in the action (its rest value {:g})\n", p.name, p.curve.front());
    const checked::Track& t = *p.track;
    if (t.form == checked::TrackForm::constant) return fmt::format("track    {}: constant {:g}\n", p.name, t.initial);
    std::string word, borders = "0", values = fmt::format("{:g}", t.initial);
    double frames = 0, value = t.initial;
    for (const checked::Atom& a : t.atoms) {
        frames += a.frames;
        value += a.displacement;
        word += fmt::format("{}{}", word.empty() ? "" : " ", to_char(a.kineteme));
        borders += " " + seconds_text(frames / p.track_rate);
        values += fmt::format(" {:g}", value);
    }
    return fmt::format("track    {}: {} atom{}, {}; borders {} s; values {}\n", p.name, t.atoms.size(),
                       t.atoms.size() == 1 ? "" : "s", word, borders, values);
}

int run_plot(PlotCommandOptions o) {
    if (!check_figure_path(o.output)) return status_usage;
    if (std::string problem = check_options(o); !problem.empty()) {
        render_plain_error(std::cerr, problem);
        return status_usage;
    }
    const bool script = is_script(o.input);
    MotionInputOptions in;
    if (o.rate_given && !script) in.load.rate = o.rate;
    in.load.asf = o.load.asf;
    in.compile.method = *compiler::method_from_name(o.method);
    in.compile.ends = *compiler::ends_from_name(o.ends);
    in.compile.rate = script && o.rate_given ? o.rate : 0;
    in.action = o.action;
    in.analyse = !script;
    int status = status_ok;
    std::optional<MotionInput> input = load_motion_input(o.input, in, status);
    if (!input) return status;
    const runtime::Motion& motion = input->motion;
    std::optional<std::vector<analyzer::Dof>> dofs = selected_dofs(o, motion.skeleton);
    if (!dofs) return status_usage;
    const double min_height = figures::track_plot_min_height(dofs->size());
    if (!o.height_given) o.height = figures::track_plot_default_height(dofs->size());  // at most 3746 (24 tracks)
    if (o.height < min_height) {
        render_plain_error(std::cerr, fmt::format("--height {:g} is too small for {} track{}: at least {:g} points",
                                                  o.height, dofs->size(), dofs->size() == 1 ? "" : "s", min_height));
        return status_usage;
    }

    const checked::Script& analysis = *input->script;
    const double rate = script ? (in.compile.rate > 0 ? in.compile.rate : analysis.rate) : motion.clip.rate();
    const analyzer::AnalyzeOptions analysis_options = analyze_defaults();
    const std::string filter =
        analysis_options.cutoff.per_dof
            ? fmt::format("low-pass per DOF, {:g} to {:g} Hz", analysis_options.cutoff.min_hz, analysis_options.cutoff.max_hz)
            : fmt::format("low-pass {:g} Hz", analysis_options.lowpass.cutoff_hz);
    figures::TrackPlot plot;
    const std::string name = fs::path(o.input).filename().string();
    std::string summary;
    const double seconds = static_cast<double>(motion.clip.frames - 1) / rate;
    if (script) {
        const std::string method =
            o.method == "smooth" ? fmt::format("smooth synthesis ({} ends)", o.ends) : std::string("paper synthesis");
        plot.title = fmt::format("{}: action {}, {}, {:g} fps", name, analysis.actions.front().name, method, rate);
        plot.curve_label = fmt::format("compiled curve ({})", o.method);
        summary = fmt::format("input    {}: action {}, {}, {} frame{} at {:g} fps ({} s)\n", o.input,
                              analysis.actions.front().name, method, motion.clip.frames,
                              motion.clip.frames == 1 ? "" : "s", rate, seconds_text(seconds));
    } else {
        plot.title = fmt::format("{}: {} frames at {:.6g} fps, analysed as hal analyze does ({})", name,
                                 motion.clip.frames, rate, filter);
        plot.curve_label = fmt::format("filtered curve ({})", filter);
        plot.raw_label = "raw capture";
        summary = fmt::format("input    {}: {} frames at {:.6g} fps ({} s), analysed as hal analyze does ({})\n",
                              o.input, motion.clip.frames, rate, seconds_text(seconds), filter);
    }
    std::vector<analyzer::Curve> curves = analyzer::curves_of(motion, *dofs);
    for (std::size_t i = 0; i < dofs->size(); ++i) {
        const analyzer::Dof& dof = (*dofs)[i];
        figures::TrackPanel panel;
        panel.name = dof.name();
        panel.kind = dof.kind;
        panel.curve_rate = rate;
        if (script) {
            panel.curve = column(motion.clip, dof.column);  // as compiled
        } else {
            panel.raw = std::move(curves[i].values);  // unwrapped, as the analyzer reads it
            const analyzer::LowpassOptions lowpass = analyzer::lowpass_for(panel.raw, rate, analysis_options);
            panel.curve = analyzer::lowpass(panel.raw, rate, lowpass);
            panel.name += fmt::format(" ({:g} Hz)", lowpass.cutoff_hz);
        }
        if (const checked::Track* t = track_of(analysis, motion.skeleton, dof)) {
            panel.track = *t;
            panel.track_rate = analysis.rate;
        }
        summary += describe(panel);
        plot.panels.push_back(std::move(panel));
    }

    const figures::TrackPlotLayout layout = figures::track_plot_layout(plot, o.width, o.height);
    {
        plot::Canvas canvas(layout.width, layout.height);
        figures::draw_track_plot(canvas, plot, layout);
        if (int written = write_figure(canvas, o.output); written != status_ok) return written;
    }
    std::cout << summary << fmt::format("figure   {}\n", o.output);
    return status_ok;
}

}  // namespace

void add_plot_command(CLI::App& app, int& status) {
    auto options = std::make_shared<PlotCommandOptions>();
    CLI::App* sub = app.add_subcommand(
        "plot", "Plot tracks over time, atoms coloured by kineteme: a script's compiled curves, or a capture's analysis");
    sub->add_option("input", options->input, "A .hal script (compiled in memory), or a .bvh or .amc capture (analysed)")
        ->required()
        ->type_name("FILE");
    sub->add_option("--track", options->tracks,
                    "The tracks to plot, one panel each, as 'hal analyze --dof' names them: JOINT.CHANNEL\n"
                    "(LeftKnee.Xrotation, rtibia.rx), a joint (all its channels), a group (lower-body, upper-body,\n"
                    "rotations, all, hip-flexion); several names, or comma-separated ones, or --track again")
        ->required()
        ->type_name("NAME");
    sub->add_option("-o,--output", options->output, "The figure: a .svg or .png file")->required()->type_name("FIG");
    sub->add_option("--action", options->action, "A script's action to plot (default: the first)")->type_name("NAME");
    sub->add_option("--method", options->method,
                    "A script's synthesis: smooth (default) or paper, as 'hal compile --method'")
        ->check(CLI::IsMember({"paper", "smooth"}));
    sub->add_option("--ends", options->ends,
                    "A script's smooth track ends: free-translations (default), rest or free, as 'hal compile --ends'")
        ->check(CLI::IsMember({"rest", "free-translations", "free"}));
    sub->add_option("--asf", options->load.asf, "An AMC capture's skeleton (default: the .asf beside it)")
        ->type_name("FILE");
    add_skip_option(sub, options->load);
    sub->add_option("--rate", options->rate,
                    "A capture's frame rate (overrides the file's; AMC: 120 by default); a script's sampling rate\n"
                    "(default: the script's)")
        ->type_name("FPS");
    sub->add_option("--width", options->width, "The figure's width in points (default: 900; 400 to 4000)")
        ->type_name("PT");
    sub->add_option("--height", options->height,
                    "The figure's height in points (default: 98 + 152 per track; at least 98 + 82 per track)")
        ->type_name("PT");
    sub->footer(
        "A script is checked and compiled as 'hal compile' does (its skeleton from its 'skeleton' line) and\n"
        "its compiled curves drawn with its atoms. A capture is analysed as 'hal analyze' does (its defaults):\n"
        "the filtered curve is drawn with the atoms found on it, the raw curve beside it. Each atom is\n"
        "coloured by its kineteme (B blue, G green, R red, Y yellow, H hold grey), its borders dashed, the\n"
        "value at each border labelled. Prints each track's atoms, borders and values.\n"
        "The figure is written whole or not at all.\n"
        "Exit status: 0 success, 1 the input has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, sub, &status] {
        PlotCommandOptions o = *options;
        o.action_given = sub->count("--action") > 0;
        o.method_given = sub->count("--method") > 0;
        o.ends_given = sub->count("--ends") > 0;
        o.asf_given = sub->count("--asf") > 0;
        o.rate_given = sub->count("--rate") > 0;
        o.height_given = sub->count("--height") > 0;
        status = run_plot(std::move(o));
        // the figure is written: free cairo's and fontconfig's caches (plot/canvas.hpp)
        plot::release_caches();
    });
}

}  // namespace hal::cli
