#include "analyzer/track_builder.hpp"

#include <cmath>
#include <numeric>

namespace hal::analyzer {
namespace {

double scale(int decimals) {
    static const double powers[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    return decimals >= 0 && decimals <= 9 ? powers[decimals] : std::pow(10.0, decimals);
}

// A value rounded to the grid, as a whole number of steps.
long long to_steps(double value, int decimals) { return std::llround(value * scale(decimals)); }

// Steps back to a value: the double nearest to steps / 10^decimals, which
// the script writer prints in at most `decimals` places.
double from_steps(long long steps, int decimals) { return static_cast<double>(steps) / scale(decimals); }

checked::Track empty_track(const Dof& dof) {
    checked::Track t;
    t.joint = dof.joint;
    t.channel = dof.channel_name;
    t.kind = dof.kind;
    return t;
}

}  // namespace

double value_step(int decimals) { return std::pow(10.0, -decimals); }

// Rounding moves each border by at most half a step, so a displacement of
// more than one step keeps a rounded displacement of at least one step.
double min_segment_displacement(int decimals) { return 1.5 * value_step(decimals); }

checked::Track constant_track(const Dof& dof, std::span<const double> filtered, int decimals) {
    checked::Track t = empty_track(dof);
    t.form = checked::TrackForm::constant;
    double mean = filtered.empty() ? 0 : std::accumulate(filtered.begin(), filtered.end(), 0.0) / static_cast<double>(filtered.size());
    t.initial = from_steps(to_steps(mean, decimals), decimals);
    return t;
}

checked::Track quantitative_track(const Dof& dof, std::span<const double> filtered, std::span<const Segment> segments,
                                  int decimals) {
    checked::Track t = empty_track(dof);
    t.form = checked::TrackForm::quantitative;
    // the value at the end of segment i: a hold's own value for a hold and
    // for the atom that ends where one begins, else the curve's
    auto end_value = [&](std::size_t i) {
        if (segments[i].kineteme == Kineteme::H) return segments[i].value;
        if (i + 1 < segments.size() && segments[i + 1].kineteme == Kineteme::H) return segments[i + 1].value;
        return filtered[segments[i].end];
    };
    const Segment& first = segments.front();
    long long start = to_steps(first.kineteme == Kineteme::H ? first.value : filtered[first.begin], decimals);
    t.initial = from_steps(start, decimals);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const Segment& s = segments[i];
        long long end = to_steps(end_value(i), decimals);
        double displacement = s.kineteme == Kineteme::H ? 0.0 : from_steps(end - start, decimals);
        t.atoms.push_back({s.kineteme, static_cast<double>(s.end - s.begin), displacement});
        t.word.push_back(s.kineteme);
        start = end;
    }
    return t;
}

}  // namespace hal::analyzer
