// hal analyze IN [-o OUT.hal]: motion capture -> script. Several captures,
// folders or --list: a batch, analysed in parallel into a folder, with
// progress and a summary on standard error.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "analyzer/analyze.hpp"
#include "cli/analysis_options.hpp"
#include "cli/batch.hpp"
#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/motion_input.hpp"
#include "cli/progress.hpp"
#include "diagnostics/render.hpp"
#include "grammar/script_writer.hpp"
#include "measures/cycle_script.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

unsigned hardware_threads() { return std::max(std::thread::hardware_concurrency(), 1u); }

struct AnalyzeCommandOptions {
    std::vector<std::string> inputs;
    std::string output, list;
    LoadOptions load;
    double rate = 0;
    bool rate_given = false;
    std::string dofs;
    AnalysisOptions analysis_options;  // analysis_options.analysis: what analyze() is given
    int jobs = static_cast<int>(hardware_threads());
    bool quiet = false;
    bool cycles = false;                    // --cycles: one cycle and its repetition (docs/analyzer.md, "Cycles")
    measures::CyclesOptions cycle_options;  // --cycle-dof
};

// The options' values, checked; an empty string when they are all usable.
std::string check_options(AnalyzeCommandOptions& o) {
    if (o.rate_given) {
        if (std::string problem = rate_problem(o.rate); !problem.empty()) return problem;
        o.load.rate = o.rate;
    }
    if (std::string problem = finish_analysis_options(o.analysis_options); !problem.empty()) return problem;
    if (o.jobs < 1) return "--jobs must be at least 1";
    return {};
}

// `skeleton` as the script in `script_folder` (the current directory when
// empty) names it (path_reference: absolute when a relative path would climb
// to the root).
std::string skeleton_reference(const std::string& skeleton, const fs::path& script_folder) {
    return path_reference(skeleton, script_folder);
}

struct Outcome {
    int status = status_ok;
    std::string script;              // the text, when status is ok
    analyzer::AnalysisCounts counts;
    double dof_seconds = 0;          // dofs × the duration the atoms span
};

// Loads and analyses `input` for a script to be written in `script_folder`,
// reporting problems on `reports`.
Outcome analyze_capture(const AnalyzeCommandOptions& o, const std::string& input, const fs::path& script_folder,
                        std::ostream& reports) {
    Outcome outcome;
    std::optional<Loaded> loaded = load_motion(input, o.load, outcome.status, reports);
    if (!loaded) return outcome;
    if (loaded->format == Format::asf) {
        render_plain_error(reports, fmt::format("'{}' is a skeleton without motion: analyze its .amc", input));
        outcome.status = status_usage;
        return outcome;
    }
    const runtime::Motion& motion = loaded->motion;
    if (motion.clip.frames < 2) {
        render_plain_error(reports, fmt::format("'{}' has {} frame{}: analysis needs at least 2", input,
                                                motion.clip.frames, motion.clip.frames == 1 ? "" : "s"));
        outcome.status = status_diagnostics;
        return outcome;
    }
    if (std::string problem = cutoff_problem(o.analysis_options.analysis.lowpass.cutoff_hz, motion.clip.rate(), input);
        !problem.empty()) {
        render_plain_error(reports, problem);
        outcome.status = status_usage;
        return outcome;
    }
    std::vector<analyzer::Dof> dofs;
    if (!o.dofs.empty()) {
        std::string error;
        std::optional<std::vector<analyzer::Dof>> selected = analyzer::select_dofs(motion.skeleton, o.dofs, error);
        if (!selected || selected->empty()) {
            render_plain_error(reports, selected ? fmt::format("--dof '{}' selects no channel of '{}'", o.dofs, input)
                                                 : fmt::format("--dof: {}", error));
            outcome.status = status_usage;
            return outcome;
        }
        dofs = std::move(*selected);
    }
    analyzer::ScriptOrigin origin;
    origin.action = action_name(input);
    origin.source = input;
    origin.skeleton = skeleton_reference(loaded->format == Format::amc ? loaded->skeleton_path : input, script_folder);
    analyzer::Analysis analysis = analyzer::analyze(motion, dofs, o.analysis_options.analysis, origin);
    if (o.cycles) {
        std::string error;
        measures::CyclesProblem problem;
        std::optional<measures::Cycles> cycles =
            measures::cycles_of(motion, analysis.script, o.analysis_options.analysis, o.cycle_options, error, problem);
        if (!cycles) {
            render_plain_error(reports, problem == measures::CyclesProblem::dof
                                            ? fmt::format("--cycle-dof: {} (name the DOF whose minima part the "
                                                          "cycles, e.g. lThigh.Xrotation)", error)
                                            : fmt::format("'{}': {}", input, error));
            outcome.status = problem == measures::CyclesProblem::no_cycles ? status_diagnostics : status_usage;
            return outcome;
        }
        outcome.script = std::move(cycles->text);
    } else {
        outcome.script = write_script(analysis.script);
    }
    outcome.counts = analysis.counts;
    outcome.dof_seconds = static_cast<double>(analysis.counts.dofs) * static_cast<double>(motion.clip.frames - 1) *
                          motion.clip.frame_time;
    outcome.status = status_ok;
    return outcome;
}

