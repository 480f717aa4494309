#include "codec/encode.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>

#include "codec/crc32.hpp"
#include "codec/decode.hpp"
#include "codec/format.hpp"
#include "codec/grid.hpp"
#include "codec/payload.hpp"

namespace hal::codec {
namespace {

using checked::ChannelKind;
using checked::TrackForm;

struct Failure {
    std::string message;
};

std::int64_t bits_of(double v) { return std::bit_cast<std::int64_t>(v); }

std::string track_name(const checked::Track& t) { return t.joint + "." + t.channel; }

// The smallest decimal precision at which every value is exact, or raw.
template <class Values>
int precision_of(const Values& values) {
    for (int p = 0; p <= max_decimals; ++p) {
        Grid g = decimal_grid(p);
        bool all = true;
        for (double v : values)
            if (!g.exact(v)) {
                all = false;
                break;
            }
        if (all) return p;
    }
    return raw_precision;
}

std::int64_t exact_steps(const Grid& g, double v) { return *g.exact(v); }

// Lossy values of a quantitative track, quantized on the borders (encode.hpp).
void quantize_values(const checked::Track& t, const Grid& g, CodedTrack& out) {
    auto nearest = [&](double v) {
        std::optional<std::int64_t> q = g.nearest(v);
        if (!q) throw Failure{fmt::format("track {}: value step {:g} too fine for its values", track_name(t), g.step)};
        return *q;
    };
    double border = t.initial;
    std::int64_t q = nearest(border);
    if (std::fabs(g.value(q)) > 1e9) q -= q > 0 ? 1 : -1;  // stay within the notation's range
    out.initial = q;
    for (const checked::Atom& a : t.atoms) {
        border += a.displacement;
        if (is_hold(a.kineteme)) {  // a hold stays a hold: its border is the one before it
            out.displacements.push_back(0);
            continue;
        }
        std::int64_t next = nearest(border);
        int sign = velocity_sign(a.kineteme);
        if (sign > 0 && next <= q) next = q + 1;
        if (sign < 0 && next >= q) next = q - 1;
        out.displacements.push_back(next - q);
        q = next;
    }
}

// Lossy durations: border times to the grid, each atom at least one step,
// the end on `total` steps.
void quantize_times(const checked::Track& t, const Grid& g, std::int64_t total, CodedTrack& out) {
    std::int64_t n = static_cast<std::int64_t>(t.atoms.size());
    if (n > total)
        throw Failure{fmt::format("track {}: time step {:g} too coarse: {} atoms in {} steps", track_name(t), g.step, n,
                                  total)};
    double time = 0;
    std::int64_t r = 0;
    for (std::int64_t k = 1; k <= n; ++k) {
        time += t.atoms[static_cast<std::size_t>(k - 1)].frames;
        std::int64_t next = total;
        if (k < n) {
            std::optional<std::int64_t> q = g.nearest(time);
            next = std::clamp(q.value_or(total), r + 1, total - (n - k));
        }
        out.durations.push_back(next - r);
        r = next;
    }
}

bool has_hold(const checked::Track& t) { return std::find(t.word.begin(), t.word.end(), Kineteme::H) != t.word.end(); }

// An action's stated duration (notation 2): the first quantitative track's
// total when it is that (lossless) or when the durations are lossy (the
// quantized tracks last the action's total on the grid); otherwise coded.
void layout_duration(const checked::Action& action, const std::optional<Grid>& time_grid, CodedAction& out) {
    if (!action.frames) return;
    double frames = *action.frames;
    auto timed = std::find_if(action.tracks.begin(), action.tracks.end(),
                              [](const checked::Track& t) { return t.form == TrackForm::quantitative; });
    if (timed != action.tracks.end() && (time_grid || frames == timed->total_frames())) {
        out.duration = StatedDuration::of_tracks;
        return;
    }
    out.duration = StatedDuration::coded;
    if (time_grid) {  // a pose: the nearest step, at least one
        std::optional<std::int64_t> q = time_grid->nearest(frames);
        if (!q) throw Failure{fmt::format("time step {:g} too fine", time_grid->step)};
        out.frames = std::max<std::int64_t>(*q, 1);
        return;
    }
    out.frames_precision = precision_of(std::vector<double>{frames});
    out.frames = out.frames_precision == raw_precision ? bits_of(frames) : exact_steps(decimal_grid(out.frames_precision), frames);
}

CodedScript layout_of(const checked::Script& script, const Steps& steps) {
    CodedScript out;
    if (script.version != 1 && script.version != max_notation)
        throw Failure{fmt::format("notation version {} cannot be stored", script.version)};
    out.notation = script.version;
    out.rate = script.rate;
    out.steps = steps;
    out.skeleton = script.skeleton;
    out.meta = script.meta;
    std::map<std::string, std::uint32_t> joints, channels;
    auto index = [](std::map<std::string, std::uint32_t>& table, std::vector<std::string>& names, const std::string& s) {
        auto [it, fresh] = table.emplace(s, static_cast<std::uint32_t>(names.size()));
        if (fresh) names.push_back(s);
        return it->second;
    };
    std::optional<Grid> time_grid;
    if (steps.time) time_grid = grid_for_step(*steps.time);
    for (const checked::Action& action : script.actions) {
        if (!action.is_flat())
            throw Failure{fmt::format("action '{}' plays other actions: the codec stores flat scripts", action.name)};
        if (out.notation == 1 && action.frames)
            throw Failure{fmt::format("action '{}' states its duration: that needs notation version 2", action.name)};
        CodedAction coded{action.name, {}};
        std::optional<std::int64_t> total_steps;  // lossy time: the action's total on the grid
        for (const checked::Track& t : action.tracks) {
            if (out.notation == 1 && has_hold(t))
                throw Failure{fmt::format("track {} holds (H): that needs notation version 2", track_name(t))};
            CodedTrack c;
            c.joint = index(joints, out.joints, t.joint);
            c.channel = index(channels, out.channels, t.channel);
            c.form = t.form;
            c.word = t.word;
            std::optional<double> value_step = t.kind == ChannelKind::rotation ? steps.rotation : steps.translation;
            if (t.form == TrackForm::qualitative) {
                coded.tracks.push_back(std::move(c));
                continue;
            }
            if (value_step) {
                Grid g = grid_for_step(*value_step);
                if (t.form == TrackForm::constant) {
                    checked::Track held = t;
                    held.atoms.clear();
                    quantize_values(held, g, c);
                } else {
                    quantize_values(t, g, c);
                }
            } else {
                std::vector<double> values{t.initial};
                for (const checked::Atom& a : t.atoms) values.push_back(a.displacement);
                c.value_precision = precision_of(values);
                if (c.value_precision == raw_precision) {
                    c.initial = bits_of(t.initial);
                    for (const checked::Atom& a : t.atoms) c.displacements.push_back(bits_of(a.displacement));
                } else {
                    Grid g = decimal_grid(c.value_precision);
                    c.initial = exact_steps(g, t.initial);
                    for (const checked::Atom& a : t.atoms) c.displacements.push_back(exact_steps(g, a.displacement));
                }
            }
            if (t.form == TrackForm::quantitative) {
                if (time_grid) {
                    if (!total_steps) {
                        std::optional<std::int64_t> q = time_grid->nearest(t.total_frames());
                        if (!q) throw Failure{fmt::format("time step {:g} too fine", time_grid->step)};
                        total_steps = std::max<std::int64_t>(*q, 1);
                    }
                    quantize_times(t, *time_grid, *total_steps, c);
                } else {
                    std::vector<double> frames;
                    for (const checked::Atom& a : t.atoms) frames.push_back(a.frames);
                    c.time_precision = precision_of(frames);
                    if (c.time_precision == raw_precision) {
                        for (double f : frames) c.durations.push_back(bits_of(f));
                    } else {
                        Grid g = decimal_grid(c.time_precision);
                        for (double f : frames) c.durations.push_back(exact_steps(g, f));
                    }
                }
            }
            coded.tracks.push_back(std::move(c));
        }
        layout_duration(action, time_grid, coded);
        out.actions.push_back(std::move(coded));
    }
    return out;
}

class Bytes {
public:
    void u8(std::uint8_t b) { out.push_back(b); }
    void f64(double v) {
        std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
        for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
    }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void varint(std::uint64_t v) {
        do {
            std::uint8_t b = v & 0x7F;
            v >>= 7;
            out.push_back(v ? (b | 0x80) : b);
        } while (v);
    }
    void string(const std::string& s) {
        varint(s.size());
        out.insert(out.end(), s.begin(), s.end());
    }
    std::vector<std::uint8_t> out;
};

std::vector<std::uint8_t> serialize(const CodedScript& s) {
    std::vector<std::uint8_t> payload = encode_payload(s);
    std::uint64_t tracks = 0, kinetemes = 0;
    for (const CodedAction& a : s.actions)
        for (const CodedTrack& t : a.tracks) ++tracks, kinetemes += t.word.size();
    Bytes b;
    for (std::uint8_t m : magic) b.u8(m);
    b.u8(format_version);
    b.u8(static_cast<std::uint8_t>((s.steps.rotation ? flag_rotation_step : 0) |
                                   (s.steps.translation ? flag_translation_step : 0) |
                                   (s.steps.time ? flag_time_step : 0) | (s.notation != 1 ? flag_notation : 0)));
    if (s.notation != 1) b.u8(static_cast<std::uint8_t>(s.notation));
    b.f64(s.rate);
    for (const std::optional<double>& step : {s.steps.rotation, s.steps.translation, s.steps.time})
        if (step) b.f64(*step);
    b.varint(s.actions.size());
    b.varint(tracks);
    b.varint(kinetemes);
    Bytes names;
    names.string(s.skeleton);
    names.varint(s.meta.size());
    for (const auto& [key, value] : s.meta) names.string(key), names.string(value);
    for (const CodedAction& a : s.actions) names.string(a.name), names.varint(a.tracks.size());
    names.varint(s.joints.size());
    for (const std::string& j : s.joints) names.string(j);
    names.varint(s.channels.size());
    for (const std::string& c : s.channels) names.string(c);
    b.varint(names.out.size());
    b.varint(payload.size());
    b.out.insert(b.out.end(), names.out.begin(), names.out.end());
    b.out.insert(b.out.end(), payload.begin(), payload.end());
    b.u32(crc32(b.out));
    return std::move(b.out);
}

}  // namespace

bool same_script(const checked::Script& a, const checked::Script& b) {
    if (a.version != b.version || a.rate != b.rate || a.skeleton != b.skeleton || a.meta != b.meta ||
        a.actions.size() != b.actions.size())
        return false;
    for (std::size_t i = 0; i < a.actions.size(); ++i) {
        const checked::Action &x = a.actions[i], &y = b.actions[i];
        if (x.name != y.name || x.frames != y.frames || x.tracks.size() != y.tracks.size()) return false;
        for (std::size_t j = 0; j < x.tracks.size(); ++j) {
            const checked::Track &s = x.tracks[j], &t = y.tracks[j];
            if (s.joint != t.joint || s.channel != t.channel || s.kind != t.kind || s.form != t.form ||
                s.word != t.word || s.atoms.size() != t.atoms.size())
                return false;
            if (s.form != TrackForm::qualitative && s.initial != t.initial) return false;
            for (std::size_t k = 0; k < s.atoms.size(); ++k)
                if (s.atoms[k].kineteme != t.atoms[k].kineteme || s.atoms[k].frames != t.atoms[k].frames ||
                    s.atoms[k].displacement != t.atoms[k].displacement)
                    return false;
        }
    }
    return true;
}

EncodeResult encode(const checked::Script& script, const EncodeOptions& options) {
    EncodeResult result;
    for (const auto& [step, what] : {std::pair{options.steps.rotation, "value step"},
                                     std::pair{options.steps.translation, "translation step"},
                                     std::pair{options.steps.time, "time step"}})
        if (step && !(*step >= min_step && *step <= max_step)) {
            result.error = fmt::format("{} must be from {:g} to {:g}", what, min_step, max_step);
            return result;
        }
    std::vector<std::uint8_t> bytes;
    try {
        bytes = serialize(layout_of(script, options.steps));
    } catch (const Failure& f) {
        result.error = f.message;
        return result;
    }
    if (options.verify) {
        DecodeResult back = decode(bytes);
        if (!back.script) {
            result.error = fmt::format("the encoding does not decode (byte {}: {})", back.error.offset, back.error.message);
            return result;
        }
        bool lossless = !options.steps.rotation && !options.steps.translation && !options.steps.time;
        if (lossless && !same_script(*back.script, script)) {
            result.error = "internal error: the lossless encoding decodes to a different script";
            return result;
        }
    }
    result.bytes = std::move(bytes);
    return result;
}

}  // namespace hal::codec
