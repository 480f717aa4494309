#include "measures/view_invariance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "grammar/kineteme.hpp"

namespace hal::measures {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Two-state code of a kineteme: 0 rising, 1 falling.
std::int8_t two_state(Kineteme k) { return velocity_sign(k) > 0 ? 0 : 1; }

}  // namespace

std::vector<ViewSegmentation> segment_views(std::span<const ViewFunction> views, double rate,
                                            const ViewInvarianceOptions& options) {
    std::vector<ViewSegmentation> result;
    result.reserve(views.size());
    for (const ViewFunction& view : views) {
        const std::size_t n = view.values.size();
        ViewSegmentation s;
        s.counted.assign(n, false);
        std::vector<double> curve(n, 0);
        std::size_t previous = n;  // last non-degenerate frame, n: none yet
        for (std::size_t k = 0; k < n; ++k) {
            if (view.degenerate[k] || !std::isfinite(view.values[k])) continue;
            curve[k] = view.values[k];
            if (previous == n) {
                std::fill(curve.begin(), curve.begin() + static_cast<std::ptrdiff_t>(k), curve[k]);
            } else {
                double step = (curve[k] - curve[previous]) / static_cast<double>(k - previous);
                for (std::size_t j = previous + 1; j < k; ++j) curve[j] = curve[previous] + step * static_cast<double>(j - previous);
            }
            previous = k;
        }
        if (previous != n && n >= 2) {
            std::fill(curve.begin() + static_cast<std::ptrdiff_t>(previous) + 1, curve.end(), curve[previous]);
            if (options.lowpass) curve = analyzer::lowpass(curve, rate, *options.lowpass);
            auto [low, high] = std::minmax_element(curve.begin(), curve.end());
            double magnitude = std::max(std::abs(*low), std::abs(*high));
            if (*high - *low > options.constant_relative * magnitude)
                s.segments = analyzer::segment(curve, rate, options.segments);
            if (!s.segments.empty())
                for (std::size_t k = 0; k < n; ++k) s.counted[k] = !view.degenerate[k] && std::isfinite(view.values[k]);
        }
        result.push_back(std::move(s));
    }
    return result;
}

void measure_invariance(Cvi& c) {
    const std::size_t k_states = static_cast<std::size_t>(c.system);
    c.invariance.assign(c.frames, nan);
    c.counted.assign(c.frames, 0);
    c.invariance_all_views.assign(c.frames, nan);
    double sum = 0, sum_all = 0;
    std::size_t instants = 0;
    for (std::size_t k = 0; k < c.frames; ++k) {
        std::array<std::size_t, 4> votes{};
        std::size_t m = 0;
        for (std::size_t v = 0; v < c.views; ++v) {
            std::int8_t s = c.state(v, k);
            if (s == no_state) continue;
            if (s < 0 || static_cast<std::size_t>(s) >= k_states) continue;  // not a state of this system: not counted (header)
            ++votes[static_cast<std::size_t>(s)];
            ++m;
        }
        c.counted[k] = m;
        const double most = static_cast<double>(*std::max_element(votes.begin(), votes.end()));
        if (c.views > 0) {
            c.invariance_all_views[k] = most / static_cast<double>(c.views);
            sum_all += c.invariance_all_views[k];
        }
        if (m == 0) continue;
        c.invariance[k] = most / static_cast<double>(m);
        sum += c.invariance[k];
        ++instants;
    }
    c.mean_invariance = instants ? sum / static_cast<double>(instants) : nan;
    c.mean_invariance_all_views = c.views > 0 && c.frames > 0 ? sum_all / static_cast<double>(c.frames) : nan;
}

Cvi cvi(std::span<const ViewSegmentation> views, StateSystem system) {
    Cvi c;
    c.system = system;
    c.views = views.size();
    c.frames = views.empty() ? 0 : views[0].counted.size();
    c.states.assign(c.views * c.frames, no_state);
    c.compactness.assign(c.views, 0);
    double sum = 0;
    std::size_t with_segments = 0;
    for (std::size_t v = 0; v < c.views; ++v) {
        const ViewSegmentation& s = views[v];
        if (s.segments.empty()) continue;
        std::vector<Kineteme> states = analyzer::frame_states(s.segments, c.frames);
        for (std::size_t k = 0; k < c.frames && k < s.counted.size(); ++k)
            if (s.counted[k])
                c.states[v * c.frames + k] =
                    system == StateSystem::four ? static_cast<std::int8_t>(states[k]) : two_state(states[k]);
        std::size_t count = 1;
        for (std::size_t i = 1; i < s.segments.size(); ++i) {
            bool same = system == StateSystem::four
                            ? s.segments[i].kineteme == s.segments[i - 1].kineteme
                            : velocity_sign(s.segments[i].kineteme) == velocity_sign(s.segments[i - 1].kineteme);
            if (!same) ++count;
        }
        c.compactness[v] = count;
        sum += static_cast<double>(count);
        ++with_segments;
    }
    c.mean_compactness = with_segments ? sum / static_cast<double>(with_segments) : nan;
    measure_invariance(c);
    return c;
}

Cvi cvi(std::span<const ViewFunction> views, double rate, StateSystem system, const ViewInvarianceOptions& options) {
    std::vector<ViewSegmentation> s = segment_views(views, rate, options);
    return cvi(s, system);
}

}  // namespace hal::measures
