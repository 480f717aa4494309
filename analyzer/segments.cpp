#include "analyzer/segments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "compiler/atom_shape.hpp"

namespace hal::analyzer {
namespace {

enum class Kind : unsigned char { velocity, acceleration };

// A sign change. Velocity events sit on frame `frame`; acceleration events
// lie inside the interval (frame, frame + 1), at `position`.
struct Event {
    Kind kind;
    std::size_t frame;
    double position;
};

// The least and greatest of some values.
struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    void add(const Range& r) {
        lo = std::min(lo, r.lo);
        hi = std::max(hi, r.hi);
    }
    double width() const { return hi > lo ? hi - lo : 0; }
};

// What the curve does between two successive events (or an end and one):
// the range of its values and of its differences d.
struct Gap {
    Range x, d;
};

struct Events {
    int velocity = +1, acceleration = +1;  // the signs at frame 0
    std::vector<Event> list;               // in time order
    std::vector<Gap> gaps;                 // list.size() + 1: before each event, and after the last
    bool rest_start = false;               // the curve starts where a hold ends
    bool rest_end = false;                 // the curve ends where a hold begins
};

// The frames of gap g: from its left event's frame to its right event's (an
// acceleration event inside (k, k+1) bounds its left gap at k + 1 and its
// right gap at k: both keep the interval that holds it).
void measure_gap(Events& e, std::span<const double> x, std::size_t g) {
    const std::size_t n = x.size();
    std::size_t lo = g == 0 ? 0 : e.list[g - 1].frame;
    std::size_t hi = g == e.list.size() ? n - 1
                     : e.list[g].kind == Kind::velocity ? e.list[g].frame
                                                         : e.list[g].frame + 1;
    Gap gap;
    for (std::size_t k = lo; k <= hi; ++k) gap.x.add(x[k]);
    for (std::size_t k = lo; k < hi; ++k) gap.d.add(x[k + 1] - x[k]);
    e.gaps[g] = gap;
}

void measure_gaps(Events& e, std::span<const double> x) {
    e.gaps.assign(e.list.size() + 1, Gap{});
    for (std::size_t g = 0; g < e.gaps.size(); ++g) measure_gap(e, x, g);
}

// The raw events of a curve, in one pass. A zero difference takes the sign
// before it, or at the start the first nonzero sign after it (+1 when all
// are zero). `before` and `after`, when given, are the differences of the
// hold intervals next to the curve's ends (the curve is a stretch between
// holds): they give its end frames an acceleration too, c[0] = d[0] - before
// and c[n-1] = after - d[n-2], and the events between them and their
// neighbours.
Events raw_events(std::span<const double> x, std::optional<double> before = std::nullopt,
                  std::optional<double> after = std::nullopt) {
    const std::size_t n = x.size();
    auto d = [&](std::size_t k) { return x[k + 1] - x[k]; };
    auto c = [&](std::size_t k) {  // k in [first_c, last_c]
        if (k == 0) return d(0) - *before;
        if (k == n - 1) return *after - d(n - 2);
        return d(k) - d(k - 1);
    };
    const std::size_t first_c = before ? 0 : 1, last_c = after ? n - 1 : n - 2;
    auto sign = [](double v) { return v > 0 ? +1 : -1; };
    Events e;
    e.rest_start = before.has_value();
    e.rest_end = after.has_value();
    for (std::size_t k = 0; k + 1 < n; ++k)
        if (d(k) != 0) {
            e.velocity = sign(d(k));
            break;
        }
    for (std::size_t k = first_c; k <= last_c; ++k)
        if (c(k) != 0) {
            e.acceleration = sign(c(k));
            break;
        }
    int velocity = e.velocity, acceleration = e.acceleration;  // carried signs of d(k-1), c(k)
    double c_k = first_c <= last_c ? c(first_c) : 0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (k > 0) {
            double d_k = d(k);
            int v = d_k != 0 ? sign(d_k) : velocity;
            if (v != velocity) e.list.push_back({Kind::velocity, k, static_cast<double>(k)});
            velocity = v;
        }
        if (k >= first_c && k + 1 <= last_c) {
            double c_next = c(k + 1);
            int a = c_next != 0 ? sign(c_next) : acceleration;
            if (a != acceleration) {
                double position = static_cast<double>(k) + 0.5;
                if (c_k != 0 && c_next != 0) position = static_cast<double>(k) + c_k / (c_k - c_next);
                e.list.push_back({Kind::acceleration, k, position});
            }
            acceleration = a;
            c_k = c_next;
        }
    }
    measure_gaps(e, x);
    return e;
}

