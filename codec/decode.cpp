#include "codec/decode.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <set>

#include "codec/crc32.hpp"
#include "codec/format.hpp"
#include "codec/grid.hpp"
#include "codec/layout.hpp"
#include "codec/payload.hpp"
#include "grammar/channel.hpp"
#include "grammar/number.hpp"

namespace hal::codec {
namespace {

using checked::ChannelKind;
using checked::TrackForm;

constexpr double duration_tolerance = 1e-6;  // frames, as the checker's E031
constexpr double max_rate = 1e6;             // as the checker's rate rule

struct Failure {
    std::size_t offset;
    std::string message;
};

// How a name is quoted in a message: printable ASCII, others as '?', at most 40 bytes.
std::string shown(std::string_view s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f ? '?' : c;
    return s.size() > 40 ? out + "..." : out;
}

bool is_identifier(std::string_view name) {
    auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (name.empty() || !(letter(name[0]) || name[0] == '_')) return false;
    for (char c : name)
        if (!(letter(c) || digit(c) || c == '_' || c == '-')) return false;
    return true;
}

class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

    std::size_t offset() const { return at_; }
    std::size_t left() const { return end_ - at_; }
    void limit(std::size_t end) { end_ = end; }

    std::uint8_t u8(const char* what) {
        need(1, what);
        return bytes_[at_++];
    }
    double f64(const char* what) {
        need(8, what);
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits |= std::uint64_t{bytes_[at_ + static_cast<std::size_t>(i)]} << (8 * i);
        at_ += 8;
        return std::bit_cast<double>(bits);
    }
    std::uint32_t u32(const char* what) {
        need(4, what);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= std::uint32_t{bytes_[at_ + static_cast<std::size_t>(i)]} << (8 * i);
        at_ += 4;
        return v;
    }
    // Unsigned LEB128 in its shortest form, at most `limit`.
    std::uint64_t varint(const char* what, std::uint64_t limit) {
        std::size_t start = at_;
        std::uint64_t v = 0;
        for (int shift = 0;; shift += 7) {
            if (at_ >= end_) throw Failure{start, fmt::format("file ends inside the {}", what)};
            std::uint8_t b = bytes_[at_++];
            if (shift == 63 && b > 1) throw Failure{start, fmt::format("{} too large", what)};
            v |= std::uint64_t{b & 0x7Fu} << shift;
            if (!(b & 0x80)) {
                if (b == 0 && shift > 0) throw Failure{start, fmt::format("{} not in its shortest form", what)};
                break;
            }
        }
        if (v > limit) throw Failure{start, fmt::format("{} {} exceeds the limit of {}", what, v, limit)};
        return v;
    }
    std::string string(const char* what) {
        std::size_t start = at_;
        std::uint64_t n = varint(what, max_string_bytes);
        if (n > left())
            throw Failure{start, fmt::format("{} of {} bytes runs past the end of the names", what, n)};
        std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), static_cast<std::size_t>(n));
        at_ += static_cast<std::size_t>(n);
        return s;
    }
    std::span<const std::uint8_t> take(std::size_t n) {
        std::span<const std::uint8_t> s = bytes_.subspan(at_, n);
        at_ += n;
        return s;
    }

private:
    void need(std::size_t n, const char* what) {
        if (left() < n) throw Failure{at_, fmt::format("file ends inside the {}", what)};
    }
    std::span<const std::uint8_t> bytes_;
    std::size_t at_ = 0;
    std::size_t end_ = bytes_.size();
};

// A string the notation writes in double quotes: any byte but a line break.
void check_quoted(const std::string& s, std::size_t at, const char* what) {
    if (s.find('\n') != std::string::npos) throw Failure{at, fmt::format("{} holds a line break", what)};
}

struct Header {
    std::uint64_t actions, tracks, kinetemes, payload;
};

// One track's numbers back to values, each checked as the checker would.
class TrackValues {
public:
    TrackValues(const CodedScript& s, const CodedTrack& t, std::size_t at) : script_(s), track_(t), at_(at) {
        ChannelKind kind = *channel_kind(s.channels[t.channel]);
        std::optional<double> step = kind == ChannelKind::rotation ? s.steps.rotation : s.steps.translation;
        raw_values_ = !step && t.value_precision == raw_precision;
        values_ = step ? grid_for_step(*step) : decimal_grid(raw_values_ ? 0 : t.value_precision);
        raw_times_ = !s.steps.time && t.time_precision == raw_precision;
        times_ = s.steps.time ? grid_for_step(*s.steps.time) : decimal_grid(raw_times_ ? 0 : t.time_precision);
    }

