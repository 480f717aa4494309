// hal diff A B: two motions of one skeleton (captures, or scripts compiled in
// memory as hal compile does) compared as hal roundtrip compares a
// reconstruction with its capture — b against a, per DOF and overall, angles
// and FK joint positions (metrics/motion_diff.hpp, cli/error_report.hpp). The
// rates are brought together first: the higher-rate motion is taken at the
// lower rate's frame times, a script by compiling it at that rate, a capture
// by linear interpolation between its frames.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "analyzer/curves.hpp"
#include "cli/commands.hpp"
#include "cli/error_report.hpp"
#include "cli/load_motion.hpp"
#include "cli/motion_input.hpp"
#include "compiler/compile.hpp"
#include "cli/json_output.hpp"
#include "cli/problems.hpp"
#include "metrics/motion_diff.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct DiffOptions {
    std::string a, b, format = "text", dofs, action, method = "smooth", ends = "free-translations", asf;
    LoadOptions load;  // --skip (the inputs' --asf is `asf`, checked against them first)
    double fail_above = 0;
    bool fail_above_given = false, action_given = false, method_given = false, ends_given = false;
};

bool is_script(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".hal";
}

// What is wrong with the options before any input is read; empty when nothing.
std::string check_options(const DiffOptions& o) {
    if (o.fail_above_given && !(std::isfinite(o.fail_above) && o.fail_above >= 0))
        return "--fail-above must be 0 or more";
    if (!is_script(o.a) && !is_script(o.b)) {
        const char* given = o.action_given ? "--action" : o.method_given ? "--method" : o.ends_given ? "--ends" : nullptr;
        if (given) return fmt::format("{} is for .hal scripts: neither input is one", given);
    }
    if (!o.asf.empty() && format_of(o.a) != Format::amc && format_of(o.b) != Format::amc)
        return "--asf is for .amc captures: neither input is one";
    return {};
}

// An input as it was given (before any change of rate).
struct Input {
    std::string path;
    bool script = false;
    std::size_t frames = 0;
    double rate = 0;

    explicit Input(const MotionInput& in)
        : path(in.path), script(in.is_script), frames(in.motion.clip.frames), rate(in.motion.clip.rate()) {}
};

// "120 frames at 120 fps" ("script, ..." for a script).
std::string describe(const Input& in) {
    return fmt::format("{}{} frame{} at {:.6g} fps", in.script ? "script, " : "", in.frames, in.frames == 1 ? "" : "s",
                       in.rate);
}

struct Report {
    Input a, b;
    metrics::MotionDiff diff;
    metrics::SkeletonMatch match;
    char resampled = 0;        // 'a', 'b' or 0: which motion was brought to the other's rate
    bool compiled = false;     // ... by compiling it at that rate (else by interpolation)
};

void print_text(const Report& r) {
    const metrics::MotionDiff& d = r.diff;
    std::cout << fmt::format("a          {} ({})\n", r.a.path, describe(r.a));
    std::cout << fmt::format("b          {} ({})\n", r.b.path, describe(r.b));
    std::string how;
    if (r.resampled)
        how = r.compiled ? fmt::format("; {} compiled at this rate", r.resampled)
                         : fmt::format("; {} resampled: linear between its frames", r.resampled);
    if (d.frames_a != d.frames_b)
        how += fmt::format("; the common span (at this rate a has {} frames, b {})", d.frames_a, d.frames_b);
    std::cout << fmt::format("compared   {} frame{} at {:.6g} fps, {} DOF{}{}\n", d.error.frames,
                             d.error.frames == 1 ? "" : "s", 1 / d.frame_time, d.error.dofs.size(),
                             d.error.dofs.size() == 1 ? "" : "s", how);
    if (r.match.offsets_differ)
        std::cout << fmt::format("offsets    differ at {} joint{} (first '{}', by up to {:.4g} units): both motions are "
                                 "posed on a's bones\n",
                                 r.match.offsets_differ, r.match.offsets_differ == 1 ? "" : "s", r.match.first_offset,
                                 r.match.max_offset);
    print_error_text(std::cout, d.error);
}

