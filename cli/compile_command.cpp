// hal compile SCRIPT -o OUT.bvh|OUT.amc: make a script move. The script's
// skeleton (a BVH, or an ASF for AMC output too) gets a clip of the action's
// curves, one quartic per atom (compiler/compile.hpp), sampled at the
// script's rate or --rate.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "analyzer/curves.hpp"
#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/script_front_end.hpp"
#include "cli/write_motion.hpp"
#include "compiler/compile.hpp"
#include "diagnostics/render.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::cli {
namespace {

struct CompileCommandOptions {
    std::string script, output, action, method = "smooth", ends = "free-translations";
    double rate = 0, max_frames = compiler::default_max_frames;
    bool rate_given = false;
};

// A warning when the compiled motion puts a foot (an ankle, the joints below
// it and their end sites, analyzer::leg_joints) more than a tenth of the
// skeleton's standing height below the ground plane, y = 0 (Y is up): the
// usual sign of a root translation the script does not name, which keeps the
// joint's OFFSET (docs/compiler.md, "Rest values").
void warn_below_ground(const std::string& script_path, const runtime::Motion& motion, const runtime::Motion& file) {
    const runtime::Skeleton& s = motion.skeleton;
    std::vector<bool> foot(s.joints.size(), false);
    for (const analyzer::LegJoints& leg : analyzer::leg_joints(s)) foot[leg.ankle] = true;
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (int p = s.joints[j].parent; p >= 0 && foot[p]) foot[j] = true;  // parents come first
    std::vector<int> site_joint;  // the joint of each end site, in Pose::end_sites order
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (s.joints[j].end_site) site_joint.push_back(static_cast<int>(j));
    const double height = runtime::rest_extent(s).y();
    double lowest = -0.1 * height;
    std::optional<std::pair<std::size_t, int>> at;  // frame, joint
    runtime::ForwardKinematics fk(s);
    runtime::Pose pose;
    for (std::size_t f = 0; f < motion.clip.frames; ++f) {
        fk.pose(motion.clip.frame(f), pose);
        for (std::size_t j = 0; j < s.joints.size(); ++j)
            if (foot[j] && pose.joints[j].y() < lowest) lowest = pose.joints[j].y(), at = {f, static_cast<int>(j)};
        for (std::size_t e = 0; e < site_joint.size(); ++e)
            if (foot[site_joint[e]] && pose.end_sites[e].y() < lowest) lowest = pose.end_sites[e].y(), at = {f, site_joint[e]};
    }
    if (!at) return;
    std::string hint;
    const runtime::Joint& root = s.joints.front();
    for (std::size_t c = 0; c < root.channels.size(); ++c)
        if (root.channels[c] == runtime::ChannelType::Yposition && file.clip.frames > 0 && file.clip.frame(0)[c] > 0)
            hint = fmt::format(": does the script give the root its height? ({}.Yposition = {:g} in the skeleton file's "
                               "first frame)", root.name, file.clip.frame(0)[c]);
    std::cerr << fmt::format("hal: warning: '{}': {} is {:.4g} units below the ground (y = 0) at frame {}{}\n", script_path,
                             s.joints[at->second].name, -lowest, at->first, hint);
}

int run_compile(const CompileCommandOptions& o) {
    std::optional<Format> target = format_of(o.output);
    if (target != Format::bvh && target != Format::amc) {
        render_plain_error(std::cerr, fmt::format("'{}': the output must be a .bvh or .amc file", o.output));
        return status_usage;
    }
    if (o.rate_given) {
        if (std::string problem = rate_problem(o.rate); !problem.empty()) {
            render_plain_error(std::cerr, problem);
            return status_usage;
        }
    }
    if (!(o.max_frames >= 1)) {
        render_plain_error(std::cerr, "--max-frames must be at least 1");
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
    options.rate = o.rate_given ? o.rate : 0;
    if (!within_frame_limit(*script, o.script, options, o.max_frames, " (--max-frames raises the limit)"))
        return status_usage;
    runtime::Motion motion = compiler::compile_action(*script, script->actions.front(), skeleton->motion.skeleton, options);
    warn_below_ground(o.script, motion, skeleton->motion);
    return write_motion(o.output, *target, motion, o.output, skeleton_path->string());
}

}  // namespace

void add_compile_command(CLI::App& app, int& status) {
    auto options = std::make_shared<CompileCommandOptions>();
    CLI::App* sub = app.add_subcommand("compile", "Compile a script to motion: its skeleton moved by its curves (BVH, or AMC)");
    sub->add_option("script", options->script, "The .hal script ('-' reads standard input)")->required()->type_name("FILE");
    sub->add_option("-o,--output", options->output, "The .bvh or .amc file to write (format from the extension)")->required()->type_name("FILE");
    sub->add_option("--method", options->method, "Synthesis: smooth (whole track, C2; default) or paper (one quartic per atom)")
        ->check(CLI::IsMember({"paper", "smooth"}));
    sub->add_option("--ends", options->ends,
                    "Smooth synthesis's track ends: free-translations (default; translation tracks need not start or\n"
                    "end at rest), rest (every track starts from rest and comes to rest, as the paper's synthesis) or\n"
                    "free (no track needs to)")
        ->check(CLI::IsMember({"rest", "free-translations", "free"}));
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate of the output (default: the script's)")
                            ->type_name("FPS");
    sub->add_option("--max-frames", options->max_frames,
                    "Refuse to write more frames than this, before allocating them (default: 1000000)")
        ->type_name("N");
    sub->add_option("--action", options->action, "The action to compile (default: the first); what it plays is expanded\n"
                                                  "first (what 'hal expand' prints)")
        ->type_name("NAME");
    sub->footer("The script must check, with its skeleton ('skeleton' line, relative to the script; to the\n"
                "current folder for '-'): a BVH, or an ASF (then .amc output works too). DOFs the action does not\n"
                "name keep their rest value.\n"
                "The output is written whole or not at all.\n"
                "Exit status: 0 success, 1 the script has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_compile(*options);
    });
}

}  // namespace hal::cli
