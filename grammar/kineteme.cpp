#include "grammar/kineteme.hpp"

namespace hal {

std::optional<Kineteme> kineteme_from_char(char c) {
    switch (c) {
        case 'B': return Kineteme::B;
        case 'G': return Kineteme::G;
        case 'R': return Kineteme::R;
        case 'Y': return Kineteme::Y;
        default: return std::nullopt;
    }
}

char to_char(Kineteme k) {
    constexpr char letters[] = {'B', 'G', 'R', 'Y'};
    return letters[static_cast<int>(k)];
}

Transition classify(Kineteme from, Kineteme to) {
    if (from == to) return Transition::repeated;
    bool velocity_flips = velocity_sign(from) != velocity_sign(to);
    bool acceleration_flips = acceleration_sign(from) != acceleration_sign(to);
    if (velocity_flips && acceleration_flips) return Transition::double_flip;
    // Velocity may only cross zero the way acceleration pushes it: from + to -
    // while acceleration is negative (G->R), from - to + while it is positive (Y->B).
    if (velocity_flips && acceleration_sign(from) * velocity_sign(from) > 0)
        return Transition::against_acceleration;
    return Transition::allowed;
}

}  // namespace hal
