// hal: one executable, one subcommand per job. Exit status: 0 success,
// 1 diagnostics, 2 usage or I/O error.
#include <fmt/format.h>

#include <cctype>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "diagnostics/closest_name.hpp"
#include "diagnostics/render.hpp"

int main(int argc, char** argv) {
    CLI::App app{"hal: the Human Activity Language toolkit: write, check and format movement scripts; read, describe, convert and analyse motion capture",
                 "hal"};
    app.set_version_flag("--version", "hal 0.1 (notation versions 1 and 2)");
    app.require_subcommand(1);
    app.footer("Run 'hal SUBCOMMAND --help' for a subcommand's options.\n"
               "Exit status: 0 success, 1 diagnostics, 2 usage or I/O error.");

    int status = hal::cli::status_ok;
    hal::cli::add_check_command(app, status);
    hal::cli::add_fmt_command(app, status);
    hal::cli::add_info_command(app, status);
    hal::cli::add_convert_command(app, status);
    hal::cli::add_analyze_command(app, status);
    hal::cli::add_compile_command(app, status);
    hal::cli::add_expand_command(app, status);
    hal::cli::add_roundtrip_command(app, status);
    hal::cli::add_diff_command(app, status);
    hal::cli::add_measure_command(app, status);
    hal::cli::add_compress_bench_command(app, status);
    hal::cli::add_encode_command(app, status);
    hal::cli::add_decode_command(app, status);
    hal::cli::add_plot_command(app, status);
    hal::cli::add_view_command(app, status);
    hal::cli::add_lsp_command(app, status);

    auto is_subcommand = [&app](const std::string& name) {
        for (const CLI::App* sub : app.get_subcommands({}))
            if (sub->get_name() == name) return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
        std::optional<std::string> guess = hal::closest_name(argv[1], names);
        hal::render_plain_error(std::cerr, guess ? fmt::format("unknown subcommand '{}' (did you mean '{}'? see 'hal --help')",
                                                               argv[1], *guess)
                                                 : fmt::format("unknown subcommand '{}' (see 'hal --help')", argv[1]));
        return hal::cli::status_usage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // CLI11's own errors in hal's form: "hal: error: files is required (see 'hal check --help')"
        std::string message = e.what(), command = "hal";
        if (!message.empty()) message[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(message[0])));
        for (const CLI::App* at = &app; !at->get_subcommands().empty();) {
            at = at->get_subcommands().front();
            command += " " + at->get_name();
        }
        hal::render_plain_error(std::cerr, fmt::format("{} (see '{} --help')", message, command));
        return hal::cli::status_usage;
    }
    return status;
}
