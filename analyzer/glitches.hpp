// Capture glitches: a sample that jumps away for one frame and comes back (a
// marker swap, a solver flip: CMU 16_07's lthumb.rx leaves by 150° for one
// frame). Filtered as it is, such a spike smears over the atoms around it;
// so the analyzer finds them first, reports each (DOF, frame, size) and
// replaces the sample by the mean of its two neighbours before filtering.
//
// Frame k (0 < k < n - 1) is a glitch when the curve moves at least
// `threshold` into it and at least `threshold` back out of it, in opposite
// directions, and lands within a quarter of the smaller of the two moves
// from where it left: |x[k+1] - x[k-1]| <= min(|d1|, |d2|) / 4, with d1 =
// x[k] - x[k-1], d2 = x[k+1] - x[k]. Its size is x[k] minus the mean of its
// neighbours. Glitches never touch: a frame whose neighbour is a glitch is
// judged on the curve with that glitch repaired.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace hal::analyzer {

struct Glitch {
    std::size_t frame;
    double size;  // curve units: how far the sample stood from its neighbours' mean
};

// Finds the glitches of `curve` and repairs them in place, in time order.
// Contract: threshold > 0.
std::vector<Glitch> repair_glitches(std::vector<double>& curve, double threshold);

}  // namespace hal::analyzer
