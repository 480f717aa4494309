// hal_cycles_table [--align F] [--travel F] [--tempo F] [--representative mean|median]
//                  [--hold-speed DEG/S] [--sweep] [--dofs]
// The measurement behind docs/analyzer.md, "Cycles": `hal analyze --cycles`
// against `hal analyze` on the 20 CMU walks of ../shared/mocap/README.md
// ("Useful sets"), both with hal analyze's analysis (holds at its default
// hold speed). Per walk, one markdown row:
//   frames; cycles (between successive minima of lfemur.rx, the left hip's
//   flexion maxima: every event of measures::find_gait_cycle); cycles played
//   as the representative, cycles written out; DOFs written as cycles (of all
//   the clip's);
//   size: bytes of the script's text and atoms (every atom of every track of
//   every action), flat and cycles, and their ratio;
//   accuracy, both scripts compiled with the default synthesis (smooth,
//   translation ends free; the cycles script read back and expanded first) at
//   the capture's rate and compared with the unfiltered capture
//   (metrics/motion_error.hpp): the mean angle error (degrees, every rotation
//   DOF and frame) and the mean joint position error (every joint, every
//   frame, % of the skeleton's size);
// a walk with fewer than two cycles (or no DOF that can be a cycle) is a line
// saying so; then the medians of every column over the walks that have a
// cycles script. The options change compose::CycleOptions and the analysis's
// hold speed; --sweep prints only the medians, for each of the settings the
// defaults were chosen from; --dofs lists, per walk, what became of each DOF
// and its word in each cycle. Deterministic output.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "corpus/corpus.hpp"
#include "grammar/script_writer.hpp"
#include "measures/cycle_script.hpp"
#include "metrics/motion_error.hpp"

using namespace hal;

