#include "grammar/checker.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "grammar/channel.hpp"
#include "grammar/number.hpp"
#include "grammar/parser.hpp"

namespace hal {
namespace {

using checked::ChannelKind;

constexpr double max_rate = 1e6;
constexpr double duration_tolerance = 1e-6;  // frames

std::string arrow(Kineteme a, Kineteme b) { return fmt::format("{}\u2192{}", to_char(a), to_char(b)); }

// The kineteme c with a->c and c->b both allowed, for a double flip a->b.
Kineteme bridge(Kineteme a, Kineteme b) {
    for (Kineteme c : {Kineteme::B, Kineteme::G, Kineteme::R, Kineteme::Y})
        if (classify(a, c) == Transition::allowed && classify(c, b) == Transition::allowed) return c;
    return a;  // unreachable for a double flip
}

class Checker {
public:
    Checker(const SourceFile& file, Diagnostics& diagnostics) : file_(file), diag_(diagnostics) {}

    checked::Script run(const ast::Script& script) {
        bool first_statement = true;
        for (const ast::Item& item : script.items) {
            if (auto* v = std::get_if<ast::VersionLine>(&item)) version(*v, first_statement);
            else if (auto* r = std::get_if<ast::RateLine>(&item)) rate(*r);
            else if (auto* s = std::get_if<ast::SkeletonLine>(&item)) skeleton(*s);
            else if (auto* m = std::get_if<ast::MetaLine>(&item)) meta(*m);
            else if (auto* a = std::get_if<ast::Action>(&item)) action(*a);
            if (!std::holds_alternative<ast::CommentLine>(item) && !std::holds_alternative<ast::BlankLine>(item))
                first_statement = false;
        }
        for (ast::Text keyword : script.rejected_headers) {
            version_seen_ |= keyword == "hal";
            rate_seen_ |= keyword == "rate";
        }
        if (!version_seen_)
            diag_.error("E010", {0, 0}, "missing 'hal 1' line: a script starts with its notation version");
        if (!rate_seen_)
            diag_.error("E012", {0, 0}, "missing 'rate' line: the header gives the frame rate (e.g. 'rate 120')");
        return std::move(out_);
    }

private:
    Span span(ast::Text t) const { return file_.span_of(t); }
    Span span(const ast::TrackName& n) const { return {span(n.joint).begin, span(n.channel).end}; }
    Span span(const ast::Quantity& q) const {
        Span s = span(q.number);
        if (!q.unit.empty()) s.end = span(q.unit).end;
        return s;
    }

    // Reports a bad number; returns false when it has no usable value.
    bool number_ok(const ast::Quantity& q, Number& n) {
        n = read_number(q.number);
        switch (n.status) {
            case NumberStatus::ok: return true;
            case NumberStatus::nan: diag_.error("E060", span(q.number), "not a number"); break;
            case NumberStatus::infinite: diag_.error("E061", span(q.number), "infinite value"); break;
            case NumberStatus::underflow:
                diag_.error("E062", span(q.number), "number out of range: too close to zero to represent");
                break;
            case NumberStatus::out_of_range:
                diag_.error("E062", span(q.number),
                            "number out of range: magnitudes go up to 1e9");
                break;
        }
        return false;
    }

    void unknown_unit(ast::Text unit) {
        diag_.error("E050", span(unit), fmt::format("unknown unit '{}'", unit))
            .notes.push_back({"durations take f, s or ms; rotation values take deg or no unit; "
                              "translation values take no unit (skeleton length units)",
                              std::nullopt});
    }

    // A header or value number that takes no unit at all.
    bool no_unit(const ast::Quantity& q, std::string_view what) {
        if (q.unit.empty()) return true;
        if (q.unit == "f" || q.unit == "s" || q.unit == "ms" || q.unit == "deg")
            diag_.error("E051", span(q.unit), fmt::format("{} takes no unit", what));
        else
            unknown_unit(q.unit);
        return false;
    }

    template <class Line>
    bool first_of_kind(const Line& line, std::optional<Span>& first, std::string_view keyword) {
        if (!first) {
            first = span(line.keyword);
            return true;
        }
        diag_.error("E013", span(line.keyword), fmt::format("duplicate '{}' line", keyword))
            .notes.push_back({"first given here", *first});
        return false;
    }

