#include "cli/io.hpp"

#include "diagnostics/render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>

namespace hal::cli {

std::optional<std::string> read_file(const std::string& path, std::string& error) {
    if (path == "-") {
        std::ostringstream buffer;
        buffer << std::cin.rdbuf();
        return buffer.str();
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        error = fmt::format("cannot read '{}': is a directory", path);
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = fmt::format("cannot read '{}': {}", path, std::strerror(errno));
        return std::nullopt;
    }
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        error = fmt::format("cannot read '{}': read error", path);
        return std::nullopt;
    }
    return text;
}

namespace {

// What a file given as a script is instead, by its first line: "a BVH
// capture", "an AMC capture", "an ASF skeleton", "not text"; empty when it
// may be a script.
std::string other_format(std::string_view text) {
    if (text.find('\0') != std::string_view::npos) return "not text (it holds NUL bytes)";
    for (std::size_t start = 0; (start = text.find_first_not_of(" \t\r\n", start)) != std::string_view::npos;) {
        std::size_t end = std::min(text.size(), text.find_first_of("\r\n", start));
        std::string_view first = text.substr(start, end - start);  // the first line that is not blank
        auto starts = [&first](std::string_view prefix) { return first.substr(0, prefix.size()) == prefix; };
        if (starts("#!OML:ASF")) return "an AMC capture";
        if (starts("#")) {  // a comment, in any of the four formats
            start = end;
            continue;
        }
        if (starts("HIERARCHY")) return "a BVH capture";
        if (starts(":FULLY-SPECIFIED") || starts(":DEGREES")) return "an AMC capture";
        if (starts(":version") || starts(":name") || starts(":units")) return "an ASF skeleton";
        return {};
    }
    return {};
}

}  // namespace

std::optional<SourceFile> read_source(const std::string& path, std::string& error) {
    std::optional<std::string> text = read_file(path, error);
    if (text && text->size() >= std::numeric_limits<std::uint32_t>::max())
        error = fmt::format("cannot read '{}': larger than 4 GiB", path), text.reset();
    if (!text) return std::nullopt;
    if (std::string other = other_format(*text); !other.empty()) {
        const std::string name = path == "-" ? "<stdin>" : path;
        error = other.starts_with("not")   ? fmt::format("'{}' is not a script: it is {}", name, other)
                : other.ends_with("skeleton") ? fmt::format("'{}' is {}, not a script: use hal info", name, other)
                                              : fmt::format("'{}' is {}, not a script: use hal info or hal analyze", name, other);
        return std::nullopt;
    }
    return SourceFile(path == "-" ? "<stdin>" : path, std::move(*text));
}

std::optional<SourceFile> read_source(const std::string& path) {
    std::string error;
    std::optional<SourceFile> source = read_source(path, error);
    if (!source) render_plain_error(std::cerr, error);
    return source;
}

std::string path_reference(const std::string& target, const std::filesystem::path& folder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path base = fs::weakly_canonical(folder.empty() ? fs::current_path(ec) : fs::absolute(folder, ec), ec);
    fs::path to = ec ? fs::path() : fs::weakly_canonical(fs::absolute(target, ec), ec);
    if (ec) return fs::absolute(target, ec).lexically_normal().generic_string();
    fs::path relative = to.lexically_relative(base);
    std::size_t up = 0, depth = 0;
    for (const fs::path& part : relative) up += part == "..";
    for (const fs::path& part : base.relative_path()) depth += !part.empty();
    if (relative.empty() || (up > 0 && up >= depth)) return to.lexically_normal().generic_string();
    return relative.lexically_normal().generic_string();
}

bool write_file_atomically(const std::string& path, const std::string& contents, std::string& error) {
    std::string temporary = path + ".hal-tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            error = fmt::format("cannot write '{}': {}", path, std::strerror(errno));
            return false;
        }
        out << contents;
        out.flush();
        if (!out) {
            error = fmt::format("cannot write '{}': write error", path);
            std::remove(temporary.c_str());
            return false;
        }
    }
    std::error_code ec;  // keep the replaced file's permissions
    if (auto existing = std::filesystem::status(path, ec); !ec && std::filesystem::exists(existing))
        std::filesystem::permissions(temporary, existing.permissions(), ec);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        error = fmt::format("cannot replace '{}': {}", path, std::strerror(errno));
        std::remove(temporary.c_str());
        return false;
    }
    return true;
}

}  // namespace hal::cli
