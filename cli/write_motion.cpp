#include "cli/write_motion.hpp"

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"

namespace hal::cli {

int write_motion(const std::string& path, Format format, const runtime::Motion& motion, const std::string& source,
                 const std::string& asf) {
    Problems problems;
    return write_motion(path, format, motion, source, asf, problems);
}

int write_motion(const std::string& path, Format format, const runtime::Motion& motion, const std::string& source,
                 const std::string& asf, Problems& problems) {
    std::string text;
    if (format == Format::amc) {
        text = runtime::write_amc(motion.skeleton, motion.clip,
                                  asf.empty() ? std::string() : path_reference(asf, std::filesystem::path(path).parent_path()));
    } else {
        std::string problem;
        std::optional<runtime::Motion> profile = runtime::to_bvh_profile(motion, problem);
        if (!profile) {
            problems.error(fmt::format("cannot write '{}' as BVH: {}", source, problem), path);
            return status_diagnostics;
        }
        text = runtime::write_bvh(*profile);
    }
    std::string error;
    if (!write_file_atomically(path, text, error)) {
        problems.error(error, path);
        return status_usage;
    }
    return status_ok;
}

}  // namespace hal::cli
