// hal info FILE: what a capture holds — skeleton, channels, frames, rate, duration.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/load_motion.hpp"
#include "diagnostics/render.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::cli {
namespace {

struct InfoOptions {
    std::string file;
    LoadOptions load;
    double rate = 0;
    bool rate_given = false;
    std::string format = "text";
};

const char* format_name(Format f) { return f == Format::bvh ? "bvh" : f == Format::asf ? "asf" : "amc"; }

std::string channel_names(const runtime::Skeleton& s, const runtime::Joint& j, const char* separator) {
    std::string out;
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
        if (c) out += separator;
        out += s.channel_name(j.channels[c]);
    }
    return out;
}

int depth_of(const runtime::Skeleton& s, int j) {
    int d = 0;
    for (; s.joints[j].parent >= 0; j = s.joints[j].parent) ++d;
    return d;
}

void print_text(const InfoOptions& o, const Loaded& l, double height) {
    const runtime::Skeleton& s = l.motion.skeleton;
    const runtime::Clip& c = l.motion.clip;
    std::cout << fmt::format("file      {}\n", o.file);
    std::cout << fmt::format("format    {}{}\n", format_name(l.format),
                             l.skeleton_path.empty() ? "" : fmt::format(" (skeleton {})", l.skeleton_path));
    std::cout << fmt::format("joints    {}\n", s.joints.size());
    std::cout << fmt::format("channels  {}\n", s.channel_count());
    if (l.format != Format::asf) {
        std::cout << fmt::format("frames    {}\n", c.frames);
        std::cout << fmt::format("rate      {:.6g} fps{}\n", c.rate(),
                                 l.format == Format::amc && !o.load.rate ? " (AMC stores no rate: 120 assumed, --rate sets it)" : "");
        std::cout << fmt::format("duration  {:.6g} s\n", static_cast<double>(c.frames) * c.frame_time);
    }
    std::cout << fmt::format("height    {:.6g}{}\n", height,
                             s.metres_per_unit > 0 ? fmt::format(" units ({:.4g} m)", height * s.metres_per_unit) : " units");
    std::cout << "skeleton\n";
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        std::string channels = channel_names(s, s.joints[j], " ");
        std::cout << fmt::format("  {:{}}{}{}{}\n", "", 2 * depth_of(s, static_cast<int>(j)), s.joints[j].name,
                                 channels.empty() ? "" : "  ", channels);
    }
}

void print_json(const InfoOptions& o, const Loaded& l, double height) {
    const runtime::Skeleton& s = l.motion.skeleton;
    const runtime::Clip& c = l.motion.clip;
    std::cout << fmt::format("{{\"file\":{},\"format\":\"{}\",", json_quote(o.file), format_name(l.format));
    if (!l.skeleton_path.empty()) std::cout << fmt::format("\"skeleton\":{},", json_quote(l.skeleton_path));
    std::cout << fmt::format("\"joint_count\":{},\"channel_count\":{},", s.joints.size(), s.channel_count());
    if (l.format != Format::asf)
        std::cout << fmt::format("\"frames\":{},\"rate\":{},\"duration\":{},", c.frames, c.rate(),
                                 static_cast<double>(c.frames) * c.frame_time);
    std::cout << fmt::format("\"height\":{},\"joints\":[", height);
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        const runtime::Joint& joint = s.joints[j];
        std::cout << fmt::format("{}{{\"name\":{},\"parent\":{},\"offset\":[{},{},{}],\"channels\":[", j ? "," : "",
                                 json_quote(joint.name),
                                 joint.parent < 0 ? std::string("null") : json_quote(s.joints[joint.parent].name),
                                 joint.offset.x(), joint.offset.y(), joint.offset.z());
        for (std::size_t k = 0; k < joint.channels.size(); ++k)
            std::cout << (k ? "," : "")
                      << json_quote(s.channel_name(joint.channels[k]));
        std::cout << "]}";
    }
    std::cout << "]}\n";
}

int run_info(InfoOptions& o) {
    if (o.rate_given) o.load.rate = o.rate;
    int status;
    std::optional<Loaded> loaded = load_motion(o.file, o.load, status);
    if (!loaded) return status;
    double height = runtime::skeleton_height(loaded->motion.skeleton);
    if (o.format == "json") print_json(o, *loaded, height);
    else print_text(o, *loaded, height);
    return status_ok;
}

}  // namespace

void add_info_command(CLI::App& app, int& status) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand("info", "Describe a capture: skeleton, channels, frames, rate, duration");
    sub->add_option("file", options->file, "A .bvh, .asf or .amc file")->required();
    sub->add_option("--asf", options->load.asf, "The skeleton of an AMC file (default: the .asf beside it)");
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate to use instead of the file's (AMC: 120 by default)");
    sub->add_option("--format", options->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    sub->footer("Exit status: 0 success, 1 the file has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_info(*options);
    });
}

}  // namespace hal::cli
