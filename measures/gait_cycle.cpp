#include "measures/gait_cycle.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analyzer/curves.hpp"
#include "analyzer/cyclic_word.hpp"

namespace hal::measures {

std::optional<GaitCycle> find_gait_cycle(std::span<const double> curve, double rate, const GaitCycleOptions& options) {
    const double seconds = analyzer::cycle_seconds(curve, rate, options.shortest, options.longest);
    if (seconds <= 0) return std::nullopt;
    GaitCycle cycle;
    cycle.period_frames = seconds * rate;
    std::vector<double> x = analyzer::lowpass(curve, rate, options.lowpass);
    if (options.event == CycleEvent::minimum)
        for (double& v : x) v = -v;
    const std::size_t n = x.size();
    const auto half = static_cast<std::size_t>(std::floor(cycle.period_frames / 2));
    for (std::size_t k = 1; k + 1 < n; ++k) {
        if (!(x[k - 1] < x[k] && x[k] >= x[k + 1])) continue;
        const std::size_t lo = k > half ? k - half : 0, hi = std::min(n - 1, k + half);
        if (*std::max_element(x.begin() + static_cast<std::ptrdiff_t>(lo), x.begin() + static_cast<std::ptrdiff_t>(hi) + 1) <= x[k])
            cycle.events.push_back(k);
    }
    if (cycle.events.size() < 2) return std::nullopt;
    // of the pairs of successive events lasting within `tolerance` of the
    // period, the one whose middle is nearest the clip's middle
    const double middle = static_cast<double>(n - 1) / 2;
    std::optional<std::size_t> best;
    double distance = 0;
    for (std::size_t i = 0; i + 1 < cycle.events.size(); ++i) {
        const double length = static_cast<double>(cycle.events[i + 1] - cycle.events[i]);
        if (std::abs(length - cycle.period_frames) > options.tolerance * cycle.period_frames) continue;
        double d = std::abs(static_cast<double>(cycle.events[i] + cycle.events[i + 1]) / 2 - middle);
        if (!best || d < distance) best = i, distance = d;
    }
    if (!best) return std::nullopt;
    cycle.begin = cycle.events[*best];
    cycle.end = cycle.events[*best + 1];
    return cycle;
}

std::optional<GaitCycle> find_gait_cycle(const runtime::Motion& motion, std::string_view dof, const GaitCycleOptions& options,
                                         std::string& error) {
    error.clear();
    std::optional<analyzer::Dof> one = analyzer::one_dof(motion.skeleton, dof, error);
    return one ? find_gait_cycle(motion, *one, options) : std::nullopt;
}

std::optional<GaitCycle> find_gait_cycle(const runtime::Motion& motion, const analyzer::Dof& dof,
                                         const GaitCycleOptions& options) {
    std::vector<analyzer::Curve> curves = analyzer::curves_of(motion, std::span(&dof, 1));
    return find_gait_cycle(curves.at(0).values, motion.clip.rate(), options);
}

std::string CycleCut::word() const {
    std::string w;
    for (const checked::Atom& a : atoms) w += to_char(a.kineteme);
    return w;
}

namespace {

CycleCut cut_atoms(const checked::Track& track, std::size_t first, std::size_t last) {  // atoms first..last-1
    CycleCut cut;
    double start = 0;
    for (std::size_t i = 0; i < track.atoms.size(); ++i) {
        const checked::Atom& a = track.atoms[i];
        if (i >= first && i < last) {
            if (cut.atoms.empty()) cut.begin = static_cast<std::size_t>(start);
            cut.atoms.push_back(a);
            cut.end = static_cast<std::size_t>(start + a.frames);
            if (i == 0 || i + 1 == track.atoms.size()) cut.partial = true;
        }
        start += a.frames;
    }
    return cut;
}

}  // namespace

CycleCut cycle_cut(const checked::Track& track, std::size_t begin, std::size_t end, CutRule rule) {
    if (track.form == checked::TrackForm::constant || track.atoms.empty()) return {};
    const std::size_t n = track.atoms.size();
    std::vector<double> borders(n + 1, 0.0);  // borders[i]: the first frame of atom i
    for (std::size_t i = 0; i < n; ++i) borders[i + 1] = borders[i] + track.atoms[i].frames;
    if (rule == CutRule::own_extrema) {
        std::vector<std::size_t> events;  // atom indices i whose start is a velocity event
        for (std::size_t i = 1; i < n; ++i)
            if (velocity_sign(track.atoms[i - 1].kineteme) != velocity_sign(track.atoms[i].kineteme)) events.push_back(i);
        auto nearest = [&](double frame) {
            std::size_t best = events.at(0);
            for (std::size_t e : events)
                if (std::abs(borders[e] - frame) < std::abs(borders[best] - frame)) best = e;
            return best;
        };
        if (events.size() >= 2) {
            const std::size_t first = nearest(static_cast<double>(begin));
            const std::size_t last = nearest(borders[first] + static_cast<double>(end - begin));
            if (last > first) return cut_atoms(track, first, last);
        }
    }
    std::size_t first = n, last = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double mid = (borders[i] + borders[i + 1]) / 2;
        if (mid >= static_cast<double>(begin) && mid < static_cast<double>(end)) first = std::min(first, i), last = i + 1;
    }
    return first < last ? cut_atoms(track, first, last) : CycleCut{};
}

}  // namespace hal::measures

namespace hal::measures {

int PerformanceDescription::find(std::string_view dof) const {
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i] == dof) return static_cast<int>(i);
    return -1;
}

std::optional<PerformanceDescription> describe(const runtime::Motion& motion, std::string name, const DescribeOptions& options,
                                               std::string& error) {
    error.clear();
    std::optional<std::vector<analyzer::Dof>> dofs = analyzer::select_dofs(motion.skeleton, options.dofs, error);
    if (!dofs) return std::nullopt;
    PerformanceDescription p;
    p.name = std::move(name);
    p.rate = motion.clip.rate();
    if (!options.cycle_dof.empty()) {
        GaitCycleOptions c = options.cycle;
        c.lowpass = options.analysis.lowpass;
        std::optional<analyzer::Dof> dof = analyzer::one_dof(motion.skeleton, options.cycle_dof, error);
        if (!dof) return std::nullopt;
        p.cycle = find_gait_cycle(motion, *dof, c);
        if (!p.cycle) {
            error = "no gait cycle found on " + dof->name();
            return std::nullopt;
        }
    }
    analyzer::Analysis a = analyze(motion, *dofs, options.analysis, {});
    for (const checked::Track& t : a.script.actions.at(0).tracks) {
        p.dofs.push_back(t.joint + "." + t.channel);
        if (p.cycle) {
            p.cuts.push_back(cycle_cut(t, p.cycle->begin, p.cycle->end, options.cut));
        } else {
            CycleCut whole;
            if (t.form != checked::TrackForm::constant) whole = cut_atoms(t, 0, t.atoms.size());
            p.cuts.push_back(std::move(whole));
        }
    }
    return p;
}

}  // namespace hal::measures
