#include "cli/figure_output.hpp"

#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {

bool check_figure_path(const std::string& path) {
    if (path.empty() || plot::image_format_of(path)) return true;
    render_plain_error(std::cerr, fmt::format("'{}': a figure is written as .svg or .png", path));
    return false;
}

int write_figure(const plot::Canvas& canvas, const std::string& path) {
    std::string error;
    if (canvas.write(path, error)) return status_ok;
    render_plain_error(std::cerr, error);
    return status_usage;
}

}  // namespace hal::cli
