// Any motion a command can be given, as one thing: a script (compiled in
// memory, as hal compile does) or a capture (BVH, or AMC with its ASF), and,
// when asked, a capture's analysis (hal analyze's defaults). Used by the
// commands that show or compare motions: hal plot, hal diff, hal view.
#pragma once

#include <optional>
#include <string>

#include "analyzer/analyze.hpp"
#include "cli/load_motion.hpp"
#include "compiler/compile.hpp"
#include "grammar/checked.hpp"
#include "runtime/clip.hpp"

namespace hal::cli {

struct MotionInputOptions {
    LoadOptions load;                   // captures: --asf, --rate
    compiler::CompileOptions compile;   // scripts: method, ends, rate (0: the script's)
    std::string action;                 // scripts: the action (empty: the first)
    bool analyse = false;               // captures: also analyse them
};

struct MotionInput {
    std::string path;
    bool is_script = false;
    runtime::Motion motion;                 // the capture, or the script compiled
    std::optional<checked::Script> script;  // the flat script, or the capture's analysis (when asked)
};

// hal analyze's analysis: analyzer::default_analysis() (docs/analyzer.md).
analyzer::AnalyzeOptions analyze_defaults();

// Loads `path` by its extension (.hal, .bvh, .amc). On failure reports (as
// hal compile or hal info would) and returns nullopt with `status` 1
// (problems in the input) or 2 (usage or I/O).
std::optional<MotionInput> load_motion_input(const std::string& path, const MotionInputOptions& options, int& status);
// The same, reporting to `problems` (cli/problems.hpp; a problem names the file it is in).
std::optional<MotionInput> load_motion_input(const std::string& path, const MotionInputOptions& options, int& status,
                                             Problems& problems);

}  // namespace hal::cli
