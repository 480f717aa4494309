#include "cli/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <thread>

#include "cli/io.hpp"
#include "cli/load_motion.hpp"

namespace hal::cli {
namespace {

namespace fs = std::filesystem;

bool is_capture(const fs::path& path) {
    std::optional<Format> format = format_of(path.string());
    return format == Format::bvh || format == Format::amc;
}

std::string_view trim(std::string_view s) {
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace

std::optional<std::vector<std::string>> read_path_list(const std::string& list, std::string& error) {
    std::optional<std::string> text = read_file(list, error);
    if (!text) return std::nullopt;
    std::vector<std::string> paths;
    std::string_view rest = *text;
    while (!rest.empty()) {
        std::size_t end = rest.find('\n');
        std::string_view line = trim(rest.substr(0, end));
        rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
        if (!line.empty() && line.front() != '#') paths.emplace_back(line);
    }
    return paths;
}

std::optional<std::vector<std::string>> inputs_and_list(const std::vector<std::string>& inputs, const std::string& list,
                                                        std::string& error) {
    std::vector<std::string> paths = inputs;
    if (list.empty()) return paths;
    std::optional<std::vector<std::string>> listed = read_path_list(list, error);
    if (!listed) return std::nullopt;
    paths.insert(paths.end(), listed->begin(), listed->end());
    return paths;
}

std::optional<std::vector<BatchFile>> plan_batch(const std::vector<std::string>& inputs,
                                                 const std::string& output_folder, std::string& error) {
    const fs::path out = output_folder;
    std::vector<BatchFile> files;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (!fs::is_directory(input, ec)) {
            files.push_back({input, (out / fs::path(input).stem()).concat(".hal").string()});
            continue;
        }
        std::vector<fs::path> found;
        fs::recursive_directory_iterator it(input, fs::directory_options::skip_permission_denied, ec), end;
        for (; !ec && it != end; it.increment(ec)) {
            std::error_code type_ec;
            if (it->is_regular_file(type_ec) && is_capture(it->path())) found.push_back(it->path());
        }
        if (ec) {
            error = fmt::format("cannot search '{}': {}", input, ec.message());
            return std::nullopt;
        }
        std::sort(found.begin(), found.end());
        for (const fs::path& path : found) {
            fs::path relative = path.lexically_relative(input);
            files.push_back({path.string(), (out / relative.replace_extension(".hal")).string()});
        }
    }
    std::map<std::string, const BatchFile*> by_output;
    for (const BatchFile& file : files) {
        auto [at, inserted] = by_output.emplace(fs::path(file.output).lexically_normal().generic_string(), &file);
        if (!inserted) {
            error = fmt::format("'{}' and '{}' would both be written to '{}'", at->second->input, file.input,
                                file.output);
            return std::nullopt;
        }
    }
    return files;
}

void run_parallel(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work) {
    std::atomic<std::size_t> next = 0;
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < count;) work(i);
    };
    std::size_t n = std::min<std::size_t>(std::max(threads, 1u), count);
    if (n <= 1) return worker();
    std::vector<std::jthread> pool;
    pool.reserve(n);
    for (std::size_t t = 0; t < n; ++t) pool.emplace_back(worker);
}

}  // namespace hal::cli
