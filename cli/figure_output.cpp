#include "cli/figure_output.hpp"

#include <fmt/format.h>

#include "cli/commands.hpp"

namespace hal::cli {

bool check_figure_path(const std::string& path) {
    Problems problems;
    return check_figure_path(path, problems);
}

bool check_figure_path(const std::string& path, Problems& problems) {
    if (path.empty() || plot::image_format_of(path)) return true;
    problems.error(fmt::format("'{}': a figure is written as .svg or .png", path), path);
    return false;
}

int write_figure(const plot::Canvas& canvas, const std::string& path) {
    Problems problems;
    return write_figure(canvas, path, problems);
}

int write_figure(const plot::Canvas& canvas, const std::string& path, Problems& problems) {
    std::string error;
    if (canvas.write(path, error)) return status_ok;
    problems.error(error, path);
    return status_usage;
}

}  // namespace hal::cli
