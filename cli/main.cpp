// hal: one executable, one subcommand per job. Exit status: 0 success,
// 1 diagnostics, 2 usage or I/O error.
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"hal: the Human Activity Language toolkit: write, check and format movement scripts",
                 "hal"};
    app.set_version_flag("--version", "hal 0.1 (notation version 1)");
    app.require_subcommand(1);
    app.footer("Run 'hal SUBCOMMAND --help' for a subcommand's options.\n"
               "Exit status: 0 success, 1 diagnostics, 2 usage or I/O error.");

    int status = hal::cli::status_ok;
    hal::cli::add_check_command(app, status);
    hal::cli::add_fmt_command(app, status);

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