// A run that can be cancelled: removing events `first` (and `second`, when
// set) of the list leaves a valid word.
struct Run {
    double length;  // frames
    double begin;
    std::size_t first;
    std::optional<std::size_t> second;
    bool at_start = false;  // a run from frame 0 to event `first`
    bool at_end = false;    // a run from event `first` to the last frame
    bool rest = false;      // at_start or at_end, where a hold is: a velocity run, cancelled with the
                            // acceleration events between it and the hold (cancel_head, cancel_tail)
    double swing = 0;       // velocity run: the range of x over it; acceleration run: the range of d
    Kind kind = Kind::velocity;
};

// Calls `visit` on every cancellable run of the events, velocity runs first,
// each kind in time order.
template <class Visit>
void for_each_run(const Events& e, std::span<const double> x, Visit visit) {
    const std::size_t n = x.size();
    const std::size_t count = e.list.size();
    const double last = static_cast<double>(n - 1);
    auto position_at = [&](std::optional<std::size_t> i, bool start) { return i ? e.list[*i].position : start ? 0.0 : last; };
    auto add = [&](Kind kind, std::optional<std::size_t> from, std::optional<std::size_t> to, double swing) {
        Run r;
        r.kind = kind;
        r.begin = position_at(from, true);
        r.length = position_at(to, false) - r.begin;
        r.at_start = !from;
        r.at_end = !to;
        r.rest = (r.at_start && e.rest_start) || (r.at_end && e.rest_end);
        r.first = from ? *from : *to;
        if (from && to) r.second = *to;
        r.swing = swing;
        visit(r);
    };
    // velocity runs: the gaps from one velocity event to the next
    std::optional<std::size_t> previous;
    Range covered;
    for (std::size_t g = 0; g <= count; ++g) {
        covered.add(e.gaps[g].x);
        if (g == count || e.list[g].kind != Kind::velocity) continue;
        add(Kind::velocity, previous, g, covered.width());
        previous = g;
        covered = Range{};
    }
    if (previous) add(Kind::velocity, previous, std::nullopt, covered.width());

    // acceleration runs: one gap between two acceleration events, or an end and
    // one (none at an end next to a hold: segments.hpp, "Holds")
    std::optional<std::size_t> previous_a;
    for (std::size_t i = 0; i < count; ++i) {
        if (e.list[i].kind != Kind::acceleration) continue;
        if (!previous_a && i == 0 && !e.rest_start) add(Kind::acceleration, std::nullopt, i, e.gaps[0].d.width());
        if (previous_a && *previous_a + 1 == i) add(Kind::acceleration, previous_a, i, e.gaps[i].d.width());
        previous_a = i;
    }
    if (previous_a && *previous_a + 1 == count && !e.rest_end)
        add(Kind::acceleration, previous_a, std::nullopt, e.gaps[count].d.width());
}

// The cancellable run of least `key`, the earliest among equals.
template <class Key>
std::optional<Run> least_run(const Events& e, std::span<const double> x, Key key) {
    std::optional<Run> best;
    double best_key = 0;
    for_each_run(e, x, [&](const Run& r) {
        double k = key(r);
        if (!best || k < best_key || (k == best_key && r.begin < best->begin)) {
            best = r;
            best_key = k;
        }
    });
    return best;
}

std::optional<Run> shortest_run(const Events& e, std::span<const double> x) {
    return least_run(e, x, [](const Run& r) { return r.length; });
}

// Removes one event or two. Removing a pair, or an event at the end, leaves
// the states before it as they are; removing the first event of the track
// (`at_start`) gives the frames before it the state after it.
void cancel(Events& e, std::size_t first, std::optional<std::size_t> second, bool at_start) {
    if (at_start) (e.list[first].kind == Kind::velocity ? e.velocity : e.acceleration) *= -1;
    auto remove = [&](std::size_t i) {  // its two gaps become one
        e.gaps[i].x.add(e.gaps[i + 1].x);
        e.gaps[i].d.add(e.gaps[i + 1].d);
        e.gaps.erase(e.gaps.begin() + static_cast<std::ptrdiff_t>(i + 1));
        e.list.erase(e.list.begin() + static_cast<std::ptrdiff_t>(i));
    };
    if (second) remove(*second);
    remove(first);
}

