#include "analyzer/cyclic_word.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace hal::analyzer {

std::size_t word_period(std::string_view w) {
    for (std::size_t p = 1; p < w.size(); ++p) {
        bool periodic = true;
        for (std::size_t i = 0; i + p < w.size() && periodic; ++i) periodic = w[i] == w[i + p];
        if (periodic) return p;
    }
    return w.size();
}

std::string cycle_unit(std::string_view word, std::size_t period) {
    std::string unit(word.substr(0, period ? period : word_period(word)));
    std::string best = unit;
    for (std::size_t r = 1; r < unit.size(); ++r) {
        std::string rotated = unit.substr(r) + unit.substr(0, r);
        if (rotated < best) best = rotated;  // 'B' < 'G' < 'R' < 'Y' in ASCII
    }
    return best;
}

std::string word_of(const checked::Track& track) {
    std::string w;
    for (Kineteme k : track.word) w += to_char(k);
    return w;
}

Repetition repetition(const checked::Track& track, double rate, double cycle) {
    Repetition r;
    if (track.atoms.size() < 3 || cycle <= 0) return r;
    std::string inner = word_of(track);
    inner = inner.substr(1, inner.size() - 2);
    double frames = 0;
    for (std::size_t i = 1; i + 1 < track.atoms.size(); ++i) frames += track.atoms[i].frames;
    const double per_atom = frames / rate / static_cast<double>(inner.size());
    const std::size_t own = word_period(inner);
    std::size_t multiple = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(cycle / (per_atom * static_cast<double>(own)))));
    std::size_t period = own * multiple;
    r.unit = cycle_unit(inner + inner, period);  // doubled: a period longer than the word still has its letters
    r.unit_seconds = per_atom * static_cast<double>(period);
    r.periods = static_cast<double>(inner.size()) / static_cast<double>(period);
    r.repeats = std::abs(r.unit_seconds - cycle) <= 0.25 * cycle && r.periods >= 1.5;
    return r;
}

double cycle_seconds(std::span<const double> curve, double rate, double shortest, double longest) {
    const std::size_t n = curve.size();
    const std::size_t lo = static_cast<std::size_t>(shortest * rate), hi = static_cast<std::size_t>(longest * rate);
    if (lo < 1 || n < 3 * lo) return 0;
    double mean = std::accumulate(curve.begin(), curve.end(), 0.0) / static_cast<double>(n);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = curve[i] - mean;
    auto correlation = [&](std::size_t lag) {
        double s = 0;
        for (std::size_t i = 0; i + lag < n; ++i) s += x[i] * x[i + lag];
        return s / static_cast<double>(n - lag);
    };
    const std::size_t top = std::min(hi, n - lo);  // at least `lo` samples overlap
    std::vector<double> r(top + 2);
    for (std::size_t lag = lo - 1; lag <= top + 1; ++lag) r[lag] = correlation(lag);
    std::vector<std::size_t> peaks;
    for (std::size_t lag = lo; lag <= top; ++lag)
        if (r[lag] > r[lag - 1] && r[lag] >= r[lag + 1] && r[lag] > 0) peaks.push_back(lag);
    if (peaks.empty()) return 0;
    double highest = 0;
    for (std::size_t p : peaks) highest = std::max(highest, r[p]);
    for (std::size_t p : peaks)  // the first strong peak: not a multiple of the cycle
        if (r[p] >= 0.7 * highest) return static_cast<double>(p) / rate;
    return 0;
}

}  // namespace hal::analyzer
