// hal_view_fk_dump: hal's forward kinematics (runtime/forward_kinematics.hpp)
// of a capture, or of its round trip, as CSV: what the browser tests compare
// the joint positions hal view's page computes with.
//
//   hal_view_fk_dump IN.bvh [-o OUT.csv]
//   hal_view_fk_dump IN.amc --asf IN.asf [--roundtrip] [-o OUT.csv]
//
// --roundtrip: the motion hal view --roundtrip shows beside the capture, made
// the same way (compiler::round_trip with analyzer::default_analysis() and the smooth
// method, every DOF). The output is hal_fk_dump's (tests/interop/):
//
//   # height <skeleton_height>
//   frame,joint,x,y,z
//
// for every frame. Exit status: 0, 1 when the input has problems
// (diagnostics on standard error), 2 usage or I/O error.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "compiler/roundtrip.hpp"
#include "diagnostics/render.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "runtime/forward_kinematics.hpp"

namespace {

int usage() {
    std::cerr << "usage: hal_view_fk_dump IN.bvh|IN.amc [--asf IN.asf] [--roundtrip] [-o OUT.csv]\n";
    return 2;
}

std::optional<hal::SourceFile> read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (!(in && text << in.rdbuf())) {
        hal::render_plain_error(std::cerr, fmt::format("cannot read '{}'", path));
        return std::nullopt;
    }
    return hal::SourceFile(path, std::move(text).str());
}

bool report(const hal::SourceFile& file, const hal::Diagnostics& diagnostics) {
    for (const hal::Diagnostic& d : diagnostics.sorted()) hal::render_text(std::cerr, file, d);
    return !diagnostics.has_errors();
}

}  // namespace

int main(int argc, char** argv) {
    std::string input, output, asf;
    bool roundtrip = false;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (arg == "-o" && i + 1 < argc) output = argv[++i];
        else if (arg == "--asf" && i + 1 < argc) asf = argv[++i];
        else if (arg == "--roundtrip") roundtrip = true;
        else if (!arg.empty() && arg[0] != '-' && input.empty()) input = arg;
        else return usage();
    }
    if (input.empty()) return usage();
    std::string ext = std::filesystem::path(input).extension().string();
    if (ext != ".bvh" && !(ext == ".amc" && !asf.empty())) return usage();

    std::optional<hal::runtime::Motion> motion;
    std::optional<hal::SourceFile> file = read(input);
    if (!file) return 2;
    hal::Diagnostics diagnostics;
    if (ext == ".bvh") {
        motion = hal::runtime::read_bvh(*file, diagnostics);
        if (!report(*file, diagnostics) || !motion) return 1;
    } else {
        std::optional<hal::SourceFile> asf_file = read(asf);
        if (!asf_file) return 2;
        hal::Diagnostics asf_diagnostics;
        std::optional<hal::runtime::Skeleton> skeleton = hal::runtime::read_asf(*asf_file, asf_diagnostics);
        if (!report(*asf_file, asf_diagnostics) || !skeleton) return 1;
        std::optional<hal::runtime::Clip> clip = hal::runtime::read_amc(*file, *skeleton, diagnostics, {120});
        if (!report(*file, diagnostics) || !clip) return 1;
        motion = hal::runtime::Motion{std::move(*skeleton), std::move(*clip)};
    }
    if (roundtrip) {
        hal::analyzer::ScriptOrigin origin;
        origin.source = input;
        hal::compiler::RoundTrip r = hal::compiler::round_trip(*motion, {}, hal::analyzer::default_analysis(), {}, origin);
        motion = std::move(r.compiled);
    }

    const hal::runtime::Skeleton& skeleton = motion->skeleton;
    std::string csv = fmt::format("# height {:.17g}\nframe,joint,x,y,z\n", hal::runtime::skeleton_height(skeleton));
    hal::runtime::ForwardKinematics fk(skeleton);
    hal::runtime::Pose pose;
    for (std::size_t f = 0; f < motion->clip.frames; ++f) {
        fk.pose(motion->clip.frame(f), pose);
        for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
            const Eigen::Vector3d& p = pose.joints[j];
            fmt::format_to(std::back_inserter(csv), "{},{},{:.17g},{:.17g},{:.17g}\n", f, skeleton.joints[j].name, p.x(),
                           p.y(), p.z());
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
