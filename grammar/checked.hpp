// A checked script: what a .hal file means once the checker accepted it.
// Numbers are values, kinetemes are enums, durations are in frames at the
// script's rate. This is what the compiler consumes and the analyzer produces.
#pragma once

#include <string>
#include <utility>
#include <vector>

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
    double displacement;  // end minus start; sign agrees with the kineteme
};

struct Track {
    std::string joint;
    std::string channel;
    ChannelKind kind = ChannelKind::rotation;
    TrackForm form = TrackForm::quantitative;
    double initial = 0;           // quantitative and constant tracks
    std::vector<Atom> atoms;      // quantitative tracks
    std::vector<Kineteme> word;   // every form but constant: the kinetemes in order

    double total_frames() const;
};

struct Action {
    std::string name;
    std::vector<Track> tracks;
};

struct Script {
    int version = 1;
    double rate = 0;           // frames per second
    std::string skeleton;      // as written; empty when not given
    std::vector<std::pair<std::string, std::string>> meta;
    std::vector<Action> actions;
};

}  // namespace hal::checked
