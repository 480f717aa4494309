// `hal analyze --cycles` as a library call (docs/analyzer.md, "Cycles"): a
// walk's analysis rewritten as one gait cycle and its repetition. The cycle
// boundaries are every gait event of one DOF (find_gait_cycle, the hip's
// flexion maximum by default); compose::cycle_script does the rewriting; the
// text written is read back (parse, check, expand) and must give one flat
// action lasting exactly as long as the analysis — otherwise it is a bug,
// reported as such, and no text is returned.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compose/cycles.hpp"
#include "grammar/checked.hpp"
#include "measures/gait_cycle.hpp"
#include "runtime/clip.hpp"

namespace hal::measures {

struct CyclesOptions {
    std::string cycle_dof = "hip-flexion";  // named as --dof names it (CMU: lfemur.rx)
    GaitCycleOptions cycle;               // its lowpass is replaced by the analysis's
    compose::CycleOptions compose;        // its decimals are replaced by the analysis's
};

struct Cycles {
    GaitCycle gait;                // the events: the boundaries
    compose::CycleScript cycles;   // the script, and what became of each DOF
    std::string text;              // the script as hal analyze --cycles writes it
    checked::Script expanded;      // the text read back and expanded: one flat action
};

enum class CyclesProblem {
    none,
    dof,        // cycle_dof does not name one DOF of the skeleton (a usage error)
    no_cycles,  // no period, fewer than two cycles, or no DOF repeats
    internal,   // the script written does not read back to the analysis's length (a bug)
};

// `analysis`: analyzer::analyze of `motion` with `analysis_options` (its
// first action). nullopt with `error` and `problem` set on failure.
std::optional<Cycles> cycles_of(const runtime::Motion& motion, const checked::Script& analysis,
                                const analyzer::AnalyzeOptions& analysis_options, const CyclesOptions& options,
                                std::string& error, CyclesProblem& problem);

// A script's text parsed, checked and its first action expanded (imports
// are refused: the text stands alone); nullopt with the diagnostics rendered
// in `error`.
std::optional<checked::Script> expand_text(const std::string& text, std::string& error);

}  // namespace hal::measures
