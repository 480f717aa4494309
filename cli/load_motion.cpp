#include "cli/load_motion.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <ostream>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "diagnostics/render.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

bool report(std::ostream& out, const SourceFile& file, const Diagnostics& diagnostics) {
    for (const Diagnostic& d : diagnostics.sorted()) render_text(out, file, d);
    return !diagnostics.has_errors();
}

// read_source, reporting on `out` instead of standard error.
std::optional<SourceFile> read_source_to(std::ostream& out, const std::string& path) {
    std::string error;
    std::optional<std::string> text = read_file(path, error);
    if (text && text->size() >= std::numeric_limits<std::uint32_t>::max())
        error = fmt::format("cannot read '{}': larger than 4 GiB", path), text.reset();
    if (!text) {
        render_plain_error(out, error);
        return std::nullopt;
    }
    return SourceFile(path, std::move(*text));
}

// The ASF for `amc`: the given one, else the only .asf in its folder.
std::optional<std::string> find_asf(std::ostream& out, const std::string& amc, const std::string& given) {
    if (!given.empty()) return given;
    fs::path folder = fs::path(amc).parent_path();
    std::error_code ec;
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(folder.empty() ? "." : folder, ec))
        if (format_of(entry.path().string()) == Format::asf) found.push_back(entry.path());
    if (found.size() == 1) return found[0].string();
    render_plain_error(out, fmt::format("'{}' needs its skeleton: give --asf FILE ({})", amc,
                                        found.empty() ? "no .asf beside it" : "several .asf beside it"));
    return std::nullopt;
}

}  // namespace

std::string rate_problem(double rate) {
    return rate > 0 && rate <= 1e6 ? std::string() : "--rate must be above 0 and at most 1000000";
}

std::optional<Format> format_of(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".bvh") return Format::bvh;
    if (ext == ".asf") return Format::asf;
    if (ext == ".amc") return Format::amc;
    return std::nullopt;
}

std::optional<Loaded> load_motion(const std::string& path, const LoadOptions& options, int& status,
                                  std::ostream& reports) {
    status = status_usage;
    std::optional<Format> format = format_of(path);
    if (!format) {
        render_plain_error(reports, fmt::format("'{}': unknown format (expected .bvh, .asf or .amc)", path));
        return std::nullopt;
    }
    if (options.rate) {
        if (std::string problem = rate_problem(*options.rate); !problem.empty()) {
            render_plain_error(reports, problem);
            return std::nullopt;
        }
    }
    Loaded loaded{*format, {}, {}};
    if (*format == Format::bvh) {
        std::optional<SourceFile> source = read_source_to(reports, path);
        if (!source) return std::nullopt;
        Diagnostics diagnostics;
        std::optional<runtime::Motion> motion = runtime::read_bvh(*source, diagnostics, {options.rate});
        status = status_diagnostics;
        if (!report(reports, *source, diagnostics) || !motion) return std::nullopt;
        loaded.motion = std::move(*motion);
        status = status_ok;
        return loaded;
    }
    std::string asf_path = path;
    if (*format == Format::amc) {
        std::optional<std::string> found = find_asf(reports, path, options.asf);
        if (!found) return std::nullopt;
        asf_path = *found;
        loaded.skeleton_path = asf_path;
    }
    std::optional<SourceFile> asf_source = read_source_to(reports, asf_path);
    if (!asf_source) return std::nullopt;
    Diagnostics asf_diagnostics;
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(*asf_source, asf_diagnostics);
    status = status_diagnostics;
    if (!report(reports, *asf_source, asf_diagnostics) || !skeleton) return std::nullopt;
    loaded.motion.skeleton = std::move(*skeleton);
    loaded.motion.clip.channels = loaded.motion.skeleton.channel_count();
    if (*format == Format::amc) {
        status = status_usage;
        std::optional<SourceFile> source = read_source_to(reports, path);
        if (!source) return std::nullopt;
        Diagnostics diagnostics;
        std::optional<runtime::Clip> clip =
            runtime::read_amc(*source, loaded.motion.skeleton, diagnostics, {options.rate.value_or(120)});
        status = status_diagnostics;
        if (!report(reports, *source, diagnostics) || !clip) return std::nullopt;
        loaded.motion.clip = std::move(*clip);
    }
    status = status_ok;
    return loaded;
}

}  // namespace hal::cli
