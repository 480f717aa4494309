#include "compose/part.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace hal::compose {
namespace {

using checked::Atom;
using checked::Track;
using checked::TrackForm;

bool same_value(double a, double b) { return std::fabs(a - b) <= value_tolerance; }

// A computed displacement rounded to 12 significant digits, so that a split
// atom reads as written (-0.45, not -0.44999999999999996); the two halves
// then add up to the whole within 1e-12 of it, far inside value_tolerance.
double readable(double v) {
    if (v == 0 || !std::isfinite(v)) return v;
    double scale = std::pow(10.0, 11 - std::floor(std::log10(std::fabs(v))));
    double r = std::round(v * scale) / scale;
    return r == 0 ? v : r;
}

double end_value(const Track& t) {
    double v = t.initial;
    for (const Atom& a : t.atoms) v += a.displacement;
    return v;
}

// A constant track as a quantitative one: one hold over `frames`.
Track as_atoms(const Track& t, double frames) {
    if (t.form != TrackForm::constant) return t;
    Track q = t;
    q.form = TrackForm::quantitative;
    q.atoms = {{Kineteme::H, frames, 0}};
    q.word = {Kineteme::H};
    return q;
}

Track held(const Track& like, double value, double frames) {
    Track t = like;
    t.form = TrackForm::quantitative;
    t.initial = value;
    t.atoms = {{Kineteme::H, frames, 0}};
    t.word = {Kineteme::H};
    return t;
}

// Appends `atoms` to `out`, merging the first into the last when both have
// the same kineteme (one state is one atom).
void append(std::vector<Atom>& out, const std::vector<Atom>& atoms) {
    std::size_t first = 0;
    if (!out.empty() && !atoms.empty() && out.back().kineteme == atoms.front().kineteme) {
        out.back().frames += atoms.front().frames;
        out.back().displacement += atoms.front().displacement;
        first = 1;
    }
    out.insert(out.end(), atoms.begin() + static_cast<std::ptrdiff_t>(first), atoms.end());
}

void rebuild_word(Track& t) {
    t.word.clear();
    t.word.reserve(t.atoms.size());
    for (const Atom& a : t.atoms) t.word.push_back(a.kineteme);
}

std::optional<Kineteme> rest_or(Kineteme k) {
    if (is_hold(k)) return std::nullopt;
    return k;
}

// The tracks of a part by DOF key, in order.
std::map<std::string, std::size_t> index_of(const Part& p) {
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < p.tracks.size(); ++i) index.emplace(dof_key(p.tracks[i].joint, p.tracks[i].channel), i);
    return index;
}

Kineteme mirrored(Kineteme k) {
    switch (k) {
        case Kineteme::B: return Kineteme::R;
        case Kineteme::R: return Kineteme::B;
        case Kineteme::G: return Kineteme::Y;
        case Kineteme::Y: return Kineteme::G;
        case Kineteme::H: break;
    }
    return Kineteme::H;
}

}  // namespace

std::string dof_key(std::string_view joint, std::string_view channel) {
    std::string key(joint);
    key += '.';
    for (char c : channel) key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return key;
}

std::string dof_name(const Track& track) { return track.joint + "." + track.channel; }

Part part_of(const checked::Action& action) {
    Part p;
    for (const Track& t : action.tracks) {
        if (t.form == TrackForm::qualitative) continue;
        if (t.form == TrackForm::quantitative && !p.frames) p.frames = t.total_frames();
        p.tracks.push_back(t);
    }
    if (!p.frames) p.frames = action.frames;
    return p;
}

checked::Action action_of(const Part& part, std::string name) {
    checked::Action a;
    a.name = std::move(name);
    bool timed_track = false;
    for (Track t : part.tracks) {
        if (t.form == TrackForm::quantitative &&
            std::all_of(t.atoms.begin(), t.atoms.end(), [](const Atom& x) { return is_hold(x.kineteme); })) {
            t.form = TrackForm::constant;
            t.atoms.clear();
            t.word.clear();
        }
        timed_track |= t.form == TrackForm::quantitative;
        a.tracks.push_back(std::move(t));
    }
    if (!timed_track) a.frames = part.frames;
    return a;
}