// Merges gaps from..to (inclusive) into gap `from`, removing the events
// from..to-1 between them.
void remove_events(Events& e, std::size_t from, std::size_t to) {
    for (std::size_t g = from + 1; g <= to; ++g) {
        e.gaps[from].x.add(e.gaps[g].x);
        e.gaps[from].d.add(e.gaps[g].d);
    }
    e.gaps.erase(e.gaps.begin() + static_cast<std::ptrdiff_t>(from + 1), e.gaps.begin() + static_cast<std::ptrdiff_t>(to + 1));
    e.list.erase(e.list.begin() + static_cast<std::ptrdiff_t>(from), e.list.begin() + static_cast<std::ptrdiff_t>(to));
}

// The first velocity run of a stretch after a hold, ending at velocity event
// v, cancelled with the acceleration events before it: the frames before v
// take the state after it, which speeds up (at a velocity event the
// acceleration has the new velocity's sign), so the hold is still followed
// by B or R, and every later state is as it was.
void cancel_head(Events& e, std::size_t v) {
    for (std::size_t i = 0; i <= v; ++i) (e.list[i].kind == Kind::velocity ? e.velocity : e.acceleration) *= -1;
    remove_events(e, 0, v + 1);
}

// The last velocity run of a stretch before a hold, from velocity event v,
// cancelled with the acceleration events after it: the state before v,
// which slows down (the velocity reaches 0 decelerating), lasts into the
// hold, so it is still preceded by G or Y.
void cancel_tail(Events& e, std::size_t v) { remove_events(e, v, e.list.size()); }

void cancel(Events& e, const Run& r) {
    if (r.rest && r.at_start) cancel_head(e, r.first);
    else if (r.rest) cancel_tail(e, r.first);
    else cancel(e, r.first, r.second, r.at_start);
}

// Frames for the events: velocity events on theirs, acceleration events on
// the nearer free frame of their interval. Returns false when some event
// finds no frame (two events less than a frame apart on both sides).
bool place(const Events& e, std::size_t n, std::vector<std::size_t>& borders) {
    borders.assign(e.list.size(), 0);
    std::size_t last = 0;
    for (std::size_t i = 0; i < e.list.size(); ++i) {
        const Event& ev = e.list[i];
        if (ev.kind == Kind::velocity) {
            if (ev.frame <= last) return false;
            borders[i] = last = ev.frame;
            continue;
        }
        std::size_t limit = n - 1;  // exclusive
        if (i + 1 < e.list.size() && e.list[i + 1].kind == Kind::velocity) limit = e.list[i + 1].frame;
        std::size_t near = ev.position - static_cast<double>(ev.frame) <= 0.5 ? ev.frame : ev.frame + 1;
        std::size_t far = near == ev.frame ? ev.frame + 1 : ev.frame;
        auto fits = [&](std::size_t f) { return f > last && f < limit; };
        if (fits(near)) borders[i] = near;
        else if (fits(far)) borders[i] = far;
        else return false;
        last = borders[i];
    }
    return true;
}

struct Placed {
    std::vector<std::size_t> borders;     // one per event
    std::vector<Segment> segments;
};

Placed segments_of(const Events& e, std::vector<std::size_t> borders, std::size_t n) {
    Placed p{std::move(borders), {}};
    int v = e.velocity, a = e.acceleration;
    auto state = [&] { return v > 0 ? (a > 0 ? Kineteme::B : Kineteme::G) : (a > 0 ? Kineteme::Y : Kineteme::R); };
    std::size_t begin = 0;
    for (std::size_t i = 0; i < e.list.size(); ++i) {
        p.segments.push_back({state(), begin, p.borders[i]});
        begin = p.borders[i];
        (e.list[i].kind == Kind::velocity ? v : a) *= -1;
    }
    p.segments.push_back({state(), begin, n - 1});
    return p;
}

// The events bounding segment s: index s-1 on its left, s on its right.
bool is_acceleration(const Events& e, std::size_t index) { return e.list[index].kind == Kind::acceleration; }

