// Fuzz target `amc`: any bytes as an Acclaim AMC motion over the fixed
// skeleton tests/formats/good.asf (runtime/acclaim.hpp). Contract:
//   - read_amc returns normally; a clip exactly when there is no diagnostic,
//     every diagnostic inside the file and renderable;
//   - a clip read has the skeleton's channels and frames × channels values;
//   - when its values are finite, write_amc's text reads back to the same
//     frames with every value within 0.5e-6 (write_amc's documented
//     precision: 6 decimals), plus the double's own rounding of large values.
#include <cmath>
#include <optional>

#include "fuzz/fuzz_support.hpp"
#include "runtime/acclaim.hpp"

namespace hal::fuzz {
namespace {

const runtime::Skeleton& good_skeleton() {
    static const runtime::Skeleton skeleton = [] {
        Diagnostics d;
        std::optional<runtime::Skeleton> s = runtime::read_asf(SourceFile("good.asf", source_text("tests/formats/good.asf")), d);
        require(s.has_value(), "tests/formats/good.asf reads");
        return *s;
    }();
    return skeleton;
}

}  // namespace
}  // namespace hal::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    const runtime::Skeleton& skeleton = fuzz::good_skeleton();
    SourceFile file("fuzz.amc", fuzz::text_of(data, size));
    Diagnostics diagnostics;
    std::optional<runtime::Clip> clip = runtime::read_amc(file, skeleton, diagnostics);
    fuzz::require(clip.has_value() == !diagnostics.has_errors(), "read_amc returns a clip exactly when nothing is wrong");
    fuzz::require_renderable(file, diagnostics);
    if (!clip) return 0;
    fuzz::require(clip->channels == skeleton.channel_count() && clip->values.size() == clip->frames * clip->channels,
                  "a clip read has the skeleton's channels and frames x channels values");
    for (double v : clip->values)
        if (!std::isfinite(v)) return 0;
    std::string text = runtime::write_amc(skeleton, *clip);
    SourceFile written("written.amc", text);
    Diagnostics again;
    std::optional<runtime::Clip> back = runtime::read_amc(written, skeleton, again);
    std::ostringstream report;
    for (const Diagnostic& d : again.items()) render_text(report, written, d);
    fuzz::require(back.has_value(), "write_amc's text reads back", report.str());
    fuzz::require(back->frames == clip->frames, "write_amc's text reads back to the same frames");
    for (std::size_t i = 0; i < clip->values.size(); ++i) {
        double a = clip->values[i], b = back->values[i];
        fuzz::require(std::abs(a - b) <= 0.5e-6 + 4e-16 * std::abs(a), "write_amc's values read back within 0.5e-6",
                      std::to_string(a) + " came back as " + std::to_string(b));
    }
    return 0;
}
