// hal info FILE: what a capture holds — skeleton, channels, frames, rate, duration.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/load_motion.hpp"
#include "cli/json_output.hpp"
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

// The rest pose's size: its height along Y (up), its span across (X or Z).
struct Size {
    double height, span;
};

void print_text(const InfoOptions& o, const Loaded& l, Size size) {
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
    auto length = [&s](double units) {
        return s.metres_per_unit > 0 ? fmt::format("{:.6g} units ({:.4g} m)", units, units * s.metres_per_unit)
                                     : fmt::format("{:.6g} units", units);
    };
    std::cout << fmt::format("height    {}\n", length(size.height));
    std::cout << fmt::format("span      {}\n", length(size.span));
    std::cout << "skeleton\n";
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        std::string channels = channel_names(s, s.joints[j], " ");
        std::cout << fmt::format("  {:{}}{}{}{}\n", "", 2 * depth_of(s, static_cast<int>(j)), s.joints[j].name,
                                 channels.empty() ? "" : "  ", channels);
    }
}

void print_json_report(const InfoOptions& o, const Loaded& l, Size size) {
    const runtime::Skeleton& s = l.motion.skeleton;
    const runtime::Clip& c = l.motion.clip;
    Json report = {{"file", o.file}, {"format", format_name(l.format)}};
    if (!l.skeleton_path.empty()) report["skeleton"] = l.skeleton_path;
    report["joint_count"] = s.joints.size();
    report["channel_count"] = s.channel_count();
    if (l.format != Format::asf) {
        report["frames"] = c.frames;
        report["rate"] = c.rate();
        report["duration"] = static_cast<double>(c.frames) * c.frame_time;
    }
    report["height"] = size.height;
    report["span"] = size.span;
    Json joints = Json::array();
    for (const runtime::Joint& joint : s.joints) {
        Json channels = Json::array();
        for (runtime::ChannelType channel : joint.channels) channels.push_back(s.channel_name(channel));
        joints.push_back({{"name", joint.name},
                          {"parent", joint.parent < 0 ? Json(nullptr) : Json(s.joints[joint.parent].name)},
                          {"offset", {joint.offset.x(), joint.offset.y(), joint.offset.z()}},
                          {"channels", std::move(channels)}});
    }
    report["joints"] = std::move(joints);
    print_json(report);
}

int run_info(InfoOptions& o) {
    if (o.rate_given) o.load.rate = o.rate;
    o.load.keep_values = false;  // info reports no value: every frame is checked, none kept
    int status;
    Problems problems(std::cerr, o.format == "json");
    std::optional<Loaded> loaded = load_motion(o.file, o.load, status, problems);
    if (!loaded) {
        if (problems.json()) print_json(file_problems_json(o.file, problems.objects()));  // the JSON carries every error
        return status;
    }
    const Eigen::Vector3d extent = runtime::rest_extent(loaded->motion.skeleton);
    const Size size{extent.y(), std::max(extent.x(), extent.z())};
    if (o.format == "json") print_json_report(o, *loaded, size);
    else print_text(o, *loaded, size);
    return status_ok;
}

}  // namespace

void add_info_command(CLI::App& app, int& status) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand("info", "Describe a capture: skeleton, channels, frames, rate, duration");
    sub->add_option("file", options->file, "A .bvh, .asf or .amc file")->required()->type_name("FILE");
    sub->add_option("--asf", options->load.asf, "The skeleton of an AMC file (default: the .asf beside it)")->type_name("FILE");
    add_skip_option(sub, options->load);
    CLI::Option* rate = sub->add_option("--rate", options->rate, "Frame rate to use instead of the file's (AMC: 120 by default)")->type_name("FPS");
    sub->add_option("--format", options->format, "Output: text or json")->check(CLI::IsMember({"text", "json"}));
    sub->footer("height: the rest pose's extent along Y, the up axis; span: its largest extent across (X or Z),\n"
                "a T-pose's arm span.\n"
                "Exit status: 0 success, 1 the file has problems (reported file:line:col), 2 usage or I/O error.");
    sub->callback([options, rate, &status] {
        options->rate_given = rate->count() > 0;
        status = run_info(*options);
    });
}

}  // namespace hal::cli
