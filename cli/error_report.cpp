#include "cli/error_report.hpp"

#include <fmt/format.h>

#include <algorithm>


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

void add_error_json(Json& report, const metrics::MotionError& e, const std::vector<std::size_t>* atoms) {
    report["mean_angle"] = e.mean_angle;
    report["max_angle"] = e.max_angle;
    report["mean_position"] = e.mean_position;
    report["p99_position"] = e.p99_position;
    report["max_position"] = e.max_position;
    report["height"] = e.height;
    Json dofs = Json::array();
    for (std::size_t i = 0; i < e.dofs.size(); ++i) {
        const metrics::DofError& d = e.dofs[i];
        Json dof = {{"track", d.track}, {"kind", kind_name(d.kind)}};
        if (atoms) dof["atoms"] = (*atoms)[i];
        dof["mean"] = d.mean;
        dof["max"] = d.max;
        dofs.push_back(std::move(dof));
    }
    report["dofs"] = std::move(dofs);
}

}  // namespace hal::cli
