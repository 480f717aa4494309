// hal measure: the paper's principles measured on a capture (issue 6,
// docs/measures.md), one subcommand each:
//   hal measure cvi CAPTURE --joint J -o FIG   the CVI graph of one joint (Fig. 4)
//   hal measure views CAPTURE [-o FIG]         external vs internal over joints (Fig. 5)
// (and reproducibility, selectivity: cli/measure_tables_command.cpp; -o is
// the figure in all four)
// Both put a ring of virtual cameras around the box of every joint's
// trajectory (measures/camera_ring.hpp) and measure with the library's
// defaults. A figure is written whole or not at all; nothing is printed when
// it cannot be.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "analyzer/curves.hpp"
#include "cli/commands.hpp"
#include "cli/figure_output.hpp"
#include "cli/load_motion.hpp"
#include "diagnostics/closest_name.hpp"
#include "cli/json_output.hpp"
#include "cli/problems.hpp"
#include "figures/cvi_graph.hpp"
#include "figures/views_chart.hpp"
#include "measures/view_invariance.hpp"
#include "plot/canvas.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct RingArguments {
    std::size_t cameras = 8;
    double radius = 0, height = 0;
};

struct CviCommandOptions {
    std::string input, joint, representation = "internal", output, format = "text";
    int states = 4;
    RingArguments ring;
    LoadOptions load;
};

struct ViewsCommandOptions {
    std::string input, joints, output, format = "text";  // joints empty: the legs' (analyzer::leg_joints)
    RingArguments ring;
    LoadOptions load;
};

std::string check_ring(const RingArguments& r) {
    if (r.cameras < 1 || r.cameras > 360) return "--cameras must be 1 to 360";
    if (!(std::isfinite(r.radius) && r.radius >= 0)) return "--radius must be 0 (automatic) or more";
    if (!std::isfinite(r.height)) return "--height must be a number";
    return {};
}

// A capture with motion, or nullopt after reporting (status set).
std::optional<Loaded> load_capture(const std::string& input, const LoadOptions& load, int& status, Problems& problems) {
    std::optional<Loaded> loaded = load_motion(input, load, status, problems);
    if (!loaded) return std::nullopt;
    if (loaded->format == Format::asf || loaded->motion.clip.frames < 2) {
        problems.error(fmt::format("'{}' has no motion to measure (at least 2 frames)", input), input);
        status = loaded->format == Format::asf ? status_usage : status_diagnostics;
        return std::nullopt;
    }
    return loaded;
}

// The poses of a capture, and the ring around the box of all its joints.
struct Scene {
    std::vector<runtime::Pose> poses;
    measures::CameraRing ring;
};

Scene make_scene(const runtime::Motion& motion, const RingArguments& r) {
    Scene s;
    s.poses = runtime::poses(motion);
    std::vector<measures::Trajectory> all;
    for (std::size_t j = 0; j < motion.skeleton.joints.size(); ++j)
        all.push_back(measures::joint_trajectory(s.poses, static_cast<int>(j)));
    measures::CameraRingOptions options;
    options.count = r.cameras;
    options.radius = r.radius;
    options.height = r.height;
    s.ring = measures::camera_ring(all, options);
    return s;
}

// One joint's functions in every view of the ring, for one representation.
// nullopt with `error` set when the joint is unknown or has no limb angle.
std::optional<std::vector<measures::ViewFunction>> view_functions(const runtime::Motion& motion, const Scene& scene,
                                                                  const std::string& joint, bool internal,
                                                                  std::string& error) {
    const int index = motion.skeleton.find(joint);
    if (index < 0) {
        std::vector<std::string> names;
        for (const runtime::Joint& j : motion.skeleton.joints) names.push_back(j.name);
        std::optional<std::string> guess = closest_name(joint, names);
        error = guess ? fmt::format("unknown joint '{}' (did you mean '{}'?)", joint, *guess)
                      : fmt::format("unknown joint '{}'", joint);
        return std::nullopt;
    }
    std::vector<measures::ViewFunction> views;
    if (internal) {
        std::optional<measures::LimbJoints> limb = measures::limb_joints(motion.skeleton, joint);
        if (!limb) {
            error = fmt::format("joint '{}' has no limb angle (it is the root, or has several children)", joint);
            return std::nullopt;
        }
        measures::Limb points = measures::limb_trajectories(motion.skeleton, scene.poses, *limb);
        for (const measures::Camera& c : scene.ring.cameras) views.push_back(measures::internal_function(c, points));
    } else {
        measures::Trajectory points = measures::joint_trajectory(scene.poses, index);
        for (const measures::Camera& c : scene.ring.cameras)
            views.push_back(measures::external_function(c, points, motion.clip.rate()));
    }
    return views;
}

