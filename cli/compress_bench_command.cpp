// hal compress-bench FILES...: every compression method over its sweep on
// every clip (compression/rate_distortion.hpp): each method's curve (its
// Pareto front of size against mean angle error), a table like the paper's
// Table 2, and where the kinetology codec's curve lies below the paper's
// two baselines (docs/compression.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "cli/batch.hpp"
#include "cli/commands.hpp"
#include "cli/figure_output.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/progress.hpp"
#include "compiler/roundtrip.hpp"
#include "compression/rate_distortion.hpp"
#include "cli/json_output.hpp"
#include "cli/problems.hpp"
#include "diagnostics/json.hpp"
#include "plot/line_chart.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;
using compression::Method;
using compression::Point;

constexpr Method all_methods[] = {Method::kinetology, Method::piecewise_linear, Method::uniform_linear,
                                  Method::uniform_cubic};

// The sizes, in % of the file, at which the kinetology curve is compared
// with the baselines' (the target range of issue 7).
constexpr double compared_percents[] = {0.5, 0.7, 1, 1.5, 2, 3, 4, 5};

struct CompressBenchOptions {
    std::vector<std::string> inputs;
    std::string list, format = "text", output, plots, plot_format = "svg";
    LoadOptions load;
    double rate = 0;
    bool rate_given = false;
    int jobs = static_cast<int>(std::max(std::thread::hardware_concurrency(), 1u));
    bool quiet = false;
};

struct ClipResult {
    std::optional<compression::Capture> capture;
    std::vector<std::vector<Point>> points;  // per method of all_methods, in sweep order
    std::vector<std::vector<Point>> fronts;  // per method
    std::optional<Point> reference;          // kinetology with hal roundtrip's defaults, lossless, smooth
    std::string reports;                     // what loading reported, as text
    std::vector<Json> problems;              // ... and as JSON, for --format=json
    int status = status_ok;
};

bool is_reference(const compression::Setting& s) {
    const compression::KinetologySetting& k = s.kinetology;
    const analyzer::AnalyzeOptions r = analyzer::paper_segmentation();
    return s.method == Method::kinetology && k.analysis.lowpass.cutoff_hz == r.lowpass.cutoff_hz &&
           k.analysis.segments.min_swing == r.segments.min_swing &&
           k.analysis.segments.min_speed_swing == r.segments.min_speed_swing && k.value_step == 0 &&
           k.time_step == 0 && k.synthesis == compiler::Method::smooth;
}

void run_clip(const std::string& path, const CompressBenchOptions& o, ClipResult& r) {
    std::ostringstream reports;
    Problems problems(reports, o.format == "json");
    std::optional<Loaded> loaded = load_motion(path, o.load, r.status, problems);
    if (loaded && (loaded->format == Format::asf || loaded->motion.clip.frames < 2)) {
        problems.error(fmt::format("'{}' has no motion to compress (at least 2 frames)", path), path);
        r.status = loaded->format == Format::asf ? status_usage : status_diagnostics;
        loaded.reset();
    }
    r.reports = reports.str();
    r.problems = problems.objects();
    if (!loaded) return;
    std::error_code ec;
    std::uintmax_t bytes = fs::file_size(path, ec);
    r.capture.emplace(fs::path(path).stem().string(), std::move(loaded->motion), ec ? 0 : bytes);
    for (Method m : all_methods) {
        std::vector<Point> points;
        for (const compression::Setting& s : compression::sweep(m)) {
            points.push_back(compression::measure(*r.capture, s));
            if (is_reference(s)) r.reference = points.back();
        }
        r.fronts.push_back(compression::pareto_front(points));
        r.points.push_back(std::move(points));
    }
}

std::string point_row(const compression::Capture& c, const Point& p) {
    const metrics::MotionError& e = p.error;
    return fmt::format("| {} | {} | {} | {:.3f}% | {:.1f} | {:.1f} | {:.3f} | {:.2f} | {:.3f} | {:.3f} | {:.2f} |\n",
                       method_name(p.setting.method), p.setting.label(), p.bytes, p.percent_of_file(c),
                       p.bits_per_dof_second(c), p.ratio_to_float32(c), e.mean_angle, e.max_angle,
                       100 * e.mean_position / e.height, 100 * e.p99_position / e.height,
                       100 * e.max_position / e.height);
}

// Where the kinetology curve is below each of the paper's baselines, at the
// compared sizes where all three curves reach.
struct Verdict {
    std::size_t compared = 0, below_piecewise = 0, below_uniform = 0, below_both = 0;
};

