// hal fmt FILE...: print scripts in canonical form, rewrite them (-i), or
// report which are not canonical (--check).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "diagnostics/error_budget.hpp"
#include "diagnostics/render.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"

namespace hal::cli {
namespace {

struct FmtOptions {
    std::vector<std::string> files;
    bool in_place = false;
    bool check = false;
};

int run_fmt(const FmtOptions& options) {
    int status = status_ok;
    for (const std::string& path : options.files) {
        std::optional<SourceFile> source = read_source(path);
        if (!source) {
            status = status_usage;
            continue;
        }
        const SourceFile& file = *source;
        Diagnostics diagnostics;
        ast::Script script = parse(file, diagnostics);
        if (diagnostics.has_errors()) {
            for (const Diagnostic& d : capped(diagnostics.sorted())) render_text(std::cerr, file, d);
            std::cerr << fmt::format("hal: not formatting '{}': it does not parse\n", file.path());
            status = std::max<int>(status, status_diagnostics);
            continue;
        }
        std::string formatted = format(script);
        if (options.check) {
            if (formatted != file.text()) {
                std::cerr << fmt::format("hal: '{}' is not in canonical form (run 'hal fmt -i')\n",
                                         file.path());
                status = std::max<int>(status, status_diagnostics);
            }
        } else if (options.in_place) {
            if (path == "-") {
                render_plain_error(std::cerr, "-i cannot rewrite standard input");
                status = status_usage;
            } else if (std::string error;
                       formatted != file.text() && !write_file_atomically(path, formatted, error)) {
                render_plain_error(std::cerr, error);
                status = status_usage;
            }
        } else {
            std::cout << formatted;
        }
    }
    return status;
}

}  // namespace

void add_fmt_command(CLI::App& app, int& status) {
    auto options = std::make_shared<FmtOptions>();
    CLI::App* sub = app.add_subcommand("fmt", "Print scripts in canonical form (comments kept)");
    sub->add_option("files", options->files, "Scripts to format ('-' reads standard input)")->required()->type_name("FILE");
    auto* in_place = sub->add_flag("-i,--in-place", options->in_place, "Rewrite the files in place");
    sub->add_flag("--check", options->check,
                  "Change nothing; exit 1 if a file is not in canonical form")
        ->excludes(in_place);
    sub->footer("Exit status: 0 success, 1 a file does not parse (or, with --check, is not "
                "canonical), 2 usage or I/O error.");
    sub->callback([options, &status] { status = run_fmt(*options); });
}

}  // namespace hal::cli