    void version(const ast::VersionLine& v, bool first_statement) {
        version_seen_ = true;
        if (!first_of_kind(v, first_version_, "hal")) return;
        if (!first_statement)
            diag_.error("E010", span(v.keyword), "the 'hal' line must come first (comments aside)");
        Number n;
        if (!number_ok(v.version, n) || !no_unit(v.version, "the notation version")) return;
        if (n.value != 1 || n.has_sign)
            diag_.error("E011", span(v.version), fmt::format("unsupported notation version {}", v.version.number))
                .notes.push_back({"this hal reads version 1", std::nullopt});
    }

    void rate(const ast::RateLine& r) {
        rate_seen_ = true;
        if (!first_of_kind(r, first_rate_, "rate")) return;
        Number n;
        if (!number_ok(r.rate, n) || !no_unit(r.rate, "the frame rate")) return;
        if (n.value <= 0 || n.value > max_rate) {
            diag_.error("E062", span(r.rate), fmt::format("frame rate must be above 0 and at most {:g}", max_rate));
            return;
        }
        out_.rate = n.value;
    }

    void skeleton(const ast::SkeletonLine& s) {
        if (first_of_kind(s, first_skeleton_, "skeleton")) out_.skeleton = ast::unquote(s.path);
    }

    void meta(const ast::MetaLine& m) {
        auto [it, fresh] = meta_keys_.emplace(m.key, span(m.key));
        if (!fresh) {
            diag_.error("E013", span(m.key), fmt::format("duplicate metadata key '{}'", m.key))
                .notes.push_back({"first given here", it->second});
            return;
        }
        out_.meta.emplace_back(std::string(m.key), ast::unquote(m.value));
    }

    void action(const ast::Action& a) {
        if (!a.open.name.empty()) {  // empty: the action line did not parse
            auto [it, fresh] = action_names_.emplace(a.open.name, span(a.open.name));
            if (!fresh)
                diag_.error("E018", span(a.open.name), fmt::format("duplicate action '{}'", a.open.name))
                    .notes.push_back({"first defined here", it->second});
        }
        checked::Action result{std::string(a.open.name), {}};
        std::unordered_map<std::string, Span> names;
        std::vector<std::pair<const ast::Track*, double>> timed;  // valid quantitative tracks
        bool any_track = false;
        for (const ast::ActionItem& item : a.items) {
            auto* t = std::get_if<ast::Track>(&item);
            if (!t) continue;
            any_track = true;
            checked::Track track;
            bool ok = this->track(*t, track);
            std::string key = fmt::format("{}.{}", track.joint, track.channel);
            auto [seen, unique] = names.emplace(key, span(t->head.name));
            if (!unique)
                diag_.error("E030", span(t->head.name), fmt::format("duplicate track '{}'", key))
                    .notes.push_back({"first defined here", seen->second});
            if (ok && track.form == checked::TrackForm::quantitative && out_.rate > 0)
                timed.emplace_back(t, track.total_frames());
            if (ok) result.tracks.push_back(std::move(track));
        }
        durations_agree(timed);
        if (!any_track && a.unparsed_lines == 0)
            diag_.error("E019", span(a.open.name), fmt::format("action '{}' has no tracks", a.open.name));
        out_.actions.push_back(std::move(result));
    }

    // The tracks of an action last alike. The reference is the total most of
    // them share (the earliest on a tie), so one wrong track is the one blamed.
    void durations_agree(const std::vector<std::pair<const ast::Track*, double>>& timed) {
        auto same = [](double a, double b) { return std::fabs(a - b) <= duration_tolerance; };
        std::size_t reference = 0, best = 0;
        for (std::size_t i = 0; i < timed.size(); ++i) {
            std::size_t n = 0;
            for (const auto& other : timed) n += same(timed[i].second, other.second);
            if (n > best) best = n, reference = i;
        }
        for (const auto& [track, frames] : timed) {
            if (same(frames, timed[reference].second)) continue;
            const ast::TrackName& other = timed[reference].first->head.name;
            diag_.error("E031", span(track->head.name),
                        fmt::format("track lasts {:g} frames, but {}.{} lasts {:g}", frames, other.joint,
                                    other.channel, timed[reference].second))
                .notes.push_back({"all tracks of an action last alike", span(other)});
        }
    }