Verdict verdict(const ClipResult& r) {
    Verdict v;
    const compression::Capture& c = *r.capture;
    for (double percent : compared_percents) {
        double k = compression::error_at(r.fronts[0], c, percent);
        double pla = compression::error_at(r.fronts[1], c, percent);
        double uniform = compression::error_at(r.fronts[2], c, percent);
        if (std::isnan(k) || std::isnan(pla) || std::isnan(uniform)) continue;
        ++v.compared;
        v.below_piecewise += k < pla;
        v.below_uniform += k < uniform;
        v.below_both += k < pla && k < uniform;
    }
    return v;
}

// Each method's mean angle error at a few sizes: the curves side by side.
void print_equal_sizes(std::ostream& out, const std::vector<ClipResult>& results) {
    constexpr double sizes[] = {0.5, 1, 2, 5};
    out << "\n## Mean angle error at equal size\n\nEach method's curve read at 0.5%, 1%, 2% and 5% of the file "
           "(degrees; — below its smallest point).\n\n| clip | method | 0.5% | 1% | 2% | 5% |\n|---|---|---|---|---|---|\n";
    for (const ClipResult& r : results) {
        if (!r.capture) continue;
        for (std::size_t m = 0; m < r.fronts.size(); ++m) {
            out << fmt::format("| {} | {} |", r.capture->name, method_name(all_methods[m]));
            for (double percent : sizes) {
                double e = compression::error_at(r.fronts[m], *r.capture, percent);
                out << (std::isnan(e) ? std::string(" — |") : fmt::format(" {:.3f} |", e));
            }
            out << "\n";
        }
    }
}

void print_text(std::ostream& out, const std::vector<std::string>& paths, const std::vector<ClipResult>& results) {
    out << fmt::format("# hal compress-bench: {} clips\n\n", paths.size());
    out << "Errors against the original capture (docs/error_metrics.md); sizes against the capture file.\n\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
        const ClipResult& r = results[i];
        if (!r.capture) continue;
        const compression::Capture& c = *r.capture;
        out << fmt::format("## {} ({} frames at {:.6g} fps, {} DOFs, {} bytes)\n\n", paths[i], c.motion.clip.frames,
                           c.motion.clip.rate(), c.dofs(), c.file_bytes);
        out << "Each method's curve: the settings of its sweep that no other of its settings beats on both size and "
               "mean angle error.\n\n";
        out << "| method | setting | bytes | % of file | bits / DOF-s | × float32 | mean ° | max ° | mean pos. % | "
               "p99 pos. % | max pos. % |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const std::vector<Point>& front : r.fronts)
            for (const Point& p : front) out << point_row(c, p);
        out << "\n";
    }
    out << fmt::format("## Table 2\n\nThe kinetology codec at hal roundtrip's defaults (4 Hz, no swing rules, "
                       "lossless, smooth), and each baseline's mean angle error at the same size (on its curve, "
                       "interpolated in log size, flat beyond its largest point; — below its smallest). Then, at the sizes{} (% of the file) that all three "
                       "of kinetology, piecewise-linear and uniform-linear reach, at how many the kinetology curve "
                       "has the lower error.\n\n",
                       [] {
                           std::string list;
                           for (double p : compared_percents) list += fmt::format(" {:g}", p);
                           return list;
                       }());
    out << "| clip | size KB | rate | compression rate | mean ° | piecewise-linear ° | uniform-linear ° | "
           "uniform-cubic ° | sizes compared | kinetology below piecewise-linear | below uniform-linear | below both "
           "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    auto cell = [](double x) { return std::isnan(x) ? std::string("—") : fmt::format("{:.3f}", x); };
    for (std::size_t i = 0; i < results.size(); ++i) {
        const ClipResult& r = results[i];
        if (!r.capture || !r.reference) continue;
        const compression::Capture& c = *r.capture;
        double percent = r.reference->percent_of_file(c);
        Verdict v = verdict(r);
        out << fmt::format("| {} | {:.0f} | {:.6g} | {:.3f}% | {:.3f} | {} | {} | {} | {} | {} | {} | {} |\n", c.name,
                           static_cast<double>(c.file_bytes) / 1024, c.motion.clip.rate(), percent,
                           r.reference->error.mean_angle, cell(compression::error_at(r.fronts[1], c, percent)),
                           cell(compression::error_at(r.fronts[2], c, percent)),
                           cell(compression::error_at(r.fronts[3], c, percent)), v.compared, v.below_piecewise,
                           v.below_uniform, v.below_both);
    }
    print_equal_sizes(out, results);
}

