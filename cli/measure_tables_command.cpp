// hal measure reproducibility FILES... and hal measure selectivity FILES...:
// the paper's reproducibility (Fig. 8) and selectivity (Figs. 9-11) on a set
// of performances (measures/reproducibility.hpp, measures/selectivity.hpp,
// docs/reproducibility_selectivity.md), as markdown tables (standard output
// or --table FILE), and with -o FIG a figure: the reproducibility as a bar
// chart, the descriptions as atom bars. -o is the figure in every measure
// subcommand.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/batch.hpp"
#include "cli/commands.hpp"
#include "cli/figure_output.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "diagnostics/render.hpp"
#include "measures/reproducibility.hpp"
#include "measures/selectivity.hpp"
#include "figures/atom_bars.hpp"
#include "plot/bar_chart.hpp"
#include "runtime/skeleton.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

struct TableCommandOptions {
    std::vector<std::string> inputs;
    std::string list, table, figure, dofs = "all", cycle_dof = "hip-flexion";  // figure: -o
    bool whole = false;
    LoadOptions load;
    measures::GaitCycleOptions cycle;
};

struct Performances {
    std::vector<std::string> names;
    std::vector<runtime::Motion> motions;
};

// Every input loaded, or nullopt after reporting (status set).
std::optional<Performances> load_all(const TableCommandOptions& o, int& status) {
    std::string error;
    std::optional<std::vector<std::string>> paths = inputs_and_list(o.inputs, o.list, error);
    if (!paths) {
        render_plain_error(std::cerr, error);
        status = status_usage;
        return std::nullopt;
    }
    if (paths->empty()) {
        render_plain_error(std::cerr, "no performance to compare: give captures or --list");
        status = status_usage;
        return std::nullopt;
    }
    Performances p;
    for (const std::string& path : *paths) {
        std::optional<Loaded> loaded = load_motion(path, o.load, status);
        if (!loaded) return std::nullopt;
        runtime::Clip& clip = loaded->motion.clip;
        if (loaded->format == Format::asf || clip.frames < 2) {
            render_plain_error(std::cerr, fmt::format("'{}' has no motion to measure (at least 2 frames{})", path,
                                                      o.load.skip.value_or(0) ? fmt::format(" after --skip {}", *o.load.skip) : ""));
            status = loaded->format == Format::asf ? status_usage : status_diagnostics;
            return std::nullopt;
        }
        p.names.push_back(fs::path(path).stem().string());
        p.motions.push_back(std::move(loaded->motion));
    }
    return p;
}

measures::DescribeOptions describe_options(const TableCommandOptions& o) {
    measures::DescribeOptions d;
    d.dofs = o.dofs;
    d.cycle_dof = o.whole ? std::string() : o.cycle_dof;
    d.cycle = o.cycle;
    return d;
}

bool check_cycle(const TableCommandOptions& o) {
    if (o.cycle.shortest > 0 && o.cycle.longest > o.cycle.shortest) return true;
    render_plain_error(std::cerr, "--shortest-cycle must be above 0 and below --longest-cycle");
    return false;
}

