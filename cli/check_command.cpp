// hal check FILE...: parse and check scripts, report every problem.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/json_output.hpp"
#include "diagnostics/error_budget.hpp"
#include "diagnostics/json.hpp"
#include "diagnostics/render.hpp"
#include "cli/script_front_end.hpp"

namespace hal::cli {
namespace {

struct CheckOptions {
    std::vector<std::string> files;
    std::string format = "text";
    bool skeleton = true;
};

std::string plural(std::size_t n, const char* word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

int run_check(const CheckOptions& options) {
    bool json = options.format == "json";
    bool io_failed = false;
    std::size_t errors = 0, failed_files = 0;
    Json report = {{"files", Json::array()}};
    for (const std::string& path : options.files) {
        std::string error;
        std::optional<SourceFile> source = read_source(path, error);
        if (!source) {
            render_plain_error(std::cerr, error);
            io_failed = true;
            if (json) {  // the JSON carries it too, as a problem without a position
                report["files"].push_back(file_problems_json(path, {plain_error_json(path, error)}));
            }
            continue;
        }
        FrontEnd front = run_front_end(std::move(*source), options.skeleton, true);
        const SourceFile& file = front.file();
        std::vector<Diagnostic> sorted = capped(front.diagnostics.sorted());
        errors += sorted.size();
        failed_files += !sorted.empty();
        if (json) {
            Json list = Json::array();
            for (const Diagnostic& d : sorted) list.push_back(diagnostic_json(file, d));
            report["files"].push_back({{"file", file.path()}, {"errors", sorted.size()}, {"diagnostics", std::move(list)}});
        } else {
            for (const Diagnostic& d : sorted) render_text(std::cerr, file, d);
        }
    }
    if (json) print_json(report);
    else if (errors)
        std::cerr << (options.files.size() == 1
                          ? fmt::format("hal: {}\n", plural(errors, "error"))
                          : fmt::format("hal: {} in {} of {} files\n", plural(errors, "error"),
                                        failed_files, options.files.size()));
    if (io_failed) return status_usage;
    return errors ? status_diagnostics : status_ok;
}

}  // namespace

void add_check_command(CLI::App& app, int& status) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check", "Check scripts: report every syntax and semantic problem, like a compiler");
    sub->add_option("files", options->files, "Scripts to check ('-' reads standard input)")
        ->required()->type_name("FILE");
    sub->add_option("--format", options->format, "Output: text (diagnostics on stderr) or json (on stdout)")
        ->check(CLI::IsMember({"text", "json"}));
    sub->add_flag_callback("--no-skeleton", [options] { options->skeleton = false; },
                           "Do not check the tracks against the script's skeleton file");
    sub->footer("A script's 'skeleton' file (relative to the script; to the current folder for '-') is read,\n"
                "and every track must name one of its joints and channels. Imported scripts are checked too, and every action is expanded\n"
                "(what 'hal expand' prints), so problems of composition are reported where they are written.\n"
                "Exit status: 0 all valid, 1 diagnostics, 2 usage or I/O error.");
    sub->callback([options, &status] { status = run_check(*options); });
}

}  // namespace hal::cli
