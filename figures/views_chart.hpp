// External vs internal representation over joints (the paper's Fig. 5): four
// grouped bar charts on one page — mean view-invariance (0..1) and mean
// compactness (segments per view), each for the 2-state and the 4-state
// system; one band per joint, one bar per representation (external: blue,
// internal: vermillion, the palette's first two colours).
#pragma once

#include <string>
#include <vector>

#include "plot/canvas.hpp"

namespace hal::figures {

struct ViewsRow {
    std::string joint;
    // [0]: external, [1]: internal
    double invariance2[2] = {0, 0}, compactness2[2] = {0, 0}, invariance4[2] = {0, 0}, compactness4[2] = {0, 0};
};

inline constexpr double views_chart_width = 900, views_chart_height = 620;

// Draws on a canvas of views_chart_width × views_chart_height; `title` above.
void draw_views_chart(plot::Canvas& canvas, const std::vector<ViewsRow>& rows, const std::string& title);

}  // namespace hal::figures
