// The value composition computes with: a *part*, a flat set of tracks that
// lasts a known time (or is a timeless pose), and the operations of the
// notation's composition on it — sequence, repeat, phase, mirror, time and
// amplitude scaling, layers. Every operation is exact and deterministic (the
// same atoms as writing the result by hand), and none reads source text: a
// problem comes back as a Problem naming the DOF and the values, and the
// expander (expand.hpp) turns it into a diagnostic at the place it was
// written.
//
// A part's tracks are quantitative (holds allowed) or constant; DOFs are
// matched by joint and channel, the channel's letter case ignored (BVH
// channel names are case-insensitive). Values agree within value_tolerance
// (degrees or length units) and durations within frame_tolerance.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/checked.hpp"

namespace hal::compose {

inline constexpr double value_tolerance = 1e-6;
inline constexpr double frame_tolerance = 1e-6;

struct Part {
    std::optional<double> frames;       // nullopt: a timeless pose (constant tracks only)
    std::vector<checked::Track> tracks;  // quantitative or constant
};

// What went wrong, for one DOF. The expander words it.
struct Problem {
    enum class Kind {
        value_jump,       // join: the next part starts elsewhere than the last ended (left, right values)
        bad_transition,   // join or loop: left kineteme -> right kineteme is forbidden
        cannot_hold,      // the DOF moves at a part's end, and the next part does not mention it
        cannot_start,     // the DOF rests before a part that starts it decelerating (G or Y)
        loop_open,        // repeat / phase: the DOF ends elsewhere than it starts
        not_in_part,      // amplitude names a DOF the part does not have (dof)
        no_mirror,        // mirror has no rule for the DOF (why)
        layer_overlap,    // the DOF is in two layers (left_index, right_index)
        layer_duration,   // layers last differently (left_value, right_value frames of layers left_index, right_index)
    };
    Kind kind;
    std::string dof;  // "joint.channel"
    double left_value = 0, right_value = 0;
    std::size_t left_index = 0, right_index = 0;
    std::optional<Kineteme> left, right;  // nullopt: at rest (a constant or a DOF not mentioned)
    std::string why;
};

// The DOF key of a track: "joint.channel" with the channel in lower case.
std::string dof_key(std::string_view joint, std::string_view channel);
std::string dof_name(const checked::Track& track);  // "joint.channel" as written

// A flat action's part: its tracks; lasting its quantitative tracks' total,
// or its stated duration, or timeless. Contract: a checked, flat action with
// no qualitative track.
Part part_of(const checked::Action& action);

// The flat action a part stands for: constant where a track only holds, a
// hold-only part's tracks constant, `frames` set when it has no quantitative
// track but a duration.
checked::Action action_of(const Part& part, std::string name);

// The value a DOF rests at when no part has moved it yet (the skeleton's rest
// pose); nullopt when unknown (then the first part that names the DOF sets it).
using RestValue = std::function<std::optional<double>(const checked::Track& track)>;

// ---- operations ------------------------------------------------------------

// a, then b. Per DOF: continuous value; kinetemes across the join allowed,
// or equal and merged; a DOF b does not mention holds its last value (so a
// must end it at rest: G, Y, H or constant), a DOF a does not mention rests
// at its rest value until b moves it (b must start it from rest: B, R, H or
// constant). Contract: both timed.
std::optional<Part> sequence(const Part& a, const Part& b, const RestValue& rest, std::vector<Problem>& problems);

// The loop check of a part played again from its end: each DOF ends where it
// starts, and its last kineteme may precede its first (or equals it: merged).
void check_loop(const Part& part, std::vector<Problem>& problems);

// `part` played `count` times. Contract: timed, count ≥ 1, check_loop clean.
Part repeat(const Part& part, std::size_t count);

// The cyclic part started `offset` frames into its cycle: every DOF's word
// rotated, an atom cut there split in two of its kineteme with the
// displacement shared in proportion to time (each half rounded to 12
// significant digits, so that it reads as written), values continuous. Contract:
// timed, check_loop clean, 0 ≤ offset < frames.
Part rotate(const Part& part, double offset);

struct MirrorRule {
    std::string joint, channel;  // the DOF's mirror image
    double sign = 1;             // value' = sign · value + shift
    double shift = 0;
};
using MirrorRules = std::function<std::optional<MirrorRule>(const checked::Track& track, std::string& why)>;

// Left and right exchanged: each track renamed to its image, its values
// mapped, and where the sign flips B↔R and G↔Y. Problems: no_mirror.
std::optional<Part> mirror(const Part& part, const MirrorRules& rules, std::vector<Problem>& problems);

// Every duration × factor (> 0). A timeless part stays timeless.
Part scale_time(const Part& part, double factor);

// Every displacement of the named DOFs (all when `dofs` is empty) × factor
// (> 0), initial values kept. Problems: not_in_part.
std::optional<Part> scale_amplitude(const Part& part, double factor, const std::vector<std::string>& dofs,
                                    std::vector<Problem>& problems);

// Parts played at once, on disjoint DOFs. Timed layers last alike; timeless
// ones take their time. Problems: layer_overlap, layer_duration (layers by
// index into `layers`).
std::optional<Part> layer(const std::vector<Part>& layers, std::vector<Problem>& problems);

// The state a DOF ends (or starts) a part in: its value and kineteme
// (nullopt: at rest) and its last (first) atom's mean velocity, per frame.
struct EndState {
    double value = 0;
    std::optional<Kineteme> kineteme;
    double velocity = 0;
};
std::optional<EndState> end_state(const Part& part, const checked::Track& like);
std::optional<EndState> start_state(const Part& part, const checked::Track& like);

}  // namespace hal::compose
