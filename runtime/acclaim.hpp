// Acclaim ASF (skeleton) and AMC (motion) files, in the CMU and HDM05
// variants: :units (length, angle deg|rad), :root order and axis, bones with
// direction, length, axis, dof in any order and limits (with inf), :hierarchy;
// AMC :FULLY-SPECIFIED, :DEGREES / :RADIANS, frames numbered from 1. Mixed
// line endings and Latin-1 bytes are accepted.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/clip.hpp"
#include "runtime/text_sink.hpp"

namespace hal::runtime {

// The ASF as a Skeleton (Source::asf): one joint per bone at the bone's
// start, the root first, then depth first in :hierarchy order (the order of
// :bonedata does not matter); see skeleton.hpp for the model. `axis a b c XYZ`
// gives pre = Rz(c)·Ry(b)·Rx(a); metres_per_unit = 0.0254 / :units length;
// angles in degrees whatever the file's unit. :skin is skipped, any other
// unknown section is an error, and so is the `l` (stretch) dof. Codes
// E200–E224 (docs/formats.md); returns nullopt when there is any.
std::optional<Skeleton> read_asf(const SourceFile& file, Diagnostics& diagnostics);

struct AmcReadOptions {
    double rate = 120;  // AMC files do not store it
    // False: every frame is read and checked as usual, but only one frame's
    // values are held at a time and none is kept (the clip's `values` stay
    // empty, `frames` is still set): for hal info.
    bool keep_values = true;
};

// The AMC's frames as a Clip over `skeleton` (from read_asf): channel values
// in the skeleton's channel order, in degrees whatever the file's angle unit;
// frame_time = 1 / options.rate. Frames are numbered from 1; bones may come in
// any order within a frame, and a bone with dof missing from a frame is an
// error (not held). Codes E300–E311; returns nullopt when there is any.
std::optional<Clip> read_amc(const SourceFile& file, const Skeleton& skeleton,
                             Diagnostics& diagnostics, const AmcReadOptions& options = {});

// AMC text for `clip` over an ASF skeleton: "#!OML:ASF", followed by a space
// and `asf` when it is given (the skeleton's file, as CMU's files name it:
// hal info finds it there), :FULLY-SPECIFIED, :DEGREES, frames numbered from 1, one line
// per bone with dof in joint order (the root first, in :root order), values
// with up to 6 decimals and no trailing zeros, LF. read_amc gives the values
// back within 0.5e-6. Contract: skeleton.source == Source::asf.
std::string write_amc(const Skeleton& skeleton, const Clip& clip, std::string_view asf = {});
// The same text into `sink` (flushed at the end).
void write_amc(const Skeleton& skeleton, const Clip& clip, std::string_view asf, TextSink& sink);

// The skeleton file an AMC's first line names ("#!OML:ASF PATH", as CMU's
// files and write_amc have it), or an empty string.
std::string amc_header_asf(std::string_view amc_text);

}  // namespace hal::runtime
