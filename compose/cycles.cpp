#include "compose/cycles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "compose/part.hpp"

namespace hal::compose {
namespace {

using checked::Atom;
using checked::Track;
using checked::TrackForm;

constexpr double tolerance = frame_tolerance;

// An atom with its displacement in whole steps of 10^-decimals.
struct StepAtom {
    Kineteme kineteme;
    double frames;
    long long steps;
};

// One DOF over one stretch of the clip.
struct Piece {
    long long initial = 0;
    std::vector<StepAtom> atoms;

    long long end() const {
        long long v = initial;
        for (const StepAtom& a : atoms) v += a.steps;
        return v;
    }
    std::string word() const {
        std::string w;
        for (const StepAtom& a : atoms) w += to_char(a.kineteme);
        return w;
    }
    long long swing() const {
        long long s = 0;
        for (const StepAtom& a : atoms) s += std::llabs(a.steps);
        return s;
    }
};

int sign_of(Kineteme k) { return velocity_sign(k); }

// The track in steps; a moving atom that would round to no step keeps one.
Piece in_steps(const Track& t, double scale) {
    Piece p;
    p.initial = std::llround(t.initial * scale);
    for (const Atom& a : t.atoms) {
        long long s = is_hold(a.kineteme) ? 0 : std::llround(a.displacement * scale);
        if (!is_hold(a.kineteme) && s * sign_of(a.kineteme) <= 0) s = sign_of(a.kineteme);
        p.atoms.push_back({a.kineteme, a.frames, s});
    }
    return p;
}

// Moves, at each boundary, one border onto it, so that the boundaries fall
// at the same phase of the DOF's movement: the borders of one kind (the
// kinetemes on both sides, e.g. Y|B) — the kind that lies next to the most
// boundaries (within `reach` frames and with the boundary in one of the two
// atoms it separates, so that no other border is crossed), ties the nearer
// in all, then the first in the track. Atoms keep their displacements; the
// two atoms of a moved border change durations.
void align_borders(Piece& p, std::span<const double> boundaries, double reach) {
    const std::size_t n = p.atoms.size();
    if (reach <= 0 || n < 2) return;
    std::vector<double> starts(n);  // starts[k]: the first frame of atom k
    for (std::size_t k = 1; k < n; ++k) starts[k] = starts[k - 1] + p.atoms[k - 1].frames;
    const double total = starts[n - 1] + p.atoms[n - 1].frames;
    using Kind = std::pair<Kineteme, Kineteme>;
    auto kind_of = [&](std::size_t border) { return Kind{p.atoms[border - 1].kineteme, p.atoms[border].kineteme}; };
    // the border (index: the atom it starts) of kind `kind` next to e, and how
    // far: the border e is on (0), or one of the two of the atom e is inside
    auto candidate = [&](double e, Kind kind, double& distance) -> std::optional<std::size_t> {
        if (e <= tolerance || e >= total - tolerance) return std::nullopt;
        std::size_t k = static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end(), e + tolerance) -
                                                 starts.begin()) - 1;
        if (k > 0 && std::fabs(e - starts[k]) <= tolerance) {
            distance = 0;
            return kind_of(k) == kind ? std::optional<std::size_t>(k) : std::nullopt;
        }
        double end = k + 1 < n ? starts[k + 1] : total;
        std::optional<std::size_t> best;
        distance = std::numeric_limits<double>::infinity();
        if (k > 0 && kind_of(k) == kind && e - starts[k] <= reach) best = k, distance = e - starts[k];
        if (k + 1 < n && kind_of(k + 1) == kind && end - e <= reach && end - e < distance) best = k + 1, distance = end - e;
        return best;
    };
    std::vector<Kind> kinds;
    for (std::size_t b = 1; b < n; ++b)
        if (std::find(kinds.begin(), kinds.end(), kind_of(b)) == kinds.end()) kinds.push_back(kind_of(b));
    std::optional<Kind> chosen;
    std::size_t best_count = 0;
    double best_distance = 0;
    for (const Kind& kind : kinds) {
        std::size_t count = 0;
        double total_distance = 0;
        for (double e : boundaries) {
            double distance = 0;
            if (candidate(e, kind, distance)) ++count, total_distance += distance;
        }
        if (count > best_count || (count == best_count && count > 0 && total_distance < best_distance))
            chosen = kind, best_count = count, best_distance = total_distance;
    }
    if (!chosen) return;
    for (double e : boundaries) {
        double distance = 0;
        std::optional<std::size_t> b = candidate(e, *chosen, distance);
        if (!b || distance == 0) continue;
        double shift = e - starts[*b];
        p.atoms[*b - 1].frames += shift;
        p.atoms[*b].frames -= shift;
        starts[*b] = e;
    }
}

