// The script as the codec stores it: names in tables, numbers as whole
// numbers of grid steps (grid.hpp) or as the bits of raw IEEE doubles. The
// encoder turns a checked::Script into this (quantize.hpp), the coded payload
// (payload.hpp) is this, and the decoder validates it and turns it back.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "grammar/checked.hpp"

namespace hal::codec {

// A lossless track's precision: 0..9 decimals (grid 10^-p), or raw doubles.
inline constexpr int raw_precision = 10;

// Largest whole numbers of steps the payload holds: a duration (1e9 frames
// at 10^-9 frame is 1e18 < 2^62) and a displacement or value (2^53: exact
// in a double).
inline constexpr std::int64_t max_duration_steps = std::int64_t{1} << 62;
inline constexpr std::int64_t max_displacement_steps = std::int64_t{1} << 53;

struct CodedTrack {
    std::uint32_t joint = 0;    // index into CodedScript::joints
    std::uint32_t channel = 0;  // index into CodedScript::channels
    checked::TrackForm form = checked::TrackForm::quantitative;
    int value_precision = 0;    // lossless values only; lossy: the script's grid
    int time_precision = 0;     // lossless durations only
    std::int64_t initial = 0;   // steps, or a raw double's bits (constant and quantitative)
    std::vector<Kineteme> word;  // the kinetemes (qualitative: the word; quantitative: of the atoms)
    std::vector<std::int64_t> durations;      // steps >= 1, or raw bits
    std::vector<std::int64_t> displacements;  // |steps| >= 1 signed as the kineteme, or raw bits; 0 for a hold (not coded)
    std::size_t end_offset = 0;  // decoding: the coder's read position after this track (for errors)
};

// An action's stated duration (notation 2): none, the total of its first
// quantitative track (nothing more is coded), or coded on its own.
enum class StatedDuration { none, of_tracks, coded };

struct CodedAction {
    std::string name;
    std::vector<CodedTrack> tracks;
    StatedDuration duration = StatedDuration::none;
    int frames_precision = 0;  // coded, lossless durations: 0..9 decimals or raw
    std::int64_t frames = 0;   // coded: steps >= 1, or a raw double's bits
    std::size_t end_offset = 0;  // decoding: the coder's read position after the action (for errors)
};

// The lossy grids (a step given for that quantity), or lossless (nullopt).
struct Steps {
    std::optional<double> rotation, translation, time;
};

struct CodedScript {
    int notation = 1;  // the script's version: 2 codes holds and stated durations
    double rate = 0;
    Steps steps;
    std::string skeleton;
    std::vector<std::pair<std::string, std::string>> meta;
    std::vector<std::string> joints;    // in order of first use
    std::vector<std::string> channels;  // in order of first use
    std::vector<CodedAction> actions;
};

}  // namespace hal::codec
