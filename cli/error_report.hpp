// The errors of metrics::motion_error as the commands print them: hal
// roundtrip (with each DOF's atoms) and hal diff (without), in text and JSON,
// so that both report alike (docs/error_metrics.md).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "cli/json_output.hpp"
#include "metrics/motion_error.hpp"

namespace hal::cli {

// "rotation" or "translation".
const char* kind_name(checked::ChannelKind kind);

// The "angles" and "positions" lines, then the table: one row per DOF with
// its track, its atoms (when `atoms` is given: one per DOF), mean and max,
// and unit (deg or units). The percentages of the skeleton's size are left
// out when the size is 0.
void print_error_text(std::ostream& out, const metrics::MotionError& error,
                      const std::vector<std::size_t>* atoms = nullptr);

// Adds the JSON members to `report`, in this order: "mean_angle",
// "max_angle", "mean_position", "p99_position", "max_position", "height",
// "dofs":[{"track","kind",("atoms",)"mean","max"},...].
void add_error_json(Json& report, const metrics::MotionError& error, const std::vector<std::size_t>* atoms = nullptr);

}  // namespace hal::cli