    double value(std::int64_t coded, const char* what) const {
        double v = number(coded, raw_values_, values_);
        if (!std::isfinite(v) || std::fabs(v) > max_magnitude) fail(fmt::format("{} out of range", what));
        if (v != 0 && std::fabs(v) < DBL_MIN) fail(fmt::format("{} too close to zero", what));
        return v;
    }
    double displacement(std::int64_t coded, Kineteme k) const {
        if (k == Kineteme::H) return 0;  // a hold's displacement is not coded: it is 0
        double v = value(coded, "displacement");
        if (v == 0) fail("zero displacement");
        if ((v > 0) != (velocity_sign(k) > 0)) fail(fmt::format("{} atom with a displacement of the wrong sign", to_char(k)));
        return v;
    }
    // Frames, and the frames the checker gets back from the text write_script writes.
    std::pair<double, double> frames(std::int64_t coded) const {
        double f = number(coded, raw_times_, times_);
        if (const char* problem = frames_problem(f, script_.rate)) fail(fmt::format("duration {}", problem));
        return {f, f == std::floor(f) ? f : f / script_.rate * script_.rate};
    }
    [[noreturn]] void fail(const std::string& message) const {
        throw Failure{at_, fmt::format("track {}.{}: {}", shown(script_.joints[track_.joint]),
                                       shown(script_.channels[track_.channel]), message)};
    }

    static double number(std::int64_t coded, bool raw, const Grid& g) {
        if (raw) return std::bit_cast<double>(coded);
        if (std::llabs(coded) > max_steps) return HUGE_VAL;
        return g.value(coded);
    }
    // What is wrong with a duration of `f` frames for the checker (nullptr:
    // nothing): it is positive and finite, at most 1e9 frames when whole,
    // else (written in seconds) from DBL_MIN to 1e9 seconds.
    static const char* frames_problem(double f, double rate) {
        if (!(f > 0) || !std::isfinite(f)) return "not positive";
        if (f == std::floor(f)) return f > max_magnitude ? "out of range" : nullptr;
        double seconds = f / rate;  // written in seconds when not whole
        if (!(seconds >= DBL_MIN) || seconds > max_magnitude) return "out of range";
        return nullptr;
    }

private:
    const CodedScript& script_;
    const CodedTrack& track_;
    std::size_t at_;
    bool raw_values_, raw_times_;
    Grid values_, times_;
};

// The tracks of an action last alike, as E031 wants: some track's total is
// within the tolerance of every other one's.
bool totals_agree(const std::vector<double>& totals) {
    if (totals.empty()) return true;
    auto [lo, hi] = std::minmax_element(totals.begin(), totals.end());
    for (double t : totals)
        if (std::fabs(t - *lo) <= duration_tolerance && std::fabs(*hi - t) <= duration_tolerance) return true;
    return false;
}

// An action's stated duration (notation 2), in frames: the first
// quantitative track's total, or its own, which must then agree with the
// tracks' as E080 wants (within the tolerance).
std::optional<double> stated_frames(const CodedScript& s, const CodedAction& a, const std::vector<double>& totals,
                                    std::size_t at) {
    switch (a.duration) {
        case StatedDuration::none: return std::nullopt;
        case StatedDuration::of_tracks: return totals.front();
        case StatedDuration::coded: break;
    }
    bool raw = !s.steps.time && a.frames_precision == raw_precision;
    Grid g = s.steps.time ? grid_for_step(*s.steps.time) : decimal_grid(raw ? 0 : a.frames_precision);
    double f = TrackValues::number(a.frames, raw, g);
    if (const char* problem = TrackValues::frames_problem(f, s.rate))
        throw Failure{at, fmt::format("action '{}': duration {}", a.name, problem)};
    if (!totals.empty() && !(std::fabs(f - totals.front()) <= duration_tolerance))
        throw Failure{at, fmt::format("the duration of action '{}' is {} frames, but its tracks last {}", a.name, f,
                                      totals.front())};
    return f;
}