// Repairs one segment that does not move far enough in its direction.
// Returns false when nothing can be cancelled (a single segment).
bool repair(Events& e, const Placed& p, std::size_t s, std::span<const double> x, double need) {
    const std::size_t count = p.segments.size();
    if (count == 1) return false;
    auto length = [&](std::size_t seg) { return static_cast<double>(p.segments[seg].end - p.segments[seg].begin); };
    // bounds: left event s-1 (when s > 0), right event s (when s + 1 < count)
    // an end of the curve counts as an acceleration border that may go, unless a hold is there
    auto left_a = [&](std::size_t seg) { return seg == 0 ? !e.rest_start : is_acceleration(e, seg - 1); };
    auto right_a = [&](std::size_t seg) { return seg + 1 == count ? !e.rest_end : is_acceleration(e, seg); };
    auto a_cancellable = [&](std::size_t seg) { return left_a(seg) && right_a(seg); };
    auto cancel_segment = [&](std::size_t seg) {
        if (seg == 0) cancel(e, 0, std::nullopt, true);
        else if (seg + 1 == count) cancel(e, seg - 1, std::nullopt, false);
        else cancel(e, seg - 1, seg, false);
    };
    // 1. the segment is an acceleration run of its own
    if (a_cancellable(s)) {
        cancel_segment(s);
        return true;
    }
    // 2. a neighbour across an acceleration border is one
    std::optional<std::size_t> neighbour;
    if (s > 0 && is_acceleration(e, s - 1) && a_cancellable(s - 1)) neighbour = s - 1;
    if (s + 1 < count && is_acceleration(e, s) && a_cancellable(s + 1) && (!neighbour || length(s + 1) < length(*neighbour)))
        neighbour = s + 1;
    if (neighbour) {
        cancel_segment(*neighbour);
        return true;
    }
    // 3. move its one acceleration border to a frame where both sides move far enough
    std::optional<std::size_t> border;  // event index
    if (s > 0 && is_acceleration(e, s - 1)) border = s - 1;
    else if (s + 1 < count && is_acceleration(e, s)) border = s;
    if (border) {
        std::size_t lo = p.segments[*border].begin, hi = p.segments[*border + 1].end;  // the two sides
        int sign_left = velocity_sign(p.segments[*border].kineteme), sign_right = velocity_sign(p.segments[*border + 1].kineteme);
        std::optional<std::size_t> best;
        std::size_t current = p.borders[*border];
        for (std::size_t f = lo + 1; f < hi; ++f) {
            bool ok = sign_left * (x[f] - x[lo]) >= need && sign_left * (x[f] - x[lo]) > 0 &&
                      sign_right * (x[hi] - x[f]) >= need && sign_right * (x[hi] - x[f]) > 0;
            auto distance = [&](std::size_t g) { return g > current ? g - current : current - g; };
            if (ok && (!best || distance(f) < distance(*best))) best = f;
        }
        if (best) {
            e.list[*border].frame = *best;
            e.list[*border].position = static_cast<double>(*best);
            measure_gap(e, x, *border);
            measure_gap(e, x, *border + 1);
            return true;
        }
    }
    // 4. cancel the velocity run around it
    std::size_t first = s, last = s;
    while (first > 0 && is_acceleration(e, first - 1)) --first;
    while (last + 1 < count && is_acceleration(e, last)) ++last;
    if (first > 0 && last + 1 < count) cancel(e, first - 1, last, false);
    else if (first == 0 && last + 1 < count) e.rest_start ? cancel_head(e, last) : cancel(e, last, std::nullopt, true);
    else if (first > 0 && last + 1 == count) e.rest_end ? cancel_tail(e, first - 1) : cancel(e, first - 1, std::nullopt, false);
    else return false;
    return true;
}

bool moves_enough(const Segment& s, std::span<const double> x, double need) {
    double moved = velocity_sign(s.kineteme) * (x[s.end] - x[s.begin]);
    return moved > 0 && moved >= need;
}

// What every stretch of a curve is judged by: thresholds of the whole curve.
struct Thresholds {
    double length;              // frames: the artifact threshold
    double least_displacement;  // a velocity run's least swing
    double least_slope_change;  // an acceleration run's least swing (of d)
    double min_displacement;    // every segment moves this far
    double max_mean_error = std::numeric_limits<double>::infinity();  // the fidelity bound (curve units)
    double max_error = std::numeric_limits<double>::infinity();
    bool bounded() const { return std::isfinite(max_mean_error) || std::isfinite(max_error); }
};