Outcome analyze_guarded(const AnalyzeCommandOptions& o, const std::string& input, const fs::path& script_folder,
                        std::ostream& reports) {
    try {
        return analyze_capture(o, input, script_folder, reports);
    } catch (const std::exception& e) {
        render_plain_error(reports, fmt::format("'{}': internal error: {}", input, e.what()));
        Outcome failed;
        failed.status = status_usage;
        return failed;
    }
}

int run_one(const AnalyzeCommandOptions& o) {
    const std::string& input = o.inputs.front();
    std::string output = o.output;
    std::error_code ec;
    if (!output.empty() && fs::is_directory(output, ec))
        output = (fs::path(output) / fs::path(input).stem()).concat(".hal").string();
    if (format_of(output)) {
        render_plain_error(std::cerr, fmt::format("-o '{}' names a capture: the script is a .hal file", output));
        return status_usage;
    }
    fs::path folder = output.empty() ? fs::path() : fs::path(output).parent_path();
    Outcome outcome = analyze_guarded(o, input, folder, std::cerr);
    if (outcome.status != status_ok) return outcome.status;
    if (output.empty()) {
        std::cout << outcome.script << std::flush;
        if (!std::cout) {
            render_plain_error(std::cerr, "cannot write to standard output");
            return status_usage;
        }
        return status_ok;
    }
    std::string error;
    if (!write_file_atomically(output, outcome.script, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

struct FileResult {
    int status = status_ok;
    std::string reports;  // what loading or writing reported
    analyzer::AnalysisCounts counts;
    double dof_seconds = 0;
};


void print_summary(std::ostream& out, const std::vector<BatchFile>& files, const std::vector<FileResult>& results,
                   double seconds) {
    std::size_t failed = 0;
    analyzer::AnalysisCounts total;
    double dof_seconds = 0;
    for (const FileResult& r : results) {
        failed += r.status != status_ok;
        total.dofs += r.counts.dofs;
        total.atoms += r.counts.atoms;
        total.samples += r.counts.samples;
        dof_seconds += r.dof_seconds;
    }
    out << fmt::format("files      {} ({} succeeded, {} failed)\n", files.size(), files.size() - failed, failed);
    out << fmt::format("dofs       {}\n", total.dofs);
    out << fmt::format("atoms      {}\n", total.atoms);
    out << fmt::format("samples    {} (frames × dofs)\n", total.samples);
    out << fmt::format("atom rate  {:.4g} atoms per second per dof\n",
                       dof_seconds > 0 ? static_cast<double>(total.atoms) / dof_seconds : 0.0);
    out << fmt::format("wall time  {:.3g} s, {:.4g} files/s\n", seconds,
                       seconds > 0 ? static_cast<double>(files.size()) / seconds : 0.0);
    for (std::size_t i = 0, k = 0; i < files.size(); ++i)
        if (results[i].status != status_ok)
            out << fmt::format("failed ({} of {}): {}\n{}", ++k, failed, files[i].input, results[i].reports);
    for (std::size_t i = 0; i < files.size(); ++i)  // warnings of files that succeeded
        if (results[i].status == status_ok && !results[i].reports.empty())
            out << fmt::format("reported for {}:\n{}", files[i].input, results[i].reports);
}

int run_batch(const AnalyzeCommandOptions& o, std::vector<std::string> inputs) {
    if (o.output.empty()) {
        render_plain_error(std::cerr, "several inputs need -o DIR, the folder to write their scripts to");
        return status_usage;
    }
    std::error_code ec;
    if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec)) {
        render_plain_error(std::cerr, fmt::format("-o '{}' is a file: several inputs need a folder", o.output));
        return status_usage;
    }
    std::string error;
    std::optional<std::vector<BatchFile>> planned = plan_batch(inputs, o.output, error);
    if (!planned) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    const std::vector<BatchFile>& files = *planned;
    if (files.empty()) {
        render_plain_error(std::cerr, "no .bvh or .amc file in the inputs");
        return status_usage;
    }
    fs::create_directories(o.output, ec);
    if (ec) {
        render_plain_error(std::cerr, fmt::format("cannot create folder '{}': {}", o.output, ec.message()));
        return status_usage;
    }

    auto start = std::chrono::steady_clock::now();
    Progress progress(std::cerr, Progress::style_for(STDERR_FILENO, o.quiet), files.size());
    std::vector<FileResult> results(files.size());
    std::mutex folders;  // one thread at a time creates folders
    run_parallel(files.size(), static_cast<unsigned>(o.jobs), [&](std::size_t i) {
        const BatchFile& file = files[i];
        FileResult& result = results[i];
        progress.started(file.input);
        std::ostringstream reports;
        fs::path folder = fs::path(file.output).parent_path();
        {
            std::lock_guard lock(folders);
            std::error_code folder_ec;
            fs::create_directories(folder, folder_ec);
            if (folder_ec)
                render_plain_error(reports, fmt::format("cannot create folder '{}': {}", folder.string(),
                                                        folder_ec.message()));
        }
        Outcome outcome;
        if (reports.str().empty()) outcome = analyze_guarded(o, file.input, folder, reports);
        else outcome.status = status_usage;
        if (outcome.status == status_ok) {
            std::string write_error;
            if (!write_file_atomically(file.output, outcome.script, write_error)) {
                render_plain_error(reports, write_error);
                outcome.status = status_usage;
            }
        }
        result.status = outcome.status;
        result.reports = reports.str();
        if (outcome.status == status_ok) {
            result.counts = outcome.counts;
            result.dof_seconds = outcome.dof_seconds;
            progress.succeeded(file.input, outcome.counts.dofs, outcome.counts.atoms);
        } else {
            progress.failed(file.input, result.reports);
        }
    });
    progress.finish();
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_summary(std::cerr, files, results, seconds);
    int status = status_ok;
    for (const FileResult& r : results) status = std::max(status, r.status);
    return status;
}

int run_analyze(AnalyzeCommandOptions& o) {
    if (std::string problem = check_options(o); !problem.empty()) {
        render_plain_error(std::cerr, problem);
        return status_usage;
    }
    std::string error;
    std::optional<std::vector<std::string>> gathered = inputs_and_list(o.inputs, o.list, error);
    if (!gathered) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    std::vector<std::string> inputs = std::move(*gathered);
    if (inputs.empty()) {
        render_plain_error(std::cerr, o.list.empty() ? "give a capture, a folder or --list FILE"
                                                     : fmt::format("--list '{}' names no file", o.list));
        return status_usage;
    }
    std::error_code ec;
    if (o.list.empty() && inputs.size() == 1 && !fs::is_directory(inputs[0], ec)) return run_one(o);
    return run_batch(o, std::move(inputs));
}

std::string dof_help() {
    std::string help =
        "DOFs to analyse, comma-separated (default: all): groups, joints (all their channels)\n"
        "or JOINT.CHANNEL (Hips.Xrotation, rfemur.rx; channels in BVH or ASF spelling). Groups:";
    std::size_t width = 0;
    for (const analyzer::DofGroup& g : analyzer::dof_groups()) width = std::max(width, g.name.size());
    for (const analyzer::DofGroup& g : analyzer::dof_groups())
        help += fmt::format("\n  {:{}}  {}", g.name, width, g.description);
    return help;
}

}  // namespace

