#include "cli/io.hpp"

#include "diagnostics/render.hpp"

#include <fmt/format.h>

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

std::optional<SourceFile> read_source(const std::string& path) {
    std::string error;
    std::optional<std::string> text = read_file(path, error);
    if (text && text->size() >= std::numeric_limits<std::uint32_t>::max())
        error = fmt::format("cannot read '{}': larger than 4 GiB", path), text.reset();
    if (!text) {
        render_plain_error(std::cerr, error);
        return std::nullopt;
    }
    return SourceFile(path == "-" ? "<stdin>" : path, std::move(*text));
}

bool write_file_atomically(const std::string& path, const std::string& contents, std::string& error) {
    std::string temporary = path + ".hal-tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            error = fmt::format("cannot write '{}': {}", temporary, std::strerror(errno));
            return false;
        }
        out << contents;
        out.flush();
        if (!out) {
            error = fmt::format("cannot write '{}': write error", temporary);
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
