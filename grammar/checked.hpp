// A checked script: what a .hal file means once the checker accepted it.
// Numbers are values, kinetemes are enums, durations are in frames at the
// script's rate.
//
// A *flat* script — actions of tracks only, no layers, no imports — is what
// the compiler consumes and the analyzer produces. Notation 2 adds what the
// composition stage (compose/) resolves and expands into a flat script:
// layers of played parts, imports and mirror pairs. Those carry the spans of
// their source text (in the file the script was checked from), so that
// expansion can report problems where they were written.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "diagnostics/diagnostic.hpp"
#include "grammar/kineteme.hpp"

namespace hal::checked {

enum class ChannelKind { rotation, translation };  // degrees | skeleton length units

enum class TrackForm {
    quantitative,  // initial value and atoms
    constant,      // held at `initial`
    qualitative,   // a word only: can be compared, not compiled
};

struct Atom {
    Kineteme kineteme;
    double frames;        // > 0; whole when written in frames
    double displacement;  // end minus start; sign agrees with the kineteme (0 for a hold, H)
};

struct Track {
    std::string joint;
    std::string channel;
    ChannelKind kind = ChannelKind::rotation;
    TrackForm form = TrackForm::quantitative;
    double initial = 0;           // quantitative and constant tracks
    std::vector<Atom> atoms;      // quantitative tracks
    std::vector<Kineteme> word;   // every form but constant: the kinetemes in order
    Span span{};                  // its name in the source (notation 2 reports; 0 when made by a program)

    double total_frames() const;
};

// ---- notation 2: composition ----------------------------------------------

// A modifier of a played part; a part's modifiers apply left to right.
struct Modifier {
    enum class Kind { repeat, mirror, phase, speed, duration, amplitude };
    Kind kind = Kind::repeat;
    // repeat: the count (whole, ≥ 1); phase: the fraction of the part's
    // duration in [0, 1), or frames when `in_frames`; speed: the factor (> 0,
    // durations are divided by it); duration: frames (> 0); amplitude: the
    // factor (> 0) on displacements.
    double value = 0;
    bool in_frames = false;
    std::vector<std::string> tracks;  // amplitude: "joint.channel" of the tracks it scales; empty: all
    std::vector<Span> track_spans;
    Span span;  // the keyword
};

// A part as a play line writes it: an action's name (or a transition or a
// hold of a given duration) and its modifiers.
struct Played {
    enum class Kind { action, transition, hold };
    Kind kind = Kind::action;
    std::string name;   // the action played (kind action)
    double frames = 0;  // transition, hold: its duration
    std::vector<Modifier> modifiers;
    Span span;          // the name, or the keyword transition / hold
};

// Parts played one after another ("play A" then "then B" ...).
struct Layer {
    std::vector<Played> parts;
};

struct Action {
    std::string name;
    std::vector<Track> tracks;
    // Its stated duration ('duration 2s', notation 2), in frames at the
    // script's rate: a pose held that long, or a check on the tracks' total.
    std::optional<double> frames{};
    std::vector<Layer> layers{};  // notation 2: played parts, at once with its own tracks
    Span span{};                  // its name
    Span duration_span{};         // the 'duration' line's value, when stated

    bool is_flat() const { return layers.empty(); }
};

struct Import {
    std::string path;  // as written: relative to the importing file's folder
    Span span;
};

// An explicit mirror pair ('pair LeftHip RightHip'): overrides pairing by name.
struct Pair {
    std::string left, right;
    Span left_span, right_span;
};

struct Script {
    int version = 1;
    double rate = 0;           // frames per second
    std::string skeleton;      // as written; empty when not given
    std::vector<std::pair<std::string, std::string>> meta;
    std::vector<Action> actions;
    std::vector<Import> imports{};  // notation 2
    std::vector<Pair> pairs{};      // notation 2
};

}  // namespace hal::checked
