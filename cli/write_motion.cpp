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
    std::optional<runtime::Motion> profile;
    if (format == Format::bvh) {
        std::string problem;
        profile = runtime::to_bvh_profile(motion, problem);
        if (!profile) {
            render_plain_error(std::cerr, fmt::format("cannot write '{}' as BVH: {}", source, problem));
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
        render_plain_error(std::cerr, error);
        return status_usage;
    }
    return status_ok;
}

}  // namespace hal::cli