std::optional<Part> sequence(const Part& a, const Part& b, const RestValue& rest, std::vector<Problem>& problems) {
    const double fa = *a.frames, fb = *b.frames;
    std::size_t before = problems.size();
    auto index_a = index_of(a), index_b = index_of(b);
    std::vector<std::string> keys;  // a's DOFs in order, then b's new ones
    for (const Track& t : a.tracks) keys.push_back(dof_key(t.joint, t.channel));
    for (const Track& t : b.tracks)
        if (!index_a.count(dof_key(t.joint, t.channel))) keys.push_back(dof_key(t.joint, t.channel));

    Part out;
    out.frames = fa + fb;
    for (const std::string& key : keys) {
        auto ia = index_a.find(key), ib = index_b.find(key);
        const Track* ta = ia == index_a.end() ? nullptr : &a.tracks[ia->second];
        const Track* tb = ib == index_b.end() ? nullptr : &b.tracks[ib->second];
        const Track& like = ta ? *ta : *tb;
        Problem p{Problem::Kind::value_jump, dof_name(like)};
        if (ta && tb && ta->form == TrackForm::constant && tb->form == TrackForm::constant &&
            same_value(ta->initial, tb->initial)) {
            out.tracks.push_back(*ta);
            continue;
        }
        Track left = ta ? as_atoms(*ta, fa) : held(*tb, rest(*tb).value_or(tb->initial), fa);
        double left_end = end_value(left);
        Track right = tb ? as_atoms(*tb, fb) : held(*ta, left_end, fb);
        Kineteme last = left.atoms.back().kineteme, first = right.atoms.front().kineteme;
        p.left_value = left_end;
        p.right_value = right.initial;
        p.left = ta ? rest_or(last) : std::nullopt;
        p.right = rest_or(first);
        if (!same_value(left_end, right.initial)) {
            problems.push_back(p);
            continue;
        }
        Transition transition = classify(last, first);
        if (transition != Transition::allowed && transition != Transition::repeated) {
            p.kind = !tb ? Problem::Kind::cannot_hold
                   : !ta || is_hold(last) ? Problem::Kind::cannot_start
                                          : Problem::Kind::bad_transition;
            problems.push_back(p);
            continue;
        }
        append(left.atoms, right.atoms);
        rebuild_word(left);
        out.tracks.push_back(std::move(left));
    }
    if (problems.size() != before) return std::nullopt;
    return out;
}

void check_loop(const Part& part, std::vector<Problem>& problems) {
    for (const Track& t : part.tracks) {
        if (t.form != TrackForm::quantitative) continue;
        double end = end_value(t);
        Problem p{Problem::Kind::loop_open, dof_name(t), end, t.initial};
        p.left = rest_or(t.atoms.back().kineteme);
        p.right = rest_or(t.atoms.front().kineteme);
        if (!same_value(end, t.initial)) {
            problems.push_back(p);
            continue;
        }
        Transition transition = classify(t.atoms.back().kineteme, t.atoms.front().kineteme);
        if (transition == Transition::allowed || transition == Transition::repeated) continue;
        p.kind = Problem::Kind::bad_transition;
        problems.push_back(p);
    }
}

Part repeat(const Part& part, std::size_t count) {
    Part out;
    out.frames = *part.frames * static_cast<double>(count);
    for (const Track& t : part.tracks) {
        if (t.form != TrackForm::quantitative) {
            out.tracks.push_back(t);
            continue;
        }
        Track r = t;
        r.atoms.reserve(t.atoms.size() * count);
        for (std::size_t i = 1; i < count; ++i) append(r.atoms, t.atoms);
        rebuild_word(r);
        out.tracks.push_back(std::move(r));
    }
    return out;
}

Part rotate(const Part& part, double offset) {
    if (offset == 0) return part;
    Part out;
    out.frames = part.frames;
    for (const Track& t : part.tracks) {
        if (t.form != TrackForm::quantitative) {
            out.tracks.push_back(t);
            continue;
        }
        // the atom the cut falls in, and the value there
        std::size_t k = 0;
        double start = 0, value = t.initial;
        while (k < t.atoms.size() && start + t.atoms[k].frames <= offset + frame_tolerance) {
            start += t.atoms[k].frames;
            value += t.atoms[k].displacement;
            ++k;
        }
        Track r = t;
        r.atoms.clear();
        std::vector<Atom> head;  // what comes before the cut, played last
        if (k < t.atoms.size() && offset - start > frame_tolerance) {
            const Atom& cut = t.atoms[k];
            double share = (offset - start) / cut.frames;
            Atom first{cut.kineteme, offset - start, readable(cut.displacement * share)};
            Atom second{cut.kineteme, cut.frames - first.frames, readable(cut.displacement - first.displacement)};
            value += first.displacement;
            r.atoms.push_back(second);
            r.atoms.insert(r.atoms.end(), t.atoms.begin() + static_cast<std::ptrdiff_t>(k) + 1, t.atoms.end());
            head.assign(t.atoms.begin(), t.atoms.begin() + static_cast<std::ptrdiff_t>(k));
            head.push_back(first);
        } else {
            r.atoms.assign(t.atoms.begin() + static_cast<std::ptrdiff_t>(k), t.atoms.end());
            head.assign(t.atoms.begin(), t.atoms.begin() + static_cast<std::ptrdiff_t>(k));
        }
        append(r.atoms, head);
        r.initial = value;
        rebuild_word(r);
        out.tracks.push_back(std::move(r));
    }
    return out;
}

