// The analysis's options, one set for every command that analyses a
// capture (hal analyze, hal roundtrip): the same names, defaults, help and
// checks, starting from analyzer::default_analysis(), with --words for the
// paper's coarser words (analyzer::words_analysis()).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "analyzer/analyze.hpp"

namespace hal::cli {

struct AnalysisOptions {
    analyzer::AnalyzeOptions analysis = analyzer::default_analysis();
    std::string min_atom;  // DURATION; analysis.segments' when not given
    bool words = false;
    // set by add_analysis_options: whether the bound and the holds were given
    double glitch = analyzer::default_glitches.rotation;  // --glitch DEG
    CLI::Option *glitch_given = nullptr, *cutoff_given = nullptr, *mean_given = nullptr, *max_given = nullptr, *hold_given = nullptr;
};

// Adds --glitch, --cutoff, --rolloff, --min-atom, --min-swing, --min-speed-swing,
// --max-mean-error, --max-error, --words, --hold-speed, --constant-below and
// --decimals to `sub`, bound to `options` (which must outlive it).
void add_analysis_options(CLI::App* sub, AnalysisOptions& options);

// After parsing: applies --glitch, --cutoff (one cutoff for every DOF instead of
// each DOF's own), --words (the bound, the holds and the per-DOF cutoffs
// off, unless given) and --min-atom, and checks every value. Returns the problem ("--cutoff
// must be above 0"), or an empty string when the options are usable.
std::string finish_analysis_options(AnalysisOptions& options);

// One line that says what the analysis was ("cutoff 4 Hz, ..."), for reports.
std::string analysis_summary(const analyzer::AnalyzeOptions& analysis);

}  // namespace hal::cli
