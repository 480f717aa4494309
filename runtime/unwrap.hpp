// Angle continuity: rotation channels as continuous curves, without the
// ±360° jumps that Euler angles written in (-180, 180] make.
#pragma once

#include "runtime/clip.hpp"

namespace hal::runtime {

// Adds to each rotation value the multiple of 360° that brings it closest to
// the same channel's value on the previous frame. The first frame is kept.
// Each value changes by a whole number of turns, so poses are unchanged.
void unwrap_rotations(const Skeleton& skeleton, Clip& clip);

}  // namespace hal::runtime
