// The round trip: capture -> analyze -> script -> compile -> clip, compared
// with the original, unfiltered capture. How much of a capture survives the
// trip through the notation.
//
// Errors are per DOF over every frame: |compiled - captured| in degrees for
// rotations (on the unwrapped curves) and in length units for translations;
// and per joint position through forward kinematics (every joint, every
// frame), in length units and as a fraction of the skeleton's size
// (runtime::skeleton_height).
#pragma once

#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"

namespace hal::compiler {

struct DofError {
    std::string track;  // "lfemur.rx"
    checked::ChannelKind kind;
    std::size_t atoms = 0;  // 0 for a constant track
    double mean = 0, max = 0;
};

struct RoundTrip {
    std::string script;              // the analysis, as text
    runtime::Motion compiled;        // the script compiled back, at the capture's rate
    std::vector<DofError> dofs;      // in the analysed DOFs' order
    double mean_angle = 0, max_angle = 0;        // degrees, over every rotation DOF and frame
    double mean_position = 0, max_position = 0;  // length units, over every joint and frame
    double height = 0;                            // the skeleton's size
    std::size_t atoms = 0;
    double seconds = 0;                           // the clip's duration, (frames - 1) / rate
    double atoms_per_dof_second() const;
};

// The analysis the round trip uses by default: the analyzer's filter and
// duration rule, without its two swing rules (min_swing = min_speed_swing =
// 0) — the paper's own segmentation. The swing rules make words reproducible
// across performers (docs/analyzer.md); for reconstruction they cost more
// than half of the error (docs/compiler.md, "Measured").
analyzer::AnalyzeOptions roundtrip_analysis();

// Contract: the motion has at least 2 frames; dofs as for analyzer::analyze.
RoundTrip round_trip(const runtime::Motion& capture, std::span<const analyzer::Dof> dofs,
                     const analyzer::AnalyzeOptions& analysis, const CompileOptions& compile,
                     const analyzer::ScriptOrigin& origin);

}  // namespace hal::compiler
