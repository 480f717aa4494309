#include "lsp/hover.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grammar/channel.hpp"
#include "grammar/kineteme.hpp"
#include "grammar/number.hpp"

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

std::string duration_text(const ast::Quantity& q, std::optional<double> frames, std::optional<double> rate) {
    std::string written = fmt::format("{}{}", q.number, q.unit);
    if (!frames) return fmt::format("**{}** — a duration: `f` frames, `s` seconds, `ms` milliseconds", written);
    if (!rate) return fmt::format("**{}** — {:g} frames", written, *frames);
    return fmt::format("**{}** — {:g} frames, {:g} s at rate {:g}", written, *frames, *frames / *rate, *rate);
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
    return fmt::format("a positive value moves {} toward {} (at the rest pose, in the skeleton's axes)", tip, toward(u));
}

std::optional<HoverText> hover_at(const SourceFile& file, const ast::Script& script, std::uint32_t offset,
                                  const runtime::Skeleton* skeleton) {
    std::optional<double> rate;
    for (const ast::Item& item : script.items)
        if (const auto* r = std::get_if<ast::RateLine>(&item)) {
            rate = number_of(r->rate.number);
            if (rate && *rate <= 0) rate.reset();
        }
    for (const ast::Item& item : script.items) {
        const auto* action = std::get_if<ast::Action>(&item);
        if (!action) continue;
        for (const ast::ActionItem& entry : action->items) {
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