// The segments of events whose artifacts are cancelled: borders placed on
// frames and every segment made to move far enough (repair). nullopt when
// no segmentation obeys the rules (a stretch between two holds, or next to
// one); without holds, empty when the curve cannot move far enough in one
// segment.
std::optional<std::vector<Segment>> finish(Events e, std::span<const double> x, const Thresholds& t) {
    const std::size_t n = x.size();
    std::vector<std::size_t> borders;
    while (true) {
        if (!place(e, n, borders)) {
            // events closer than a frame on both sides: drop the shortest run
            std::optional<Run> shortest = shortest_run(e, x);
            if (!shortest) return std::nullopt;  // only runs at a hold's side are left
            cancel(e, *shortest);
            continue;
        }
        Placed p = segments_of(e, borders, n);
        auto bad = std::find_if(p.segments.begin(), p.segments.end(),
                                [&](const Segment& s) { return !moves_enough(s, x, t.min_displacement); });
        if (bad == p.segments.end()) return std::move(p.segments);
        if (repair(e, p, static_cast<std::size_t>(bad - p.segments.begin()), x, t.min_displacement)) continue;
        // one segment left: it goes the way the curve goes, if far enough;
        // after a hold it speeds up (B, R), before one it slows down (G, Y)
        if (e.rest_start && e.rest_end) return std::nullopt;
        double moved = x[n - 1] - x[0];
        Segment whole{p.segments[0].kineteme, 0, n - 1};
        if (e.rest_start) whole.kineteme = moved > 0 ? Kineteme::B : Kineteme::R;
        else if (e.rest_end) whole.kineteme = moved > 0 ? Kineteme::G : Kineteme::Y;
        else if (moved * velocity_sign(whole.kineteme) < 0) {
            e.velocity *= -1;
            whole = segments_of(e, {}, n).segments[0];
        }
        if (!moves_enough(whole, x, t.min_displacement)) {
            if (e.rest_start || e.rest_end) return std::nullopt;
            return std::vector<Segment>{};
        }
        return std::vector<Segment>{whole};
    }
}

// How far the paper's reconstruction of segments first..last lies from the
// curve, frame by frame over frames segments[first].begin ..
// segments[last].end: each segment is its atom's shape (atom_shape.hpp) from
// the curve's value at its first frame to its value at its last, so the
// error is 0 at every border. A segment's shape depends on its kineteme and
// on its neighbours' (its border kinds), nothing further.
std::vector<double> reconstruction_error(std::span<const double> x, std::span<const Segment> segments, std::size_t first,
                                         std::size_t last, bool rest_start, bool rest_end) {
    using compiler::Border;
    const std::size_t origin = segments[first].begin;
    std::vector<double> error(segments[last].end - origin + 1, 0.0);
    for (std::size_t i = first; i <= last; ++i) {
        const Segment& s = segments[i];
        Border start = i > 0 ? compiler::border_between(segments[i - 1].kineteme, s.kineteme)
                       : rest_start ? Border::rest
                                    : compiler::start_border(s.kineteme);
        Border end = i + 1 < segments.size() ? compiler::border_between(s.kineteme, segments[i + 1].kineteme)
                     : rest_end ? Border::rest
                                : compiler::end_border(s.kineteme);
        compiler::Poly q = compiler::atom_shape(s.kineteme, start, end, compiler::paper_margin);
        const double frames = static_cast<double>(s.end - s.begin), moved = x[s.end] - x[s.begin];
        for (std::size_t k = s.begin + 1; k < s.end; ++k)
            error[k - origin] =
                std::abs(x[k] - (x[s.begin] + moved * compiler::shape_value(q, static_cast<double>(k - s.begin) / frames)));
    }
    return error;
}

bool same_segment(const Segment& a, const Segment& b) { return a.kineteme == b.kineteme && a.begin == b.begin && a.end == b.end; }

// A run the swing rules would cancel, found again by where it lies.
struct Candidate {
    Kind kind;
    double begin, length;
    double cost;  // error added per atom saved, when last measured
};

bool same_run(const Run& r, const Candidate& c) { return r.kind == c.kind && r.begin == c.begin && r.length == c.length; }

