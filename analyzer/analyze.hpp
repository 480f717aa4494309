// Capture -> script: the whole analysis of one motion, in the order of the
// data flow (each step is its own unit):
//
//   curves_of (curves.hpp)       channels -> curves, rotations unwrapped
//   lowpass (lowpass.hpp)        FFT low-pass, edges that do not ring
//   segment (segments.hpp)       velocity/acceleration signs -> events,
//                                artifacts cancelled, borders on frames
//   build_track (track_builder.hpp)  borders -> atoms with durations and
//                                displacements, or a constant track
//
// The result always passes `hal check`: output that fails the checker is a bug.
#pragma once

#include <span>
#include <string>

#include "analyzer/curves.hpp"
#include "analyzer/lowpass.hpp"
#include "analyzer/segments.hpp"
#include "analyzer/track_builder.hpp"
#include "grammar/checked.hpp"

namespace hal::analyzer {

struct AnalyzeOptions {
    LowpassOptions lowpass;      // cutoff 4 Hz by default (docs/analyzer.md)
    SegmentOptions segments;     // artifact rules (docs/analyzer.md)
    TrackOptions track;          // constant-track tolerances, value precision
};

// What the script says about where it came from.
struct ScriptOrigin {
    std::string action = "motion";  // an identifier
    std::string source;             // meta source: the capture file, as given
    std::string skeleton;           // the skeleton line: a path relative to the script's folder; may be empty
};

struct AnalysisCounts {
    std::size_t dofs = 0;       // tracks written
    std::size_t atoms = 0;      // over all quantitative tracks
    std::size_t samples = 0;    // frames × DOFs analysed
};

struct Analysis {
    checked::Script script;
    AnalysisCounts counts;
};

// Analyses `dofs` of `motion` (all of them when empty). Contract: the clip
// has at least 2 frames and a positive rate; dofs come from all_dofs or
// select_dofs of this skeleton. Deterministic: the same input gives the same
// script.
Analysis analyze(const runtime::Motion& motion, std::span<const Dof> dofs, const AnalyzeOptions& options,
                 const ScriptOrigin& origin);

}  // namespace hal::analyzer
