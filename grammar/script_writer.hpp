// Checked script -> text: what the analyzer writes. The text is in canonical
// form (hal fmt leaves it as it is) and reads back, through parse and check,
// to the same values: numbers are written in their shortest form that
// round-trips exactly, displacements with their sign, durations in frames
// ("12f") when whole, and otherwise in seconds (then exact to rounding).
// Holds as "H 30f"; a stated duration as a 'duration' line; notation 2's
// composition as written by hand: 'import' and 'pair' lines in the header,
// and in an action its layers as 'play' (a layer's first part) and 'then'
// lines, each part an action's name, 'transition TIME' or 'hold TIME', with
// its modifiers in order ('repeat 3', 'mirror', 'phase 0.5' or 'phase 66f',
// 'speed 0.75', 'duration 2s', 'amplitude 1.2 on lfemur.rx'), before the
// action's own tracks. The version line is the script's.
#pragma once

#include <string>

#include "grammar/checked.hpp"

namespace hal {

struct ScriptWriteOptions {
    int atoms_per_line = 8;  // a track's further atoms go on continuation lines
};

// Contract: `script` is valid (what check() returns, or built to its rules:
// action names and metadata keys are identifiers, every quantitative track's
// word matches its atoms); joint names that are not identifiers are quoted.
std::string write_script(const checked::Script& script, const ScriptWriteOptions& options = {});

}  // namespace hal