Json input_json(const Input& in) {
    return {{"file", in.path}, {"script", in.script}, {"frames", in.frames}, {"rate", in.rate}};
}

// The report; with the problems when it is printed although the command fails
// (--fail-above).
void print_json_report(const Report& r, const Problems& problems) {
    const metrics::MotionDiff& d = r.diff;
    Json report = {{"a", input_json(r.a)},
                   {"b", input_json(r.b)},
                   {"frames", d.error.frames},
                   {"rate", 1 / d.frame_time},
                   {"resampled", r.resampled ? Json(std::string(1, r.resampled)) : Json(nullptr)},
                   {"resampling", !r.resampled ? Json(nullptr) : Json(r.compiled ? "compiled" : "linear")},
                   {"frames_a", d.frames_a},
                   {"frames_b", d.frames_b},
                   {"common_span", d.frames_a != d.frames_b},
                   {"offsets_differ", r.match.offsets_differ},
                   {"first_offset", r.match.offsets_differ ? Json(r.match.first_offset) : Json(nullptr)},
                   {"max_offset", r.match.max_offset}};
    add_error_json(report, d.error);
    if (problems.count()) add_problems(report, problems.objects());
    print_json(report);
}

// Every problem goes to `problems`: a problem of one input names it, one of
// the options or of the pair names no file. With --format=json the caller
// prints them ({"a","b","errors","diagnostics"}) unless the report was
// printed (`printed`), with them in it.
int run_diff(const DiffOptions& o, Problems& problems, bool& printed) {
    if (std::string problem = check_options(o); !problem.empty()) {
        problems.error(problem);
        return status_usage;
    }
    MotionInputOptions load;
    load.load.asf = o.asf;
    load.load.skip = o.load.skip;
    load.action = o.action;
    load.compile.method = *compiler::method_from_name(o.method);
    load.compile.ends = *compiler::ends_from_name(o.ends);
    int status = status_ok;
    std::optional<MotionInput> a = load_motion_input(o.a, load, status, problems);
    if (!a) return status;
    std::optional<MotionInput> b = load_motion_input(o.b, load, status, problems);
    if (!b) return status;
    for (const MotionInput* in : {&*a, &*b})
        if (in->motion.clip.frames == 0) {
            problems.error(fmt::format("'{}' has no frames: nothing to compare", in->path), in->path);
            return status_diagnostics;
        }
    Report r{Input(*a), Input(*b), {}, metrics::match_skeletons(a->motion.skeleton, b->motion.skeleton, fmt::format("'{}'", o.a),
                                                     fmt::format("'{}'", o.b))};
    if (!r.match.mismatch.empty()) {
        problems.error(fmt::format("the skeletons differ: {}", r.match.mismatch));
        return status_diagnostics;
    }
    std::vector<analyzer::Dof> dofs;
    if (!o.dofs.empty()) {
        std::string error;
        std::optional<std::vector<analyzer::Dof>> selected = analyzer::select_dofs(a->motion.skeleton, o.dofs, error);
        if (!selected || selected->empty()) {
            problems.error(selected ? fmt::format("--dof '{}' selects no channel", o.dofs)
                                    : fmt::format("--dof: {}", error));
            return status_usage;
        }
        dofs = std::move(*selected);
    }
    // the rates: the higher-rate motion at the lower rate; a script is
    // compiled at it (its curves sampled there), a capture interpolated
    // (metrics::diff_motions)
    const double fa = a->motion.clip.frame_time, fb = b->motion.clip.frame_time;
    if (!metrics::same_rate(fa, fb)) {
        MotionInput& higher = fa < fb ? *a : *b;
        r.resampled = fa < fb ? 'a' : 'b';
        if (higher.is_script) {
            compiler::CompileOptions compile = load.compile;
            compile.rate = 1 / std::max(fa, fb);
            // files round their frame times (0.0166666667 for 1/60 s): a rate
            // that is one with a whole number is that number, so the script
            // keeps its last frame (floor(duration × rate) + 1 frames)
            if (double whole = std::round(compile.rate); whole >= 1 && metrics::same_rate(1 / whole, 1 / compile.rate))
                compile.rate = whole;
            higher.motion = compiler::compile_action(*higher.script, higher.script->actions.front(),
                                                     higher.motion.skeleton, compile);
            r.compiled = true;
        }
    }
    r.diff = metrics::diff_motions(a->motion, b->motion, dofs);
    int status_out = status_ok;
    if (o.fail_above_given && r.diff.error.max_angle > o.fail_above) {
        const auto worst = std::max_element(r.diff.error.dofs.begin(), r.diff.error.dofs.end(),
                                            [](const metrics::DofError& x, const metrics::DofError& y) {
                                                auto angle = [](const metrics::DofError& e) {
                                                    return e.kind == checked::ChannelKind::rotation ? e.max : -1.0;
                                                };
                                                return angle(x) < angle(y);
                                            });
        problems.error(fmt::format("the motions differ by up to {:.3f} deg ({}), more than --fail-above {:g}",
                                   r.diff.error.max_angle, worst->track, o.fail_above));
        status_out = status_diagnostics;
    }
    if (o.format == "json") print_json_report(r, problems);
    else print_text(r);
    printed = true;
    return status_out;
}

}  // namespace