// Every point of every clip; the problems of the clips that could not be
// measured (or of the run) after them, when there are any.
Json report_json(const std::vector<std::string>& paths, const std::vector<ClipResult>& results,
                 const std::vector<Json>& problems) {
    Json clips = Json::array();
    for (std::size_t i = 0; i < results.size(); ++i) {
        const ClipResult& r = results[i];
        if (!r.capture) continue;
        const compression::Capture& c = *r.capture;
        Json points = Json::array();
        for (std::size_t m = 0; m < r.points.size(); ++m)
            for (const Point& p : r.points[m]) {
                bool on_front = std::any_of(r.fronts[m].begin(), r.fronts[m].end(), [&](const Point& q) {
                    return q.bytes == p.bytes && q.setting.label() == p.setting.label();
                });
                const metrics::MotionError& e = p.error;
                points.push_back({{"method", std::string(method_name(p.setting.method))},
                                  {"setting", p.setting.label()},
                                  {"bytes", p.bytes},
                                  {"percent_of_file", p.percent_of_file(c)},
                                  {"bits_per_dof_second", p.bits_per_dof_second(c)},
                                  {"ratio_to_float32", p.ratio_to_float32(c)},
                                  {"mean_angle", e.mean_angle},
                                  {"max_angle", e.max_angle},
                                  {"mean_position", e.mean_position},
                                  {"p99_position", e.p99_position},
                                  {"max_position", e.max_position},
                                  {"height", e.height},
                                  {"on_curve", on_front}});
            }
        clips.push_back({{"file", paths[i]},
                         {"frames", c.motion.clip.frames},
                         {"rate", c.motion.clip.rate()},
                         {"dofs", c.dofs()},
                         {"file_bytes", c.file_bytes},
                         {"points", std::move(points)}});
    }
    Json report = {{"clips", std::move(clips)}};
    if (!problems.empty()) add_problems(report, problems);
    return report;
}

// One clip's rate–distortion figure: every method's curve, size (% of the
// file, log) against mean angle error (degrees, log), like the paper's
// Figs. 14-15, with the kinetology codec at hal roundtrip's defaults marked.
int draw_curves(const std::string& path, const ClipResult& r, Problems& problems) {
    const compression::Capture& c = *r.capture;
    plot::LineChart chart;
    chart.title = fmt::format("{}: size against error", c.name);
    chart.x_title = "size, % of the capture file";
    chart.y_title = "mean angle error, degrees";
    chart.log_x = chart.log_y = true;
    for (std::size_t m = 0; m < r.fronts.size(); ++m) {
        plot::Series series;
        series.name = std::string(method_name(all_methods[m]));
        for (const Point& p : r.fronts[m]) {
            series.x.push_back(p.percent_of_file(c));
            series.y.push_back(p.error.mean_angle);
        }
        chart.series.push_back(std::move(series));
    }
    if (r.reference) {
        plot::Series point;
        point.name = "kinetology, hal roundtrip's defaults";
        point.line = false;
        point.x = {r.reference->percent_of_file(c)};
        point.y = {r.reference->error.mean_angle};
        chart.series.push_back(std::move(point));
    }
    plot::Canvas canvas(720, 480);
    plot::draw_line_chart(canvas, chart, {0, 0, 720, 480});
    return write_figure(canvas, path, problems);
}

