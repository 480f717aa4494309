// Fuzz target `asf`: any bytes as an Acclaim ASF skeleton
// (runtime/acclaim.hpp). Contract:
//   - read_asf returns normally; a skeleton exactly when there is no
//     diagnostic, every diagnostic inside the file and renderable;
//   - a skeleton read has the root first and every parent before its child;
//   - its rest pose (one frame of zeros) goes through to_bvh_profile, which
//     either says why not or gives a motion in the writer's profile; when
//     its offsets are finite, write_bvh's text of it reads back.
#include <cmath>
#include <optional>

#include "fuzz/fuzz_support.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    SourceFile file("fuzz.asf", fuzz::text_of(data, size));
    Diagnostics diagnostics;
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(file, diagnostics);
    fuzz::require(skeleton.has_value() == !diagnostics.has_errors(), "read_asf returns a skeleton exactly when nothing is wrong");
    fuzz::require_renderable(file, diagnostics);
    if (!skeleton) return 0;
    for (std::size_t j = 0; j < skeleton->joints.size(); ++j) {
        int parent = skeleton->joints[j].parent;
        fuzz::require(j == 0 ? parent < 0 : parent >= 0 && static_cast<std::size_t>(parent) < j,
                      "the root first, parents before children");
    }
    runtime::Motion rest;
    rest.skeleton = *skeleton;
    rest.clip.frames = 1;
    rest.clip.channels = skeleton->channel_count();
    rest.clip.values.assign(rest.clip.channels, 0.0);
    std::string problem;
    std::optional<runtime::Motion> profiled = runtime::to_bvh_profile(rest, problem);
    if (!profiled) {
        fuzz::require(!problem.empty(), "to_bvh_profile says why it cannot");
        return 0;
    }
    fuzz::require(runtime::bvh_profile_problem(profiled->skeleton).empty(), "to_bvh_profile's motion is in the profile",
                  runtime::bvh_profile_problem(profiled->skeleton));
    for (double v : profiled->clip.values)
        if (!std::isfinite(v)) return 0;  // write_bvh's contract: finite values
    std::string text = runtime::write_bvh(*profiled);
    SourceFile written("written.bvh", text);
    Diagnostics again;
    std::optional<runtime::Motion> back = runtime::read_bvh(written, again);
    std::ostringstream report;
    for (const Diagnostic& d : again.items()) render_text(report, written, d);
    fuzz::require(back.has_value(), "write_bvh's text of the rest pose reads back", report.str());
    return 0;
}
