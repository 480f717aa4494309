// Clip → AMC text: the header, then each frame's number (from 1) and one line
// per bone with dof, in joint order (the root first, its values in :root
// order), each value fixed-point with 6 decimals and no trailing zeros.
#include <fmt/format.h>

#include <iterator>

#include "runtime/acclaim.hpp"
#include "runtime/value_text.hpp"

namespace hal::runtime {
void write_amc(const Skeleton& skeleton, const Clip& clip, std::string_view asf, TextSink& sink) {
    std::string& out = sink.text();
    out += "#!OML:ASF";
    if (!asf.empty()) {
        out += ' ';
        out += asf;
    }
    out += "\n:FULLY-SPECIFIED\n:DEGREES\n";
    std::vector<std::size_t> offsets = skeleton.channel_offsets();
    for (std::size_t f = 0; f < clip.frames; ++f) {
        fmt::format_to(std::back_inserter(out), "{}\n", f + 1);
        const double* frame = clip.frame(f);
        for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
            const Joint& joint = skeleton.joints[j];
            if (joint.channels.empty()) continue;
            out += joint.name;
            for (std::size_t k = 0; k < joint.channels.size(); ++k) {
                out.push_back(' ');
                append_value(out, frame[offsets[j] + k]);
            }
            out.push_back('\n');
        }
        sink.maybe_flush();
    }
    sink.flush();
}

std::string write_amc(const Skeleton& skeleton, const Clip& clip, std::string_view asf) {
    TextSink whole;
    write_amc(skeleton, clip, asf, whole);
    return std::move(whole.text());
}

std::string amc_header_asf(std::string_view text) {
    constexpr std::string_view tag = "#!OML:ASF";
    std::string_view line = text.substr(0, text.find('\n'));
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.substr(0, tag.size()) != tag) return {};
    line.remove_prefix(tag.size());
    auto blank = [](char c) { return c == ' ' || c == '\t'; };
    while (!line.empty() && blank(line.front())) line.remove_prefix(1);
    while (!line.empty() && blank(line.back())) line.remove_suffix(1);
    return std::string(line);
}

}  // namespace hal::runtime