// The swing rules under the fidelity bound (segments.hpp, "Fidelity"):
// greedy by least cost, each cancellation measured on the finished
// segmentation, over the frames of the segments it changes and their
// neighbours (the only ones whose reconstruction it can change); lazily, a
// candidate's cost is measured again only when it comes first. Returns the
// events with the accepted cancellations.
template <class IsCandidate>
Events cancel_within_bound(Events e, std::span<const double> x, const Thresholds& t, IsCandidate is_candidate) {
    std::optional<std::vector<Segment>> base = finish(e, x, t);
    if (!base || base->empty()) return e;
    std::vector<Segment> segments = std::move(*base);
    std::vector<double> current = reconstruction_error(x, segments, 0, segments.size() - 1, e.rest_start, e.rest_end);
    double current_sum = 0;
    for (double v : current) current_sum += v;
    const double mean_allowance = std::max(t.max_mean_error * static_cast<double>(x.size()), current_sum);

    struct Trial {
        Events events;
        std::vector<Segment> segments;
        std::size_t from = 0;        // the first frame whose error changes
        std::vector<double> window;  // the new errors from there
        double sum = 0;              // over the whole stretch
    };
    // the trial of cancelling r, when it saves an atom and stays within the bound
    auto attempt = [&](const Run& r) -> std::optional<Trial> {
        Trial trial{e, {}, 0, {}, 0};
        cancel(trial.events, r);
        std::optional<std::vector<Segment>> s = finish(trial.events, x, t);
        if (!s || s->empty() || s->size() >= segments.size()) return std::nullopt;
        trial.segments = std::move(*s);
        const std::vector<Segment>& now = trial.segments;
        std::size_t prefix = 0, suffix = 0;
        while (prefix < now.size() && same_segment(now[prefix], segments[prefix])) ++prefix;
        while (suffix + prefix < now.size() && same_segment(now[now.size() - 1 - suffix], segments[segments.size() - 1 - suffix]))
            ++suffix;
        const std::size_t first = prefix > 0 ? prefix - 1 : 0, last = std::min(now.size() - 1, now.size() - suffix);
        trial.from = now[first].begin;
        trial.window = reconstruction_error(x, now, first, last, e.rest_start, e.rest_end);
        double before = 0, after = 0;
        for (std::size_t k = 0; k < trial.window.size(); ++k) {
            const double old = current[trial.from + k], error = trial.window[k];
            before += old;
            after += error;
            if (error > old && error > t.max_error) return std::nullopt;
        }
        trial.sum = current_sum - before + after;
        if (trial.sum > mean_allowance) return std::nullopt;
        return trial;
    };
    auto cost_of = [&](const Trial& trial) {
        return (trial.sum - current_sum) / static_cast<double>(segments.size() - trial.segments.size());
    };

    std::vector<Candidate> candidates;
    auto add_new_candidates = [&] {
        for_each_run(e, x, [&](const Run& r) {
            if (!is_candidate(r)) return;
            if (std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& c) { return same_run(r, c); })) return;
            if (std::optional<Trial> trial = attempt(r)) candidates.push_back({r.kind, r.begin, r.length, cost_of(*trial)});
        });
    };
    add_new_candidates();
    auto order = [](const Candidate& a, const Candidate& b) { return a.cost != b.cost ? a.cost < b.cost : a.begin < b.begin; };
    while (!candidates.empty()) {
        auto first = std::min_element(candidates.begin(), candidates.end(), order);
        std::optional<Run> run;
        for_each_run(e, x, [&](const Run& r) {
            if (!run && same_run(r, *first) && is_candidate(r)) run = r;
        });
        std::optional<Trial> trial;
        if (run) trial = attempt(*run);
        if (!trial) {  // gone, or no longer within the bound
            candidates.erase(first);
            continue;
        }
        first->cost = cost_of(*trial);
        if (std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& c) { return order(c, *first); }))
            continue;  // dearer than it was: measure the new first
        e = std::move(trial->events);
        segments = std::move(trial->segments);
        std::copy(trial->window.begin(), trial->window.end(), current.begin() + static_cast<std::ptrdiff_t>(trial->from));
        current_sum = trial->sum;
        candidates.erase(first);
        add_new_candidates();
    }
    return e;
}

// The segments of a stretch `x` (frames from 0), with the differences of the
// holds before and after it when it has them (raw_events); nullopt when it
// has none that obey the rules (a stretch between two holds, or next to one).
// Without holds, an empty result means the curve cannot move far enough in
// one segment.
std::optional<std::vector<Segment>> segment_stretch(std::span<const double> x, std::optional<double> before,
                                                    std::optional<double> after, const Thresholds& t) {
    Events e = raw_events(x, before, after);
    // a run's score: its length over the threshold, or its swing over the
    // least swing that counts, whichever is smaller; below 1 it is an artifact
    const double infinity = std::numeric_limits<double>::infinity();
    auto by_length = [&](const Run& r) { return t.length > 0 ? r.length / t.length : infinity; };
    auto by_swing = [&](const Run& r) {
        // a run cut by an end of the clip shows only part of its swing: length only
        double least = r.kind == Kind::velocity ? t.least_displacement : t.least_slope_change;
        bool cut = (r.at_start || r.at_end) && !r.rest;
        return least > 0 && !cut ? r.swing / least : infinity;
    };
    if (!t.bounded()) {  // the words preset: every artifact goes, least score first
        auto score = [&](const Run& r) { return std::min(by_length(r), by_swing(r)); };
        while (true) {
            std::optional<Run> r = least_run(e, x, score);
            if (!r || !(score(*r) < 1)) break;
            cancel(e, *r);
        }
        return finish(std::move(e), x, t);
    }
    // the duration rule first, unconditionally (the paper's); then the swing
    // rules, within the bound
    while (true) {
        std::optional<Run> r = least_run(e, x, by_length);
        if (!r || !(by_length(*r) < 1)) break;
        cancel(e, *r);
    }
    e = cancel_within_bound(std::move(e), x, t, [&](const Run& r) { return by_swing(r) < 1; });
    return finish(std::move(e), x, t);
}