std::string clip_name(const std::string& input) { return fs::path(input).stem().string(); }

// Every problem goes to `problems`, naming the input (or the figure); with
// --format=json the caller prints them as a file object.
int run_cvi(const CviCommandOptions& o, Problems& problems) {
    if (std::string problem = check_ring(o.ring); !problem.empty()) {
        problems.error(problem, o.input);
        return status_usage;
    }
    if (!check_figure_path(o.output, problems)) return status_usage;
    int status = status_ok;
    std::optional<Loaded> loaded = load_capture(o.input, o.load, status, problems);
    if (!loaded) return status;
    const runtime::Motion& motion = loaded->motion;
    Scene scene = make_scene(motion, o.ring);
    std::string error;
    const bool internal = o.representation == "internal";
    auto views = view_functions(motion, scene, o.joint, internal, error);
    if (!views) {
        problems.error(error, o.input);
        return status_usage;
    }
    const measures::StateSystem system = o.states == 2 ? measures::StateSystem::two : measures::StateSystem::four;
    const measures::Cvi cvi = measures::cvi(*views, motion.clip.rate(), system);

    figures::CviGraph graph{&cvi, motion.clip.rate(), scene.ring.angles_degrees, clip_name(o.input), o.joint,
                            o.representation};
    const figures::CviLayout layout = figures::cvi_layout(cvi, motion.clip.rate());
    {
        plot::Canvas canvas(layout.width, layout.height);
        figures::draw_cvi_graph(canvas, graph, layout);
        if (int written = write_figure(canvas, o.output, problems); written != status_ok) return written;
    }
    if (o.format == "json") {
        Json compactness = Json::array();
        for (std::size_t v = 0; v < cvi.views; ++v) compactness.push_back(cvi.compactness[v]);
        print_json({{"file", o.input},
                    {"frames", motion.clip.frames},
                    {"rate", motion.clip.rate()},
                    {"joint", o.joint},
                    {"representation", o.representation},
                    {"states", o.states},
                    {"cameras", cvi.views},
                    {"radius", scene.ring.radius},
                    {"height", scene.ring.height},
                    {"mean_invariance", cvi.mean_invariance},
                    {"mean_compactness", cvi.mean_compactness},
                    {"compactness", std::move(compactness)},
                    {"figure", o.output}});
    } else {
        std::cout << fmt::format("file             {} ({} frames at {:.6g} fps)\n", o.input, motion.clip.frames,
                                 motion.clip.rate());
        std::cout << fmt::format("joint            {}, {} representation, {}-state system\n", o.joint,
                                 o.representation, o.states);
        std::cout << fmt::format("cameras          {}, radius {:.4g}, height {:.4g}\n", cvi.views, scene.ring.radius,
                                 scene.ring.height);
        std::cout << (std::isfinite(cvi.mean_invariance)
                          ? fmt::format("view-invariance  mean {:.3f}\n", cvi.mean_invariance)
                          : std::string("view-invariance  none: no view has a state at any frame\n"));
        std::cout << (std::isfinite(cvi.mean_compactness)
                          ? fmt::format("compactness      mean {:.2f} segments per view\n", cvi.mean_compactness)
                          : std::string("compactness      none: no view has segments\n"));
        std::cout << fmt::format("figure           {}\n", o.output);
    }
    return status_ok;
}

std::vector<std::string> split_joints(const std::string& list) {
    std::vector<std::string> joints;
    std::stringstream in(list);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) joints.push_back(item);
    return joints;
}