// The track cut at `points` (increasing, the first 0 and the last its
// duration): one piece per interval.
std::vector<Piece> cut(const Piece& track, const std::vector<double>& points) {
    std::vector<Piece> pieces(points.size() - 1);
    std::size_t p = 0;
    long long value = track.initial;
    double start = 0;
    pieces[0].initial = value;
    for (const StepAtom& whole : track.atoms) {
        StepAtom a = whole;
        for (;;) {
            double end = start + a.frames;
            double c = p + 1 < points.size() ? points[p + 1] : end;
            if (c < end - tolerance && p + 1 < pieces.size()) {
                // split at c: the first part's steps in proportion to time, each part at least one
                // step (an atom of one step gives each part one: the values after it move by a step,
                // which the joins' adjustments absorb)
                double share = (c - start) / a.frames;
                long long first = 0;
                if (!is_hold(a.kineteme)) {
                    long long s = sign_of(a.kineteme);
                    first = std::llround(static_cast<double>(a.steps) * share);
                    if (std::llabs(a.steps) >= 2) first = std::clamp(first * s, 1LL, std::llabs(a.steps) - 1) * s;
                    else first = s;
                }
                long long rest = a.steps - first;
                if (!is_hold(a.kineteme) && rest * sign_of(a.kineteme) <= 0) rest = sign_of(a.kineteme);
                pieces[p].atoms.push_back({a.kineteme, c - start, first});
                value += first;
                ++p;
                pieces[p].initial = value;
                a.frames = end - c;
                a.steps = rest;
                start = c;
                continue;
            }
            pieces[p].atoms.push_back(a);
            value += a.steps;
            start = end;
            if (std::fabs(end - c) <= tolerance && p + 1 < pieces.size()) {
                ++p;
                pieces[p].initial = value;
            }
            break;
        }
    }
    return pieces;
}

// `total` shared over `weights` (> 0) in proportion, whole units, each at
// least one (largest remainder). Contract: total ≥ weights.size().
std::vector<long long> share(const std::vector<double>& weights, long long total) {
    const std::size_t n = weights.size();
    std::vector<long long> out(n, 1);
    long long left = total - static_cast<long long>(n);
    double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
    if (left <= 0 || sum <= 0) return out;
    std::vector<double> exact(n);
    std::vector<std::pair<double, std::size_t>> remainder;
    long long used = 0;
    for (std::size_t i = 0; i < n; ++i) {
        // each gets one, then the rest in proportion to what it is beyond one
        exact[i] = static_cast<double>(total) * weights[i] / sum - 1;
        long long extra = exact[i] > 0 ? static_cast<long long>(std::floor(exact[i])) : 0;
        extra = std::min(extra, left - used);
        out[i] += extra;
        used += extra;
        remainder.push_back({exact[i] - static_cast<double>(extra), i});
    }
    std::stable_sort(remainder.begin(), remainder.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; used < left; k = (k + 1) % n, ++used) ++out[remainder[k].second];
    return out;
}

