// Bridges: the shortest legal kineteme word between two states of a DOF.
//
// A transition part ('then transition 0.4s') asks for one per DOF: from the
// state the DOF ends the previous part in to the state it starts the next
// one in, over the transition's duration, moving it by the difference of the
// two values. The word is the shortest that
//   - may follow the end state (after rest: B, R or H) and precede the start
//     state (before rest: G, Y or H), with every transition inside allowed;
//   - can add up to the displacement: a rising atom (B, G) for a rise, a
//     falling one (R, Y) for a fall, and for no change either a single hold
//     or both kinds;
// the first such word in the order B < G < R < Y < H, letter by letter.
//
// Durations: the transition's, shared equally (in whole frames when it is a
// whole number of frames at least as long as the word). Displacements: each
// moving atom first gets ½ v t, the distance covered when speeding up from
// rest (or slowing down to it) in its time t at the speed v, the largest of
// the two end atoms' mean speeds and the bridge's own mean speed |D| / T;
// then the atoms of one direction are scaled so that the sum is exactly D —
// those of D's direction grown (or those against it shrunk) when the first
// guess falls short, the others when it overshoots. Every displacement so has
// its kineteme's sign and is not zero, and the bridge checks like any track.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compose/part.hpp"
#include "grammar/checked.hpp"

namespace hal::compose {

// The kinetemes strictly between `from` and `to` (nullopt: at rest) that
// make the border legal, ignoring values: "" when it already is (or they
// are equal), else e.g. "B" for Y→G, "GR" for B→Y, "G" for B→rest.
std::string bridge_word(std::optional<Kineteme> from, std::optional<Kineteme> to);

// The bridge atoms from `from` to `to` over `frames` (> 0), as described
// above. Contract: values and velocities finite.
std::vector<checked::Atom> bridge(const EndState& from, const EndState& to, double frames);

}  // namespace hal::compose