// As run_cvi.
int run_views(const ViewsCommandOptions& o, Problems& problems) {
    if (std::string problem = check_ring(o.ring); !problem.empty()) {
        problems.error(problem, o.input);
        return status_usage;
    }
    std::vector<std::string> joints = split_joints(o.joints);
    if (joints.empty() && !o.joints.empty()) {
        problems.error("--joints names no joint", o.input);
        return status_usage;
    }
    if (!check_figure_path(o.output, problems)) return status_usage;
    int status = status_ok;
    std::optional<Loaded> loaded = load_capture(o.input, o.load, status, problems);
    if (!loaded) return status;
    const runtime::Motion& motion = loaded->motion;
    if (joints.empty()) {  // the legs' hips, knees and ankles, found from the skeleton's shape
        const std::vector<analyzer::LegJoints> legs = analyzer::leg_joints(motion.skeleton);
        for (int analyzer::LegJoints::*which : {&analyzer::LegJoints::hip, &analyzer::LegJoints::knee,
                                                &analyzer::LegJoints::ankle})
            for (const analyzer::LegJoints& leg : legs) joints.push_back(motion.skeleton.joints[leg.*which].name);
        if (joints.empty()) {
            problems.error(fmt::format("'{}' has no legs to measure: name joints with --joints", o.input), o.input);
            return status_usage;
        }
    }
    const double rate = motion.clip.rate();
    Scene scene = make_scene(motion, o.ring);
    std::vector<figures::ViewsRow> rows;
    for (const std::string& joint : joints) {
        figures::ViewsRow row{joint};
        for (int internal = 0; internal < 2; ++internal) {
            std::string error;
            auto views = view_functions(motion, scene, joint, internal == 1, error);
            if (!views) {
                problems.error(error, o.input);
                return status_usage;
            }
            std::vector<measures::ViewSegmentation> segmented = measures::segment_views(*views, rate);
            measures::Cvi two = measures::cvi(segmented, measures::StateSystem::two);
            measures::Cvi four = measures::cvi(segmented, measures::StateSystem::four);
            row.invariance2[internal] = two.mean_invariance;
            row.compactness2[internal] = two.mean_compactness;
            row.invariance4[internal] = four.mean_invariance;
            row.compactness4[internal] = four.mean_compactness;
        }
        rows.push_back(row);
    }
    if (!o.output.empty()) {
        plot::Canvas canvas(figures::views_chart_width, figures::views_chart_height);
        figures::draw_views_chart(canvas, rows,
                                  fmt::format("{}: external vs internal representation, {} cameras",
                                              clip_name(o.input), scene.ring.cameras.size()));
        if (int written = write_figure(canvas, o.output, problems); written != status_ok) return written;
    }
    const char* names[] = {"external", "internal"};
    if (o.format == "json") {
        Json report = {{"file", o.input},
                       {"frames", motion.clip.frames},
                       {"rate", rate},
                       {"cameras", scene.ring.cameras.size()},
                       {"radius", scene.ring.radius},
                       {"height", scene.ring.height}};
        Json rows_json = Json::array();
        for (const figures::ViewsRow& r : rows) {
            Json row = {{"joint", r.joint}};
            for (int k = 0; k < 2; ++k)
                row[names[k]] = {{"invariance2", r.invariance2[k]},
                                 {"compactness2", r.compactness2[k]},
                                 {"invariance4", r.invariance4[k]},
                                 {"compactness4", r.compactness4[k]}};
            rows_json.push_back(std::move(row));
        }
        report["joints"] = std::move(rows_json);
        if (!o.output.empty()) report["figure"] = o.output;
        print_json(report);
    } else {
        std::cout << fmt::format("file     {} ({} frames at {:.6g} fps); {} cameras, radius {:.4g}, height {:.4g}\n",
                                 o.input, motion.clip.frames, rate, scene.ring.cameras.size(), scene.ring.radius,
                                 scene.ring.height);
        std::size_t width = 5;
        for (const figures::ViewsRow& r : rows) width = std::max(width, r.joint.size());
        std::cout << fmt::format("{:<{}}  representation  invariance-2  compactness-2  invariance-4  compactness-4\n",
                                 "joint", width);
        for (const figures::ViewsRow& r : rows)
            for (int k = 0; k < 2; ++k)
                std::cout << fmt::format("{:<{}}  {:<14}  {:>12.3f}  {:>13.2f}  {:>12.3f}  {:>13.2f}\n", r.joint, width,
                                         names[k], r.invariance2[k], r.compactness2[k], r.invariance4[k],
                                         r.compactness4[k]);
        if (!o.output.empty()) std::cout << fmt::format("figure   {}\n", o.output);
    }
    return status_ok;
}

