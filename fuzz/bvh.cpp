// Fuzz target `bvh`: any bytes as a BVH file (runtime/bvh.hpp). Contract:
//   - read_bvh returns normally; a motion exactly when there is no
//     diagnostic, every diagnostic inside the file and renderable;
//   - a motion read has clip.channels == the skeleton's channel count and
//     frames × channels values;
//   - to_bvh_profile either says why not or gives a motion in the writer's
//     profile (bvh_profile_problem empty) whose text, write_bvh's, reads back
//     with the same joints, channels and frames.
#include <cmath>
#include <optional>

#include "fuzz/fuzz_support.hpp"
#include "runtime/bvh.hpp"

namespace hal::fuzz {
namespace {

void require_consistent(const runtime::Motion& m, const char* what) {
    require(m.clip.channels == m.skeleton.channel_count(), what, "clip channels differ from the skeleton's");
    require(m.clip.values.size() == m.clip.frames * m.clip.channels, what, "values are not frames x channels");
}

bool all_finite(const runtime::Clip& clip) {
    for (double v : clip.values)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace
}  // namespace hal::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    SourceFile file("fuzz.bvh", fuzz::text_of(data, size));
    Diagnostics diagnostics;
    std::optional<runtime::Motion> motion = runtime::read_bvh(file, diagnostics);
    fuzz::require(motion.has_value() == !diagnostics.has_errors(), "read_bvh returns a motion exactly when nothing is wrong");
    fuzz::require_renderable(file, diagnostics);
    if (!motion) return 0;
    fuzz::require_consistent(*motion, "a motion read");
    std::string problem;
    std::optional<runtime::Motion> profiled = runtime::to_bvh_profile(*motion, problem);
    if (!profiled) {
        fuzz::require(!problem.empty(), "to_bvh_profile says why it cannot");
        return 0;
    }
    fuzz::require_consistent(*profiled, "to_bvh_profile's motion");
    fuzz::require(runtime::bvh_profile_problem(profiled->skeleton).empty(), "to_bvh_profile's motion is in the profile",
                  runtime::bvh_profile_problem(profiled->skeleton));
    if (!fuzz::all_finite(profiled->clip)) return 0;  // write_bvh's contract: finite values
    std::string text = runtime::write_bvh(*profiled);
    SourceFile written("written.bvh", text);
    Diagnostics again;
    std::optional<runtime::Motion> back = runtime::read_bvh(written, again);
    std::ostringstream report;
    for (const Diagnostic& d : again.items()) render_text(report, written, d);
    fuzz::require(back.has_value(), "write_bvh's text reads back", report.str());
    fuzz::require(back->skeleton.joints.size() == profiled->skeleton.joints.size() &&
                      back->clip.channels == profiled->clip.channels && back->clip.frames == profiled->clip.frames,
                  "write_bvh's text reads back to the same joints, channels and frames");
    return 0;
}
