// textDocument/hover on a kineteme: its meaning (the signs of velocity and
// acceleration) and, for an atom of a quantitative track, the atom's start
// and end time (frames and seconds, at the header's rate) and value (the
// track's initial value plus the displacements before it). Read from the
// syntax tree, so it works in a file with semantic errors; a time or value
// is left out when a number before it does not read (or has an unknown unit).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"
#include "runtime/skeleton.hpp"

namespace hal::lsp {

struct HoverText {
    std::string markdown;
    Span span;  // the kineteme's
};

// The hover at byte `offset` of `file` (parsed as `script`), if it is on a
// kineteme, a track name, or a number with a time unit: an atom's duration,
// a "duration" line's, a transition's or hold's ("then hold 30f"), a
// modifier's ("phase 66f", "duration 3s") — each "**2s** — 240 frames, 2 s at
// rate 120" (frames only without a rate; what the units are when its unit is
// not f, s or ms) — or a modifier's number without a unit ("speed 0.75": what
// it does to the part). `skeleton` (the script's, or
// null) adds to a track name what a positive value does (limb_motion).
std::optional<HoverText> hover_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset,
                                  const runtime::Skeleton* skeleton = nullptr);

// What a positive value of the channel does at the rest pose, by forward
// kinematics: a rotation moves the tip of the joint's bone (its first child,
// or its end site) along axis × bone — named by the skeleton's axes that
// carry at least 30% of that motion, largest first, and, when the skeleton's
// geometry tells which way is up, left and forward (runtime/body_axes.hpp),
// by the body's directions in the same order: "a positive value moves
// LeftKnee toward −Z (backwards) at the rest pose", "toward +X (outwards, to
// the left)" (outwards / inwards for a tip off the midline); when it does
// not, "(at the rest pose, in the skeleton's axes)". A translation moves the
// joint along its axis. "" when the skeleton has no such joint or channel,
// or the joint has no bone.
std::string limb_motion(const runtime::Skeleton& skeleton, std::string_view joint, std::string_view channel);

}  // namespace hal::lsp
