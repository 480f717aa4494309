// Acclaim ASF (skeleton) and AMC (motion) files, in the CMU and HDM05
// variants: :units (length, angle deg|rad), :root order and axis, bones with
// direction, length, axis, dof in any order and limits (with inf), :hierarchy;
// AMC :FULLY-SPECIFIED, :DEGREES / :RADIANS, frames numbered from 1. Mixed
// line endings and Latin-1 bytes are accepted.
#pragma once

#include <optional>
#include <string>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/clip.hpp"

namespace hal::runtime {

// The ASF as a Skeleton (Source::asf): one joint per bone at the bone's
// start, the root first, parents before children; see skeleton.hpp for the
// model. Codes E2xx (docs/formats.md).
std::optional<Skeleton> read_asf(const SourceFile& file, Diagnostics& diagnostics);

struct AmcReadOptions {
    double rate = 120;  // AMC files do not store it
};

// The AMC's frames as a Clip over `skeleton` (from read_asf): channel values
// in degrees whatever the file's angle unit. Codes E3xx.
std::optional<Clip> read_amc(const SourceFile& file, const Skeleton& skeleton,
                             Diagnostics& diagnostics, const AmcReadOptions& options = {});

// AMC text for `clip` over an ASF skeleton: :FULLY-SPECIFIED, :DEGREES,
// frames numbered from 1, one line per bone with dof, values with up to 6
// decimals. Contract: skeleton.source == Source::asf.
std::string write_amc(const Skeleton& skeleton, const Clip& clip);

}  // namespace hal::runtime
