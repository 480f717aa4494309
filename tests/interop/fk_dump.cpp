// hal_fk_dump: our forward kinematics of a BVH file, as CSV.
//
//   hal_fk_dump IN.bvh [-o OUT.csv] [--every K]
//
// Reads IN.bvh with runtime::read_bvh and writes, for every frame (with
// --every K: frames 0, K, 2K, ...), the world position of every joint:
//
//   # height <skeleton_height>
//   frame,joint,x,y,z
//   0,hip,40.4088,81.2336,-204.198
//
// Frames count from 0 and joints are named as in the file, so the output
// joins with blender_positions.py's. Exit status: 0, 1 when the file has
// problems (diagnostics on standard error), 2 usage or I/O error.
#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "diagnostics/render.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"

namespace {

int usage() {
    std::cerr << "usage: hal_fk_dump IN.bvh [-o OUT.csv] [--every K]\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string input, output;
    long every = 1;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (arg == "-o" && i + 1 < argc) output = argv[++i];
        else if (arg == "--every" && i + 1 < argc) every = std::strtol(argv[++i], nullptr, 10);
        else if (!arg.empty() && arg[0] != '-' && input.empty()) input = arg;
        else return usage();
    }
    if (input.empty() || every < 1) return usage();

    std::ifstream in(input, std::ios::binary);
    std::ostringstream text;
    if (!(in && text << in.rdbuf())) {
        hal::render_plain_error(std::cerr, fmt::format("cannot read '{}'", input));
        return 2;
    }
    hal::SourceFile file(input, std::move(text).str());
    hal::Diagnostics diagnostics;
    std::optional<hal::runtime::Motion> motion = hal::runtime::read_bvh(file, diagnostics);
    for (const hal::Diagnostic& d : diagnostics.sorted()) hal::render_text(std::cerr, file, d);
    if (!motion) return 1;

    const hal::runtime::Skeleton& skeleton = motion->skeleton;
    std::string csv = fmt::format("# height {:.17g}\nframe,joint,x,y,z\n", hal::runtime::skeleton_height(skeleton));
    hal::runtime::ForwardKinematics fk(skeleton);
    hal::runtime::Pose pose;
    for (std::size_t f = 0; f < motion->clip.frames; f += static_cast<std::size_t>(every)) {
        fk.pose(motion->clip.frame(f), pose);
        for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
            const Eigen::Vector3d& p = pose.joints[j];
            fmt::format_to(std::back_inserter(csv), "{},{},{:.17g},{:.17g},{:.17g}\n", f, skeleton.joints[j].name,
                           p.x(), p.y(), p.z());
        }
    }

    if (output.empty()) {
        std::cout << csv;
        return std::cout.flush() ? 0 : 2;
    }
    std::ofstream out(output, std::ios::binary);
    if (!(out << csv) || !out.flush()) {
        hal::render_plain_error(std::cerr, fmt::format("cannot write '{}'", output));
        return 2;
    }
    return 0;
}