void add_ring_options(CLI::App* sub, RingArguments& ring, LoadOptions& load) {
    sub->add_option("--cameras", ring.cameras, "Cameras on the ring (default: 8)")->type_name("N");
    sub->add_option("--radius", ring.radius,
                    "The ring's radius in the capture's units (default: 0, 3 × the largest extent of the motion's box)")
        ->type_name("R");
    sub->add_option("--height", ring.height, "The cameras' height above the box's centre (default: 0)")->type_name("H");
    sub->add_option("--asf", load.asf, "The skeleton of an AMC input (default: the .asf beside it)")->type_name("FILE");
    add_skip_option(sub, load);
}

constexpr const char* exit_footer = "Exit status: 0 success, 1 the input has problems, 2 usage or I/O error.";

}  // namespace

void add_measure_command(CLI::App& app, int& status) {
    CLI::App* measure = app.add_subcommand("measure", "Measure the paper's principles on a capture, with figures");
    measure->require_subcommand(1);
    measure->footer(fmt::format("Run 'hal measure SUBCOMMAND --help' for its options (docs/measures.md).\n"
                                "-o FIG is the figure in every subcommand (.svg or .png); the tables of reproducibility and\n"
                                "selectivity go to standard output, or to --table FILE.\n{}",
                                exit_footer));

    auto cvi = std::make_shared<CviCommandOptions>();
    CLI::App* c = measure->add_subcommand(
        "cvi", "One joint seen by a ring of cameras: its states per view, view-invariance and compactness, drawn");
    c->add_option("input", cvi->input, "A .bvh or .amc file")->required()->type_name("FILE");
    c->add_option("--joint", cvi->joint, "The joint (e.g. rtibia, LeftKnee)")->required()->type_name("NAME");
    c->add_option("--representation", cvi->representation,
                  "internal (default: the projected joint angle) or external (curvature of the projected point)")
        ->check(CLI::IsMember({"internal", "external"}));
    c->add_option("--states", cvi->states, "State system: 4 (B G R Y, default) or 2 (rising, falling)")
        ->check(CLI::IsMember({2, 4}));
    add_ring_options(c, cvi->ring, cvi->load);
    c->add_option("-o,--output", cvi->output, "The figure: a .svg or .png file")->required()->type_name("FIG");
    c->add_option("--format", cvi->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    c->footer(fmt::format(
        "The figure (the paper's Fig. 4): time across, one row per camera, a colour per state; the\n"
        "view-invariance curve above (the fraction of views in the most frequent state), compactness per\n"
        "view beside (segments). Prints the mean view-invariance and mean compactness.\n{}",
        exit_footer));
    // the figure is written: free cairo's and fontconfig's caches (plot/canvas.hpp)
    c->callback([cvi, &status] {
        Problems problems(std::cerr, cvi->format == "json");
        status = run_cvi(*cvi, problems);
        plot::release_caches();
        if (problems.json() && status != status_ok) print_json(file_problems_json(cvi->input, problems.objects()));
    });

    auto views = std::make_shared<ViewsCommandOptions>();
    CLI::App* v = measure->add_subcommand(
        "views", "External vs internal representation over joints: mean view-invariance and compactness");
    v->add_option("input", views->input, "A .bvh or .amc file")->required()->type_name("FILE");
    v->add_option("--joints", views->joints,
                  "Comma-separated joints (default: the hips, knees and ankles, found from the skeleton's shape as\n"
                  "hal analyze --dof lower-body finds the legs: lfemur,rfemur,ltibia,rtibia,lfoot,rfoot for CMU)")
        ->type_name("J,J,...");
    add_ring_options(v, views->ring, views->load);
    v->add_option("-o,--output", views->output, "Also draw the comparison (the paper's Fig. 5): a .svg or .png file")
        ->type_name("FIG");
    v->add_option("--format", views->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    v->footer(fmt::format(
        "For each joint and representation, the mean view-invariance and the mean compactness (segments per\n"
        "view) in the 2-state and the 4-state system.\n{}",
        exit_footer));
    v->callback([views, &status] {
        Problems problems(std::cerr, views->format == "json");
        status = run_views(*views, problems);
        plot::release_caches();
        if (problems.json() && status != status_ok) print_json(file_problems_json(views->input, problems.objects()));
    });

    add_measure_table_commands(*measure, status);
}

}  // namespace hal::cli
