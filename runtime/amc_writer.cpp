// Clip → AMC text: the header, then each frame's number (from 1) and one line
// per bone with dof, in joint order (the root first, its values in :root
// order), each value fixed-point with 6 decimals and no trailing zeros.
#include <fmt/format.h>

#include <iterator>

#include "runtime/acclaim.hpp"

namespace hal::runtime {
namespace {

// "{:.6f}" without trailing zeros (and without a trailing '.'); "-0" is "0".
void append_value(fmt::memory_buffer& out, double v) {
    char buffer[64];
    auto result = fmt::format_to_n(buffer, sizeof buffer, "{:.6f}", v);
    std::size_t n = std::min(result.size, sizeof buffer);
    std::string_view s(buffer, n);
    if (s.find('.') != std::string_view::npos) {
        while (s.back() == '0') s.remove_suffix(1);
        if (s.back() == '.') s.remove_suffix(1);
    }
    if (s == "-0") s = "0";
    out.append(s.data(), s.data() + s.size());
}

}  // namespace

std::string write_amc(const Skeleton& skeleton, const Clip& clip) {
    fmt::memory_buffer out;
    // The skeleton does not keep the ASF's name or path: the header names none.
    fmt::format_to(std::back_inserter(out), "#!OML:ASF\n:FULLY-SPECIFIED\n:DEGREES\n");
    std::vector<std::size_t> offsets = skeleton.channel_offsets();
    for (std::size_t f = 0; f < clip.frames; ++f) {
        fmt::format_to(std::back_inserter(out), "{}\n", f + 1);
        const double* frame = clip.frame(f);
        for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
            const Joint& joint = skeleton.joints[j];
            if (joint.channels.empty()) continue;
            out.append(joint.name.data(), joint.name.data() + joint.name.size());
            for (std::size_t k = 0; k < joint.channels.size(); ++k) {
                out.push_back(' ');
                append_value(out, frame[offsets[j] + k]);
            }
            out.push_back('\n');
        }
    }
    return fmt::to_string(out);
}

}  // namespace hal::runtime