checked::Script to_script(const CodedScript& s, std::size_t payload_at) {
    checked::Script out;
    out.version = s.notation;
    out.rate = s.rate;
    out.skeleton = s.skeleton;
    out.meta = s.meta;
    for (const CodedAction& a : s.actions) {
        checked::Action action{a.name, {}};
        std::set<std::pair<std::uint32_t, std::uint32_t>> names;
        std::vector<double> totals, reread_totals;
        std::size_t action_end = payload_at;
        for (const CodedTrack& c : a.tracks) {
            std::size_t at = payload_at + c.end_offset;
            action_end = at;
            TrackValues v(s, c, at);
            if (!names.emplace(c.joint, c.channel).second) v.fail("duplicate track");
            checked::Track t;
            t.joint = s.joints[c.joint];
            t.channel = s.channels[c.channel];
            t.kind = *channel_kind(t.channel);
            t.form = c.form;
            t.word = c.word;
            if (c.form != TrackForm::qualitative) t.initial = v.value(c.initial, c.form == TrackForm::constant ? "value" : "initial value");
            if (c.form == TrackForm::quantitative) {
                double total = 0, reread = 0;
                for (std::size_t i = 0; i < c.word.size(); ++i) {
                    auto [frames, frames_reread] = v.frames(c.durations[i]);
                    t.atoms.push_back({c.word[i], frames, v.displacement(c.displacements[i], c.word[i])});
                    total += frames;
                    reread += frames_reread;
                }
                totals.push_back(total);
                reread_totals.push_back(reread);
            }
            action.tracks.push_back(std::move(t));
        }
        if (!totals_agree(totals) || !totals_agree(reread_totals))
            throw Failure{action_end, fmt::format("the tracks of action '{}' do not last alike", a.name)};
        action.frames = stated_frames(s, a, totals, payload_at + a.end_offset);
        out.actions.push_back(std::move(action));
    }
    return out;
}

