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
    std::optional<runtime::Motion> profile;
    if (format == Format::bvh) {
        std::string problem;
        profile = runtime::to_bvh_profile(motion, problem);
        if (!profile) {
            problems.error(fmt::format("cannot write '{}' as BVH: {}", source, problem), path);
            return status_diagnostics;
        }
    }
    const std::string header_asf =
        format == Format::amc && !asf.empty() ? path_reference(asf, std::filesystem::path(path).parent_path()) : std::string();
    // The text goes out in chunks of about 1 MiB, never whole in memory.
    auto produce = [&](const TextPieces& put) {
        runtime::TextSink sink(put);
        if (format == Format::amc) runtime::write_amc(motion.skeleton, motion.clip, header_asf, sink);
        else runtime::write_bvh(*profile, sink);
    };
    std::string error;
    if (!write_file_atomically(path, produce, error)) {
        problems.error(error, path);
        return status_usage;
    }
    return status_ok;
}

}  // namespace hal::cli
