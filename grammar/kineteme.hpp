// The four kinetemes and the transition rules between them: the alphabet and
// the grammar of one degree of freedom's word.
//
//   B: velocity +, acceleration +      G: velocity +, acceleration -
//   R: velocity -, acceleration -      Y: velocity -, acceleration +
//
// A border changes exactly one sign, and velocity can only cross zero in the
// direction its acceleration pushes it: the six transitions B->G, G->B, G->R,
// R->Y, Y->R, Y->B are the only ones.
#pragma once

#include <optional>
#include <string_view>

namespace hal {

enum class Kineteme { B, G, R, Y };

std::optional<Kineteme> kineteme_from_char(char c);
char to_char(Kineteme k);

inline int velocity_sign(Kineteme k) { return k == Kineteme::B || k == Kineteme::G ? +1 : -1; }
inline int acceleration_sign(Kineteme k) { return k == Kineteme::B || k == Kineteme::Y ? +1 : -1; }

enum class Transition {
    allowed,
    repeated,             // the same kineteme twice: no border at all
    against_acceleration, // B->Y or R->G: velocity crosses zero against its acceleration
    double_flip,          // B->R, R->B, G->Y, Y->G: both signs change at one instant
};

Transition classify(Kineteme from, Kineteme to);

}  // namespace hal
