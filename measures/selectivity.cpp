#include "measures/selectivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hal::measures {
namespace {

// Middle of each atom over the description's duration.
std::vector<double> phases(std::span<const checked::Atom> atoms) {
    double total = 0;
    for (const checked::Atom& a : atoms) total += a.frames;
    std::vector<double> out;
    double start = 0;
    for (const checked::Atom& a : atoms) {
        out.push_back(total > 0 ? (start + a.frames / 2) / total : 0);
        start += a.frames;
    }
    return out;
}

struct Best {
    std::size_t length = 0;
    double cost = 0;
};

constexpr double cost_tolerance = 1e-9;  // sums in different orders round differently

// Whether x is better than y: longer, or as long and cheaper.
bool better(const Best& x, const Best& y) {
    return x.length > y.length || (x.length == y.length && x.cost < y.cost - cost_tolerance);
}
bool same(const Best& x, const Best& y) { return x.length == y.length && std::abs(x.cost - y.cost) <= cost_tolerance; }

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1), next(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        next[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            next[j] = std::min({row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
        std::swap(row, next);
    }
    return row[b.size()];
}

std::vector<AlignedPair> align(std::span<const checked::Atom> a, std::span<const checked::Atom> b) {
    const std::size_t n = a.size(), m = b.size();
    const std::vector<double> pa = phases(a), pb = phases(b);
    // best[i][j]: the best alignment of a[i..] with b[j..]
    std::vector<std::vector<Best>> best(n + 1, std::vector<Best>(m + 1));
    auto matched = [&](std::size_t i, std::size_t j) {
        return Best{best[i + 1][j + 1].length + 1, best[i + 1][j + 1].cost + std::abs(pa[i] - pb[j])};
    };
    for (std::size_t i = n; i-- > 0;)
        for (std::size_t j = m; j-- > 0;) {
            Best x = best[i + 1][j];
            if (better(best[i][j + 1], x)) x = best[i][j + 1];
            if (a[i].kineteme == b[j].kineteme && better(matched(i, j), x)) x = matched(i, j);
            best[i][j] = x;
        }
    std::vector<AlignedPair> pairs;
    std::size_t i = 0, j = 0;
    while (i < n && j < m) {
        if (a[i].kineteme == b[j].kineteme && same(matched(i, j), best[i][j])) {
            pairs.push_back({i, j});
            ++i, ++j;
        } else if (same(best[i + 1][j], best[i][j])) {
            ++i;
        } else {
            ++j;
        }
    }
    return pairs;
}

double relative_difference(double a, double b) {
    return std::abs(a - b) / std::min(std::abs(a), std::abs(b)) * 100;
}

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2;
}

Dissimilarity dissimilarity(const PerformanceDescription& a, const PerformanceDescription& b, std::span<const std::string> dofs) {
    Dissimilarity d;
    std::span<const std::string> names = dofs.empty() ? std::span<const std::string>(a.dofs) : dofs;
    std::vector<double> times, displacements;
    for (const std::string& dof : names) {
        int ia = a.find(dof), ib = b.find(dof);
        if (ia < 0 || ib < 0) continue;
        const std::vector<checked::Atom>& x = a.cuts[static_cast<std::size_t>(ia)].atoms;
        const std::vector<checked::Atom>& y = b.cuts[static_cast<std::size_t>(ib)].atoms;
        std::vector<AlignedPair> pairs = align(x, y);
        d.unaligned += x.size() + y.size() - 2 * pairs.size();
        for (const AlignedPair& p : pairs) {
            SegmentDissimilarity s{dof, p.a, p.b, x[p.a].kineteme,
                                   relative_difference(x[p.a].frames / a.rate, y[p.b].frames / b.rate),
                                   relative_difference(x[p.a].displacement, y[p.b].displacement)};
            times.push_back(s.time);
            displacements.push_back(s.displacement);
            d.segments.push_back(std::move(s));
        }
    }
    d.median_time = median(std::move(times));
    d.median_displacement = median(std::move(displacements));
    return d;
}

SelectivityTable selectivity_table(std::span<const PerformanceDescription> performances, std::span<const std::string> dofs) {
    SelectivityTable t;
    t.dofs.assign(dofs.begin(), dofs.end());
    for (const PerformanceDescription& p : performances) {
        t.performances.push_back(p.name);
        std::vector<std::string> words;
        std::vector<std::size_t> atoms;
        for (const std::string& dof : dofs) {
            int i = p.find(dof);
            words.push_back(i < 0 ? "" : p.cuts[static_cast<std::size_t>(i)].word());
            atoms.push_back(i < 0 ? 0 : p.cuts[static_cast<std::size_t>(i)].atoms.size());
        }
        t.words.push_back(std::move(words));
        t.atoms.push_back(std::move(atoms));
    }
    for (std::size_t a = 0; a < performances.size(); ++a)
        for (std::size_t b = a + 1; b < performances.size(); ++b) {
            PairComparison c;
            c.a = a;
            c.b = b;
            for (std::size_t k = 0; k < dofs.size(); ++k) {
                c.distance.push_back(edit_distance(t.words[a][k], t.words[b][k]));
                if (performances[a].find(dofs[k]) >= 0 && performances[b].find(dofs[k]) >= 0 && t.words[a][k] == t.words[b][k])
                    ++c.equal_words;
            }
            c.quantitative = dissimilarity(performances[a], performances[b], dofs);
            t.pairs.push_back(std::move(c));
        }
    return t;
}

std::string format_markdown(const SelectivityTable& t) {
    std::string out = "| performance |";
    for (const std::string& d : t.dofs) out += " " + d + " |";
    out += "\n|---|";
    for (std::size_t k = 0; k < t.dofs.size(); ++k) out += "---|";
    out += "\n";
    for (std::size_t p = 0; p < t.performances.size(); ++p) {
        out += "| " + t.performances[p] + " |";
        for (std::size_t k = 0; k < t.dofs.size(); ++k)
            out += fmt::format(" {} ({}) |", t.words[p][k].empty() ? "-" : t.words[p][k], t.atoms[p][k]);
        out += "\n";
    }
    out += "\n| pair | equal words | edit distance per DOF | aligned segments | unaligned atoms | median time dissimilarity | "
           "median displacement dissimilarity |\n|---|---|---|---|---|---|---|\n";
    for (const PairComparison& c : t.pairs)
        out += fmt::format("| {} / {} | {} of {} | {} | {} | {} | {:.1f}% | {:.1f}% |\n", t.performances[c.a], t.performances[c.b],
                           c.equal_words, t.dofs.size(), fmt::join(c.distance, " "), c.quantitative.segments.size(),
                           c.quantitative.unaligned, c.quantitative.median_time, c.quantitative.median_displacement);
    return out;
}

}  // namespace hal::measures
