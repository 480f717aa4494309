// BVH files: reading any BVH seen in practice, and writing the one profile
// every consumer loads (Blender, three.js, Assimp).
#pragma once

#include <optional>
#include <string>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/clip.hpp"
#include "runtime/text_sink.hpp"

namespace hal::runtime {

struct BvhReadOptions {
    // Overrides the file's Frame Time (frames per second), when set to a
    // positive finite value; the file's Frame Time may then be 0 or negative.
    std::optional<double> rate;
    // False: every frame is read and checked as usual, but no value is kept
    // (the clip's `values` stay empty, `frames` is still set): for callers
    // that report on the file without its motion (hal info).
    bool keep_values = true;
};

// Reads HIERARCHY and MOTION. Accepts any channel order per joint, 0 to 6
// distinct channels on any joint, End Site, tabs or spaces, LF / CRLF / mixed
// line endings, a UTF-8 BOM. Joints come in file (depth-first) order with
// pre = I and rotation_order the order of their rotation channels (missing
// axes appended in X, Y, Z order); values are stored as written (degrees);
// the clip's frame_time is the file's unless options.rate is set. Every
// problem is a diagnostic at its file:line:col (codes E1xx, docs/formats.md;
// all MOTION problems, up to 20); returns nullopt when there is any.
std::optional<Motion> read_bvh(const SourceFile& file, Diagnostics& diagnostics,
                               const BvhReadOptions& options = {});

// Whether `motion` is in the writer's profile: one root with position
// channels X Y Z then three rotation channels, every other joint exactly three
// rotation channels, pre = I, root offset 0 0 0, unique names of
// [A-Za-z0-9_] only, parents before children, finite offsets; rotation
// channels listed in rotation_order. Returns an empty string if so, else
// what is not.
std::string bvh_profile_problem(const Skeleton& skeleton);

// The BVH text of a motion in the writer's profile (contract:
// bvh_profile_problem(m.skeleton) is empty): "ROOT name" and "{" on separate
// lines, tab indentation, LF line endings, no BOM, one frame per line,
// Frame Time with 9 significant digits, values with up to 6 decimals
// (trailing zeros dropped, never "-0"). Joints are written depth first,
// children in index order, with the frame values in the same order. Contract
// also: the clip matches the skeleton and its values are finite.
std::string write_bvh(const Motion& motion);
// The same text into `sink` (flushed at the end).
void write_bvh(const Motion& motion, TextSink& sink);

// A motion in the writer's profile with the same forward kinematics as
// `motion` (positions of every joint and end site): ASF pre-rotations are
// folded into the rotations, missing rotation channels added, rotations
// re-expressed in ZXY order (kept when a joint already has three), constant
// position channels of non-root joints (within 1e-6 of the skeleton's size)
// folded into their offsets, names made plain and unique. A root with a
// single child whose position moves (Bandai's joint_Root above Hips) is
// dropped, with its own trajectory, and the child becomes the root: every
// other joint keeps its forward kinematics. Moving position channels on any
// other non-root joint cannot be expressed: returns nullopt and sets `problem`.
std::optional<Motion> to_bvh_profile(const Motion& motion, std::string& problem);

}  // namespace hal::runtime