checked::Script read(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
    Reader r(bytes);
    if (bytes.size() < magic.size() || !std::equal(magic.begin(), magic.end(), bytes.begin()))
        throw Failure{0, "not a hal binary script (no HALB signature)"};
    r.take(magic.size());
    std::uint8_t version = r.u8("header");
    if (version != format_version)
        throw Failure{4, fmt::format("unsupported format version {} (this hal reads version {})", version, format_version)};
    std::uint8_t flags = r.u8("header");
    if (flags & ~known_flags) throw Failure{5, fmt::format("unknown flags 0x{:02x}", flags)};
    CodedScript s;
    if (flags & flag_notation) {
        std::uint8_t notation = r.u8("header");
        if (notation == 1)
            throw Failure{6, "notation version 1 is stored without the notation flag"};
        if (notation < 1 || notation > max_notation)
            throw Failure{6, fmt::format("unsupported notation version {} (this hal reads versions 1 and 2)", notation)};
        s.notation = notation;
    }
    std::size_t at = r.offset();
    s.rate = r.f64("header");
    if (!(s.rate >= DBL_MIN && s.rate <= max_rate)) throw Failure{at, "frame rate must be above 0 and at most 1e6"};
    for (auto [flag, step] : {std::pair{flag_rotation_step, &s.steps.rotation},
                              std::pair{flag_translation_step, &s.steps.translation},
                              std::pair{flag_time_step, &s.steps.time}}) {
        if (!(flags & flag)) continue;
        at = r.offset();
        double v = r.f64("header");
        if (!(v >= min_step && v <= max_step)) throw Failure{at, fmt::format("quantization step {} out of range", v)};
        *step = v;
    }
    Header h;
    h.actions = r.varint("action count", max_actions);
    at = r.offset();
    h.tracks = r.varint("track count", max_tracks);
    std::size_t kinetemes_at = r.offset();
    h.kinetemes = r.varint("kineteme count", max_kinetemes);
    std::uint64_t names = r.varint("names size", max_file_bytes);
    std::size_t payload_at = r.offset();
    h.payload = r.varint("payload size", max_file_bytes);
    if (h.payload < min_payload_bytes) throw Failure{payload_at, "payload shorter than 5 bytes"};
    std::uint64_t size = r.offset() + names + h.payload + 4;
    if (size > bytes.size())
        throw Failure{bytes.size(), fmt::format("truncated: the header announces {} bytes, the file has {}", size,
                                                bytes.size())};
    if (size < bytes.size())
        throw Failure{static_cast<std::size_t>(size),
                      fmt::format("{} byte{} after the checksum", bytes.size() - size, bytes.size() - size == 1 ? "" : "s")};
    if (h.tracks > tracks_per_payload_byte * h.payload)
        throw Failure{at, fmt::format("{} tracks cannot fit in a {}-byte payload", h.tracks, h.payload)};
    if (h.kinetemes > kinetemes_per_payload_byte * h.payload)
        throw Failure{kinetemes_at, fmt::format("{} kinetemes cannot fit in a {}-byte payload", h.kinetemes, h.payload)};
    r.limit(bytes.size() - 4 - static_cast<std::size_t>(h.payload));  // the names end where the payload begins

    at = r.offset();
    s.skeleton = r.string("skeleton path");
    check_quoted(s.skeleton, at, "skeleton path");
    std::uint64_t meta = r.varint("metadata count", r.left() / 2);
    std::set<std::string> keys;
    for (std::uint64_t i = 0; i < meta; ++i) {
        at = r.offset();
        std::string key = r.string("metadata key");
        if (!is_identifier(key)) throw Failure{at, fmt::format("metadata key '{}' is not an identifier", shown(key))};
        if (!keys.insert(key).second) throw Failure{at, fmt::format("duplicate metadata key '{}'", key)};
        at = r.offset();
        std::string value = r.string("metadata value");
        check_quoted(value, at, "metadata value");
        s.meta.emplace_back(std::move(key), std::move(value));
    }
    if (h.actions > r.left() / 3) throw Failure{r.offset(), fmt::format("{} actions cannot fit in the bytes left", h.actions)};
    std::set<std::string> action_names;
    std::uint64_t tracks = 0;
    for (std::uint64_t i = 0; i < h.actions; ++i) {
        at = r.offset();
        std::string name = r.string("action name");
        if (!is_identifier(name)) throw Failure{at, fmt::format("action name '{}' is not an identifier", shown(name))};
        if (!action_names.insert(name).second) throw Failure{at, fmt::format("duplicate action '{}'", name)};
        at = r.offset();
        std::uint64_t n = r.varint("track count", h.tracks - tracks);
        if (n == 0) throw Failure{at, fmt::format("action '{}' has no tracks", name)};
        tracks += n;
        s.actions.push_back({std::move(name), std::vector<CodedTrack>(static_cast<std::size_t>(n))});
    }
    if (tracks != h.tracks)
        throw Failure{r.offset(), fmt::format("the actions hold {} tracks, the header counts {}", tracks, h.tracks)};
    for (auto [table, what] : {std::pair{&s.joints, "joint name"}, std::pair{&s.channels, "channel name"}}) {
        std::uint64_t n = r.varint(table == &s.joints ? "joint count" : "channel count",
                                   std::min<std::uint64_t>(max_names, r.left()));
        std::set<std::string> seen;
        for (std::uint64_t i = 0; i < n; ++i) {
            at = r.offset();
            std::string name = r.string(what);
            check_quoted(name, at, what);
            if (table == &s.channels && !channel_kind(name))
                throw Failure{at, fmt::format("unknown channel '{}'", shown(name))};
            if (!seen.insert(name).second) throw Failure{at, fmt::format("duplicate {} '{}'", what, shown(name))};
            table->push_back(std::move(name));
        }
    }
    if (r.left() != 0) throw Failure{r.offset(), fmt::format("{} unused byte{} at the end of the names", r.left(), r.left() == 1 ? "" : "s")};
    r.limit(bytes.size());
    std::size_t payload_start = r.offset();
    std::span<const std::uint8_t> payload = r.take(static_cast<std::size_t>(h.payload));
    if (std::optional<PayloadError> e = decode_payload(payload, h.kinetemes, s))
        throw Failure{payload_start + e->offset, e->message};
    checked::Script script = to_script(s, payload_start);
    at = r.offset();
    std::uint32_t stored = r.u32("checksum");
    std::uint32_t computed = crc32(bytes.first(at));
    if (options.verify_checksum && stored != computed)
        throw Failure{at, fmt::format("checksum mismatch: stored {:08x}, computed {:08x}", stored, computed)};
    return script;
}

}  // namespace

DecodeResult decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
    DecodeResult result;
    try {
        result.script = read(bytes, options);
    } catch (const Failure& f) {
        result.error = {f.offset, f.message};
    }
    return result;
}

}  // namespace hal::codec
