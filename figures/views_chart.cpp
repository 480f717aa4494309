#include "figures/views_chart.hpp"

#include "plot/bar_chart.hpp"

namespace hal::figures {

void draw_views_chart(plot::Canvas& canvas, const std::vector<ViewsRow>& rows, const std::string& title) {
    canvas.fill_rect({0, 0, views_chart_width, views_chart_height}, plot::white);
    canvas.text({views_chart_width / 2, 12}, title,
                {12, plot::black, plot::HAlign::middle, plot::VAlign::top, 0, true});
    struct Panel {
        const char* title;
        const char* axis;
        double (ViewsRow::*values)[2];
        bool unit_range;
    };
    const Panel panels[] = {
        {"view-invariance, 2-state", "mean view-invariance", &ViewsRow::invariance2, true},
        {"compactness, 2-state", "mean segments per view", &ViewsRow::compactness2, false},
        {"view-invariance, 4-state", "mean view-invariance", &ViewsRow::invariance4, true},
        {"compactness, 4-state", "mean segments per view", &ViewsRow::compactness4, false},
    };
    const double w = views_chart_width / 2, h = (views_chart_height - 36) / 2;
    for (int p = 0; p < 4; ++p) {
        plot::BarChart chart;
        chart.title = panels[p].title;
        chart.value_title = panels[p].axis;
        chart.groups = {"external", "internal"};
        chart.values.assign(2, {});
        for (const ViewsRow& r : rows) {
            chart.categories.push_back(r.joint);
            for (int g = 0; g < 2; ++g) chart.values[static_cast<std::size_t>(g)].push_back((r.*panels[p].values)[g]);
        }
        if (panels[p].unit_range) chart.value_range = {{0.0, 1.0}};
        plot::draw_bar_chart(canvas, chart, {w * (p % 2), 36 + h * (p / 2), w, h});
    }
}

}  // namespace hal::figures
