// hal: one executable, one subcommand per job. Exit status: 0 success,
// 1 diagnostics, 2 usage or I/O error.
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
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
    hal::cli::add_measure_command(app, status);
    hal::cli::add_compress_bench_command(app, status);
    hal::cli::add_encode_command(app, status);
    hal::cli::add_decode_command(app, status);
    hal::cli::add_lsp_command(app, status);

    auto is_subcommand = [&app](const std::string& name) {
        for (const CLI::App* sub : app.get_subcommands({}))
            if (sub->get_name() == name) return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
        hal::render_plain_error(std::cerr, fmt::format("unknown subcommand '{}' (see 'hal --help')", argv[1]));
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
        app.exit(e);
        return hal::cli::status_usage;
    }
    return status;
}
