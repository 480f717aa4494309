#include "grammar/checker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "diagnostics/closest_name.hpp"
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
            else if (auto* i = std::get_if<ast::ImportLine>(&item)) import(*i);
            else if (auto* p = std::get_if<ast::PairLine>(&item)) pair(*p);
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
        if ((n.value != 1 && n.value != 2) || n.has_sign) {
            diag_.error("E011", span(v.version), fmt::format("unsupported notation version {}", v.version.number))
                .notes.push_back({"this hal reads versions 1 and 2", std::nullopt});
            return;
        }
        out_.version = version_ = static_cast<int>(n.value);
    }

    // E021 for a construct of notation 2 in a 'hal 1' file. Returns false
    // when it was reported. With no valid version line (E010, E011 said so)
    // nothing is reported.
    bool version_2(Span where, std::string_view what) {
        if (version_ != 1) return true;
        diag_.error("E021", where, fmt::format("{} needs notation version 2", what))
            .notes.push_back({"change the 'hal 1' line to 'hal 2': version 2 reads every version 1 script alike",
                              std::nullopt});
        return false;
    }

    void import(const ast::ImportLine& i) {
        if (!version_2(span(i.keyword), "'import'")) return;
        out_.imports.push_back({ast::unquote(i.path), span(i.path)});
    }

    void pair(const ast::PairLine& p) {
        if (!version_2(span(p.keyword), "'pair'")) return;
        auto name = [](ast::Text t) { return t.front() == '"' ? ast::unquote(t) : std::string(t); };
        out_.pairs.push_back({name(p.left), name(p.right), span(p.left), span(p.right)});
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
        result.span = span(a.open.name.empty() ? a.open.keyword : a.open.name);
        std::unordered_map<std::string, Span> names;
        std::vector<std::pair<const ast::Track*, double>> timed;  // valid quantitative tracks
        bool any_track = false, any_play = false;
        const ast::DurationLine* stated = nullptr;
        for (const ast::ActionItem& item : a.items) {
            if (auto* d = std::get_if<ast::DurationLine>(&item)) {
                if (!version_2(span(d->keyword), "'duration'")) continue;
                if (stated) {
                    diag_.error("E081", span(d->keyword), "duplicate 'duration' line")
                        .notes.push_back({"first given here", span(stated->keyword)});
                    continue;
                }
                stated = d;
                double frames = 0;
                if (duration(d->duration, frames)) {
                    result.frames = frames;
                    result.duration_span = span(d->duration);
                }
                continue;
            }
            if (auto* p = std::get_if<ast::PlayLine>(&item)) {
                any_play = true;
                if (version_2(span(p->keyword), fmt::format("'{}'", p->keyword)))
                    play(*p, result, a.unparsed_lines > 0);
                continue;
            }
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
        if (result.frames && !timed.empty()) stated_duration_agrees(*result.frames, result.duration_span, timed);
        if (!any_track && !any_play && !stated && a.unparsed_lines == 0)  // a duration alone is a rest
            diag_.error("E019", span(a.open.name), fmt::format("action '{}' has no tracks", a.open.name));
        out_.actions.push_back(std::move(result));
    }

    // E080: a stated duration against the tracks' (when they agree among
    // themselves; E031 reports them otherwise).
    void stated_duration_agrees(double frames, Span where, const std::vector<std::pair<const ast::Track*, double>>& timed) {
        double tracks = timed.front().second;
        for (const auto& t : timed)
            if (std::fabs(t.second - tracks) > duration_tolerance) return;
        if (std::fabs(frames - tracks) <= duration_tolerance) return;
        const ast::TrackName& name = timed.front().first->head.name;
        diag_.error("E080", where, fmt::format("the action's duration is {:g} frames, but its tracks last {:g}", frames, tracks))
            .notes.push_back({fmt::format("{}.{} lasts {:g} frames", name.joint, name.channel, tracks), span(name)});
    }

    // ---- played parts -----------------------------------------------------

    // `unparsed`: a line of the action did not parse (it may have been the
    // 'play' line a 'then' continues: no E082 then).
    void play(const ast::PlayLine& line, checked::Action& action, bool unparsed) {
        if (line.keyword == "then" && action.layers.empty()) {
            if (unparsed) return;
            diag_.error("E082", span(line.keyword), "'then' without a 'play' line above it")
                .notes.push_back({"a layer starts with 'play PART'; 'then PART' plays the next part after it",
                                  std::nullopt});
            return;
        }
        // A 'play' line opens its layer even when it has errors, so its
        // 'then' lines cause no second error.
        if (line.keyword == "play") action.layers.emplace_back();
        checked::Played part;
        part.span = span(line.name);
        if (!line.duration.number.empty()) {
            part.kind = line.name == "hold" ? checked::Played::Kind::hold : checked::Played::Kind::transition;
            if (!duration(line.duration, part.frames)) return;
        } else {
            part.name = std::string(line.name);
        }
        bool ok = true;
        for (const ast::Modifier& m : line.modifiers) {
            checked::Modifier modifier;
            if (this->modifier(m, modifier)) part.modifiers.push_back(std::move(modifier));
            else ok = false;
        }
        if (ok && part.kind == checked::Played::Kind::transition && !line.modifiers.empty()) {
            diag_.error("E084", span(line.modifiers.front().keyword), "a transition takes no modifiers")
                .notes.push_back({"its duration is all it takes: 'then transition 0.4s'", std::nullopt});
            ok = false;
        }
        if (!ok) return;
        action.layers.back().parts.push_back(std::move(part));
    }

    // Checks one modifier and fills `out`; false when it has an error.
    bool modifier(const ast::Modifier& m, checked::Modifier& out) {
        using Kind = checked::Modifier::Kind;
        static const std::pair<std::string_view, Kind> known[] = {
            {"repeat", Kind::repeat}, {"mirror", Kind::mirror}, {"phase", Kind::phase},
            {"speed", Kind::speed},   {"duration", Kind::duration}, {"amplitude", Kind::amplitude}};
        out.span = span(m.keyword);
        const auto* entry = std::find_if(std::begin(known), std::end(known), [&](const auto& k) { return k.first == m.keyword; });
        if (entry == std::end(known)) {
            Diagnostic& d = diag_.error("E083", span(m.keyword), fmt::format("unknown modifier '{}'", m.keyword));
            std::vector<std::string> names;
            for (const auto& k : known) names.emplace_back(k.first);
            if (auto guess = closest_name(m.keyword, names))
                d.notes.push_back({fmt::format("did you mean '{}'?", *guess), std::nullopt});
            else
                d.notes.push_back({"modifiers are repeat N, mirror, phase F, speed F, duration TIME and amplitude F",
                                   std::nullopt});
            return false;
        }
        out.kind = entry->second;
        bool has_value = !m.value.number.empty();
        if (out.kind != Kind::amplitude && (!m.on.empty() || !m.tracks.empty())) {
            Span where = !m.on.empty() ? span(m.on) : span(m.tracks.front());
            diag_.error("E084", where, fmt::format("'{}' takes no tracks", m.keyword))
                .notes.push_back({"only amplitude is given tracks: 'amplitude 1.2 on LeftKnee.Xrotation'", std::nullopt});
            return false;
        }
        if (out.kind == Kind::mirror) {
            if (!has_value) return true;
            diag_.error("E084", span(m.value), "'mirror' takes no value");
            return false;
        }
        static const std::pair<Kind, std::string_view> examples[] = {
            {Kind::repeat, "a count (e.g. repeat 3)"},      {Kind::phase, "a fraction or a time (e.g. phase 0.5 or phase 66f)"},
            {Kind::speed, "a factor (e.g. speed 0.75)"},    {Kind::duration, "a time (e.g. duration 2s)"},
            {Kind::amplitude, "a factor (e.g. amplitude 1.2)"}};
        std::string_view example;
        for (const auto& e : examples)
            if (e.first == out.kind) example = e.second;
        if (!has_value) {
            diag_.error("E084", span(m.keyword), fmt::format("'{}' needs {}", m.keyword, example));
            return false;
        }
        if (out.kind == Kind::duration) return duration(m.value, out.value);
        if (out.kind == Kind::phase && !m.value.unit.empty()) {
            out.in_frames = true;
            if (m.value.unit == "deg") {
                diag_.error("E051", span(m.value.unit), "unit 'deg' does not fit a phase")
                    .notes.push_back({"a phase is a fraction of the cycle (phase 0.5) or a time (phase 66f)", std::nullopt});
                return false;
            }
            if (m.value.unit != "f" && m.value.unit != "s" && m.value.unit != "ms") {
                unknown_unit(m.value.unit);
                return false;
            }
            Number n;
            if (!number_ok(m.value, n)) return false;
            if (n.value == 0) return true;  // duration() wants a positive time
            return duration(m.value, out.value);
        }
        Number n;
        if (!number_ok(m.value, n)) return false;
        if (!no_unit(m.value, fmt::format("'{}'", m.keyword))) return false;
        out.value = n.value;
        switch (out.kind) {
            case Kind::repeat:
                if (n.value >= 1 && n.value == std::floor(n.value)) break;
                diag_.error("E084", span(m.value), fmt::format("repeat count {} is not a whole number of at least 1", m.value.number));
                return false;
            case Kind::phase:
                if (n.value >= 0 && n.value < 1) break;
                diag_.error("E084", span(m.value), fmt::format("phase {} is not a fraction in [0, 1)", m.value.number))
                    .notes.push_back({"a fraction of the part's cycle (phase 0.5), or a time into it (phase 66f, phase 0.55s)",
                                      std::nullopt});
                return false;
            case Kind::speed:
            case Kind::amplitude:
                if (n.value > 0) break;
                diag_.error("E084", span(m.value), fmt::format("{} factor {} is not positive", m.keyword, m.value.number))
                    .notes.push_back({out.kind == Kind::speed
                                          ? "speed 2 plays twice as fast, speed 0.5 half as fast"
                                          : "amplitude 1.5 makes every displacement half as large again; mirror flips sides",
                                      std::nullopt});
                return false;
            default: break;
        }
        if (out.kind == Kind::amplitude) {
            if (!m.on.empty() && m.tracks.empty()) {
                diag_.error("E084", span(m.on), "'on' needs at least one track (joint.channel)");
                return false;
            }
            if (m.on.empty() && !m.tracks.empty()) {
                diag_.error("E084", span(m.tracks.front()), "write 'on' before the tracks: 'amplitude 1.2 on LeftKnee.Xrotation'");
                return false;
            }
            for (const ast::TrackName& t : m.tracks) {
                std::string joint = t.joint.front() == '"' ? ast::unquote(t.joint) : std::string(t.joint);
                out.tracks.push_back(joint + "." + std::string(t.channel));
                out.track_spans.push_back(span(t));
            }
        }
        return true;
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
        out.span = span(name);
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
                if (atom->kineteme == "H") {
                    if (!atom->displacement.number.empty())
                        diag_.error("E055", span(atom->displacement), "a hold has no displacement")
                            .notes.push_back({"write 'H DURATION': the DOF keeps its value", std::nullopt});
                } else {
                    displacement(atom->displacement, k, kind, result.displacement);
                }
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
            if (auto k = kineteme_from_char(text[0])) {
                if (*k == Kineteme::H && !version_2(span(text), "a hold (H)")) return std::nullopt;
                return k;
            }
        diag_.error("E040", span(text), fmt::format("unknown kineteme '{}'", text))
            .notes.push_back({"kinetemes are B (velocity +, acceleration +), G (+, -), R (-, -), Y (-, +) "
                              "and H (at rest)",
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
                        .notes.push_back({fmt::format("merge the two into one {} atom, adding their durations{}",
                                                      to_char(b), is_hold(b) ? "" : " and displacements"),
                                          std::nullopt});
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
            case Transition::cannot_stop:
                diag_.error("E053", where,
                            fmt::format("forbidden transition {}: a curve that is speeding up cannot come to rest",
                                        arrow(a, b)))
                    .notes.push_back({fmt::format("decelerate first: {}\u2192{}\u2192H", to_char(a),
                                                  a == Kineteme::B ? 'G' : 'Y'),
                                      span(at_a)});
                return;
            case Transition::cannot_start:
                diag_.error("E054", where,
                            fmt::format("forbidden transition {}: motion from rest speeds up, it cannot start "
                                        "decelerating", arrow(a, b)))
                    .notes.push_back({fmt::format("start with {0}: H\u2192{0}\u2192{1}",
                                                  b == Kineteme::G ? 'B' : 'R', to_char(b)),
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

    // Reads a duration into frames; false (reported) when it has a problem.
    bool duration(const ast::Quantity& q, double& frames) {
        Number n;
        if (!number_ok(q, n)) return false;
        if (q.unit.empty()) {
            diag_.error("E049", span(q), "duration needs a unit: f (frames), s or ms");
            return false;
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
            return false;
        }
        if (n.value <= 0) {
            diag_.error("E047", span(q), "duration must be positive");
            return false;
        }
        if (q.unit == "f" && n.value != std::floor(n.value)) {
            diag_.error("E048", span(q), fmt::format("frame count {} is not a whole number", q.number))
                .notes.push_back({"durations between frames are written in seconds (e.g. 0.1s)", std::nullopt});
            return false;
        }
        frames = n.value * per_unit;
        return true;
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
    int version_ = 0;  // 0 until a valid version line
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
