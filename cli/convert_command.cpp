// hal convert IN -o OUT: BVH or AMC to BVH (the writer's profile), AMC to AMC.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/io.hpp"
#include "cli/load_motion.hpp"
#include "cli/write_motion.hpp"
#include "diagnostics/render.hpp"

namespace hal::cli {
namespace {

struct ConvertOptions {
    std::string input, output;
    LoadOptions load;
    double rate = 0;
    bool rate_given = false;
};

int run_convert(ConvertOptions& o) {
    if (o.rate_given) o.load.rate = o.rate;
    std::optional<Format> target = format_of(o.output);
    if (target != Format::bvh && target != Format::amc) {
        render_plain_error(std::cerr, fmt::format("'{}': the output must be a .bvh or .amc file", o.output));
        return status_usage;
    }
    int status;
    std::optional<Loaded> loaded = load_motion(o.input, o.load, status);
    if (!loaded) return status;
    if (loaded->format == Format::asf) {
        render_plain_error(std::cerr, fmt::format("'{}' is a skeleton without motion: convert its .amc", o.input));
        return status_usage;
    }
    if (*target == Format::amc && loaded->format != Format::amc) {
        render_plain_error(std::cerr, "AMC output needs an ASF skeleton: convert from an .amc file");
        return status_usage;
    }
    return write_motion(o.output, *target, loaded->motion, o.input, loaded->skeleton_path);
}

}  // namespace

void add_convert_command(CLI::App& app, int& status) {
    auto options = std::make_shared<ConvertOptions>();
    CLI::App* sub = app.add_subcommand(
        "convert", "Convert a capture, keeping its motion: BVH or AMC to BVH, AMC to AMC (format from -o)");
    sub->add_option("input", options->input, "A .bvh or .amc file")->required()->type_name("FILE");
    sub->add_option("-o,--output", options->output, "The .bvh or .amc file to write")->required()->type_name("FILE");
    sub->add_option("--asf", options->load.asf, "The skeleton of an AMC input (default: the .asf beside it)")->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate to use instead of the input's (AMC: 120 by default)")->type_name("FPS");
    sub->footer("BVH output follows the profile every consumer loads: one root with position channels, three\n"
                "rotation channels per joint, plain unique names. The output is written whole or not at all.\n"
                "Exit status: 0 success, 1 the input has problems, 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_convert(*options);
    });
}

}  // namespace hal::cli
