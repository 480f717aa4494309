#include "lsp/hover.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "grammar/channel.hpp"
#include "grammar/kineteme.hpp"
#include "grammar/number.hpp"
#include "runtime/body_axes.hpp"
#include "runtime/forward_kinematics.hpp"
#include "runtime/mirror.hpp"

namespace hal::lsp {
namespace {

std::string meaning(Kineteme k) {
    switch (k) {
        case Kineteme::B: return "velocity +, acceleration +: the angle rises, faster and faster";
        case Kineteme::G: return "velocity +, acceleration −: the angle rises, slower and slower";
        case Kineteme::R: return "velocity −, acceleration −: the angle falls, faster and faster";
        case Kineteme::Y: return "velocity −, acceleration +: the angle falls, slower and slower";
        case Kineteme::H: return "velocity 0, acceleration 0: a hold";
    }
    return "";
}

std::optional<double> number_of(ast::Text text) {
    if (text.empty()) return std::nullopt;
    Number n = read_number(text);
    if (n.status != NumberStatus::ok) return std::nullopt;
    return n.value;
}

// An atom's duration in frames, when it reads.
std::optional<double> frames_of(const ast::Quantity& q, std::optional<double> rate) {
    std::optional<double> d = number_of(q.number);
    if (!d) return std::nullopt;
    if (q.unit == "f") return d;
    if (!rate) return std::nullopt;
    if (q.unit == "s") return *d * *rate;
    if (q.unit == "ms") return *d * *rate / 1000;
    return std::nullopt;
}

bool contains(const SourceFile& file, ast::Text text, std::uint32_t offset) {
    if (text.empty()) return false;
    Span s = file.span_of(text);
    return offset >= s.begin && offset <= s.end;
}

std::string time_text(double frames, std::optional<double> rate) {
    if (!rate) return fmt::format("frame {:g}", frames);
    return fmt::format("frame {:g} ({:g} s)", frames, frames / *rate);
}

// The span of a quantity as written: number and unit.
Span quantity_span(const SourceFile& file, const ast::Quantity& q) {
    Span s = file.span_of(q.number);
    if (!q.unit.empty()) s.end = file.span_of(q.unit).end;
    return s;
}

std::string track_text(const ast::TrackName& name) {
    std::optional<checked::ChannelKind> kind = channel_kind(name.channel);
    std::string what = !kind ? "not a channel name (E032)"
                       : *kind == checked::ChannelKind::rotation ? "a rotation, in degrees"
                                                                 : "a translation, in the skeleton's length unit";
    return fmt::format("**{}.{}** — joint `{}`, channel `{}`: {}", name.joint, name.channel, name.joint, name.channel,
                       what);
}

std::string toward(const Eigen::Vector3d& u) {
    std::vector<int> axes;
    for (int i = 0; i < 3; ++i)
        if (std::abs(u[i]) >= 0.3 * u.norm()) axes.push_back(i);
    std::sort(axes.begin(), axes.end(), [&](int a, int b) { return std::abs(u[a]) > std::abs(u[b]); });
    std::string out;
    for (int i : axes) out += fmt::format("{}{}{}", out.empty() ? "" : " ", u[i] > 0 ? "+" : "−", "XYZ"[i]);
    return out;
}

// The anatomical words of the axes toward() names, in its order: up / down,
// forwards / backwards, to the left / to the right — the latter with
// "outwards" or "inwards" when the moving point is off the midline (`side`:
// its distance from the sagittal plane, + on the left) by more than 1e-6 of
// the skeleton's size.
std::string anatomical(const Eigen::Vector3d& u, const runtime::BodyAxes& body, double side, double size) {
    std::vector<int> axes;
    for (int i = 0; i < 3; ++i)
        if (std::abs(u[i]) >= 0.3 * u.norm()) axes.push_back(i);
    std::sort(axes.begin(), axes.end(), [&](int a, int b) { return std::abs(u[a]) > std::abs(u[b]); });
    std::vector<std::string> words;
    for (int i : axes) {
        Eigen::Vector3d e = (u[i] > 0 ? 1.0 : -1.0) * Eigen::Vector3d::Unit(i);
        if (e == body.up) words.emplace_back("up");
        else if (e == -body.up) words.emplace_back("down");
        else if (e == body.forward) words.emplace_back("forwards");
        else if (e == -body.forward) words.emplace_back("backwards");
        else {
            bool to_left = e == body.left;
            if (std::abs(side) > 1e-6 * size) words.emplace_back((side > 0) == to_left ? "outwards" : "inwards");
            words.emplace_back(to_left ? "to the left" : "to the right");
        }
    }
    return fmt::format("{}", fmt::join(words, ", "));
}

std::string duration_text(const ast::Quantity& q, std::optional<double> frames, std::optional<double> rate) {
    std::string written = fmt::format("{}{}", q.number, q.unit);
    if (!frames) return fmt::format("**{}** — a duration: `f` frames, `s` seconds, `ms` milliseconds", written);
    if (!rate) return fmt::format("**{}** — {:g} frames", written, *frames);
    return fmt::format("**{}** — {:g} frames, {:g} s at rate {:g}", written, *frames, *frames / *rate, *rate);
}

// A modifier's value written without a unit, as the modifier reads it
// (nullopt when the number does not read or the modifier is unknown).
std::optional<std::string> modifier_text(const ast::Modifier& m) {
    std::optional<double> v = number_of(m.value.number);
    if (!v) return std::nullopt;
    std::string written = fmt::format("**{} {}**", m.keyword, m.value.number);
    if (m.keyword == "speed")
        return *v > 0 ? fmt::format("{} — every duration of the part divided by {:g}: it lasts {:g} times as long",
                                    written, *v, 1 / *v)
                      : fmt::format("{} — a speed factor must be positive", written);
    if (m.keyword == "phase")
        return fmt::format("{} — start {:g} of the way into the part's cycle (a time takes a unit: `phase 66f`)",
                           written, *v);
    if (m.keyword == "repeat") return fmt::format("{} — the part {:g} times", written, *v);
    if (m.keyword == "amplitude") return fmt::format("{} — every displacement of the part × {:g}", written, *v);
    if (m.keyword == "duration")
        return fmt::format("{} — a duration: `f` frames, `s` seconds, `ms` milliseconds", written);
    return std::nullopt;
}

}  // namespace

std::string limb_motion(const runtime::Skeleton& skeleton, std::string_view joint_name, std::string_view channel) {
    int j = skeleton.find(joint_name);
    if (j < 0) return "";
    std::optional<runtime::ChannelType> type = skeleton.source == runtime::Skeleton::Source::asf
                                                   ? runtime::channel_from_asf_name(channel)
                                                   : runtime::channel_from_bvh_name(channel);
    const runtime::Joint& joint = skeleton.joints[static_cast<std::size_t>(j)];
    if (!type || std::find(joint.channels.begin(), joint.channels.end(), *type) == joint.channels.end()) return "";
    Eigen::Vector3d axis = Eigen::Vector3d::Unit(static_cast<int>(runtime::axis_of(*type)));
    if (!runtime::is_rotation(*type))
        return fmt::format("a positive value moves {} toward {}", joint.name, toward(axis));
    axis = joint.pre * axis;  // at the rest pose every joint's frame is the skeleton's
    std::optional<Eigen::Vector3d> bone;
    std::string tip;
    for (const runtime::Joint& child : skeleton.joints)
        if (child.parent == j) {
            bone = child.offset;
            tip = child.name;
            break;
        }
    if (!bone && joint.end_site) {
        bone = *joint.end_site;
        tip = fmt::format("the end of {}", joint.name);
    }
    if (!bone || bone->norm() == 0) return "";
    Eigen::Vector3d u = axis.cross(*bone);
    if (u.norm() < 1e-9 * bone->norm()) return fmt::format("a positive value turns {}'s bone about itself", joint.name);
    std::optional<runtime::BodyAxes> body = runtime::body_axes(skeleton);
    if (!body)
        return fmt::format("a positive value moves {} toward {} (at the rest pose, in the skeleton's axes)", tip,
                           toward(u));
    // the tip's side of the body, for outwards / inwards
    const runtime::Pose rest = runtime::rest_pose(skeleton);
    Eigen::Vector3d at = rest.joints[static_cast<std::size_t>(j)] + *bone;
    double side = body->left.dot(at) - body->midline;
    return fmt::format("a positive value moves {} toward {} ({}) at the rest pose", tip, toward(u),
                       anatomical(u, *body, side, runtime::skeleton_height(skeleton)));
}

std::optional<HoverText> hover_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset,
                                  const runtime::Skeleton* skeleton) {
    std::optional<double> rate;
    for (const ast::Item& item : script.items)
        if (const auto* r = std::get_if<ast::RateLine>(&item)) {
            rate = number_of(r->rate.number);
            if (rate && *rate <= 0) rate.reset();
        }
    // A time outside atoms: "duration 2s", "then transition 0.4s", "then hold 30f",
    // a modifier's "phase 66f" or "duration 3s"; a modifier's number without a
    // unit ("speed 0.75", "phase 0.5", "repeat 3", "amplitude 1.2"): what it does.
    auto on_quantity = [&](const ast::Quantity& q) {
        if (q.number.empty()) return false;
        Span span = quantity_span(file, q);
        return offset >= span.begin && offset < span.end;
    };
    auto time_hover = [&](const ast::Quantity& q) {
        return HoverText{duration_text(q, frames_of(q, rate), rate), quantity_span(file, q)};
    };
    for (const ast::Item& item : script.items) {
        const auto* action = std::get_if<ast::Action>(&item);
        if (!action) continue;
        for (const ast::ActionItem& entry : action->items) {
            if (const auto* line = std::get_if<ast::DurationLine>(&entry)) {
                if (on_quantity(line->duration)) return time_hover(line->duration);
                continue;
            }
            if (const auto* play = std::get_if<ast::PlayLine>(&entry)) {
                if (on_quantity(play->duration)) return time_hover(play->duration);
                for (const ast::Modifier& m : play->modifiers) {
                    if (!on_quantity(m.value)) continue;
                    if (!m.value.unit.empty()) return time_hover(m.value);
                    std::optional<std::string> text = modifier_text(m);
                    if (!text) return std::nullopt;
                    return HoverText{std::move(*text), quantity_span(file, m.value)};
                }
                continue;
            }
            const auto* track = std::get_if<ast::Track>(&entry);
            if (!track) continue;
            std::string name = fmt::format("{}.{}", track->head.name.joint, track->head.name.channel);
            const ast::TrackName& head = track->head.name;
            if (!head.joint.empty() && !head.channel.empty()) {
                Span span{file.span_of(head.joint).begin, file.span_of(head.channel).end};
                if (offset >= span.begin && offset < span.end) {
                    std::string text = track_text(head);
                    std::string joint = head.joint.starts_with("\"") ? ast::unquote(head.joint) : std::string(head.joint);
                    if (std::string motion = skeleton ? limb_motion(*skeleton, joint, head.channel) : ""; !motion.empty())
                        text += "\n\n" + motion;
                    return HoverText{std::move(text), span};
                }
            }
            if (const auto* word = boost::get<ast::WordBody>(&track->head.body)) {
                if (!contains(file, word->word, offset)) continue;
                Span s = file.span_of(word->word);
                std::uint32_t at = std::min(offset, s.end - 1) - s.begin;
                std::optional<Kineteme> k = kineteme_from_char(word->word[at]);
                if (!k) return std::nullopt;
                return HoverText{fmt::format("**{}** — {}\n\nletter {} of the word of {}", to_char(*k), meaning(*k),
                                             at + 1, name),
                                 {s.begin + at, s.begin + at + 1}};
            }
            const auto* atoms = boost::get<ast::AtomsBody>(&track->head.body);
            if (!atoms) continue;
            std::optional<double> value = number_of(atoms->initial.number);
            std::optional<double> time = 0.0;
            std::vector<const ast::Atom*> list = ast::atoms_of(*track);
            for (std::size_t n = 0; n < list.size(); ++n) {
                const ast::Atom& a = *list[n];
                std::optional<double> frames = frames_of(a.duration, rate);
                bool hold = a.kineteme == "H";
                std::optional<double> displacement = hold && a.displacement.number.empty()
                                                         ? std::optional<double>(0.0)
                                                         : number_of(a.displacement.number);
                if (!a.duration.number.empty()) {
                    Span span = quantity_span(file, a.duration);
                    if (offset >= span.begin && offset < span.end)
                        return HoverText{duration_text(a.duration, frames, rate), span};
                }
                if (contains(file, a.kineteme, offset)) {
                    std::optional<Kineteme> k =
                        a.kineteme.size() == 1 ? kineteme_from_char(a.kineteme[0]) : std::nullopt;
                    if (!k) return std::nullopt;
                    std::string text = fmt::format("**{}** — {}\n\natom {} of {}", to_char(*k), meaning(*k), n + 1, name);
                    if (time && frames)
                        text += fmt::format(": {} → {}", time_text(*time, rate), time_text(*time + *frames, rate));
                    if (value && displacement) text += fmt::format("; value {:g} → {:g}", *value, *value + *displacement);
                    return HoverText{std::move(text), file.span_of(a.kineteme)};
                }
                time = time && frames ? std::optional<double>(*time + *frames) : std::nullopt;
                value = value && displacement ? std::optional<double>(*value + *displacement) : std::nullopt;
            }
        }
    }
    return std::nullopt;
}

}  // namespace hal::lsp
