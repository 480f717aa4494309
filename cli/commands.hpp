// The subcommands of the `hal` executable. Each add_* registers one
// subcommand (its options and --help) on the app; when the subcommand runs it
// stores its exit status in `status`.
#pragma once

#include <CLI/CLI.hpp>

namespace hal::cli {

// Exit statuses shared by every subcommand.
enum Status : int {
    status_ok = 0,
    status_diagnostics = 1,  // the input has problems, reported as diagnostics
    status_usage = 2,        // bad command line, or a file could not be read or written
};

void add_check_command(CLI::App& app, int& status);
void add_fmt_command(CLI::App& app, int& status);
void add_info_command(CLI::App& app, int& status);
void add_convert_command(CLI::App& app, int& status);
void add_compile_command(CLI::App& app, int& status);
void add_expand_command(CLI::App& app, int& status);
void add_roundtrip_command(CLI::App& app, int& status);
void add_diff_command(CLI::App& app, int& status);
void add_measure_command(CLI::App& app, int& status);
// hal measure reproducibility and hal measure selectivity, under `measure`.
void add_measure_table_commands(CLI::App& measure, int& status);
void add_analyze_command(CLI::App& app, int& status);
void add_compress_bench_command(CLI::App& app, int& status);
void add_encode_command(CLI::App& app, int& status);
void add_decode_command(CLI::App& app, int& status);
void add_plot_command(CLI::App& app, int& status);
void add_view_command(CLI::App& app, int& status);
void add_lsp_command(CLI::App& app, int& status);

}  // namespace hal::cli