// The atoms' displacements adjusted to add up to `target` steps, every sign
// kept, each moving atom at least one step. False when no such adjustment
// exists (the atoms are unchanged then).
bool adjust(std::vector<StepAtom>& atoms, long long target) {
    long long P = 0, N = 0, rises = 0, falls = 0;
    for (const StepAtom& a : atoms) {
        if (a.steps > 0) P += a.steps, ++rises;
        if (a.steps < 0) N -= a.steps, ++falls;
    }
    if (P - N == target) return true;
    long long p = 0, n = 0;  // the new totals
    if (rises == 0 && falls == 0) return false;
    if (falls == 0) {
        if (target < rises) return false;
        p = target;
    } else if (rises == 0) {
        if (-target < falls) return false;
        n = -target;
    } else {
        double t = static_cast<double>(target - (P - N)) / static_cast<double>(P + N);
        if (t > 0.9) {
            n = std::max(falls, std::llround(0.1 * static_cast<double>(N)));
            p = target + n;
        } else if (t < -0.9) {
            p = std::max(rises, std::llround(0.1 * static_cast<double>(P)));
            n = p - target;
        } else {
            p = std::llround(static_cast<double>(P) * (1 + t));
            n = p - target;
        }
        if (p < rises) p = rises, n = p - target;
        if (n < falls) n = falls, p = target + n;
        if (p < rises) return false;  // cannot happen: p = target + n grows with n
    }
    auto spread = [&](int sign, long long total) {
        std::vector<double> w;
        std::vector<std::size_t> at;
        for (std::size_t i = 0; i < atoms.size(); ++i)
            if (atoms[i].steps * sign > 0) w.push_back(static_cast<double>(std::llabs(atoms[i].steps))), at.push_back(i);
        if (w.empty()) return;
        std::vector<long long> s = share(w, total);
        for (std::size_t k = 0; k < at.size(); ++k) atoms[at[k]].steps = sign * s[k];
    };
    spread(+1, p);
    spread(-1, n);
    return true;
}

template <typename T>
T median(std::vector<T> v) {
    std::sort(v.begin(), v.end());
    std::size_t m = v.size() / 2;
    if (v.size() % 2 == 1) return v[m];
    if constexpr (std::is_integral_v<T>)
        return static_cast<T>(std::llround((static_cast<double>(v[m - 1]) + static_cast<double>(v[m])) / 2));
    else
        return (v[m - 1] + v[m]) / 2;
}

template <typename T>
T mean(const std::vector<T>& v) {
    double sum = 0;
    for (T x : v) sum += static_cast<double>(x);
    double m = sum / static_cast<double>(v.size());
    if constexpr (std::is_integral_v<T>)
        return static_cast<T>(std::llround(m));
    else
        return m;
}

struct Dof {
    std::size_t track = 0;      // index in the action
    bool quantitative = false;
    Piece steps;                // the track in steps, its borders aligned to the boundaries
    std::optional<Piece> lead, tail;
    std::vector<Piece> cycles;
    std::string word;           // W
    std::vector<bool> matches;  // per cycle: its word is W
    std::size_t matching = 0;
    CycleDofKind kind = CycleDofKind::no_repeat;
    std::size_t flat_cost = 0;  // its flat track's size estimate
};

// Size estimates, in atoms: a track line costs one more, an action three.
constexpr std::size_t track_cost = 1, action_cost = 3;
// Up to this many cycles every set of written-out cycles is tried.
constexpr std::size_t exhaustive_cycles = 12;

std::size_t cost_of(const Piece& p) { return p.atoms.size() + track_cost; }

// The cycles in which some cyclic DOF's word is not its W.
std::vector<bool> differing_cycles(const std::vector<Dof>& dofs, const std::vector<bool>& cyclic, std::size_t n) {
    std::vector<bool> out(n, false);
    for (std::size_t d = 0; d < dofs.size(); ++d)
        if (cyclic[d])
            for (std::size_t i = 0; i < n; ++i) out[i] = out[i] || !dofs[d].matches[i];
    return out;
}

