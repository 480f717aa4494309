#include "cli/script_front_end.hpp"

#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/mirror_rules.hpp"
#include "cli/skeleton_channels.hpp"
#include "diagnostics/error_budget.hpp"
#include "diagnostics/render.hpp"
#include "grammar/skeleton_check.hpp"

namespace hal::cli {

std::optional<std::filesystem::path> declared_skeleton(const ast::Script& script, const SourceFile& file) {
    const ast::SkeletonLine* line = skeleton_line(script);
    if (!line) return std::nullopt;
    std::filesystem::path path = ast::unquote(line->path);
    if (path.is_relative() && file.path() != "<stdin>") path = std::filesystem::path(file.path()).parent_path() / path;
    return path;
}

namespace {

// Checks one module's tracks against its declared skeleton — an imported
// script that declares none, against the main script's (`main`) — and
// returns the skeleton it declares when that reads.
std::optional<runtime::Skeleton> check_skeleton(const compose::Program& program, std::size_t m,
                                                const runtime::Skeleton* main, Diagnostics& out) {
    const compose::Module& module = *program.modules[m];
    std::optional<std::filesystem::path> path = declared_skeleton(module.ast, *module.file);
    Diagnostics found;
    std::optional<runtime::Skeleton> skeleton;
    if (!path) {
        if (m > 0 && main)
            check_tracks_against(module.ast, *module.file, channels_of(*main), found,
                                 program.main().script ? program.main().script->skeleton : std::string());
    } else {
        std::string why;
        skeleton = load_skeleton(path->string(), why);
        if (!skeleton && why == "no such file")  // where it looked, from the current folder
            why += fmt::format(" '{}'{}", path->lexically_normal().generic_string(),
                               module.file->path() == "<stdin>" ? " (a script on standard input looks from the current folder)"
                                                                : "");
        if (skeleton) check_tracks_against(module.ast, *module.file, channels_of(*skeleton), found);
        else skeleton_unusable(*skeleton_line(module.ast), *module.file, why, found);
    }
    for (Diagnostic d : found.items()) {
        d.file = program.file_of(m);
        out.add(std::move(d));
    }
    return skeleton;
}

}  // namespace

FrontEnd run_front_end(SourceFile source, bool with_skeleton, bool check_all) {
    compose::ReadText read = [](const std::string& path, std::string& error) { return read_file(path, error); };
    return run_front_end(std::move(source), with_skeleton, check_all, read);
}

FrontEnd run_front_end(SourceFile source, bool with_skeleton, bool check_all, const compose::ReadText& read) {
    FrontEnd f;
    f.program = compose::load_program(std::move(source), read, f.diagnostics);
    if (with_skeleton)
        for (std::size_t m = 0; m < f.program.modules.size(); ++m) {
            std::optional<runtime::Skeleton> skeleton =
                check_skeleton(f.program, m, f.skeleton ? &*f.skeleton : nullptr, f.diagnostics);
            if (m == 0) f.skeleton = std::move(skeleton);
        }
    const checked::Script* script = f.program.main().script ? &*f.program.main().script : nullptr;
    f.facts = skeleton_facts(f.skeleton ? &*f.skeleton : nullptr, script, f.program.main().file.get(), with_skeleton,
                             f.diagnostics);
    if (check_all && !f.diagnostics.has_errors()) compose::check_composition(f.program, f.facts, f.diagnostics);
    return f;
}

std::optional<checked::Script> flat_script(FrontEnd& front, std::string_view action) {
    if (front.diagnostics.has_errors() || !front.program.main().script) return std::nullopt;
    return compose::expand(front.program, action, front.facts, front.diagnostics);
}

namespace {

// E070 on every qualitative track of the flat action `name` of the script:
// a word alone has no durations. (Composition reports the played ones.)
void check_compilable(FrontEnd& front, const std::string& name) {
    for (const ast::Item& item : front.ast().items) {
        const ast::Action* a = std::get_if<ast::Action>(&item);
        if (!a || a->open.name != name) continue;
        for (const ast::ActionItem& entry : a->items) {
            const ast::Track* track = std::get_if<ast::Track>(&entry);
            if (!track || !boost::get<ast::WordBody>(&track->head.body)) continue;
            const ast::TrackName& track_name = track->head.name;
            Diagnostic& d = front.diagnostics.error(
                "E070", Span{front.file().span_of(track_name.joint).begin, front.file().span_of(track_name.channel).end},
                fmt::format("track '{}.{}' is qualitative: a word alone cannot be compiled", track_name.joint,
                            track_name.channel));
            d.notes.push_back({"give it atoms (KINETEME DURATION DISPLACEMENT) or a constant value (= VALUE)", std::nullopt});
        }
    }
}

}  // namespace

std::optional<checked::Script> compilable_script(FrontEnd& front, const std::string& script_path, const std::string& action,
                                                 int& status) {
    Problems problems;
    return compilable_script(front, script_path, action, status, problems);
}

std::optional<checked::Script> compilable_script(FrontEnd& front, const std::string& script_path, const std::string& action,
                                                 int& status, Problems& problems) {
    status = status_diagnostics;
    const checked::Script* script = front.script();
    if (!script) {
        report_diagnostics(front, problems);
        return std::nullopt;
    }
    if (script->actions.empty()) {
        problems.error(fmt::format("'{}' has no action", script_path), script_path);
        return std::nullopt;
    }
    const checked::Action* chosen = &script->actions.front();
    if (!action.empty()) {
        chosen = nullptr;
        std::string names;
        for (const checked::Action& a : script->actions) {
            if (a.name == action) chosen = &a;
            names += (names.empty() ? "" : ", ") + a.name;
        }
        if (!chosen) {
            problems.error(fmt::format("'{}' has no action '{}' (it has {})", script_path, action, names), script_path);
            status = status_usage;
            return std::nullopt;
        }
    }
    if (chosen->is_flat()) check_compilable(front, chosen->name);
    std::optional<checked::Script> flat = flat_script(front, chosen->name);
    if (!flat) {
        report_diagnostics(front, problems);
        return std::nullopt;
    }
    return flat;
}

bool within_frame_limit(const checked::Script& flat, const std::string& script_path,
                        const compiler::CompileOptions& options, double max_frames, std::string_view hint) {
    Problems problems;
    return within_frame_limit(flat, script_path, options, max_frames, hint, problems);
}

bool within_frame_limit(const checked::Script& flat, const std::string& script_path,
                        const compiler::CompileOptions& options, double max_frames, std::string_view hint,
                        Problems& problems) {
    const double frames = compiler::output_frames(flat, flat.actions.front(), options);
    if (frames <= max_frames) return true;
    problems.error(fmt::format("'{}': action '{}' would compile to {:.0f} frames at {} fps: more than {:.0f}{}",
                               script_path, flat.actions.front().name, frames,
                               options.rate > 0 ? options.rate : flat.rate, max_frames, hint),
                   script_path);
    return false;
}

int report_diagnostics(const FrontEnd& front) {
    Problems problems;
    return report_diagnostics(front, problems);
}

int report_diagnostics(const FrontEnd& front, Problems& problems) {
    std::vector<Diagnostic> sorted = capped(front.diagnostics.sorted());
    problems.diagnostics(front.file(), sorted);
    if (!problems.json())
        problems.text() << fmt::format("hal: {} error{}\n", sorted.size(), sorted.size() == 1 ? "" : "s");
    return status_diagnostics;
}

}  // namespace hal::cli