// A hold: frames begin..end of the curve.
struct Hold {
    std::size_t begin, end;
};

// The maximal runs of intervals slower than the hold speed that last at
// least the artifact threshold (and at least one frame).
std::vector<Hold> find_holds(std::span<const double> x, double rate, const SegmentOptions& options) {
    std::vector<Hold> holds;
    if (!(options.hold_speed > 0) || x.size() < 2) return holds;
    const double limit = options.hold_speed / rate;  // per frame
    const double least = std::max(1.0, options.artifact_frames(rate));
    std::optional<std::size_t> from;
    for (std::size_t k = 0; k + 1 <= x.size(); ++k) {
        bool slow = k + 1 < x.size() && std::abs(x[k + 1] - x[k]) < limit;
        if (slow && !from) from = k;
        if (!slow && from) {
            if (static_cast<double>(k - *from) >= least) holds.push_back({*from, k});
            from.reset();
        }
    }
    return holds;
}

// A moving stretch between two holds is judged as a velocity run is: when it
// lasts less than the artifact threshold or its swing (the range of the curve
// over it) is below the least displacement, it is an artifact, and it joins
// the holds around it into one. A stretch between a hold and an end of the
// clip is judged by its length alone (it is cut) and joins its hold. Each
// stretch is judged on its own frames, so the order does not matter.
void join_faint_stretches(std::vector<Hold>& holds, std::span<const double> x, const Thresholds& t) {
    if (holds.empty()) return;
    const std::size_t n = x.size();
    auto short_ = [&](std::size_t from, std::size_t to) { return static_cast<double>(to - from) < t.length; };
    if (short_(0, holds.front().begin)) holds.front().begin = 0;
    if (short_(holds.back().end, n - 1)) holds.back().end = n - 1;
    std::vector<Hold> joined{holds.front()};
    for (std::size_t h = 1; h < holds.size(); ++h) {
        std::size_t from = joined.back().end, to = holds[h].begin;
        auto [low, high] = std::minmax_element(x.begin() + static_cast<std::ptrdiff_t>(from),
                                               x.begin() + static_cast<std::ptrdiff_t>(to) + 1);
        bool faint = t.least_displacement > 0 && *high - *low < t.least_displacement;
        if (short_(from, to) || faint) joined.back().end = holds[h].end;
        else joined.push_back(holds[h]);
    }
    holds = std::move(joined);
}

// The segments of the curve with these holds, or the index of a hold that
// must go (segments.hpp, "Holds").
struct WithHolds {
    std::vector<Segment> segments;
    std::optional<std::size_t> drop;
};

