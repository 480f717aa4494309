#include "cli/error_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "diagnostics/render.hpp"

namespace hal::cli {

const char* kind_name(checked::ChannelKind kind) {
    return kind == checked::ChannelKind::rotation ? "rotation" : "translation";
}

void print_error_text(std::ostream& out, const metrics::MotionError& e, const std::vector<std::size_t>* atoms) {
    out << fmt::format("angles     mean {:.3f} deg, max {:.3f} deg\n", e.mean_angle, e.max_angle);
    out << fmt::format("positions  mean {:.4g}, p99 {:.4g}, max {:.4g} units", e.mean_position, e.p99_position,
                       e.max_position);
    if (e.height > 0)
        out << fmt::format(" ({:.3g}%, {:.3g}%, {:.3g}% of the skeleton's size {:.4g})", 100 * e.mean_position / e.height,
                           100 * e.p99_position / e.height, 100 * e.max_position / e.height, e.height);
    out << '\n';
    std::size_t width = 5;
    for (const metrics::DofError& d : e.dofs) width = std::max(width, d.track.size());
    out << fmt::format("{:<{}}  {}    mean       max  unit\n", "track", width, atoms ? "atoms  " : "");
    for (std::size_t i = 0; i < e.dofs.size(); ++i) {
        const metrics::DofError& d = e.dofs[i];
        out << fmt::format("{:<{}}  {}{:>8.4f}  {:>8.4f}  {}\n", d.track, width,
                           atoms ? fmt::format("{:>5}  ", (*atoms)[i]) : std::string(), d.mean, d.max,
                           d.kind == checked::ChannelKind::rotation ? "deg" : "units");
    }
}

std::string error_json_members(const metrics::MotionError& e, const std::vector<std::size_t>* atoms) {
    std::string out = fmt::format(
        "\"mean_angle\":{},\"max_angle\":{},\"mean_position\":{},\"p99_position\":{},\"max_position\":{},\"height\":{},"
        "\"dofs\":[",
        e.mean_angle, e.max_angle, e.mean_position, e.p99_position, e.max_position, e.height);
    for (std::size_t i = 0; i < e.dofs.size(); ++i) {
        const metrics::DofError& d = e.dofs[i];
        out += fmt::format("{}{{\"track\":{},\"kind\":\"{}\",{}\"mean\":{},\"max\":{}}}", i ? "," : "", json_quote(d.track),
                           kind_name(d.kind), atoms ? fmt::format("\"atoms\":{},", (*atoms)[i]) : std::string(), d.mean,
                           d.max);
    }
    return out + "]";
}

}  // namespace hal::cli