// What writing DOFs cyclic saves (in the size estimate; negative: costs)
// when the cycles `written` are written out, or nullopt when no candidate
// can be cyclic then. The candidates that fit (whose word is W in every
// cycle not written) and are smaller as a cycle than flat are cyclic
// (`cyclic`); when none is smaller, the one that costs least; the parts' own
// lines are paid once.
std::optional<long long> saving_for(const std::vector<Dof>& dofs, const std::vector<bool>& written, bool lead,
                                    bool tail, std::vector<bool>& cyclic) {
    const std::size_t n = written.size();
    cyclic.assign(dofs.size(), false);
    long long saving = 0;
    std::optional<std::pair<long long, std::size_t>> least;  // the fitting candidate that costs least
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        const Dof& x = dofs[d];
        if (x.kind != CycleDofKind::not_smaller) continue;  // not a candidate
        bool fits = true;
        for (std::size_t i = 0; i < n; ++i) fits = fits && (x.matches[i] || written[i]);
        if (!fits) continue;
        std::size_t cost = (x.lead ? cost_of(*x.lead) : 0) + (x.tail ? cost_of(*x.tail) : 0);
        std::size_t first = static_cast<std::size_t>(std::find(x.matches.begin(), x.matches.end(), true) - x.matches.begin());
        cost += cost_of(x.cycles[first]);
        for (std::size_t i = 0; i < n; ++i)
            if (written[i]) cost += cost_of(x.cycles[i]);
        long long gain = static_cast<long long>(x.flat_cost) - static_cast<long long>(cost);
        if (!least || gain > least->first) least = {gain, d};
        if (gain <= 0) continue;
        cyclic[d] = true;
        saving += gain;
    }
    if (!least) return std::nullopt;
    if (saving == 0) {
        cyclic[least->second] = true;
        saving = least->first;
    }
    std::size_t runs = 0, count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        runs += !written[i] && (i == 0 || written[i - 1]);
        count += written[i];
    }
    return saving - static_cast<long long>(action_cost * (1 + count + (lead ? 1 : 0) + (tail ? 1 : 0)) + runs);
}

Track track_of(const Track& like, const Piece& p, double scale) {
    Track t = like;
    t.form = TrackForm::quantitative;
    t.span = {};
    t.initial = static_cast<double>(p.initial) / scale;
    t.atoms.clear();
    t.word.clear();
    for (const StepAtom& a : p.atoms) {
        t.atoms.push_back({a.kineteme, a.frames, is_hold(a.kineteme) ? 0.0 : static_cast<double>(a.steps) / scale});
        t.word.push_back(a.kineteme);
    }
    return t;
}

checked::Played played(std::string name) {
    checked::Played p;
    p.kind = checked::Played::Kind::action;
    p.name = std::move(name);
    return p;
}

}  // namespace

std::size_t CycleScript::cyclic_dofs() const {
    return static_cast<std::size_t>(
        std::count_if(dofs.begin(), dofs.end(), [](const CycleDof& d) { return d.kind == CycleDofKind::cyclic; }));
}