void add_analyze_command(CLI::App& app, int& status) {
    auto options = std::make_shared<AnalyzeCommandOptions>();
    CLI::App* sub = app.add_subcommand(
        "analyze", "Analyse motion capture into a script: BVH or AMC, one file or a batch of files and folders");
    sub->add_option("inputs", options->inputs, "A .bvh or .amc file; several files or folders make a batch")
        ->type_name("IN");
    sub->add_option("-o,--output", options->output,
                    "The script to write (default: standard output); for a batch, the folder to write to")
        ->type_name("OUT");
    sub->add_option("--list", options->list,
                    "Analyse the files (or folders) a file lists, one path a line ('#' starts a comment line)")
        ->type_name("FILE");
    sub->add_option("--asf", options->load.asf, "The skeleton of AMC inputs (default: the .asf beside each)")
        ->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* rate = sub->add_option("--rate", options->rate,
                                        "Frame rate to use instead of the input's (AMC: 120 by default)")
                            ->type_name("FPS");
    sub->add_option("--dof", options->dofs, dof_help())->type_name("SELECTION");
    add_analysis_options(sub, options->analysis_options);
    sub->add_option("-j,--jobs", options->jobs,
                    fmt::format("Files analysed at once in a batch (default: the hardware threads, {} here)",
                                hardware_threads()))
        ->type_name("N");
    sub->add_flag("-q,--quiet", options->quiet, "No progress on standard error during a batch");
    CLI::Option* cycles = sub->add_flag(
        "--cycles", options->cycles,
        "A periodic capture (a walk) as one cycle and its repetition: 'play lead_in', 'then cycle repeat N',\n"
        "'then tail', cycles whose words differ written out (notation 2; 'hal expand' gives the flat script)");
    sub->add_option("--cycle-dof", options->cycle_options.cycle_dof,
                    "With --cycles: the DOF whose minima part the cycles (default: hip-flexion, the left hip's flexion\n"
                    "found from the skeleton: lfemur.rx for CMU's ASF, whose minima are its flexion maxima;\n"
                    "lThigh.Xrotation in its daz BVHs)")
        ->type_name("DOF")
        ->needs(cycles);
    sub->footer(
        "One capture: its script goes to -o FILE, or to standard output. A batch (several inputs, a folder, or\n"
        "--list): folders are searched for .bvh and .amc files, and each script goes to -o DIR with the path\n"
        "the capture has in its folder and the extension .hal (a file given directly: DIR/NAME.hal). Files are\n"
        "analysed in parallel, each on its own: one that fails is reported and the others are still written.\n"
        "Progress goes to standard error, then a summary with every failure and its reason.\n"
        "The script names its skeleton (the BVH itself, or the AMC's ASF) relative to its own folder, so that\n"
        "'hal check' finds it. Scripts are written whole or not at all.\n"
        "--cycles needs at least two cycles (three minima of --cycle-dof, a period apart); with fewer, or when no\n"
        "DOF repeats its word from cycle to cycle, it writes nothing and exits with status 1.\n"
        "Exit status: 0 success, 1 an input has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_analyze(*options);
    });
}

}  // namespace hal::cli