std::optional<Part> mirror(const Part& part, const MirrorRules& rules, std::vector<Problem>& problems) {
    std::size_t before = problems.size();
    Part out;
    out.frames = part.frames;
    std::map<std::string, std::string> images;  // image key -> source name
    for (const Track& t : part.tracks) {
        std::string why;
        std::optional<MirrorRule> rule = rules(t, why);
        if (!rule) {
            problems.push_back({Problem::Kind::no_mirror, dof_name(t), 0, 0, 0, 0, std::nullopt, std::nullopt, why});
            continue;
        }
        auto [it, fresh] = images.emplace(dof_key(rule->joint, rule->channel), dof_name(t));
        if (!fresh) {
            problems.push_back({Problem::Kind::no_mirror, dof_name(t), 0, 0, 0, 0, std::nullopt, std::nullopt,
                                "its image " + rule->joint + "." + rule->channel + " is also the image of " + it->second});
            continue;
        }
        Track m = t;
        m.joint = rule->joint;
        m.channel = rule->channel;
        m.initial = rule->sign * t.initial + rule->shift;
        for (Atom& a : m.atoms) {
            a.displacement *= rule->sign;
            if (rule->sign < 0) a.kineteme = mirrored(a.kineteme);
        }
        rebuild_word(m);
        out.tracks.push_back(std::move(m));
    }
    if (problems.size() != before) return std::nullopt;
    return out;
}

Part scale_time(const Part& part, double factor) {
    Part out = part;
    if (out.frames) *out.frames *= factor;
    for (Track& t : out.tracks)
        for (Atom& a : t.atoms) a.frames *= factor;
    return out;
}

std::optional<Part> scale_amplitude(const Part& part, double factor, const std::vector<std::string>& dofs,
                                    std::vector<Problem>& problems) {
    std::size_t before = problems.size();
    Part out = part;
    auto index = index_of(out);
    std::vector<bool> chosen(out.tracks.size(), dofs.empty());
    for (const std::string& name : dofs) {
        std::size_t dot = name.rfind('.');
        auto it = index.find(dof_key(name.substr(0, dot), name.substr(dot + 1)));
        if (it == index.end()) problems.push_back({Problem::Kind::not_in_part, name});
        else chosen[it->second] = true;
    }
    for (std::size_t i = 0; i < out.tracks.size(); ++i)
        if (chosen[i])
            for (Atom& a : out.tracks[i].atoms) a.displacement *= factor;
    if (problems.size() != before) return std::nullopt;
    return out;
}

std::optional<Part> layer(const std::vector<Part>& layers, std::vector<Problem>& problems) {
    std::size_t before = problems.size();
    Part out;
    std::optional<std::size_t> timed;  // the first timed layer: the reference
    for (std::size_t i = 0; i < layers.size(); ++i) {
        if (!layers[i].frames) continue;
        if (!timed) {
            timed = i;
            out.frames = layers[i].frames;
        } else if (std::fabs(*layers[i].frames - *out.frames) > frame_tolerance) {
            Problem p{Problem::Kind::layer_duration, {}, *out.frames, *layers[i].frames};
            p.left_index = *timed;
            p.right_index = i;
            problems.push_back(p);
        }
    }
    std::map<std::string, std::size_t> owner;
    for (std::size_t i = 0; i < layers.size(); ++i)
        for (const Track& t : layers[i].tracks) {
            auto [it, fresh] = owner.emplace(dof_key(t.joint, t.channel), i);
            if (!fresh) {
                Problem p{Problem::Kind::layer_overlap, dof_name(t)};
                p.left_index = it->second;
                p.right_index = i;
                problems.push_back(p);
                continue;
            }
            out.tracks.push_back(t);
        }
    if (problems.size() != before) return std::nullopt;
    return out;
}

std::optional<EndState> end_state(const Part& part, const Track& like) {
    std::string key = dof_key(like.joint, like.channel);
    for (const Track& t : part.tracks) {
        if (dof_key(t.joint, t.channel) != key) continue;
        if (t.form != TrackForm::quantitative) return EndState{t.initial, std::nullopt, 0};
        const Atom& last = t.atoms.back();
        return EndState{end_value(t), rest_or(last.kineteme), last.displacement / last.frames};
    }
    return std::nullopt;
}

std::optional<EndState> start_state(const Part& part, const Track& like) {
    std::string key = dof_key(like.joint, like.channel);
    for (const Track& t : part.tracks) {
        if (dof_key(t.joint, t.channel) != key) continue;
        if (t.form != TrackForm::quantitative) return EndState{t.initial, std::nullopt, 0};
        const Atom& first = t.atoms.front();
        return EndState{t.initial, rest_or(first.kineteme), first.displacement / first.frames};
    }
    return std::nullopt;
}

}  // namespace hal::compose