namespace {

struct Walk {
    std::string name;
    runtime::Motion motion;
};

struct Row {
    std::string name;
    std::size_t frames = 0, cycles = 0, regular = 0, written = 0, cyclic = 0, dofs = 0;
    std::size_t flat_bytes = 0, cycle_bytes = 0, flat_atoms = 0, cycle_atoms = 0;
    double flat_angle = 0, cycle_angle = 0, flat_position = 0, cycle_position = 0;  // degrees; % of the size
    std::vector<compose::CycleDof> dof_kinds;
    std::string problem;  // why it has no cycles script
};

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::size_t atoms_of(const checked::Script& s) {
    std::size_t n = 0;
    for (const checked::Action& a : s.actions)
        for (const checked::Track& t : a.tracks) n += t.atoms.size();
    return n;
}

// hal analyze's analysis: the library's defaults and its default hold speed
// (--hold-speed changes it)
double hold_speed = analyzer::default_hold_speed;
analyzer::AnalyzeOptions analysis_options() {
    analyzer::AnalyzeOptions o;
    o.holds.speed = hold_speed;
    return o;
}

void accuracy(const runtime::Motion& capture, const checked::Script& flat, double& angle, double& position) {
    compiler::CompileOptions options;
    options.rate = capture.clip.rate();
    runtime::Motion compiled = compiler::compile_action(flat, flat.actions.front(), capture.skeleton, options);
    std::vector<analyzer::Curve> curves = analyzer::curves_of(capture, analyzer::all_dofs(capture.skeleton));
    metrics::MotionError e = metrics::motion_error(capture, curves, compiled.clip);
    angle = e.mean_angle;
    position = 100 * e.mean_position / e.height;
}

Row measure(const Walk& w, const measures::CyclesOptions& options, bool with_accuracy) {
    const analyzer::AnalyzeOptions analysis = analysis_options();
    // as `hal analyze` writes it for a script beside the capture
    std::string subject = w.name.substr(0, w.name.find('_'));
    analyzer::ScriptOrigin origin{"clip_" + w.name, w.name + ".amc", subject + ".asf"};
    analyzer::Analysis a = analyzer::analyze(w.motion, {}, analysis, origin);
    std::string error;
    measures::CyclesProblem problem;
    std::optional<measures::Cycles> c = measures::cycles_of(w.motion, a.script, analysis, options, error, problem);
    Row r;
    r.name = w.name;
    r.frames = w.motion.clip.frames;
    r.flat_bytes = write_script(a.script).size();
    r.flat_atoms = atoms_of(a.script);
    if (with_accuracy) accuracy(w.motion, a.script, r.flat_angle, r.flat_position);
    if (!c) {
        r.problem = error;
        return r;
    }
    r.cycles = c->cycles.cycles;
    r.regular = c->cycles.regular;
    r.written = c->cycles.differing.size();
    r.cyclic = c->cycles.cyclic_dofs();
    r.dofs = c->cycles.dofs.size();
    r.cycle_bytes = c->text.size();
    r.cycle_atoms = atoms_of(c->cycles.script);
    r.dof_kinds = c->cycles.dofs;
    if (with_accuracy) accuracy(w.motion, c->expanded, r.cycle_angle, r.cycle_position);
    return r;
}

const char* kind_name(compose::CycleDofKind k) {
    switch (k) {
        case compose::CycleDofKind::cyclic: return "cyclic";
        case compose::CycleDofKind::constant: return "constant";
        case compose::CycleDofKind::no_repeat: return "no repeat";
        case compose::CycleDofKind::cannot_loop: return "cannot loop";
        case compose::CycleDofKind::travels: return "travels";
        case compose::CycleDofKind::not_smaller: return "not smaller";
        case compose::CycleDofKind::cannot_join: return "cannot join";
    }
    return "";
}

struct Medians {
    double cycles, written, cyclic, byte_ratio, atom_ratio, flat_angle, cycle_angle, flat_position, cycle_position;
};

Medians medians(const std::vector<Row>& rows) {
    auto of = [&](auto f) {
        std::vector<double> v;
        for (const Row& r : rows) v.push_back(f(r));
        return median(v);
    };
    return {of([](const Row& r) { return static_cast<double>(r.cycles); }),
            of([](const Row& r) { return static_cast<double>(r.written); }),
            of([](const Row& r) { return static_cast<double>(r.cyclic); }),
            of([](const Row& r) { return static_cast<double>(r.cycle_bytes) / static_cast<double>(r.flat_bytes); }),
            of([](const Row& r) { return static_cast<double>(r.cycle_atoms) / static_cast<double>(r.flat_atoms); }),
            of([](const Row& r) { return r.flat_angle; }),
            of([](const Row& r) { return r.cycle_angle; }),
            of([](const Row& r) { return r.flat_position; }),
            of([](const Row& r) { return r.cycle_position; })};
}

int usage(const char* argv0) {
    compose::CycleOptions d;
    fmt::print(stderr,
               "usage: {} [--align F] [--travel F] [--tempo F] [--representative mean|median] [--hold-speed DEG/S]\n"
               "          [--sweep] [--dofs]\n"
               "  --align F       a border moves onto a cycle boundary by at most this fraction of the mean cycle "
               "(default {:g})\n"
               "  --travel F      a DOF moving on by more than this fraction of its half-swing per cycle travels "
               "(default {:g})\n"
               "  --tempo F       regular cycles lasting within this fraction of their mean make one run (default {:g})\n"
               "  --representative mean|median  each atom of the cycle: its mean or its median (default mean)\n"
               "  --hold-speed S  the analysis's hold speed, as hal analyze's option (default {:g}; 0: no holds)\n"
               "  --sweep         the medians only, for the settings the defaults were chosen from\n"
               "  --dofs          per walk, what became of each DOF, and its word in each cycle\n",
               argv0, d.align, d.travel, d.tempo, analyzer::default_hold_speed);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    measures::CyclesOptions options;
    bool sweep = false, list_dofs = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if ((a == "--align" || a == "--travel" || a == "--tempo" || a == "--hold-speed") && i + 1 < argc) {
            char* end = nullptr;
            double v = std::strtod(argv[++i], &end);
            if (*end != '\0' || !(v >= 0)) return usage(argv[0]);
            (a == "--align"     ? options.compose.align
             : a == "--travel" ? options.compose.travel
             : a == "--tempo"  ? options.compose.tempo
                               : hold_speed) = v;
        } else if (a == "--representative" && i + 1 < argc) {
            std::string r = argv[++i];
            if (r != "mean" && r != "median") return usage(argv[0]);
            options.compose.representative = r == "mean" ? compose::Representative::mean : compose::Representative::median;
        } else if (a == "--sweep") {
            sweep = true;
        } else if (a == "--dofs") {
            list_dofs = true;
        } else {
            return usage(argv[0]);
        }
    }
    if (!corpus::present()) {
        fmt::print(stderr, "the motion-capture corpus is not at {} (set HAL_MOCAP_DIR)\n", corpus::dir().string());
        return 2;
    }
    std::vector<Walk> walks;
    for (const char* trial : corpus::walks()) {
        std::optional<runtime::Motion> m = corpus::load_cmu_trial(trial);
        if (!m) {
            fmt::print(stderr, "cannot load {}\n", trial);
            return 2;
        }
        walks.push_back({trial, std::move(*m)});
    }