    // Checks one track and fills `out`; returns false when it has an error.
    bool track(const ast::Track& t, checked::Track& out) {
        std::size_t errors_before = diag_.size();
        const ast::TrackName& name = t.head.name;
        out.joint = name.joint.front() == '"' ? ast::unquote(name.joint) : std::string(name.joint);
        out.channel = std::string(name.channel);
        std::optional<ChannelKind> kind = channel_kind(name.channel);
        if (!kind)
            diag_.error("E032", span(name.channel), fmt::format("unknown channel '{}'", name.channel))
                .notes.push_back({"rotation channels: Xrotation Yrotation Zrotation rx ry rz; "
                                  "translation channels: Xposition Yposition Zposition tx ty tz l",
                                  std::nullopt});
        out.kind = kind.value_or(ChannelKind::rotation);
        const auto& body = t.head.body.get();
        if (auto* c = boost::get<ast::ConstantBody>(&body)) {
            out.form = checked::TrackForm::constant;
            value(c->value, kind, out.initial);
        } else if (auto* w = boost::get<ast::WordBody>(&body)) {
            out.form = checked::TrackForm::qualitative;
            word(w->word, out.word);
        } else {
            auto* q = boost::get<ast::AtomsBody>(&body);
            out.form = checked::TrackForm::quantitative;
            value(q->initial, kind, out.initial);
            std::vector<const ast::Atom*> atoms = ast::atoms_of(t);
            if (atoms.empty())
                diag_.error("E033", span(name), "track has no atoms")
                    .notes.push_back({"a DOF held still is written 'joint.channel = value'", std::nullopt});
            const ast::Atom* previous = nullptr;
            std::optional<Kineteme> previous_kineteme;
            for (const ast::Atom* atom : atoms) {
                std::optional<Kineteme> k = kineteme(atom->kineteme);
                if (k && previous_kineteme) transition(*previous_kineteme, *k, previous->kineteme, atom->kineteme, false);
                checked::Atom result{k.value_or(Kineteme::B), 0, 0};
                duration(atom->duration, result.frames);
                displacement(atom->displacement, k, kind, result.displacement);
                out.atoms.push_back(result);
                out.word.push_back(result.kineteme);
                previous = atom;
                previous_kineteme = k;
            }
        }
        return diag_.size() == errors_before;
    }

    std::optional<Kineteme> kineteme(ast::Text text) {
        if (text.size() == 1)
            if (auto k = kineteme_from_char(text[0])) return k;
        diag_.error("E040", span(text), fmt::format("unknown kineteme '{}'", text))
            .notes.push_back({"kinetemes are B (velocity +, acceleration +), G (+, -), R (-, -) and Y (-, +)",
                              std::nullopt});
        return std::nullopt;
    }

    void word(ast::Text text, std::vector<Kineteme>& out) {
        std::optional<Kineteme> previous;
        for (std::size_t i = 0; i < text.size(); ++i) {
            ast::Text letter = text.substr(i, 1);
            std::optional<Kineteme> k = kineteme(letter);
            if (k && previous) transition(*previous, *k, text.substr(i - 1, 1), letter, true);
            if (k) out.push_back(*k);
            previous = k;
        }
    }

    void transition(Kineteme a, Kineteme b, ast::Text at_a, ast::Text at_b, bool in_word) {
        Span where = span(at_b);
        switch (classify(a, b)) {
            case Transition::allowed: return;
            case Transition::repeated:
                if (in_word)
                    diag_.error("E043", where,
                                fmt::format("repeated kineteme {}: adjacent letters must differ", to_char(b)))
                        .notes.push_back({fmt::format("write {} once: one state is one atom", to_char(b)),
                                          std::nullopt});
                else
                    diag_.error("E043", where,
                                fmt::format("repeated kineteme {}: adjacent atoms must differ", to_char(b)))
                        .notes.push_back({fmt::format("merge the two into one {} atom, adding their durations "
                                                      "and displacements", to_char(b)), std::nullopt});
                return;
            case Transition::against_acceleration: {
                bool rising = velocity_sign(a) > 0;
                diag_.error("E041", where,
                            fmt::format("forbidden transition {}: velocity cannot turn {} while acceleration is {}",
                                        arrow(a, b), rising ? "negative" : "positive",
                                        rising ? "positive" : "negative"))
                    .notes.push_back({fmt::format("the curve must first {} and pass its {}: {}",
                                                  rising ? "decelerate" : "decelerate its fall",
                                                  rising ? "maximum" : "minimum",
                                                  rising ? "B\u2192G\u2192R\u2192Y" : "R\u2192Y\u2192B\u2192G"),
                                      span(at_a)});
                return;
            }
            case Transition::double_flip:
                diag_.error("E042", where,
                            fmt::format("forbidden transition {}: velocity and acceleration cannot change "
                                        "sign at the same instant", arrow(a, b)))
                    .notes.push_back({fmt::format("put {} {} between them: {}\u2192{}\u2192{}",
                                                  bridge(a, b) == Kineteme::R ? "an" : "a",
                                                  to_char(bridge(a, b)), to_char(a), to_char(bridge(a, b)),
                                                  to_char(b)),
                                      span(at_a)});
                return;
        }
    }

