// Loading captures for the commands: BVH, ASF (skeleton only) or AMC (with
// its ASF), by file extension. Problems are reported on a stream: standard
// error by default, a per-file buffer when files are loaded in parallel.
#pragma once

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/problems.hpp"
#include "runtime/clip.hpp"

namespace hal::cli {

struct LoadOptions {
    std::string asf;              // the skeleton of an AMC; found beside it when empty
    std::optional<double> rate;   // overrides the file's rate (AMC: default 120)
    bool keep_values = true;      // false: the motion is checked whole but its values are not kept (hal info)
    // Frames dropped at the start of the capture (--skip N; CMU's
    // daz-friendly BVHs put an extra frame first, README of the corpus).
    std::optional<std::size_t> skip;
};


enum class Format { bvh, asf, amc };

struct Loaded {
    Format format;
    std::string skeleton_path;  // the ASF an AMC was read with
    runtime::Motion motion;     // an ASF alone has a clip of no frames
};

// Returns nullopt after reporting to `problems` (cli/problems.hpp: rendered
// diagnostics and "hal: error: ..." lines, and for --format=json the same as
// JSON objects; a problem names the file it is in): diagnostics (status 1),
// or a usage or I/O problem (status 2), stored in `status`. Reports nothing
// else, and touches no other stream, so calls on different threads with
// different Problems are safe.
std::optional<Loaded> load_motion(const std::string& path, const LoadOptions& options, int& status, Problems& problems);
// The same, reporting as text on `reports`.
std::optional<Loaded> load_motion(const std::string& path, const LoadOptions& options, int& status,
                                  std::ostream& reports = std::cerr);

// What is wrong with a --rate value ("--rate must be above 0 and at most
// 1000000"), or an empty string when it is usable. load_motion checks the
// rate it is given; commands check it first when they have work to skip.
std::string rate_problem(double rate);

// What is wrong with an analysis's --cutoff for a capture at `rate` frames
// per second ("--cutoff 100 Hz is not below the Nyquist frequency of
// 'x.bvh', 60 Hz at 120 fps: it would filter nothing"), or an empty string.
std::string cutoff_problem(double cutoff_hz, double rate, const std::string& input);

// Adds --skip N (LoadOptions::skip) to a command that reads captures.
void add_skip_option(CLI::App* sub, LoadOptions& options);

// The format a path's extension names (any case), if any.
std::optional<Format> format_of(const std::string& path);

}  // namespace hal::cli
