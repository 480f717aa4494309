// Checked script -> text: what the analyzer writes. The text is in canonical
// form (hal fmt leaves it as it is) and reads back, through parse and check,
// to the same values: numbers are written in their shortest form that
// round-trips exactly, displacements with their sign, durations in frames
// ("12f") when whole, and otherwise in seconds (then exact to rounding).
// Flat scripts only (layers, imports and pairs are not written): holds as
// "H 30f", a stated duration as a 'duration' line when the action has no
// quantitative track (otherwise it is the tracks' own); the version line is
// the script's.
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
