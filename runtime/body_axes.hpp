// Which way is up, left and forward for a skeleton, from its rest pose's
// geometry (no table of names beyond mirror.hpp's left/right pairs), for
// naming a motion anatomically ("backwards", "outwards, to the left").
//
// The rule, at the rest pose (rest_frame: rotations 0, position channels at
// their offsets), joints and end sites:
//   left     the sagittal plane's normal (mirror_map with no explicit pairs:
//            the mean of left − right partner positions), which must have been
//            snapped onto a coordinate axis (within mirror_snap_degrees);
//   up       of the two other axes, the one along which the rest pose extends
//            the most, at least 1.5 times as far as along the third (a
//            standing figure is taller than it is deep); its sign: toward the
//            joints below the hub (the first joint from the root with more
//            than one child) that have no partner (the spine: the mean of the
//            positions of their subtrees, relative to the hub);
//   forward  the third axis; its sign: toward the toes, from each side's
//            lowest leaf (a paired joint without children) and its last bone —
//            the leaf's end site from the leaf, or the leaf from its parent
//            when it has no end site (the toes are ahead of the ankle) — both
//            sides agreeing, each bone along that axis by at least 25% of its
//            length.
// When a step fails (no left/right pairs, a plane off the axes, a rest pose
// that is not standing, e.g. Bandai's bones all along ±X, no spine, feet
// that do not point one way) the axes are not decided: nullopt.
#pragma once

#include <Eigen/Core>

#include <optional>

#include "runtime/skeleton.hpp"

namespace hal::runtime {

struct BodyAxes {
    Eigen::Vector3d up, left, forward;  // signed coordinate axes (unit, one non-zero component)
    double midline = 0;                 // the sagittal plane: left · x = midline
};

std::optional<BodyAxes> body_axes(const Skeleton& skeleton);

}  // namespace hal::runtime