// The table on standard output, or in --table's file.
int write_table(const std::string& output, const std::string& text) {
    if (output.empty()) {
        std::cout << text;
        return status_ok;
    }
    std::string error;
    if (!write_file_atomically(output, text, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

// The reproducibility of each DOF as bars, as cut and up to rotation.
int draw_reproducibility(const std::string& path, const measures::ReproducibilityTable& t) {
    plot::BarChart chart;
    chart.title = fmt::format("Reproducibility over {} performers", t.performers.size());
    chart.value_title = "performers sharing the most common word";
    chart.groups = {"as cut (same phase)", "up to rotation"};
    chart.values.resize(2);
    for (const measures::ReproducibilityRow& r : t.rows) {
        chart.categories.push_back(r.dof);
        chart.values[0].push_back(r.as_cut.fraction);
        chart.values[1].push_back(r.any_rotation.fraction);
    }
    chart.value_range = std::pair(0.0, 1.0);
    double width = std::max(480.0, 60.0 + 18.0 * static_cast<double>(chart.categories.size()));
    plot::Canvas canvas(width, 360);
    plot::draw_bar_chart(canvas, chart, {0, 0, width, 360});
    return write_figure(canvas, path);
}

// --table is markdown: a figure's name there is -o's, given in the wrong place.
bool check_table_path(const std::string& table) {
    if (table.empty() || !plot::image_format_of(table)) return true;
    render_plain_error(std::cerr, fmt::format("--table '{}' names a figure: the table is markdown text (-o is the figure)", table));
    return false;
}

int run_reproducibility(const TableCommandOptions& o) {
    if (!check_figure_path(o.figure) || !check_table_path(o.table)) return status_usage;
    if (!check_cycle(o)) return status_usage;
    int status = status_ok;
    std::optional<Performances> p = load_all(o, status);
    if (!p) return status;
    std::vector<measures::NamedMotion> named;
    for (std::size_t i = 0; i < p->motions.size(); ++i) named.push_back({p->names[i], &p->motions[i]});
    std::vector<std::string> problems;
    measures::ReproducibilityTable t = measures::measure_reproducibility(named, describe_options(o), problems);
    for (const std::string& problem : problems) render_plain_error(std::cerr, problem);
    if (!problems.empty()) return status_diagnostics;
    if (int s = write_table(o.table, measures::format_markdown(t)); s != status_ok) return s;
    return o.figure.empty() ? status_ok : draw_reproducibility(o.figure, t);
}

// The performances' descriptions as atom bars (the paper's Figs. 9-10): one
// row per performance and DOF, "PERFORMANCE.DOF". Contract: one rate.
int draw_descriptions(const std::string& path, const std::vector<measures::PerformanceDescription>& described) {
    checked::Action action{"descriptions", {}};
    for (const measures::PerformanceDescription& p : described)
        for (std::size_t i = 0; i < p.dofs.size(); ++i) {
            checked::Track t;
            t.joint = p.name;
            t.channel = p.dofs[i];
            std::string channel = p.dofs[i].substr(p.dofs[i].rfind('.') + 1);
            std::optional<runtime::ChannelType> type = runtime::channel_from_bvh_name(channel);
            if (!type) type = runtime::channel_from_asf_name(channel);
            t.kind = type && !runtime::is_rotation(*type) ? checked::ChannelKind::translation : checked::ChannelKind::rotation;
            t.atoms = p.cuts[i].atoms;
            t.form = t.atoms.empty() ? checked::TrackForm::constant : checked::TrackForm::quantitative;
            for (const checked::Atom& a : t.atoms) t.word.push_back(a.kineteme);
            action.tracks.push_back(std::move(t));
        }
    figures::AtomBarsLayout layout = figures::atom_bars_layout(action, described.front().rate);
    plot::Canvas canvas(layout.width, layout.height);
    figures::draw_atom_bars(canvas, action,
                            described.front().cycle ? "One gait cycle of each performance" : "Each performance", layout);
    return write_figure(canvas, path);
}

int run_selectivity(const TableCommandOptions& o) {
    if (!check_figure_path(o.figure) || !check_table_path(o.table)) return status_usage;
    if (!check_cycle(o)) return status_usage;
    int status = status_ok;
    std::optional<Performances> p = load_all(o, status);
    if (!p) return status;
    std::vector<measures::PerformanceDescription> described;
    for (std::size_t i = 0; i < p->motions.size(); ++i) {
        std::string error;
        std::optional<measures::PerformanceDescription> d =
            measures::describe(p->motions[i], p->names[i], describe_options(o), error);
        if (!d) {
            render_plain_error(std::cerr, fmt::format("{}: {}", p->names[i], error));
            return status_diagnostics;
        }
        described.push_back(std::move(*d));
    }
    if (!o.figure.empty())
        for (const measures::PerformanceDescription& d : described)
            if (d.rate != described.front().rate) {
                render_plain_error(std::cerr, "-o: the performances have different frame rates: one figure has one time axis");
                return status_usage;
            }
    const std::vector<std::string> dofs = described.front().dofs;
    if (int s = write_table(o.table, measures::format_markdown(measures::selectivity_table(described, dofs)));
        s != status_ok)
        return s;
    return o.figure.empty() ? status_ok : draw_descriptions(o.figure, described);
}

void add_table_options(CLI::App* sub, TableCommandOptions& o) {
    sub->add_option("inputs", o.inputs, "The performances: .bvh or .amc files")->type_name("IN");
    sub->add_option("--list", o.list, "Also the captures a file lists, one path a line ('#' starts a comment)")
        ->type_name("FILE");
    sub->add_option("--asf", o.load.asf, "The skeleton of AMC inputs (default: the .asf beside each)")->type_name("FILE");
    add_skip_option(sub, o.load);
    sub->add_option("--dof", o.dofs, "The DOFs compared, as for hal analyze (default: all)")->type_name("SELECTION");
    sub->add_option("--cycle-dof", o.cycle_dof, "The curve whose extrema mark the gait cycle (default: hip-flexion, the left hip's flexion\n"
                    "found from the skeleton: lfemur.rx for CMU's ASF, lThigh.Xrotation for its daz BVHs)")
        ->type_name("JOINT.CHANNEL");
    sub->add_flag("--whole", o.whole, "Compare whole clips, not one gait cycle each (actions without a cycle)");
    sub->add_option("--shortest-cycle", o.cycle.shortest, fmt::format("Shortest cycle searched, seconds (default: {:g})",
                                                                      measures::GaitCycleOptions{}.shortest))
        ->type_name("S");
    sub->add_option("--longest-cycle", o.cycle.longest, fmt::format("Longest cycle searched, seconds (default: {:g})",
                                                                    measures::GaitCycleOptions{}.longest))
        ->type_name("S");
    sub->add_option("--table", o.table, "Write the table here (default: standard output)")->type_name("FILE");
}

}  // namespace

void add_measure_table_commands(CLI::App& measure, int& status) {
    constexpr const char* exits = "Exit status: 0 success, 1 an input has problems, 2 usage or I/O error.";
    auto r = std::make_shared<TableCommandOptions>();
    CLI::App* rep = measure.add_subcommand(
        "reproducibility", "How many performers share the most common description of each DOF (the paper's Fig. 8)");
    add_table_options(rep, *r);
    rep->add_option("-o,--output", r->figure, "Also draw it as bars: a .svg or .png file")->type_name("FIG");
    rep->footer(fmt::format(
        "Each performance is analysed (hal analyze's defaults), one gait cycle found on --cycle-dof and every\n"
        "DOF's word cut to it (docs/reproducibility_selectivity.md); per DOF, the fraction of performers whose\n"
        "word equals the most common one, as cut and up to rotation.\n{}",
        exits));
    rep->callback([r, &status] {
        status = run_reproducibility(*r);
        plot::release_caches();
    });

    auto s = std::make_shared<TableCommandOptions>();
    CLI::App* sel = measure.add_subcommand(
        "selectivity", "Compare performances by word and by durations and displacements (dissimilarity vectors)");
    add_table_options(sel, *s);
    sel->footer(fmt::format(
        "Per DOF each performance's word (one gait cycle, or --whole), then for every pair the edit distance\n"
        "of the words and the median relative differences of aligned atoms' durations and displacements, in %\n"
        "(docs/reproducibility_selectivity.md).\n{}",
        exits));
    sel->add_option("-o,--output", s->figure,
                    "Also draw the descriptions as atom bars (the paper's Figs. 9-10): a .svg or .png file")
        ->type_name("FIG");
    sel->callback([s, &status] {
        status = run_selectivity(*s);
        plot::release_caches();
    });
}

}  // namespace hal::cli
