#include "cli/load_motion.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <ostream>
#include <vector>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

bool report(Problems& out, const SourceFile& file, const Diagnostics& diagnostics) {
    out.diagnostics(file, diagnostics.sorted());
    return !diagnostics.has_errors();
}

// read_source, reporting on `out` instead of standard error.
std::optional<SourceFile> read_source_to(Problems& out, const std::string& path) {
    std::string error;
    std::optional<SourceFile> source = read_mapped(path, error);
    if (!source) out.error(error, path);
    return source;
}

// The ASF for `amc`: the given one, else the one its header names (relative
// to its folder) when that is a file, else the only .asf in its folder.
std::optional<std::string> find_asf(Problems& out, const std::string& amc, const std::string& given,
                                    const std::string& header) {
    if (!given.empty()) return given;
    fs::path folder = fs::path(amc).parent_path();
    std::error_code ec;
    if (!header.empty()) {
        fs::path named = fs::path(header).is_absolute() ? fs::path(header) : folder / header;
        if (fs::is_regular_file(named, ec)) return named.lexically_normal().string();
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(folder.empty() ? "." : folder, ec))
        if (format_of(entry.path().string()) == Format::asf) found.push_back(entry.path());
    if (found.size() == 1) return found[0].string();
    out.error(fmt::format("'{}' needs its skeleton: give --asf FILE ({})", amc,
                          found.empty() ? "no .asf beside it" : "several .asf beside it"),
              amc);
    return std::nullopt;
}

}  // namespace

std::string rate_problem(double rate) {
    return rate > 0 && rate <= 1e6 ? std::string() : "--rate must be above 0 and at most 1000000";
}

std::string cutoff_problem(double cutoff_hz, double rate, const std::string& input) {
    if (cutoff_hz < rate / 2 * (1 - 1e-6)) return {};  // files round their frame times (0.00833333 s)
    return fmt::format("--cutoff {:.6g} Hz is not below the Nyquist frequency of '{}', {:.6g} Hz at {:.6g} fps: it would filter nothing",
                       cutoff_hz, input, rate / 2, rate);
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
                                  std::ostream& stream) {
    Problems problems(stream);
    return load_motion(path, options, status, problems);
}

void add_skip_option(CLI::App* sub, LoadOptions& options) {
    sub->add_option("--skip", options.skip,
                    "Drop the first N frames of every capture (default: 0; CMU's daz-friendly BVHs start with an\n"
                    "extra frame: --skip 1)")
        ->type_name("N");
}

namespace {

// Drops the frames LoadOptions::skip asks for; false (reported) when none would be left.
bool skip_frames(Loaded& loaded, const std::string& path, const LoadOptions& options, Problems& reports) {
    runtime::Clip& clip = loaded.motion.clip;
    const std::size_t skip = options.skip.value_or(0);
    if (skip == 0) return true;
    if (skip >= clip.frames) {
        reports.error(fmt::format("'{}' has {} frame{}: --skip {} leaves none", path, clip.frames,
                                  clip.frames == 1 ? "" : "s", skip),
                      path);
        return false;
    }
    if (!clip.values.empty())
        clip.values.erase(clip.values.begin(), clip.values.begin() + static_cast<std::ptrdiff_t>(skip * clip.channels));
    clip.frames -= skip;
    return true;
}

}  // namespace

std::optional<Loaded> load_motion(const std::string& path, const LoadOptions& options, int& status, Problems& reports) {
    status = status_usage;
    std::optional<Format> format = format_of(path);
    if (!format) {
        reports.error(fmt::format("'{}': unknown format (expected .bvh, .asf or .amc)", path), path);
        return std::nullopt;
    }
    if (options.rate) {
        if (std::string problem = rate_problem(*options.rate); !problem.empty()) {
            reports.error(problem, path);
            return std::nullopt;
        }
    }
    Loaded loaded{*format, {}, {}};
    if (*format == Format::bvh) {
        std::optional<SourceFile> source = read_source_to(reports, path);
        if (!source) return std::nullopt;
        Diagnostics diagnostics;
        std::optional<runtime::Motion> motion = runtime::read_bvh(*source, diagnostics, {options.rate, options.keep_values});
        status = status_diagnostics;
        if (!report(reports, *source, diagnostics) || !motion) return std::nullopt;
        loaded.motion = std::move(*motion);
        if (!skip_frames(loaded, path, options, reports)) {
            status = status_usage;
            return std::nullopt;
        }
        status = status_ok;
        return loaded;
    }
    std::string asf_path = path;
    std::optional<SourceFile> amc_source;
    if (*format == Format::amc) {
        amc_source = read_source_to(reports, path);
        if (!amc_source) return std::nullopt;
        std::optional<std::string> found =
            find_asf(reports, path, options.asf, runtime::amc_header_asf(amc_source->text()));
        if (!found) return std::nullopt;
        asf_path = *found;
        loaded.skeleton_path = asf_path;
    }
    std::optional<SourceFile> asf_source = read_source_to(reports, asf_path);
    if (!asf_source) return std::nullopt;
    if (std::string_view text = asf_source->text(); text.substr(std::min(text.size(), text.find_first_not_of(" \t\r\n")), 9) == "HIERARCHY") {
        reports.error(fmt::format("'{}' is a BVH capture, not an ASF skeleton", asf_path), asf_path);
        return std::nullopt;  // status 2: the wrong kind of file
    }
    Diagnostics asf_diagnostics;
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(*asf_source, asf_diagnostics);
    status = status_diagnostics;
    if (!report(reports, *asf_source, asf_diagnostics) || !skeleton) return std::nullopt;
    loaded.motion.skeleton = std::move(*skeleton);
    loaded.motion.clip.channels = loaded.motion.skeleton.channel_count();
    if (*format == Format::amc) {
        const std::optional<SourceFile>& source = amc_source;
        Diagnostics diagnostics;
        std::optional<runtime::Clip> clip =
            runtime::read_amc(*source, loaded.motion.skeleton, diagnostics, {options.rate.value_or(120), options.keep_values});
        status = status_diagnostics;
        if (!report(reports, *source, diagnostics) || !clip) return std::nullopt;
        loaded.motion.clip = std::move(*clip);
        if (!skip_frames(loaded, path, options, reports)) {
            status = status_usage;
            return std::nullopt;
        }
    }
    status = status_ok;
    return loaded;
}

}  // namespace hal::cli
