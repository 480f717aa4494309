// The round trip: capture -> analyze -> script -> compile -> clip, compared
// with the original, unfiltered capture. How much of a capture survives the
// trip through the notation. The errors are metrics::motion_error's
// (docs/error_metrics.md), on the analysed DOFs.
#pragma once

#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "metrics/motion_error.hpp"

namespace hal::compiler {

struct RoundTrip {
    std::string script;                 // the analysis, as text
    runtime::Motion compiled;           // the script compiled back, at the capture's rate
    metrics::MotionError error;         // error.dofs in the analysed DOFs' order
    std::vector<std::size_t> atoms;     // per analysed DOF, 0 for a constant track
    std::vector<double> cutoffs;        // per analysed DOF: the low-pass cutoff it was filtered with (Hz)
    std::size_t total_atoms = 0;
    double seconds = 0;                 // the clip's duration, (frames - 1) / rate
    double atoms_per_dof_second() const;
};

// Contract: the motion has at least 2 frames; dofs as for analyzer::analyze.
RoundTrip round_trip(const runtime::Motion& capture, std::span<const analyzer::Dof> dofs,
                     const analyzer::AnalyzeOptions& analysis, const CompileOptions& compile,
                     const analyzer::ScriptOrigin& origin);

}  // namespace hal::compiler
