// The four kinetemes, the hold, and the transition rules between them: the
// alphabet and the grammar of one degree of freedom's word.
//
//   B: velocity +, acceleration +      G: velocity +, acceleration -
//   R: velocity -, acceleration -      Y: velocity -, acceleration +
//   H: a hold (notation 2): velocity 0 and acceleration 0 for a while
//
// A border changes exactly one sign, and velocity can only cross zero in the
// direction its acceleration pushes it: the six transitions B->G, G->B, G->R,
// R->Y, Y->R, Y->B are the only ones between moving states. A hold is reached
// when the velocity comes to zero while decelerating (G->H, Y->H: B and R are
// speeding up and cannot stop), and motion from rest speeds up (H->B, H->R:
// never G or Y). So ten transitions in all.
#pragma once

#include <optional>
#include <string_view>

namespace hal {

enum class Kineteme { B, G, R, Y, H };

std::optional<Kineteme> kineteme_from_char(char c);
char to_char(Kineteme k);

// +1, -1, or 0 for a hold.
inline int velocity_sign(Kineteme k) {
    return k == Kineteme::H ? 0 : k == Kineteme::B || k == Kineteme::G ? +1 : -1;
}
inline int acceleration_sign(Kineteme k) {
    return k == Kineteme::H ? 0 : k == Kineteme::B || k == Kineteme::Y ? +1 : -1;
}
inline bool is_hold(Kineteme k) { return k == Kineteme::H; }
// B and R: |velocity| grows. G and Y: it shrinks. A hold does neither.
inline bool speeds_up(Kineteme k) { return velocity_sign(k) * acceleration_sign(k) > 0; }

enum class Transition {
    allowed,
    repeated,             // the same kineteme twice: no border at all
    against_acceleration, // B->Y or R->G: velocity crosses zero against its acceleration
    double_flip,          // B->R, R->B, G->Y, Y->G: both signs change at one instant
    cannot_stop,          // B->H or R->H: a curve that is speeding up cannot come to rest
    cannot_start,         // H->G or H->Y: motion from rest speeds up, it cannot start decelerating
};

Transition classify(Kineteme from, Kineteme to);

// Why a transition is impossible, lower case ("" when it is allowed or
// repeated): e.g. "velocity and acceleration cannot change sign at the same
// instant".
std::string_view why_forbidden(Transition t);

}  // namespace hal
