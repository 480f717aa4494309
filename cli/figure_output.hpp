// Figures written by the commands (hal measure ...): the output's extension
// checked before any work, and the figure written whole or not at all
// (plot/canvas.hpp), problems reported on standard error.
#pragma once

#include <string>

#include "cli/problems.hpp"
#include "plot/canvas.hpp"

namespace hal::cli {

// True when `path` is empty (no figure asked) or names a .svg or .png file;
// otherwise reports "'x': a figure is written as .svg or .png" and returns false.
bool check_figure_path(const std::string& path);
// The same, reporting to `problems` (naming the figure).
bool check_figure_path(const std::string& path, Problems& problems);

// Writes `canvas` to `path`: status_ok, or status_usage after reporting why not.
int write_figure(const plot::Canvas& canvas, const std::string& path);
int write_figure(const plot::Canvas& canvas, const std::string& path, Problems& problems);

}  // namespace hal::cli
