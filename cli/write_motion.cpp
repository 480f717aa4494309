#include "cli/write_motion.hpp"

#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "diagnostics/render.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"

namespace hal::cli {

int write_motion(const std::string& path, Format format, const runtime::Motion& motion, const std::string& source,
                 const std::string& asf) {
    std::string text;
    if (format == Format::amc) {
        text = runtime::write_amc(motion.skeleton, motion.clip,
                                  asf.empty() ? std::string() : path_reference(asf, std::filesystem::path(path).parent_path()));
    } else {
        std::string problem;
        std::optional<runtime::Motion> profile = runtime::to_bvh_profile(motion, problem);
        if (!profile) {
            render_plain_error(std::cerr, fmt::format("cannot write '{}' as BVH: {}", source, problem));
            return status_diagnostics;
        }
        text = runtime::write_bvh(*profile);
    }
    std::string error;
    if (!write_file_atomically(path, text, error)) {
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

}  // namespace hal::cli
