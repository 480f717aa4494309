#include "grammar/kineteme.hpp"

namespace hal {

std::optional<Kineteme> kineteme_from_char(char c) {
    switch (c) {
        case 'B': return Kineteme::B;
        case 'G': return Kineteme::G;
        case 'R': return Kineteme::R;
        case 'Y': return Kineteme::Y;
        case 'H': return Kineteme::H;
        default: return std::nullopt;
    }
}

char to_char(Kineteme k) {
    constexpr char letters[] = {'B', 'G', 'R', 'Y', 'H'};
    return letters[static_cast<int>(k)];
}

Transition classify(Kineteme from, Kineteme to) {
    if (from == to) return Transition::repeated;
    if (is_hold(to)) return speeds_up(from) ? Transition::cannot_stop : Transition::allowed;
    if (is_hold(from)) return speeds_up(to) ? Transition::allowed : Transition::cannot_start;
    bool velocity_flips = velocity_sign(from) != velocity_sign(to);
    bool acceleration_flips = acceleration_sign(from) != acceleration_sign(to);
    if (velocity_flips && acceleration_flips) return Transition::double_flip;
    // Velocity may only cross zero the way acceleration pushes it: from + to -
    // while acceleration is negative (G->R), from - to + while it is positive (Y->B).
    if (velocity_flips && acceleration_sign(from) * velocity_sign(from) > 0)
        return Transition::against_acceleration;
    return Transition::allowed;
}

std::string_view why_forbidden(Transition t) {
    switch (t) {
        case Transition::allowed:
        case Transition::repeated: return "";
        case Transition::against_acceleration: return "velocity cannot cross zero against its acceleration";
        case Transition::double_flip: return "velocity and acceleration cannot change sign at the same instant";
        case Transition::cannot_stop: return "a curve that is speeding up cannot come to rest";
        case Transition::cannot_start: return "motion from rest speeds up, it cannot start decelerating";
    }
    return "";
}

}  // namespace hal