// Problems of the run (options, the list, the figures) go to `problems` and
// name no file, or the file they are about; each clip's are in its result.
// With --format=json every problem is in the document: in the report, or,
// when the run stops before one, in a document of no clips on standard output.
int run_compress_bench(CompressBenchOptions& o, Problems& problems) {
    const bool json = o.format == "json";
    std::vector<std::string> paths;
    std::vector<ClipResult> results;
    auto stop = [&](int status) {
        if (json) {
            std::vector<Json> all;
            for (const ClipResult& r : results) all.insert(all.end(), r.problems.begin(), r.problems.end());
            all.insert(all.end(), problems.objects().begin(), problems.objects().end());
            print_json(Json{{"clips", Json::array()}, {"errors", all.size()}, {"diagnostics", std::move(all)}});
        }
        return status;
    };
    if (o.rate_given) {
        if (std::string problem = rate_problem(o.rate); !problem.empty()) {
            problems.error(problem);
            return stop(status_usage);
        }
        o.load.rate = o.rate;
    }
    if (o.jobs < 1) {
        problems.error("--jobs must be at least 1");
        return stop(status_usage);
    }
    std::string error;
    std::optional<std::vector<std::string>> gathered = inputs_and_list(o.inputs, o.list, error);
    if (!gathered) {
        problems.error(error, o.list);
        return stop(status_usage);
    }
    paths = std::move(*gathered);
    if (paths.empty()) {
        problems.error(o.list.empty() ? "no capture to compress: give files or --list"
                                      : fmt::format("--list '{}' names no file", o.list),
                       o.list);
        return stop(status_usage);
    }
    results.resize(paths.size());
    Progress progress(std::cerr, Progress::style_for(2, o.quiet), paths.size());
    run_parallel(paths.size(), static_cast<unsigned>(o.jobs), [&](std::size_t i) {
        progress.started(paths[i]);
        try {
            run_clip(paths[i], o, results[i]);
        } catch (const std::exception& e) {
            results[i].capture.reset();
            results[i].reports = fmt::format("hal: error: {}\n", e.what());
            if (json) results[i].problems = {plain_error_json(paths[i], e.what())};
            results[i].status = status_diagnostics;
        }
        if (results[i].capture) {
            std::size_t n = 0;
            for (const auto& p : results[i].points) n += p.size();
            progress.succeeded(paths[i], fmt::format("{} settings", n));
        } else {
            progress.failed(paths[i], results[i].reports);
        }
    });
    progress.finish();
    int status = status_ok;
    for (const ClipResult& r : results) {
        std::cerr << r.reports;
        status = std::max(status, r.status);
    }
    if (!o.plots.empty()) {
        std::error_code ec;
        fs::create_directories(o.plots, ec);
        if (ec) {
            problems.error(fmt::format("cannot create '{}': {}", o.plots, ec.message()), o.plots);
            return stop(status_usage);
        }
        int drawn = status_ok;
        for (const ClipResult& r : results)
            if (r.capture && drawn == status_ok)
                drawn = draw_curves((fs::path(o.plots) / (r.capture->name + "." + o.plot_format)).string(), r, problems);
        plot::release_caches();
        if (drawn != status_ok) return stop(drawn);
    }
    std::string text;
    if (json) {
        std::vector<Json> all;
        for (const ClipResult& r : results) all.insert(all.end(), r.problems.begin(), r.problems.end());
        text = json_text(report_json(paths, results, all));
    } else {
        std::ostringstream out;
        print_text(out, paths, results);
        text = out.str();
    }
    if (o.output.empty()) {
        std::cout << text;
    } else if (!write_file_atomically(o.output, text, error)) {
        problems.error(error, o.output);
        return stop(status_usage);
    }
    return status;
}

}  // namespace

void add_compress_bench_command(CLI::App& app, int& status) {
    auto options = std::make_shared<CompressBenchOptions>();
    CLI::App* sub = app.add_subcommand(
        "compress-bench", "Compare the kinetology codec with the paper's compression baselines: size against error");
    sub->add_option("inputs", options->inputs, "The .bvh or .amc captures")->type_name("IN");
    sub->add_option("--list", options->list, "Also the captures a file lists, one path a line ('#' starts a comment)")
        ->type_name("FILE");
    sub->add_option("-o,--output", options->output, "Write the report here (default: standard output)")->type_name("FILE");
    sub->add_option("--asf", options->load.asf, "The skeleton of AMC inputs (default: the .asf beside each)")
        ->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate to use instead of the input's (AMC: 120 by default)")
                            ->type_name("FPS");
    sub->add_option("--plots", options->plots,
                    "Also draw each clip's curves (size against error, like the paper's Figs. 14-15) as DIR/CLIP.svg")
        ->type_name("DIR");
    sub->add_option("--plot-format", options->plot_format, "The figures' format: svg (default) or png")
        ->check(CLI::IsMember({"svg", "png"}));
    sub->add_option("--format", options->format, "Report: text (markdown tables) or json (every point)")
        ->check(CLI::IsMember({"text", "json"}));
    sub->add_option("-j,--jobs", options->jobs, "Clips measured at once (default: the hardware threads)")->type_name("N");
    sub->add_flag("-q,--quiet", options->quiet, "No progress on standard error");
    sub->footer(
        "Methods, each over its sweep (docs/compression.md): kinetology (analyze, binary codec, compile back),\n"
        "piecewise-linear (the paper's online simplification), uniform-linear (the paper's uniform sampling\n"
        "with quantization) and uniform-cubic (the same keys, cubic interpolation). Sizes in bytes, % of the\n"
        "capture file, bits per DOF-second and against float32 per DOF and frame; errors against the original\n"
        "capture (docs/error_metrics.md). Exit status: 0 success, 1 an input has problems, 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        Problems problems(std::cerr, options->format == "json");
        status = run_compress_bench(*options, problems);
    });
}

}  // namespace hal::cli
