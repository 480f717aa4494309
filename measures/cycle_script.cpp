#include "measures/cycle_script.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "analyzer/curves.hpp"
#include "compose/expand.hpp"
#include "compose/part.hpp"
#include "compose/program.hpp"
#include "diagnostics/render.hpp"
#include "grammar/script_writer.hpp"

namespace hal::measures {

std::optional<checked::Script> expand_text(const std::string& text, std::string& error) {
    Diagnostics diagnostics;
    compose::ReadText no_imports = [](const std::string& path, std::string& why) -> std::optional<std::string> {
        why = "cannot read '" + path + "': imports are not read here";
        return std::nullopt;
    };
    compose::Program program = compose::load_program(SourceFile("cycles.hal", text), no_imports, diagnostics);
    std::optional<checked::Script> flat;
    if (!diagnostics.has_errors() && program.main().script)
        flat = compose::expand(program, "", compose::SkeletonFacts{}, diagnostics);
    if (flat && !diagnostics.has_errors()) return flat;
    std::ostringstream out;
    for (const Diagnostic& d : diagnostics.sorted()) render_text(out, *program.main().file, d);
    error = out.str();
    return std::nullopt;
}

std::optional<Cycles> cycles_of(const runtime::Motion& motion, const checked::Script& analysis,
                                const analyzer::AnalyzeOptions& analysis_options, const CyclesOptions& options,
                                std::string& error, CyclesProblem& problem) {
    problem = CyclesProblem::none;
    GaitCycleOptions c = options.cycle;
    c.lowpass = analysis_options.lowpass;
    std::optional<analyzer::Dof> cycle_dof = analyzer::one_dof(motion.skeleton, options.cycle_dof, error);
    if (!cycle_dof) {
        problem = CyclesProblem::dof;
        return std::nullopt;
    }
    const std::string dof = cycle_dof->name();  // as the skeleton spells it
    std::optional<GaitCycle> gait = find_gait_cycle(motion, *cycle_dof, c);
    if (!gait) {
        // find_gait_cycle wants a pair of events a period apart; the events
        // alone may still be counted
        problem = CyclesProblem::no_cycles;
        error = fmt::format("no cycle found on {}: its curve has no period between {:g} and {:g} s, or no two "
                            "successive minima a period apart",
                            dof, c.shortest, c.longest);
        return std::nullopt;
    }
    if (gait->events.size() < 3) {
        problem = CyclesProblem::no_cycles;
        error = fmt::format("{} minima of {}: a repetition needs two cycles, three minima",
                            gait->events.size(), dof);
        return std::nullopt;
    }
    std::vector<double> boundaries(gait->events.begin(), gait->events.end());
    compose::CycleOptions o = options.compose;
    o.decimals = analysis_options.track.decimals;
    std::string why;
    std::optional<compose::CycleScript> cycles = compose::cycle_script(analysis, boundaries, o, why);
    if (!cycles) {
        problem = CyclesProblem::no_cycles;
        error = fmt::format("{} (cycles between the {} minima of {})", why, gait->events.size(), dof);
        return std::nullopt;
    }
    Cycles out{std::move(*gait), std::move(*cycles), {}, {}};
    std::string frames_list;
    for (std::size_t e : out.gait.events) frames_list += fmt::format("{}{}", frames_list.empty() ? "" : " ", e);
    out.cycles.script.meta.emplace_back(
        "cycles", fmt::format("{} cycles between the minima of {} (frames {}): {} played as the representative, {} "
                              "written out; {} of {} DOFs cyclic, the others flat",
                              out.cycles.cycles, dof, frames_list, out.cycles.regular,
                              out.cycles.differing.size(), out.cycles.cyclic_dofs(), out.cycles.dofs.size()));
    out.text = write_script(out.cycles.script);
    std::string problems;
    std::optional<checked::Script> expanded = expand_text(out.text, problems);
    double frames = 0;
    for (const checked::Track& t : analysis.actions.front().tracks)
        if (t.form == checked::TrackForm::quantitative) {
            frames = t.total_frames();
            break;
        }
    double length = 0;
    if (expanded)
        for (const checked::Track& t : expanded->actions.front().tracks)
            if (t.form == checked::TrackForm::quantitative) {
                length = t.total_frames();
                break;
            }
    if (!expanded || std::fabs(length - frames) > compose::frame_tolerance) {
        problem = CyclesProblem::internal;
        error = expanded ? fmt::format("internal error: the cycles script expands to {:g} frames, not {:g}", length, frames)
                         : "internal error: the cycles script does not check:\n" + problems;
        return std::nullopt;
    }
    out.expanded = std::move(*expanded);
    return out;
}

}  // namespace hal::measures
