#include "plot/thin.hpp"

#include <algorithm>
#include <cmath>

namespace hal::plot {

std::vector<Point> thin_polyline(const std::vector<Point>& points, double step) {
    std::vector<Point> out;
    out.reserve(std::min<std::size_t>(points.size(), 1024));
    std::size_t begin = 0;
    while (begin < points.size()) {
        // one column: [begin, end)
        const double column = std::floor((points[begin].x - points.front().x) / step);
        std::size_t end = begin + 1;
        while (end < points.size() && std::floor((points[end].x - points.front().x) / step) == column) ++end;
        if (end - begin <= 4) {
            out.insert(out.end(), points.begin() + static_cast<std::ptrdiff_t>(begin),
                       points.begin() + static_cast<std::ptrdiff_t>(end));
        } else {
            std::size_t low = begin, high = begin;
            for (std::size_t i = begin; i < end; ++i) {
                if (points[i].y < points[low].y) low = i;
                if (points[i].y > points[high].y) high = i;
            }
            std::size_t keep[] = {begin, low, high, end - 1};
            std::sort(std::begin(keep), std::end(keep));
            for (std::size_t k = 0; k < 4; ++k)
                if (k == 0 || keep[k] != keep[k - 1]) out.push_back(points[keep[k]]);
        }
        begin = end;
    }
    return out;
}

}  // namespace hal::plot
