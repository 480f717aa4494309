// Polylines with more points than a page can show (a long capture on a
// panel 800 points wide): thinned before drawing, so that figures stay small
// and look the same.
#pragma once

#include <vector>

#include "plot/canvas.hpp"

namespace hal::plot {

// The points of a polyline whose x never decreases, thinned: of the points
// in each column [x0 + k·step, x0 + (k+1)·step) (x0: the first point's x),
// only the first, the lowest, the highest and the last are kept, in their
// order, each once — so the line drawn through them covers what the whole
// line covers at that resolution, ends and extremes included. A column of
// at most 4 points keeps them all. Contract: step > 0.
std::vector<Point> thin_polyline(const std::vector<Point>& points, double step);

}  // namespace hal::plot
