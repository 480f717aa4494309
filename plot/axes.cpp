#include "plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hal::plot {
namespace {

// m × 10^k computed so that the result is the double nearest the decimal
// (10^|k| is exact for |k| <= 22).
double decimal(double m, int k) { return k >= 0 ? m * std::pow(10.0, k) : m / std::pow(10.0, -k); }

// step = mantissa × 10^exponent, mantissa in {1, 2, 5}
void split_step(double step, double& mantissa, int& exponent) {
    exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
    mantissa = std::round(step / std::pow(10.0, exponent));
}

// "-0", "-0.0", ...: a negative zero after rounding is written as zero
std::string trim(std::string s) {
    if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    return s;
}

}  // namespace

double Scale::operator()(double value) const {
    double t = kind == ScaleKind::linear ? (value - lo) / (hi - lo)
                                         : (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return from + t * (to - from);
}

double nice_step(double span, int target) {
    const double raw = span / target;
    int k = static_cast<int>(std::floor(std::log10(raw)));
    for (;; ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            double step = decimal(m, k);
            if (span / step <= target * (1 + 1e-9)) return step;
        }
}

Ticks linear_ticks(double lo, double hi, int target) {
    Ticks t;
    if (!(hi > lo)) {
        t.major.push_back(lo);
        return t;
    }
    t.step = nice_step(hi - lo, target);
    double m;
    int k;
    split_step(t.step, m, k);
    const long long first = static_cast<long long>(std::ceil(lo / t.step - 1e-9));
    const long long last = static_cast<long long>(std::floor(hi / t.step + 1e-9));
    for (long long i = first; i <= last; ++i) {
        double v = decimal(static_cast<double>(i) * m, k);
        t.major.push_back(v == 0 ? 0.0 : v);
    }
    return t;
}

Ticks log10_ticks(double lo, double hi) {
    Ticks t;
    const int k0 = static_cast<int>(std::floor(std::log10(lo))) - 1;
    const int k1 = static_cast<int>(std::ceil(std::log10(hi))) + 1;
    auto inside = [&](double v) { return v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12); };
    for (int k = k0; k <= k1; ++k) {
        if (double v = decimal(1, k); inside(v)) t.major.push_back(v);
        for (double m : {2.0, 5.0})
            if (double v = decimal(m, k); inside(v)) t.minor.push_back(v);
    }
    if (t.major.size() < 2) {
        t.major.insert(t.major.end(), t.minor.begin(), t.minor.end());
        std::sort(t.major.begin(), t.major.end());
        t.minor.clear();
    }
    return t;
}

std::pair<double, double> nice_linear_domain(double lo, double hi, int target) {
    if (!(hi > lo)) {
        double pad = lo == 0 ? 1 : std::abs(lo) / 2;
        lo -= pad, hi += pad;
    }
    const double step = nice_step(hi - lo, target);
    double m;
    int k;
    split_step(step, m, k);
    double a = decimal(std::floor(lo / step + 1e-9) * m, k), b = decimal(std::ceil(hi / step - 1e-9) * m, k);
    return {a == 0 ? 0.0 : a, b == 0 ? 0.0 : b};
}

std::pair<double, double> nice_log10_domain(double lo, double hi) {
    auto below = [](double v, bool strict) {
        int k = static_cast<int>(std::floor(std::log10(v))) + 1;
        for (;; --k)
            for (double m : {5.0, 2.0, 1.0}) {
                double mark = decimal(m, k);
                if (strict ? mark < v * (1 - 1e-12) : mark <= v * (1 + 1e-12)) return mark;
            }
    };
    auto above = [](double v, bool strict) {
        int k = static_cast<int>(std::floor(std::log10(v))) - 1;
        for (;; ++k)
            for (double m : {1.0, 2.0, 5.0}) {
                double mark = decimal(m, k);
                if (strict ? mark > v * (1 + 1e-12) : mark >= v * (1 - 1e-12)) return mark;
            }
    };
    const bool same = !(hi > lo);
    return {below(lo, same), above(hi, same)};
}

std::string format_tick(double value, double step) {
    char buffer[64];
    if (step <= 0) {
        std::snprintf(buffer, sizeof buffer, "%.6g", value);
        return trim(buffer);
    }
    double m;
    int k;
    split_step(step, m, k);
    const int decimals = std::max(0, -k);
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return trim(buffer);
}

std::string format_log10_tick(double value) {
    char buffer[64];
    if (value >= 1e-3 * (1 - 1e-12) && value <= 1e6 * (1 + 1e-12)) {
        // enough decimals for the value's leading digit, no more
        int k = static_cast<int>(std::floor(std::log10(value) + 1e-9));
        std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, -k), value);
    } else {
        std::snprintf(buffer, sizeof buffer, "%.0e", value);
    }
    return buffer;
}

Ticks ticks_for(const Scale& scale, int target) {
    return scale.kind == ScaleKind::linear ? linear_ticks(scale.lo, scale.hi, target) : log10_ticks(scale.lo, scale.hi);
}

namespace {
const Colour axis_colour = rgb(0x333333), grid_colour = rgb(0xdddddd);

std::string label_of(const Scale& scale, const Ticks& ticks, double v) {
    return scale.kind == ScaleKind::linear ? format_tick(v, ticks.step) : format_log10_tick(v);
}
}  // namespace

void draw_x_axis(Canvas& canvas, const Rect& plot, const Scale& scale, const Ticks& ticks, const AxisStyle& style) {
    const double y = plot.bottom();
    for (double v : ticks.minor) {
        double x = scale(v);
        canvas.line({x, y}, {x, y + 2.5}, axis_colour, 0.6);
    }
    for (double v : ticks.major) {
        double x = scale(v);
        if (style.grid) canvas.line({x, plot.y}, {x, y}, grid_colour, 0.5);
        canvas.line({x, y}, {x, y + 4}, axis_colour, 0.8);
        canvas.text({x, y + 6}, label_of(scale, ticks, v), {style.label_size, axis_colour, HAlign::middle, VAlign::top});
    }
    canvas.line({plot.x, y}, {plot.right(), y}, axis_colour, 0.8);
    if (!style.title.empty())
        canvas.text({plot.x + plot.width / 2, y + 10 + style.label_size + 4}, style.title,
                    {style.title_size, black, HAlign::middle, VAlign::top});
}

void draw_y_axis(Canvas& canvas, const Rect& plot, const Scale& scale, const Ticks& ticks, const AxisStyle& style) {
    const double x = plot.x;
    double widest = 0;
    for (double v : ticks.minor) {
        double y = scale(v);
        canvas.line({x - 2.5, y}, {x, y}, axis_colour, 0.6);
    }
    for (double v : ticks.major) {
        double y = scale(v);
        if (style.grid) canvas.line({x, y}, {plot.right(), y}, grid_colour, 0.5);
        canvas.line({x - 4, y}, {x, y}, axis_colour, 0.8);
        std::string label = label_of(scale, ticks, v);
        widest = std::max(widest, canvas.text_width(label, style.label_size));
        canvas.text({x - 6, y}, label, {style.label_size, axis_colour, HAlign::end, VAlign::middle});
    }
    canvas.line({x, plot.y}, {x, plot.bottom()}, axis_colour, 0.8);
    if (!style.title.empty())
        canvas.text({x - 10 - widest - 4, plot.y + plot.height / 2}, style.title,
                    {style.title_size, black, HAlign::middle, VAlign::baseline, 90});
}

}  // namespace hal::plot