void add_diff_command(CLI::App& app, int& status) {
    auto options = std::make_shared<DiffOptions>();
    CLI::App* sub = app.add_subcommand("diff", "Compare two motions of one skeleton: errors per DOF and overall, angles "
                                               "and joint positions");
    sub->add_option("a", options->a, "The first motion, the reference: a .hal script, a .bvh or an .amc file")
        ->required()
        ->type_name("MOTION");
    sub->add_option("b", options->b, "The second motion, compared with the first")->required()->type_name("MOTION");
    sub->add_option("--format", options->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    sub->add_option("--dof", options->dofs, "DOFs to compare (as for hal analyze; default: all)")->type_name("SELECTION");
    CLI::Option* fail = sub->add_option("--fail-above", options->fail_above,
                                        "Exit 1 when an angle differs by more than this on some frame (the max angle error)")
                            ->type_name("DEG");
    sub->add_option("--asf", options->asf, "The skeleton of the .amc inputs (default: the .asf beside each)")
        ->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* action = sub->add_option("--action", options->action, "The action of the .hal inputs (default: the first)")
                              ->type_name("NAME");
    CLI::Option* method = sub->add_option("--method", options->method, "Synthesis of the .hal inputs: smooth (default) or paper")
                              ->check(CLI::IsMember({"paper", "smooth"}));
    CLI::Option* ends = sub->add_option("--ends", options->ends,
                                        "Smooth synthesis's track ends: free-translations (default), rest or free")
                            ->check(CLI::IsMember({"rest", "free-translations", "free"}));
    sub->footer(
        "The skeletons must have the same joints, parents, channels, rotation orders and ASF axes (matched by name;\n"
        "the order of joints and channels may differ): otherwise the first joint or channel that differs is named.\n"
        "Offsets may differ: the report says so, and both motions are posed on a's bones.\n"
        "Rates within 1e-5 of each other are one. Otherwise the higher-rate motion is taken at the lower rate's\n"
        "frame times: a script compiled at that rate, a capture interpolated linearly between its frames (its\n"
        "rotations unwrapped). Motions of different lengths are compared over their common span.\n"
        "Errors of b against a, as hal roundtrip reports them (docs/error_metrics.md): per DOF (degrees, modulo\n"
        "whole turns, or length units), and per joint position through forward kinematics.\n"
        "Exit status: 0 compared, 1 an input has problems, the skeletons differ or --fail-above is exceeded,\n"
        "2 usage or I/O error.");
    sub->callback([options, fail, action, method, ends, &status] {
        options->fail_above_given = fail->count() > 0;
        options->action_given = action->count() > 0;
        options->method_given = method->count() > 0;
        options->ends_given = ends->count() > 0;
        Problems problems(std::cerr, options->format == "json");
        bool printed = false;
        status = run_diff(*options, problems, printed);
        // --format=json: the JSON carries every error
        if (problems.json() && problems.count() && !printed)
            print_json(Json{{"a", options->a}, {"b", options->b}, {"errors", problems.count()},
                            {"diagnostics", problems.objects()}});
    });
}

}  // namespace hal::cli
