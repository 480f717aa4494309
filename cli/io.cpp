#include "cli/io.hpp"

#include "diagnostics/render.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>

namespace hal::cli {

namespace {

// An open file descriptor, closed on scope exit.
struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

// Opens `path` for reading; -1 with `error` set (as read_file words it) when
// it cannot be read or is a directory. `info` is its fstat.
int open_for_reading(const std::string& path, struct stat& info, std::string& error) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = fmt::format("cannot read '{}': {}", path, std::strerror(errno));
        return -1;
    }
    if (::fstat(fd, &info) != 0 || S_ISDIR(info.st_mode)) {
        error = S_ISDIR(info.st_mode) ? fmt::format("cannot read '{}': is a directory", path)
                                      : fmt::format("cannot read '{}': {}", path, std::strerror(errno));
        ::close(fd);
        return -1;
    }
    return fd;
}

// Everything left on `fd`, into `text`: one read when `size_hint` is the
// exact size (a regular file), growing by doubling otherwise. False on a read
// error.
bool read_all(int fd, std::string& text, std::size_t size_hint) {
    std::size_t used = 0;
    text.resize(std::max<std::size_t>(size_hint + 1, 4096));  // + 1: the read that sees the end
    for (;;) {
        if (used == text.size()) text.resize(2 * text.size());
        ssize_t n = ::read(fd, text.data() + used, text.size() - used);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        if (n == 0) break;
        used += static_cast<std::size_t>(n);
    }
    text.resize(used);
    return true;
}

}  // namespace

std::optional<std::string> read_file(const std::string& path, std::string& error) {
    if (path == "-") {
        std::string text;
        if (!read_all(STDIN_FILENO, text, 0)) {
            error = "cannot read standard input: read error";
            return std::nullopt;
        }
        return text;
    }
    struct stat info {};
    Descriptor file{open_for_reading(path, info, error)};
    if (file.fd < 0) return std::nullopt;
    std::string text;
    if (!read_all(file.fd, text, S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0)) {
        error = fmt::format("cannot read '{}': read error", path);
        return std::nullopt;
    }
    return text;
}

std::optional<SourceFile> read_mapped(const std::string& path, std::string& error) {
    std::optional<SourceFile> result;
    auto too_large = [&](std::size_t size) {
        if (size < std::numeric_limits<std::uint32_t>::max()) return false;
        error = fmt::format("cannot read '{}': larger than 4 GiB", path);
        return true;
    };
    if (path != "-") {
        struct stat info {};
        Descriptor file{open_for_reading(path, info, error)};
        if (file.fd < 0) return std::nullopt;
        const auto size = static_cast<std::size_t>(info.st_size);
        if (S_ISREG(info.st_mode) && size > 0) {
            if (too_large(size)) return std::nullopt;
            void* bytes = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd, 0);
            if (bytes != MAP_FAILED) {
                std::shared_ptr<const void> owner(bytes, [size](const void* p) { ::munmap(const_cast<void*>(p), size); });
                return SourceFile(path, std::move(owner), std::string_view(static_cast<const char*>(bytes), size));
            }
        }
    }
    std::optional<std::string> text = read_file(path, error);  // standard input, a pipe, an empty file
    if (!text || too_large(text->size())) return std::nullopt;
    return SourceFile(path, std::move(*text));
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

std::string action_name(const std::string& path) {
    std::string name = std::filesystem::path(path).stem().string();
    auto ascii_alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    for (char& c : name)
        if (!ascii_alpha(c) && !(c >= '0' && c <= '9') && c != '_' && c != '-') c = '_';
    if (name.empty() || !(ascii_alpha(name[0]) || name[0] == '_')) name = "clip_" + name;
    return name;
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
    return write_file_atomically(path, [&contents](const TextPieces& put) { put(contents); }, error);
}

bool write_file_atomically(const std::string& path, const std::function<void(const TextPieces&)>& produce,
                           std::string& error) {
    std::string temporary = path + ".hal-tmp";
    {
        std::FILE* out = std::fopen(temporary.c_str(), "wb");
        if (!out) {
            error = fmt::format("cannot write '{}': {}", path, std::strerror(errno));
            return false;
        }
        bool written = true;
        produce([out, &written](std::string_view piece) {
            if (written && !piece.empty()) written = std::fwrite(piece.data(), 1, piece.size(), out) == piece.size();
        });
        written = std::fclose(out) == 0 && written;
        if (!written) {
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
