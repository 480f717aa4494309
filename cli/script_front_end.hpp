// A script file through the whole front end: parse and check it and the
// scripts it imports, check their tracks against the skeletons they declare,
// and compose (compose/expand.hpp) — every action for `hal check`, or the
// one to compile for `hal compile` and `hal expand`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "cli/problems.hpp"
#include "compiler/compile.hpp"
#include "compose/expand.hpp"
#include "compose/program.hpp"
#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"
#include "grammar/checked.hpp"
#include "runtime/skeleton.hpp"

namespace hal::cli {

struct FrontEnd {
    compose::Program program;                // [0] the script; its imports after it
    Diagnostics diagnostics;                 // of every step and file
    std::optional<runtime::Skeleton> skeleton;  // the script's, when it declares one that reads
    compose::SkeletonFacts facts;            // from `skeleton`

    const SourceFile& file() const { return *program.main().file; }
    const ast::Script& ast() const { return program.main().ast; }
    // The checked script (not composed) when nothing so far has an error.
    const checked::Script* script() const {
        return diagnostics.has_errors() || !program.main().script ? nullptr : &*program.main().script;
    }
};

// Runs the front end on `file`. With `with_skeleton`, reads each declared
// skeleton (relative to its script's folder) and checks the tracks against
// it; the script's own also gives composition its rest values and mirror
// images. With `check_all`, expands every action of the script (hal check).
FrontEnd run_front_end(SourceFile file, bool with_skeleton, bool check_all);
// The same, reading imported scripts through `read` (hal lsp: the editor's
// open documents before the disk).
FrontEnd run_front_end(SourceFile file, bool with_skeleton, bool check_all, const compose::ReadText& read);

// The flat script the compiler takes for `action` (empty: the first), or
// nullopt when something has an error (in front.diagnostics).
std::optional<checked::Script> flat_script(FrontEnd& front, std::string_view action);

// The flat script of `action` (empty: the first) as `hal compile` takes it:
// the script checked, the action found (else "has no action" and status 2),
// a flat action free of qualitative tracks (E070), composition expanded.
// On failure reports and sets `status`.
std::optional<checked::Script> compilable_script(FrontEnd& front, const std::string& script_path,
                                                 const std::string& action, int& status);
// The same, reporting to `problems` (a problem names the script).
std::optional<checked::Script> compilable_script(FrontEnd& front, const std::string& script_path,
                                                 const std::string& action, int& status, Problems& problems);

// Whether the flat script's action (its first) compiles to at most
// `max_frames` frames with `options` (compiler::output_frames). If not, says
// so before anything is allocated ("'walk.hal': action 'walk' would compile to
// 4400001 frames at 1000000 fps: more than 1000000", then `hint`) and returns
// false: the caller exits with status 2.
bool within_frame_limit(const checked::Script& flat, const std::string& script_path,
                        const compiler::CompileOptions& options, double max_frames, std::string_view hint = "");
// The same, reporting to `problems`.
bool within_frame_limit(const checked::Script& flat, const std::string& script_path,
                        const compiler::CompileOptions& options, double max_frames, std::string_view hint,
                        Problems& problems);

// Prints the diagnostics (sorted, on standard error) and "hal: N errors";
// returns status_diagnostics.
int report_diagnostics(const FrontEnd& front);
// The same to `problems`: as text with the count line, or as JSON objects.
int report_diagnostics(const FrontEnd& front, Problems& problems);

// The skeleton a script declares, as a path to open (relative to the
// script's folder), when it declares one.
std::optional<std::filesystem::path> declared_skeleton(const ast::Script& script, const SourceFile& file);

}  // namespace hal::cli
