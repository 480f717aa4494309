#include "cli/script_front_end.hpp"

#include "cli/skeleton_channels.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/skeleton_check.hpp"

namespace hal::cli {

std::optional<std::filesystem::path> declared_skeleton(const ast::Script& script, const SourceFile& file) {
    const ast::SkeletonLine* line = skeleton_line(script);
    if (!line) return std::nullopt;
    std::filesystem::path path = ast::unquote(line->path);
    if (path.is_relative() && file.path() != "<stdin>") path = std::filesystem::path(file.path()).parent_path() / path;
    return path;
}

FrontEnd run_front_end(SourceFile source, bool with_skeleton) {
    FrontEnd f;
    f.file = std::make_unique<SourceFile>(std::move(source));
    const SourceFile& file = *f.file;
    f.ast = parse(file, f.diagnostics);
    f.script = check(f.ast, file, f.diagnostics);
    if (with_skeleton)
        if (std::optional<std::filesystem::path> path = declared_skeleton(f.ast, file)) {
            std::string why;
            if (std::optional<SkeletonChannels> skeleton = load_skeleton_channels(path->string(), why))
                check_tracks_against(f.ast, file, *skeleton, f.diagnostics);
            else
                skeleton_unusable(*skeleton_line(f.ast), file, why, f.diagnostics);
        }
    if (f.diagnostics.has_errors()) f.script.reset();
    return f;
}

}  // namespace hal::cli