std::optional<CycleScript> cycle_script(const checked::Script& flat, std::span<const double> boundaries,
                                        const CycleOptions& options, std::string& why) {
    const checked::Action& action = flat.actions.at(0);
    double total = 0;
    for (const Track& t : action.tracks)
        if (t.form == TrackForm::quantitative) {
            total = t.total_frames();
            break;
        }
    if (boundaries.size() < 3) {
        why = fmt::format("{} cycle boundar{} found: at least 3 are needed (two cycles)", boundaries.size(),
                          boundaries.size() == 1 ? "y" : "ies");
        return std::nullopt;
    }
    for (std::size_t i = 0; i < boundaries.size(); ++i) {
        if (!(boundaries[i] >= 0 && boundaries[i] <= total + tolerance) ||
            (i > 0 && !(boundaries[i] > boundaries[i - 1] + tolerance))) {
            why = fmt::format("the cycle boundaries must increase within the action's {:g} frames", total);
            return std::nullopt;
        }
    }
    const std::size_t n = boundaries.size() - 1;
    const bool has_lead = boundaries.front() > tolerance, has_tail = boundaries.back() < total - tolerance;
    std::vector<double> points;
    if (has_lead) points.push_back(0);
    points.insert(points.end(), boundaries.begin(), boundaries.end());
    if (has_tail) points.push_back(total);
    const double scale = std::pow(10.0, options.decimals);
    const double mean_cycle = (boundaries.back() - boundaries.front()) / static_cast<double>(n);

    // ---- every DOF cut, and its words -----------------------------------
    std::vector<Dof> dofs;
    for (std::size_t k = 0; k < action.tracks.size(); ++k) {
        const Track& t = action.tracks[k];
        Dof d;
        d.track = k;
        d.quantitative = t.form == TrackForm::quantitative;
        if (!d.quantitative) {
            d.kind = CycleDofKind::constant;
            dofs.push_back(std::move(d));
            continue;
        }
        d.flat_cost = t.atoms.size() + track_cost;
        d.steps = in_steps(t, scale);
        align_borders(d.steps, boundaries, options.align * mean_cycle);
        std::vector<Piece> pieces = cut(d.steps, points);
        std::size_t first = 0;
        if (has_lead) d.lead = pieces[first++];
        d.cycles.assign(pieces.begin() + static_cast<std::ptrdiff_t>(first),
                        pieces.begin() + static_cast<std::ptrdiff_t>(first + n));
        if (has_tail) d.tail = pieces.back();
        // the most common word, ties the earliest
        std::size_t best = 0;
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t count = 0, best_count = 0;
            for (std::size_t j = 0; j < n; ++j) {
                count += d.cycles[j].word() == d.cycles[i].word();
                best_count += d.cycles[j].word() == d.cycles[best].word();
            }
            if (count > best_count) best = i;
        }
        d.word = d.cycles[best].word();
        for (std::size_t i = 0; i < n; ++i) d.matches.push_back(d.cycles[i].word() == d.word);
        d.matching = static_cast<std::size_t>(std::count(d.matches.begin(), d.matches.end(), true));
        // can it be cyclic?
        bool rises = false, falls = false, moves = false;
        for (const StepAtom& a : d.cycles[best].atoms) {
            rises |= a.steps > 0;
            falls |= a.steps < 0;
            moves |= !is_hold(a.kineteme);
        }
        Transition wrap = classify(d.cycles[best].atoms.back().kineteme, d.cycles[best].atoms.front().kineteme);
        std::vector<long long> net, half_swing;
        for (std::size_t i = 0; i < n; ++i)
            if (d.matches[i]) {
                net.push_back(std::llabs(d.cycles[i].end() - d.cycles[i].initial));
                half_swing.push_back(d.cycles[i].swing());
            }
        if (d.matching < 2) d.kind = CycleDofKind::no_repeat;
        else if ((moves && !(rises && falls)) || (wrap != Transition::allowed && wrap != Transition::repeated))
            d.kind = CycleDofKind::cannot_loop;
        else if (static_cast<double>(median(net)) > options.travel * static_cast<double>(median(half_swing)) / 2)
            d.kind = CycleDofKind::travels;
        else
            d.kind = CycleDofKind::not_smaller;  // a candidate, until chosen
        dofs.push_back(std::move(d));
    }

    // ---- the cycles written out, and the cyclic DOFs: the smallest estimate ----
    // every set of written cycles (but all) when there are at most
    // exhaustive_cycles, by the number written and then in lexicographic order,
    // the first best kept; beyond, a greedy growth (below)
    std::vector<bool> cyclic(dofs.size(), false);
    std::optional<long long> best;
    {
        std::vector<bool> written(n, false), trial_cyclic;
        auto consider = [&](const std::vector<bool>& w) {
            std::optional<long long> s = saving_for(dofs, w, has_lead, has_tail, trial_cyclic);
            if (s && (!best || *s > *best)) {
                best = s;
                cyclic = trial_cyclic;
                return true;
            }
            return false;
        };
        if (n <= exhaustive_cycles) {
            // by the number written, then in order, so that the first best is kept
            for (std::size_t count = 0; count < n; ++count) {
                std::vector<bool> w(n, false);
                std::fill(w.end() - static_cast<std::ptrdiff_t>(count), w.end(), true);
                do consider(w);
                while (std::next_permutation(w.begin(), w.end()));
            }
        } else {
            // from none written, grown each time by the cycles a candidate DOF
            // differs in, the DOF that makes the saving largest, while it grows
            consider(written);
            std::vector<bool> used(dofs.size(), false);
            for (;;) {
                std::optional<std::size_t> pick;
                std::vector<bool> pick_written;
                for (std::size_t d = 0; d < dofs.size(); ++d) {
                    if (used[d] || dofs[d].kind != CycleDofKind::not_smaller) continue;
                    std::vector<bool> w = written;
                    for (std::size_t i = 0; i < n; ++i) w[i] = w[i] || !dofs[d].matches[i];
                    if (std::find(w.begin(), w.end(), false) == w.end()) continue;  // all written
                    if (consider(w)) pick = d, pick_written = w;
                }
                if (!pick) break;
                used[*pick] = true;
                written = pick_written;
            }
        }
    }

    // ---- the parts, adjusted to join; a DOF whose written cycle cannot join goes flat
    std::vector<bool> differing;
    std::vector<Piece> representative(dofs.size());
    std::vector<std::vector<Piece>> written(dofs.size());  // per DOF: lead (if any), cycles (all n), tail (if any)
    double cycle_frames = 0;
    for (;;) {
        differing = differing_cycles(dofs, cyclic, n);
        std::vector<std::size_t> regular;
        for (std::size_t i = 0; i < n; ++i)
            if (!differing[i]) regular.push_back(i);
        bool any = std::find(cyclic.begin(), cyclic.end(), true) != cyclic.end();
        if (!any || regular.empty()) break;
        double sum = 0;
        for (std::size_t i : regular) sum += boundaries[i + 1] - boundaries[i];
        cycle_frames = std::max(1.0, std::round(sum / static_cast<double>(regular.size())));
        bool changed = false;
        for (std::size_t d = 0; d < dofs.size(); ++d) {
            if (!cyclic[d]) continue;
            Dof& x = dofs[d];
            // the representative
            Piece rep;
            const std::size_t length = x.word.size();
            std::vector<double> frames(length);
            std::vector<StepAtom> atoms;
            std::vector<long long> starts;
            for (std::size_t j = 0; j < length; ++j) {
                std::vector<double> f;
                std::vector<long long> s;
                for (std::size_t i = 0; i < n; ++i)
                    if (x.matches[i]) f.push_back(x.cycles[i].atoms[j].frames), s.push_back(x.cycles[i].atoms[j].steps);
                frames[j] = options.representative == Representative::mean ? mean(f) : median(f);
                atoms.push_back({x.cycles[std::find(x.matches.begin(), x.matches.end(), true) - x.matches.begin()].atoms[j].kineteme,
                                 0, options.representative == Representative::mean ? mean(s) : median(s)});
            }
            if (static_cast<double>(length) > cycle_frames) {  // cannot last as long as the others: flat
                cyclic[d] = false;
                x.kind = CycleDofKind::cannot_join;
                changed = true;
                continue;
            }
            std::vector<long long> whole = share(frames, static_cast<long long>(cycle_frames));
            for (std::size_t j = 0; j < length; ++j) atoms[j].frames = static_cast<double>(whole[j]);
            rep.atoms = std::move(atoms);
            adjust(rep.atoms, 0);  // closable: checked when the DOF became a candidate
            for (std::size_t i : regular) starts.push_back(x.cycles[i].initial), starts.push_back(x.cycles[i].end());
            rep.initial = options.representative == Representative::mean ? mean(starts) : median(starts);
            representative[d] = rep;
            // the value at each boundary
            std::vector<long long> at(n + 1);
            for (std::size_t i = 0; i <= n; ++i) {
                bool next_to_regular = (i < n && !differing[i]) || (i > 0 && !differing[i - 1]);
                at[i] = next_to_regular ? rep.initial : i < n ? x.cycles[i].initial : x.cycles[n - 1].end();
            }
            std::vector<Piece> parts;
            if (x.lead) {
                Piece lead = *x.lead;
                if (!adjust(lead.atoms, at[0] - lead.initial)) lead.initial = at[0] - (lead.end() - lead.initial);
                parts.push_back(lead);
            }
            bool joins = true;
            for (std::size_t i = 0; i < n; ++i) {
                Piece c = x.cycles[i];
                if (differing[i]) {
                    c.initial = at[i];
                    joins = joins && adjust(c.atoms, at[i + 1] - at[i]);
                }
                parts.push_back(c);
            }
            if (x.tail) {
                Piece tail = *x.tail;
                long long end = tail.end();
                tail.initial = at[n];
                adjust(tail.atoms, end - at[n]);  // else it ends where its atoms take it
                parts.push_back(tail);
            }
            if (!joins) {
                cyclic[d] = false;
                x.kind = CycleDofKind::cannot_join;
                changed = true;
                continue;
            }
            written[d] = std::move(parts);
        }
        if (!changed) break;
    }
    bool any = std::find(cyclic.begin(), cyclic.end(), true) != cyclic.end();
    if (!any || std::find(differing.begin(), differing.end(), false) == differing.end()) {
        why = fmt::format("no DOF can be written as a cycle: none repeats its word in two of the {} cycles, loops and "
                          "stays in place", n);
        return std::nullopt;
    }

    // ---- the script -----------------------------------------------------------
    CycleScript out;
    out.cycles = n;
    out.cycle_frames = cycle_frames;
    for (std::size_t i = 0; i < n; ++i) {
        if (differing[i]) out.differing.push_back(i);
        else ++out.regular;
    }
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        CycleDof info;
        info.dof = dof_name(action.tracks[dofs[d].track]);
        info.kind = cyclic[d] ? CycleDofKind::cyclic : dofs[d].kind;
        info.word = dofs[d].word;
        info.matching = dofs[d].matching;
        for (const Piece& c : dofs[d].cycles) info.words.push_back(c.word());
        out.dofs.push_back(std::move(info));
    }
    const std::string& main_name = action.name;
    bool clash = main_name == "lead_in" || main_name == "cycle" || main_name == "tail" || main_name.rfind("cycle_", 0) == 0;
    const std::string prefix = clash ? main_name + "_" : "";
    auto cycle_name = [&](std::size_t i) { return fmt::format("{}cycle_{}", prefix, i + 1); };

    checked::Script& script = out.script;
    script.version = 2;
    script.rate = flat.rate;
    script.skeleton = flat.skeleton;
    script.meta = flat.meta;
    script.imports = flat.imports;
    script.pairs = flat.pairs;

    checked::Action main;
    main.name = main_name;
    checked::Layer layer;
    if (has_lead) layer.parts.push_back(played(prefix + "lead_in"));
    for (std::size_t i = 0; i < n;) {
        if (differing[i]) {
            layer.parts.push_back(played(cycle_name(i)));
            ++i;
            continue;
        }
        // a run: consecutive regular cycles, each lasting within `tempo` of the run's mean
        std::size_t j = i + 1;
        double length = boundaries[i + 1] - boundaries[i];
        while (j < n && !differing[j]) {
            double next = boundaries[j + 1] - boundaries[j];
            double lo = next, hi = next;
            for (std::size_t k = i; k < j; ++k) {
                lo = std::min(lo, boundaries[k + 1] - boundaries[k]);
                hi = std::max(hi, boundaries[k + 1] - boundaries[k]);
            }
            double m = (length + next) / static_cast<double>(j - i + 1);
            if (hi - m > options.tempo * m || m - lo > options.tempo * m) break;
            length += next;
            ++j;
        }
        checked::Played run = played(prefix + "cycle");
        const std::size_t k = j - i;
        if (k > 1) {
            checked::Modifier repeat;
            repeat.kind = checked::Modifier::Kind::repeat;
            repeat.value = static_cast<double>(k);
            run.modifiers.push_back(repeat);
        }
        if (std::fabs(length - static_cast<double>(k) * cycle_frames) > tolerance) {
            checked::Modifier duration;
            duration.kind = checked::Modifier::Kind::duration;
            duration.value = length;
            run.modifiers.push_back(duration);
        }
        layer.parts.push_back(std::move(run));
        i = j;
    }
    if (has_tail) layer.parts.push_back(played(prefix + "tail"));
    main.layers.push_back(std::move(layer));
    for (std::size_t d = 0; d < dofs.size(); ++d)
        if (!cyclic[d]) main.tracks.push_back(action.tracks[dofs[d].track]);
    script.actions.push_back(std::move(main));

    auto part_action = [&](std::string name, auto piece_of) {
        checked::Action a;
        a.name = std::move(name);
        for (std::size_t d = 0; d < dofs.size(); ++d)
            if (cyclic[d]) a.tracks.push_back(track_of(action.tracks[dofs[d].track], piece_of(d), scale));
        script.actions.push_back(std::move(a));
    };
    const std::size_t offset = has_lead ? 1 : 0;
    if (has_lead) part_action(prefix + "lead_in", [&](std::size_t d) -> const Piece& { return written[d].front(); });
    part_action(prefix + "cycle", [&](std::size_t d) -> const Piece& { return representative[d]; });
    for (std::size_t i : out.differing)
        part_action(cycle_name(i), [&](std::size_t d) -> const Piece& { return written[d][offset + i]; });
    if (has_tail) part_action(prefix + "tail", [&](std::size_t d) -> const Piece& { return written[d].back(); });
    return out;
}

}  // namespace hal::compose