    if (sweep) {
        fmt::print("| representative | align | travel | tempo | walks | median cycles written out | median cyclic DOFs | median bytes "
                   "cycles / flat | median atoms cycles / flat | median mean ° flat | median mean ° cycles | median joint "
                   "pos. % flat | median joint pos. % cycles |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        std::vector<compose::CycleOptions> settings;
        compose::CycleOptions d = options.compose;
        for (compose::Representative r : {compose::Representative::mean, compose::Representative::median})
            for (double tempo : {0.0, 0.03, 0.1, 1.0}) {
                compose::CycleOptions o = d;
                o.representative = r;
                o.tempo = tempo;
                settings.push_back(o);
            }
        for (double align : {0.0, 0.05, 0.15, 0.2, 0.3}) {
            compose::CycleOptions o = d;
            o.align = align;
            settings.push_back(o);
        }
        for (double travel : {0.1, 0.5, 1.0}) {
            compose::CycleOptions o = d;
            o.travel = travel;
            settings.push_back(o);
        }
        // every setting's rows, then the medians over the walks that have a
        // cycles script under every setting, so that the rows compare alike
        std::vector<std::vector<Row>> all;
        std::set<std::string> common;
        for (const Walk& w : walks) common.insert(w.name);
        for (const compose::CycleOptions& setting : settings) {
            measures::CyclesOptions o = options;
            o.compose = setting;
            std::vector<Row> rows;
            for (const Walk& w : walks) {
                rows.push_back(measure(w, o, true));
                if (!rows.back().problem.empty()) common.erase(w.name);
            }
            all.push_back(std::move(rows));
        }
        for (std::size_t k = 0; k < settings.size(); ++k) {
            const compose::CycleOptions& setting = settings[k];
            std::vector<Row> rows;
            for (const Row& r : all[k])
                if (common.count(r.name)) rows.push_back(r);
            Medians m = medians(rows);
            fmt::print("| {} | {:g} | {:g} | {:g} | {} | {:g} | {:g} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n",
                       setting.representative == compose::Representative::mean ? "mean" : "median", setting.align,
                       setting.travel, setting.tempo, rows.size(), m.written, m.cyclic, m.byte_ratio, m.atom_ratio,
                       m.flat_angle, m.cycle_angle, m.flat_position, m.cycle_position);
        }
        return 0;
    }

    fmt::print("`hal analyze --cycles` (align {:g}, travel {:g}, tempo {:g}, {} representative) against `hal analyze`, "
               "hal analyze's analysis (hold speed {:g} deg/s); "
               "errors of the default synthesis (smooth) against the unfiltered capture: mean angle error in degrees "
               "over every rotation DOF and frame, mean joint position error in % of the skeleton's size.\n\n",
               options.compose.align, options.compose.travel, options.compose.tempo,
               options.compose.representative == compose::Representative::mean ? "mean" : "median", hold_speed);
    fmt::print("| walk | frames | cycles | played as `cycle` | written out | cyclic DOFs | bytes flat | bytes cycles | "
               "bytes cycles / flat | atoms flat | atoms cycles | atoms cycles / flat | mean ° flat | mean ° cycles | joint "
               "pos. % flat | joint pos. % cycles |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<Row> rows;
    std::vector<std::string> refused;
    for (const Walk& w : walks) {
        std::optional<Row> r = measure(w, options, true);
        if (!r->problem.empty()) {
            fmt::print("| {} | {} | — | — | — | — | {} | — | — | {} | — | — | {:.3f} | — | {:.3f} | — |\n", r->name, r->frames,
                       r->flat_bytes, r->flat_atoms, r->flat_angle, r->flat_position);
            refused.push_back(fmt::format("{}: {}", r->name, r->problem));
            continue;
        }
        fmt::print("| {} | {} | {} | {} | {} | {} of {} | {} | {} | {:.3f} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | "
                   "{:.3f} |\n",
                   r->name, r->frames, r->cycles, r->regular, r->written, r->cyclic, r->dofs, r->flat_bytes, r->cycle_bytes,
                   static_cast<double>(r->cycle_bytes) / static_cast<double>(r->flat_bytes), r->flat_atoms, r->cycle_atoms,
                   static_cast<double>(r->cycle_atoms) / static_cast<double>(r->flat_atoms), r->flat_angle, r->cycle_angle,
                   r->flat_position, r->cycle_position);
        std::fflush(stdout);
        rows.push_back(std::move(*r));
    }
    Medians m = medians(rows);
    fmt::print("| **median of {}** | | {:g} | | {:g} | {:g} | | | **{:.3f}** | | | **{:.3f}** | **{:.3f}** | **{:.3f}** | **{:.3f}** | "
               "**{:.3f}** |\n",
               rows.size(), m.cycles, m.written, m.cyclic, m.byte_ratio, m.atom_ratio, m.flat_angle, m.cycle_angle, m.flat_position,
               m.cycle_position);
    std::size_t flat_total = 0, cycle_total = 0;
    for (const Row& r : rows) flat_total += r.flat_bytes, cycle_total += r.cycle_bytes;
    fmt::print("\nOver the {} walks with a cycles script: {} bytes of cycles scripts against {} flat ({:.3f}).\n", rows.size(),
               cycle_total, flat_total, static_cast<double>(cycle_total) / static_cast<double>(flat_total));
    if (!refused.empty()) fmt::print("\nNo cycles script (—):\n\n");
    for (const std::string& why : refused) fmt::print("- {}\n", why);
    if (list_dofs)
        for (const Row& r : rows) {
            fmt::print("\n{}:\n", r.name);
            for (const compose::CycleDof& d : r.dof_kinds) {
                fmt::print("  {:14} {:12}", d.dof, kind_name(d.kind));
                for (const std::string& w : d.words) fmt::print(" {}", w);
                fmt::print("\n");
            }
        }
    return 0;
}