    void value(const ast::Quantity& q, std::optional<ChannelKind> kind, double& out) {
        Number n;
        if (!number_ok(q, n)) return;
        if (!value_unit(q, kind)) return;
        out = n.value;
    }

    // Units of a value or displacement: none, or 'deg' on a rotation channel.
    bool value_unit(const ast::Quantity& q, std::optional<ChannelKind> kind) {
        if (q.unit.empty() || (q.unit == "deg" && kind != ChannelKind::translation)) return true;
        if (q.unit == "deg")
            diag_.error("E051", span(q.unit), "unit 'deg' does not fit a translation channel")
                .notes.push_back({"translation values are in the skeleton's length units, written "
                                  "without a unit", std::nullopt});
        else if (q.unit == "f" || q.unit == "s" || q.unit == "ms")
            diag_.error("E051", span(q.unit), fmt::format("duration unit '{}' on a value", q.unit));
        else
            unknown_unit(q.unit);
        return false;
    }

    void duration(const ast::Quantity& q, double& frames) {
        Number n;
        if (!number_ok(q, n)) return;
        if (q.unit.empty()) {
            diag_.error("E049", span(q), "duration needs a unit: f (frames), s or ms");
            return;
        }
        double per_unit;
        if (q.unit == "f") per_unit = 1;
        else if (q.unit == "s") per_unit = out_.rate;
        else if (q.unit == "ms") per_unit = out_.rate / 1000;
        else {
            if (q.unit == "deg")
                diag_.error("E051", span(q.unit), "unit 'deg' does not fit a duration");
            else
                unknown_unit(q.unit);
            return;
        }
        if (n.value <= 0) {
            diag_.error("E047", span(q), "duration must be positive");
            return;
        }
        if (q.unit == "f" && n.value != std::floor(n.value)) {
            diag_.error("E048", span(q), fmt::format("frame count {} is not a whole number", q.number))
                .notes.push_back({"durations between frames are written in seconds (e.g. 0.1s)", std::nullopt});
            return;
        }
        frames = n.value * per_unit;
    }

    void displacement(const ast::Quantity& q, std::optional<Kineteme> k, std::optional<ChannelKind> kind,
                      double& out) {
        Number n;
        if (!number_ok(q, n)) return;
        if (!n.has_sign) {
            diag_.error("E046", span(q), fmt::format("displacement needs an explicit sign: +{0} or -{0}", q.number));
            return;
        }
        if (!value_unit(q, kind)) return;
        if (n.value == 0) {
            diag_.error("E045", span(q), "zero displacement: every atom moves")
                .notes.push_back({"a DOF held still is a constant track: 'joint.channel = value'", std::nullopt});
            return;
        }
        if (k && (n.value > 0) != (velocity_sign(*k) > 0)) {
            bool rises = velocity_sign(*k) > 0;
            diag_.error("E044", span(q),
                        fmt::format("{} atom with a {} displacement: {}", to_char(*k),
                                    rises ? "negative" : "positive",
                                    rises ? "B and G rise (velocity +)" : "R and Y fall (velocity -)"));
            return;
        }
        out = n.value;
    }

    const SourceFile& file_;
    Diagnostics& diag_;
    checked::Script out_;
    bool version_seen_ = false;
    bool rate_seen_ = false;
    std::optional<Span> first_version_, first_rate_, first_skeleton_;
    std::map<ast::Text, Span> meta_keys_;
    std::map<ast::Text, Span> action_names_;
};

}  // namespace

double checked::Track::total_frames() const {
    double sum = 0;
    for (const Atom& a : atoms) sum += a.frames;
    return sum;
}

std::optional<checked::Script> check(const ast::Script& script, const SourceFile& file, Diagnostics& diagnostics) {
    checked::Script result = Checker(file, diagnostics).run(script);
    if (diagnostics.has_errors()) return std::nullopt;
    return result;
}

std::optional<checked::Script> parse_and_check(const SourceFile& file, Diagnostics& diagnostics) {
    ast::Script script = parse(file, diagnostics);
    return check(script, file, diagnostics);
}

}  // namespace hal