WithHolds segment_with_holds(std::span<const double> x, const std::vector<Hold>& holds, const Thresholds& t) {
    const std::size_t n = x.size();
    WithHolds out;
    auto shorter = [&](std::size_t h, std::size_t g) {  // of two holds, the shorter; the later on a tie
        return holds[h].end - holds[h].begin < holds[g].end - holds[g].begin ? h : g;
    };
    std::size_t from = 0;
    for (std::size_t h = 0; h <= holds.size(); ++h) {
        std::size_t to = h < holds.size() ? holds[h].begin : n - 1;
        if (to > from) {
            std::optional<double> before, after;
            if (h > 0) before = x[from] - x[from - 1];
            if (h < holds.size()) after = x[to + 1] - x[to];
            std::optional<std::vector<Segment>> s = segment_stretch(x.subspan(from, to - from + 1), before, after, t);
            if (!s || s->empty()) {  // (empty only without holds: then no hold is next to it)
                if (h > 0 && h < holds.size()) out.drop = shorter(h - 1, h);
                else if (h > 0) out.drop = h - 1;
                else if (h < holds.size()) out.drop = h;
                return out;
            }
            for (Segment& g : *s) {
                g.begin += from;
                g.end += from;
                out.segments.push_back(g);
            }
        }
        if (h < holds.size()) {
            out.segments.push_back({Kineteme::H, holds[h].begin, holds[h].end});
            from = holds[h].end;
        }
    }
    // the values of the holds: the mean, clamped so that both neighbours keep
    // their signs and move at least min_displacement (something when that is
    // 0, and a hair more, so that the sums below cannot round it away)
    auto [low, high] = std::minmax_element(x.begin(), x.end());
    const double need = std::max(t.min_displacement * (1 + 1e-9), 1e-9 * std::max(1.0, *high - *low));
    for (std::size_t i = 0, h = 0; i < out.segments.size(); ++i) {
        Segment& g = out.segments[i];
        if (g.kineteme != Kineteme::H) continue;
        double sum = 0;  // of the differences from the first value: a constant run keeps its value exactly
        for (std::size_t k = g.begin; k <= g.end; ++k) sum += x[k] - x[g.begin];
        double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
        bool legal = true;
        if (i > 0) {  // it ends at the hold: G needs v above its start, Y below
            const Segment& p = out.segments[i - 1];
            legal = legal && (p.kineteme == Kineteme::G || p.kineteme == Kineteme::Y);
            if (velocity_sign(p.kineteme) > 0) lo = std::max(lo, x[p.begin] + need);
            else hi = std::min(hi, x[p.begin] - need);
        }
        if (i + 1 < out.segments.size()) {  // it starts at the hold: B needs v below its end, R above
            const Segment& q = out.segments[i + 1];
            legal = legal && (q.kineteme == Kineteme::B || q.kineteme == Kineteme::R);
            if (velocity_sign(q.kineteme) > 0) hi = std::min(hi, x[q.end] - need);
            else lo = std::max(lo, x[q.end] + need);
        }
        // (the neighbours' kinds hold by construction; checked all the same,
        // so that no output can break the rules)
        if (!legal || lo > hi) {
            out.drop = h;
            return out;
        }
        g.value = std::clamp(x[g.begin] + sum / static_cast<double>(g.end - g.begin + 1), lo, hi);
        ++h;
    }
    return out;
}

}  // namespace

std::vector<Segment> segment(std::span<const double> x, double rate, const SegmentOptions& options) {
    const std::size_t n = x.size();
    if (n < 2) return {};
    auto [low, high] = std::minmax_element(x.begin(), x.end());
    double peak_slope = 0;
    for (std::size_t k = 0; k + 1 < n; ++k) peak_slope = std::max(peak_slope, std::abs(x[k + 1] - x[k]));
    const Thresholds t{options.artifact_frames(rate), options.min_swing * (*high - *low),
                       options.min_speed_swing * peak_slope, options.min_displacement, options.max_mean_error,
                       options.max_error};
    std::vector<Hold> holds = find_holds(x, rate, options);
    join_faint_stretches(holds, x, t);
    if (holds.size() == 1 && holds[0].begin == 0 && holds[0].end == n - 1) {
        double sum = 0;
        for (double v : x) sum += v - x[0];
        return {{Kineteme::H, 0, n - 1, x[0] + sum / static_cast<double>(n)}};
    }
    while (true) {
        WithHolds s = segment_with_holds(x, holds, t);
        if (!s.drop) return std::move(s.segments);
        holds.erase(holds.begin() + static_cast<std::ptrdiff_t>(*s.drop));
    }
}

std::vector<Kineteme> frame_states(std::span<const Segment> segments, std::size_t frames) {
    std::vector<Kineteme> states(frames, Kineteme::B);
    for (const Segment& s : segments)
        for (std::size_t f = s.begin; f < s.end && f < frames; ++f) states[f] = s.kineteme;
    if (!segments.empty() && frames > 0) states[frames - 1] = segments.back().kineteme;
    return states;
}

std::vector<int> frame_velocity_signs(std::span<const Segment> segments, std::size_t frames) {
    std::vector<int> signs(frames, +1);
    std::vector<Kineteme> states = frame_states(segments, frames);
    for (std::size_t f = 0; f < frames; ++f) signs[f] = velocity_sign(states[f]);
    return signs;
}

}  // namespace hal::analyzer
