#include "cli/motion_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/script_front_end.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {

analyzer::AnalyzeOptions analyze_defaults() { return analyzer::default_analysis(); }

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::optional<MotionInput> load_script(const std::string& path, const MotionInputOptions& options, int& status,
                                       Problems& problems) {
    std::string error;
    std::optional<SourceFile> source = read_source(path, error);
    if (!source) {
        problems.error(error, path);
        status = status_usage;
        return std::nullopt;
    }
    FrontEnd front = run_front_end(std::move(*source), true, false);
    std::optional<std::filesystem::path> skeleton_path = declared_skeleton(front.ast(), front.file());
    if (front.script() && !skeleton_path) {
        problems.error(fmt::format("'{}' declares no skeleton: a script moves one (a 'skeleton' line)", path), path);
        status = status_diagnostics;
        return std::nullopt;
    }
    std::optional<checked::Script> script = compilable_script(front, path, options.action, status, problems);
    if (!script) return std::nullopt;
    if (!within_frame_limit(*script, path, options.compile, compiler::default_max_frames, "", problems)) {
        status = status_usage;
        return std::nullopt;
    }
    std::optional<Loaded> skeleton = load_motion(skeleton_path->string(), {}, status, problems);
    if (!skeleton) return std::nullopt;
    MotionInput input;
    input.path = path;
    input.is_script = true;
    input.motion = compiler::compile_action(*script, script->actions.front(), skeleton->motion.skeleton, options.compile);
    input.script = std::move(script);
    return input;
}

}  // namespace

std::optional<MotionInput> load_motion_input(const std::string& path, const MotionInputOptions& options, int& status) {
    Problems problems;
    return load_motion_input(path, options, status, problems);
}

std::optional<MotionInput> load_motion_input(const std::string& path, const MotionInputOptions& options, int& status,
                                             Problems& problems) {
    if (lower_extension(path) == ".hal") return load_script(path, options, status, problems);
    std::optional<Format> format = format_of(path);
    if (format != Format::bvh && format != Format::amc) {
        problems.error(fmt::format("'{}': a motion is a .hal script, a .bvh or an .amc file", path), path);
        status = status_usage;
        return std::nullopt;
    }
    std::optional<Loaded> loaded = load_motion(path, options.load, status, problems);
    if (!loaded) return std::nullopt;
    MotionInput input;
    input.path = path;
    input.motion = std::move(loaded->motion);
    if (options.analyse) {
        if (input.motion.clip.frames < 2) {
            problems.error(fmt::format("'{}' has {} frame{}: an analysis needs at least 2", path,
                                       input.motion.clip.frames, input.motion.clip.frames == 1 ? "" : "s"),
                           path);
            status = status_diagnostics;
            return std::nullopt;
        }
        analyzer::ScriptOrigin origin;
        origin.source = path;
        std::vector<analyzer::Dof> dofs = analyzer::all_dofs(input.motion.skeleton);
        input.script = analyzer::analyze(input.motion, dofs, analyze_defaults(), origin).script;
    }
    return input;
}

}  // namespace hal::cli
