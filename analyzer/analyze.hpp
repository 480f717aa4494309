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

#include <limits>
#include <span>
#include <string>

#include "analyzer/curves.hpp"
#include "analyzer/cutoff.hpp"
#include "analyzer/glitches.hpp"
#include "analyzer/lowpass.hpp"
#include "analyzer/segments.hpp"
#include "analyzer/track_builder.hpp"
#include "grammar/checked.hpp"

namespace hal::analyzer {

// Holds (notation 2, docs/analyzer.md "Holds"): a DOF whose filtered speed
// stays below a threshold for at least the minimum atom duration
// (SegmentOptions::artifact) is at rest there, an H atom (segments.hpp).
struct HoldOptions {
    double speed = 0;                // degrees per second, for rotations; 0: no holds
    double height_per_degree = 0.005;  // translations: speed × this × the skeleton's height per second
                                       // (the constant-track tolerances' ratio: 0.0025 of the height to 0.5°)
};

// The hold speed of default_analysis() (docs/analyzer.md, "Holds":
// measured on the corpus). The library's AnalyzeOptions (the words preset)
// has holds off.
inline constexpr double default_hold_speed = 1;

// The fidelity bound of the swing rules (segments.hpp, "Fidelity"), in
// degrees; a translation's in the length of a degree at half the
// skeleton's height (π/180 × height / 2, as the compression measures scale
// it: docs/error_metrics.md). Infinite: no bound.
struct FidelityOptions {
    double mean = std::numeric_limits<double>::infinity();  // the reconstruction's mean |error| over a stretch
    double max = std::numeric_limits<double>::infinity();   // at any frame the swing rules touch
};

// One-frame spikes (glitches.hpp), found and repaired before filtering:
// rotations that jump `rotation` degrees or more into a frame and back out,
// translations `translation` of the skeleton's height. 0: not looked for.
struct GlitchOptions {
    double rotation = 0;
    double translation = 0;
};

// The member defaults are the words preset (words_analysis below).
struct AnalyzeOptions {
    LowpassOptions lowpass;      // cutoff 4 Hz by default (docs/analyzer.md)
    SegmentOptions segments;     // artifact rules (docs/analyzer.md); hold_speed and the bound are set per DOF
    TrackOptions track;          // constant-track tolerances, value precision
    HoldOptions holds;           // off by default
    FidelityOptions fidelity;    // none by default
    CutoffChoice cutoff;         // per_dof: each DOF's cutoff from its signal (cutoff.hpp), instead of lowpass.cutoff_hz
    GlitchOptions glitches;      // off by default
};

// The bound default_analysis uses (docs/analyzer.md, "Fidelity": measured on
// the corpus).
inline constexpr FidelityOptions default_fidelity{0.25, 2.0};

// The per-DOF cutoffs default_analysis uses (docs/analyzer.md, "Cutoffs":
// measured on the corpus): from the 4 Hz the words were tuned with up to 7.
inline constexpr CutoffChoice default_cutoff_choice{true, 4, 7, 0.5};

// The glitch thresholds default_analysis uses (docs/analyzer.md, "Glitches"):
// 30° into a frame and back out in 1/120 s or more is no joint's movement;
// 10% of the body's height likewise.
inline constexpr GlitchOptions default_glitches{30, 0.1};

// The one analysis of every command that writes or measures a script
// (hal analyze, roundtrip, view, plot, diff): glitches repaired
// (default_glitches), each DOF's cutoff chosen from its signal
// (default_cutoff_choice), the duration rule, the swing rules within
// default_fidelity, and holds at default_hold_speed.
AnalyzeOptions default_analysis();

// The paper's coarser words, for the measures that compare words
// (reproducibility, selectivity, CVI; `--words`): every swing artifact
// cancelled whatever it costs, no holds. Equal to AnalyzeOptions{}.
AnalyzeOptions words_analysis();

// The paper's segmentation alone: the filter and the duration rule, no
// swing rule, no holds — the finest words, for tables that compare against
// the paper's reconstruction (docs/compiler.md).
AnalyzeOptions paper_segmentation();

// What the script says about where it came from.
struct ScriptOrigin {
    std::string action = "motion";  // an identifier
    std::string source;             // meta source: the capture file, as given
    std::string skeleton;           // the skeleton line: a path relative to the script's folder; may be empty
};

struct AnalysisCounts {
    std::size_t dofs = 0;       // tracks written
    std::size_t atoms = 0;      // over all quantitative tracks, holds included
    std::size_t holds = 0;      // H atoms among them
    std::size_t samples = 0;    // frames × DOFs analysed
};

struct Analysis {
    checked::Script script;
    AnalysisCounts counts;
    std::vector<double> cutoffs;  // Hz, per analysed DOF, in the tracks' order: the low-pass cutoff used
    struct DofGlitch {
        std::size_t track;  // index in the action's tracks
        Glitch glitch;
    };
    std::vector<DofGlitch> glitches;  // found and repaired (GlitchOptions), in track then frame order
};

// The low-pass options a DOF's curve is filtered with: options.lowpass, its
// cutoff chosen from the curve when options.cutoff.per_dof (cutoff.hpp).
LowpassOptions lowpass_for(std::span<const double> curve, double rate, const AnalyzeOptions& options);

// Analyses `dofs` of `motion` (all of them when empty). Contract: the clip
// has at least 2 frames and a positive rate; dofs come from all_dofs or
// select_dofs of this skeleton. Deterministic: the same input gives the same
// script. A script with a hold is notation 2 (version 2), else version 1; a
// DOF that is one hold from start to end is a constant track at its value.
Analysis analyze(const runtime::Motion& motion, std::span<const Dof> dofs, const AnalyzeOptions& options,
                 const ScriptOrigin& origin);

}  // namespace hal::analyzer
