#include "analyzer/segments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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
// are zero).
Events raw_events(std::span<const double> x) {
    const std::size_t n = x.size();
    auto d = [&](std::size_t k) { return x[k + 1] - x[k]; };
    auto c = [&](std::size_t k) { return d(k) - d(k - 1); };  // k in [1, n-2]
    auto sign = [](double v) { return v > 0 ? +1 : -1; };
    Events e;
    for (std::size_t k = 0; k + 1 < n; ++k)
        if (d(k) != 0) {
            e.velocity = sign(d(k));
            break;
        }
    for (std::size_t k = 1; k + 1 < n; ++k)
        if (c(k) != 0) {
            e.acceleration = sign(c(k));
            break;
        }
    int velocity = e.velocity, acceleration = e.acceleration;  // carried signs of d(k-1), c(k)
    double c_k = n >= 3 ? c(1) : 0;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        double d_k = d(k);
        int v = d_k != 0 ? sign(d_k) : velocity;
        if (v != velocity) e.list.push_back({Kind::velocity, k, static_cast<double>(k)});
        velocity = v;
        if (k + 2 < n) {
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

    // acceleration runs: one gap between two acceleration events, or an end and one
    std::optional<std::size_t> previous_a;
    for (std::size_t i = 0; i < count; ++i) {
        if (e.list[i].kind != Kind::acceleration) continue;
        if (!previous_a && i == 0) add(Kind::acceleration, std::nullopt, i, e.gaps[0].d.width());
        if (previous_a && *previous_a + 1 == i) add(Kind::acceleration, previous_a, i, e.gaps[i].d.width());
        previous_a = i;
    }
    if (previous_a && *previous_a + 1 == count) add(Kind::acceleration, previous_a, std::nullopt, e.gaps[count].d.width());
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

void cancel(Events& e, const Run& r) { cancel(e, r.first, r.second, r.at_start); }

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
    auto left_a = [&](std::size_t seg) { return seg == 0 || is_acceleration(e, seg - 1); };
    auto right_a = [&](std::size_t seg) { return seg + 1 == count || is_acceleration(e, seg); };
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
    if (first == 0 && last + 1 == count) return false;
    if (first == 0) cancel(e, last, std::nullopt, true);
    else if (last + 1 == count) cancel(e, first - 1, std::nullopt, false);
    else cancel(e, first - 1, last, false);
    return true;
}

bool moves_enough(const Segment& s, std::span<const double> x, double need) {
    double moved = velocity_sign(s.kineteme) * (x[s.end] - x[s.begin]);
    return moved > 0 && moved >= need;
}

}  // namespace

std::vector<Segment> segment(std::span<const double> x, double rate, const SegmentOptions& options) {
    const std::size_t n = x.size();
    if (n < 2) return {};
    Events e = raw_events(x);
    // a run's score: its length over the threshold, or its swing over the
    // least swing that counts, whichever is smaller; below 1 it is an artifact
    const double threshold = options.artifact_frames(rate);
    auto [low, high] = std::minmax_element(x.begin(), x.end());
    double peak_slope = 0;
    for (std::size_t k = 0; k + 1 < n; ++k) peak_slope = std::max(peak_slope, std::abs(x[k + 1] - x[k]));
    const double least_displacement = options.min_swing * (*high - *low);
    const double least_slope_change = options.min_speed_swing * peak_slope;
    const double infinity = std::numeric_limits<double>::infinity();
    auto score = [&](const Run& r) {
        double by_length = threshold > 0 ? r.length / threshold : infinity;
        // a run cut by an end of the clip shows only part of its swing: length only
        double least = r.kind == Kind::velocity ? least_displacement : least_slope_change;
        double by_swing = least > 0 && !r.at_start && !r.at_end ? r.swing / least : infinity;
        return std::min(by_length, by_swing);
    };
    while (true) {
        std::optional<Run> r = least_run(e, x, score);
        if (!r || !(score(*r) < 1)) break;
        cancel(e, *r);
    }
    std::vector<std::size_t> borders;
    while (true) {
        if (!place(e, n, borders)) {
            // events closer than a frame on both sides: drop the shortest run
            cancel(e, *shortest_run(e, x));
            continue;
        }
        Placed p = segments_of(e, borders, n);
        auto bad = std::find_if(p.segments.begin(), p.segments.end(),
                                [&](const Segment& s) { return !moves_enough(s, x, options.min_displacement); });
        if (bad == p.segments.end()) return std::move(p.segments);
        if (repair(e, p, static_cast<std::size_t>(bad - p.segments.begin()), x, options.min_displacement)) continue;
        // one segment left: it goes the way the curve goes, if far enough
        double moved = x[n - 1] - x[0];
        Segment whole{p.segments[0].kineteme, 0, n - 1};
        if (moved * velocity_sign(whole.kineteme) < 0) {
            e.velocity *= -1;
            whole = segments_of(e, {}, n).segments[0];
        }
        if (!moves_enough(whole, x, options.min_displacement)) return {};
        return {whole};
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
