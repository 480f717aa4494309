#include "codec/payload.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <memory>

#include "codec/binarization.hpp"
#include "grammar/channel.hpp"

namespace hal::codec {
namespace {

using checked::ChannelKind;
using checked::TrackForm;

constexpr int duration_buckets = 8;
constexpr int displacement_buckets = 16;

// Every adaptive context of the payload. Encoder and decoder build one each
// and update it alike.
struct Model {
    Probability joint_same, joint_new;
    UIntModel joint_index;
    std::array<UIntModel, 16> channel;                    // by the previous track's channel + 1
    std::array<Probability, 3> form_quantitative{}, form_constant{};  // by the previous form
    std::array<SymbolModel, 2> value_precision{}, time_precision{};   // by channel kind
    std::array<UIntModel, 2> initial, constant;           // by channel kind
    Probability implied;
    UIntModel count, word_length;
    std::array<std::array<SymbolModel, 2>, 2> first{};    // [qualitative][kind]
    // [from Y][kind][previous choice at this track: none, turn, inflection]
    std::array<std::array<std::array<Probability, 3>, 2>, 2> transition{};
    std::array<std::array<std::array<UIntModel, duration_buckets>, 2>, 5> duration;  // by kineteme, H last
    std::array<std::array<std::array<UIntModel, displacement_buckets>, 2>, 4> displacement;  // (a hold has none)
    // notation 2
    Probability holds;                                    // the script has holds
    std::array<std::array<Probability, 2>, 2> first_hold{};  // [qualitative][kind]
    // after G or Y, "it stops": [from Y][kind][a hold earlier in this track]
    std::array<std::array<std::array<Probability, 2>, 2>, 2> stop{};
    // after H, "it rises" (B, else R): [kind][before the hold: none, G, Y]
    std::array<std::array<Probability, 3>, 2> resume{};
    Probability stated, stated_of_tracks;
    SymbolModel frames_precision{};
    UIntModel frames;
};

int bucket(std::uint64_t previous, int buckets) {
    return std::min(static_cast<int>(std::bit_width(previous)), buckets - 1);
}

struct Failure {
    std::string message;
};

class Writer {
public:
    static constexpr bool decoding = false;
    void bit(Probability& p, bool& b) { coder_.encode_bit(p, b ? 1 : 0); }
    void uint(UIntModel& m, std::uint64_t& x) { encode_uint(coder_, m, x); }
    void sint(UIntModel& m, std::int64_t& x) { encode_int(coder_, m, x); }
    void symbol(SymbolModel& m, int bits, unsigned& s) { encode_symbol(coder_, m, bits, s); }
    void raw(std::int64_t& x) { coder_.encode_direct(static_cast<std::uint64_t>(x), 64); }
    void require(bool, const char*) {}
    std::vector<std::uint8_t> finish() { return coder_.finish(); }

private:
    RangeEncoder coder_;
};

class Reader {
public:
    static constexpr bool decoding = true;
    explicit Reader(std::span<const std::uint8_t> bytes) : coder_(bytes) {
        if (coder_.overrun()) throw Failure{"coded payload shorter than its 5 opening bytes"};
        if (!coder_.ok()) throw Failure{"coded payload does not start with a 0 byte"};
    }
    void bit(Probability& p, bool& b) { b = coder_.decode_bit(p) != 0, check(); }
    void uint(UIntModel& m, std::uint64_t& x) {
        std::optional<std::uint64_t> v = decode_uint(coder_, m);
        check();
        if (!v) throw Failure{"integer too large"};
        x = *v;
    }
    void sint(UIntModel& m, std::int64_t& x) {
        std::optional<std::int64_t> v = decode_int(coder_, m);
        check();
        if (!v) throw Failure{"integer too large"};
        x = *v;
    }
    void symbol(SymbolModel& m, int bits, unsigned& s) { s = decode_symbol(coder_, m, bits), check(); }
    void raw(std::int64_t& x) { x = static_cast<std::int64_t>(coder_.decode_direct(64)), check(); }
    void require(bool condition, const char* message) {
        if (!condition) throw Failure{message};
    }
    std::size_t consumed() const { return coder_.consumed(); }

private:
    void check() {
        if (coder_.overrun()) throw Failure{"coded payload ends early"};
    }
    RangeDecoder coder_;
};

// An action's stated duration (notation 2), after its tracks: whether there
// is one; with quantitative tracks, whether it is the first one's total;
// otherwise its frames as a duration of a track is coded (precision when
// lossless, steps minus 1 or a raw double).
template <class Io>
void code_duration(Io& io, Model& m, const CodedScript& script, CodedAction& action) {
    bool stated = action.duration != StatedDuration::none;
    io.bit(m.stated, stated);
    if (!stated) {
        action.duration = StatedDuration::none;
    } else {
        bool timed = std::any_of(action.tracks.begin(), action.tracks.end(),
                                 [](const CodedTrack& t) { return t.form == TrackForm::quantitative; });
        bool of_tracks = timed && action.duration == StatedDuration::of_tracks;
        if (timed) io.bit(m.stated_of_tracks, of_tracks);
        action.duration = of_tracks ? StatedDuration::of_tracks : StatedDuration::coded;
        if (!of_tracks) {
            bool time_lossy = script.steps.time.has_value();
            if (!time_lossy) {
                unsigned p = static_cast<unsigned>(action.frames_precision);
                io.symbol(m.frames_precision, 4, p);
                io.require(p <= raw_precision, "bad duration precision");
                action.frames_precision = static_cast<int>(p);
            }
            if (!time_lossy && action.frames_precision == raw_precision) {
                io.raw(action.frames);
            } else {
                std::uint64_t u = static_cast<std::uint64_t>(action.frames) - (Io::decoding ? 0 : 1);
                io.uint(m.frames, u);
                io.require(u < static_cast<std::uint64_t>(max_duration_steps), "duration too large");
                action.frames = static_cast<std::int64_t>(u + 1);
            }
        }
    }
    if constexpr (Io::decoding) action.end_offset = io.consumed();
}

// Codes (Writer) or decodes (Reader) every track: one function for both
// directions, so the two cannot disagree on the order or the contexts.
template <class Io>
void code_tracks(Io& io, CodedScript& script, std::uint64_t& kinetemes_left) {
    auto model = std::make_unique<Model>();
    Model& m = *model;
    bool notation_2 = script.notation >= 2;
    // notation 2: one decision says whether any track holds; without holds
    // the kinetemes are coded exactly as in notation 1
    bool holds = false;
    if (!Io::decoding)
        for (const CodedAction& a : script.actions)
            for (const CodedTrack& t : a.tracks) holds |= std::find(t.word.begin(), t.word.end(), Kineteme::H) != t.word.end();
    if (notation_2) io.bit(m.holds, holds);
    std::uint32_t joints_used = 0;
    std::vector<bool> channel_used(script.channels.size(), false);
    bool any_track = false;
    std::uint32_t previous_joint = 0, previous_channel = 0;
    int previous_form = 0;
    auto take_kinetemes = [&](std::uint64_t n) {
        io.require(n <= kinetemes_left, "more kinetemes than the header counts");
        kinetemes_left -= n;
    };
    for (CodedAction& action : script.actions) {
        std::map<int, std::uint64_t> totals;  // time grid -> a track's total, in steps
        for (CodedTrack& t : action.tracks) {
            // joint: the previous track's, the next new one, or an earlier one
            bool same = any_track && t.joint == previous_joint;
            if (any_track) io.bit(m.joint_same, same);
            if (same) {
                t.joint = previous_joint;
            } else {
                bool fresh = t.joint == joints_used;
                io.bit(m.joint_new, fresh);
                if (fresh) {
                    io.require(joints_used < script.joints.size(), "more joints than the joint table holds");
                    t.joint = joints_used++;
                } else {
                    std::uint64_t index = t.joint;
                    io.uint(m.joint_index, index);
                    io.require(index < joints_used && !(any_track && index == previous_joint),
                               "joint reference out of range");
                    t.joint = static_cast<std::uint32_t>(index);
                }
            }
            std::uint64_t channel = t.channel;
            io.uint(m.channel[any_track ? std::min<std::uint32_t>(previous_channel + 1, 15) : 0], channel);
            io.require(channel < script.channels.size(), "channel reference out of range");
            t.channel = static_cast<std::uint32_t>(channel);
            channel_used[channel] = true;
            ChannelKind kind = channel_kind(script.channels[channel]).value_or(ChannelKind::rotation);
            int k = kind == ChannelKind::rotation ? 0 : 1;
            bool value_lossy = (kind == ChannelKind::rotation ? script.steps.rotation : script.steps.translation).has_value();

            bool quantitative = t.form == TrackForm::quantitative;
            io.bit(m.form_quantitative[previous_form], quantitative);
            if (!quantitative) {
                bool constant = t.form == TrackForm::constant;
                io.bit(m.form_constant[previous_form], constant);
                t.form = constant ? TrackForm::constant : TrackForm::qualitative;
            } else {
                t.form = TrackForm::quantitative;
            }
            previous_form = static_cast<int>(t.form);
            previous_joint = t.joint;
            previous_channel = t.channel;
            any_track = true;

            if (t.form != TrackForm::qualitative && !value_lossy) {
                unsigned p = static_cast<unsigned>(t.value_precision);
                io.symbol(m.value_precision[k], 4, p);
                io.require(p <= raw_precision, "bad value precision");
                t.value_precision = static_cast<int>(p);
            }
            bool raw_values = !value_lossy && t.value_precision == raw_precision;
            if (t.form == TrackForm::constant) {
                if (raw_values) io.raw(t.initial);
                else io.sint(m.constant[k], t.initial);
                if constexpr (Io::decoding) t.end_offset = io.consumed();
                continue;
            }

            bool qualitative = t.form == TrackForm::qualitative;
            bool held = false;  // a hold earlier in this track
            auto next_kineteme = [&](std::size_t i, int& last_choice) {
                if (i == 0) {
                    if (holds) {
                        bool hold = t.word[0] == Kineteme::H;
                        io.bit(m.first_hold[qualitative][k], hold);
                        if (hold) {
                            t.word[0] = Kineteme::H, held = true;
                            return;
                        }
                    }
                    unsigned first = static_cast<unsigned>(t.word[0]);
                    io.symbol(m.first[qualitative][k], 2, first);
                    t.word[0] = static_cast<Kineteme>(first);
                    return;
                }
                Kineteme from = t.word[i - 1];
                if (from == Kineteme::B || from == Kineteme::R) {  // one successor only
                    t.word[i] = from == Kineteme::B ? Kineteme::G : Kineteme::Y;
                    return;
                }
                if (from == Kineteme::H) {  // motion from rest speeds up: B or R
                    int before = i < 2 ? 0 : t.word[i - 2] == Kineteme::G ? 1 : 2;
                    bool rises = t.word[i] == Kineteme::B;
                    io.bit(m.resume[k][before], rises);
                    t.word[i] = rises ? Kineteme::B : Kineteme::R;
                    return;
                }
                if (holds) {  // after G or Y the curve may come to rest
                    bool hold = t.word[i] == Kineteme::H;
                    io.bit(m.stop[from == Kineteme::Y][k][held], hold);
                    if (hold) {
                        t.word[i] = Kineteme::H, held = true;
                        return;
                    }
                }
                // after G: R (a maximum, "turn") or B (an inflection); after Y: B (a minimum) or R
                Kineteme turn = from == Kineteme::G ? Kineteme::R : Kineteme::B;
                bool inflection = t.word[i] != turn;
                io.bit(m.transition[from == Kineteme::Y][k][last_choice], inflection);
                last_choice = inflection ? 2 : 1;
                t.word[i] = inflection ? (from == Kineteme::G ? Kineteme::B : Kineteme::R) : turn;
            };

            if (qualitative) {
                std::uint64_t n = t.word.size() - (Io::decoding ? 0 : 1);
                if (Io::decoding) {
                    io.uint(m.word_length, n);
                    io.require(n < kinetemes_left, "more kinetemes than the header counts");
                    t.word.assign(n + 1, Kineteme::B);
                } else {
                    io.uint(m.word_length, n);
                }
                take_kinetemes(t.word.size());
                int last_choice = 0;
                for (std::size_t i = 0; i < t.word.size(); ++i) next_kineteme(i, last_choice);
                if constexpr (Io::decoding) t.end_offset = io.consumed();
                continue;
            }

            // quantitative
            if (raw_values) io.raw(t.initial);
            else io.sint(m.initial[k], t.initial);
            bool time_lossy = script.steps.time.has_value();
            if (!time_lossy) {
                unsigned p = static_cast<unsigned>(t.time_precision);
                io.symbol(m.time_precision[k], 4, p);
                io.require(p <= raw_precision, "bad duration precision");
                t.time_precision = static_cast<int>(p);
            }
            bool raw_times = !time_lossy && t.time_precision == raw_precision;
            int grid_key = time_lossy ? -1 : t.time_precision;
            std::uint64_t total = 0;  // of this track, in steps (not for raw durations)
            if (!Io::decoding && !raw_times)
                for (std::int64_t u : t.durations) total += static_cast<std::uint64_t>(u);
            auto known = totals.find(grid_key);
            bool implied = false;
            if (!raw_times && known != totals.end()) {
                implied = total == known->second;
                io.bit(m.implied, implied);
            }
            std::uint64_t count = t.durations.size();
            if (!implied) {
                std::uint64_t n = count - (Io::decoding ? 0 : 1);
                io.uint(m.count, n);
                io.require(n < kinetemes_left, "more kinetemes than the header counts");
                count = n + 1;
            }
            if (Io::decoding) {
                t.word.clear(), t.durations.clear(), t.displacements.clear();
                if (!implied) {
                    t.word.reserve(count), t.durations.reserve(count), t.displacements.reserve(count);
                }
            }
            std::uint64_t target = implied ? known->second : 0, sum = 0;
            std::uint64_t previous_duration = 0, previous_displacement = 0;
            int last_choice = 0;
            for (std::size_t i = 0;; ++i) {
                if (implied ? sum == target : i == count) break;
                take_kinetemes(1);
                if (Io::decoding) {
                    t.word.push_back(Kineteme::B);
                    t.durations.push_back(0);
                    t.displacements.push_back(0);
                }
                next_kineteme(i, last_choice);
                int kk = static_cast<int>(t.word[i]);
                if (raw_times) {
                    io.raw(t.durations[i]);
                } else {
                    std::uint64_t u = static_cast<std::uint64_t>(t.durations[i]) - (Io::decoding ? 0 : 1);
                    io.uint(m.duration[kk][k][bucket(previous_duration, duration_buckets)], u);
                    io.require(u < static_cast<std::uint64_t>(max_duration_steps), "duration too large");
                    ++u;
                    io.require(!implied || u <= target - sum, "durations overrun the track's implied total");
                    sum += u;
                    t.durations[i] = static_cast<std::int64_t>(u);
                    previous_duration = u;
                }
                if (t.word[i] == Kineteme::H) {  // a hold: no displacement at all
                    t.displacements[i] = 0;
                } else if (raw_values) {
                    io.raw(t.displacements[i]);
                } else {
                    std::int64_t d = t.displacements[i];
                    std::uint64_t magnitude = static_cast<std::uint64_t>(d < 0 ? -d : d) - (Io::decoding ? 0 : 1);
                    io.uint(m.displacement[kk][k][bucket(previous_displacement, displacement_buckets)], magnitude);
                    io.require(magnitude < static_cast<std::uint64_t>(max_displacement_steps), "displacement too large");
                    ++magnitude;
                    previous_displacement = magnitude;
                    std::int64_t signed_steps = static_cast<std::int64_t>(magnitude);
                    t.displacements[i] = velocity_sign(t.word[i]) > 0 ? signed_steps : -signed_steps;
                }
            }
            if (!raw_times) totals[grid_key] = Io::decoding ? sum : total;
            if constexpr (Io::decoding) t.end_offset = io.consumed();
        }
        if (notation_2) code_duration(io, m, script, action);
    }
    io.require(joints_used == script.joints.size(), "the joint table holds a name no track uses");
    io.require(std::all_of(channel_used.begin(), channel_used.end(), [](bool b) { return b; }),
               "the channel table holds a name no track uses");
}

}  // namespace

std::vector<std::uint8_t> encode_payload(const CodedScript& script) {
    Writer writer;
    CodedScript copy = script;  // code_tracks writes back what it codes (unchanged when encoding)
    std::uint64_t unlimited = ~std::uint64_t{0};
    code_tracks(writer, copy, unlimited);
    return writer.finish();
}

std::optional<PayloadError> decode_payload(std::span<const std::uint8_t> bytes, std::uint64_t kinetemes,
                                           CodedScript& script) {
    std::size_t at = 0;
    try {
        Reader reader(bytes);
        at = reader.consumed();
        std::uint64_t left = kinetemes;
        try {
            code_tracks(reader, script, left);
        } catch (const Failure&) {
            at = reader.consumed();
            throw;
        }
        at = reader.consumed();
        if (left != 0) throw Failure{"fewer kinetemes than the header counts"};
        if (reader.consumed() != bytes.size())
            throw Failure{std::to_string(bytes.size() - reader.consumed()) + " unused byte(s) at the end of the coded payload"};
    } catch (const Failure& f) {
        return PayloadError{std::min(at, bytes.size()), f.message};
    }
    return std::nullopt;
}

}  // namespace hal::codec
