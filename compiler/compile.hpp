// Checked script -> motion: each track's curve (a synthesis method, one
// quartic per atom), sampled at the script's rate or any other, into a clip
// of the script's skeleton. DOFs the action does not name keep their rest
// value: 0 for rotations, the joint's offset for position channels (which
// replace the offset's axis, skeleton.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/paper_synthesis.hpp"
#include "compiler/smooth_synthesis.hpp"
#include "compiler/track_curve.hpp"
#include "grammar/checked.hpp"
#include "runtime/clip.hpp"

namespace hal::compiler {

enum class Method { paper, smooth };

std::optional<Method> method_from_name(std::string_view name);  // "paper", "smooth"
std::string_view method_name(Method method);

// The track ends of the smooth method (the paper method always imagines the
// missing neighbour, paper_synthesis.hpp): `rest` imagines it too — a track
// starts from rest before a first B or R and comes to rest after a last G or
// Y; `free` imposes nothing at the ends (SmoothOptions::free_ends);
// `free_translations`, the default, frees the ends of translation tracks
// only, since a capture cut in mid-stride does not start or stop travelling
// (docs/compiler.md, "Track ends", has the measurements).
enum class Ends { rest, free_translations, free };

std::optional<Ends> ends_from_name(std::string_view name);  // "rest", "free-translations", "free"
std::string_view ends_name(Ends ends);

struct CompileOptions {
    Method method = Method::smooth;  // docs/compiler.md says why
    double rate = 0;                 // frames per second of the output; 0: the script's
    PaperOptions paper;
    SmoothOptions smooth;            // smooth.free_ends is set per track from `ends`
    Ends ends = Ends::free_translations;
};

// A synthesis note with the track it is about ("lfemur.rx").
struct TrackNote {
    std::string track;
    SynthesisNote note;
};

// The clip column a track drives. On failure returns nullopt with `error`
// saying why ("no joint 'x' in the skeleton", "joint 'x' has no channel 'y'").
std::optional<std::size_t> column_of(const runtime::Skeleton& skeleton, const checked::Track& track, std::string& error);

// A quantitative or constant track's curve by options.method, with the ends
// options.ends gives it (contract: not qualitative).
TrackCurve track_curve(const checked::Track& track, double script_rate, const CompileOptions& options,
                       std::vector<SynthesisNote>* notes = nullptr);

// The action's duration in seconds: its quantitative tracks' common length
// (holds included); with none, its stated duration (Action::frames: a pose
// held that long, its constant tracks' values on every frame), or 0 when it
// states none. When both exist the checker has made them agree, and the
// tracks' total is what counts.
double action_seconds(const checked::Action& action, double script_rate);

// How many frames compile_action makes of `action`: floor(duration × rate)
// + 1 (rate: options.rate, or the script's when 0). A double, so that a huge
// script or rate is counted rather than overflowed: callers check it against
// a limit before compiling (hal compile --max-frames, default_max_frames).
double output_frames(const checked::Script& script, const checked::Action& action, const CompileOptions& options);

// The commands' limit on a compiled motion's frames (overridable with hal
// compile --max-frames): 1,000,000 frames, 2.3 hours at 120 fps, about 0.5 GB
// of samples for a 66-channel skeleton.
inline constexpr double default_max_frames = 1e6;

// Compiles `action` of `script` onto `skeleton`. Contract: every track is on
// the skeleton (column_of succeeds) and none is qualitative. The clip has
// floor(duration × rate) + 1 frames (duration: action_seconds), frame f at
// f / rate seconds: a pose-only action stated to last 240 frames at 120 fps
// gives 241 frames at the script's rate.
runtime::Motion compile_action(const checked::Script& script, const checked::Action& action,
                               const runtime::Skeleton& skeleton, const CompileOptions& options,
                               std::vector<TrackNote>* notes = nullptr);

// Samples `curve` at `frames` instants f / rate into out[f * stride].
void sample(const TrackCurve& curve, double rate, std::size_t frames, double* out, std::size_t stride);

}  // namespace hal::compiler
