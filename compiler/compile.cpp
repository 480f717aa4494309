#include "compiler/compile.hpp"

#include <algorithm>
#include <cmath>

namespace hal::compiler {

std::optional<Method> method_from_name(std::string_view name) {
    if (name == "paper") return Method::paper;
    if (name == "smooth") return Method::smooth;
    return std::nullopt;
}

std::string_view method_name(Method method) { return method == Method::paper ? "paper" : "smooth"; }

std::optional<Ends> ends_from_name(std::string_view name) {
    if (name == "rest") return Ends::rest;
    if (name == "free-translations") return Ends::free_translations;
    if (name == "free") return Ends::free;
    return std::nullopt;
}

std::string_view ends_name(Ends ends) {
    switch (ends) {
    case Ends::rest: return "rest";
    case Ends::free_translations: return "free-translations";
    case Ends::free: break;
    }
    return "free";
}

std::optional<std::size_t> column_of(const runtime::Skeleton& skeleton, const checked::Track& track, std::string& error) {
    int j = skeleton.find(track.joint);
    if (j < 0) {
        error = "no joint '" + track.joint + "' in the skeleton";
        return std::nullopt;
    }
    std::optional<runtime::ChannelType> type = runtime::channel_from_bvh_name(track.channel);
    if (!type) type = runtime::channel_from_asf_name(track.channel);
    const runtime::Joint& joint = skeleton.joints[static_cast<std::size_t>(j)];
    for (std::size_t c = 0; type && c < joint.channels.size(); ++c)
        if (joint.channels[c] == *type) return skeleton.channel_offsets()[static_cast<std::size_t>(j)] + c;
    error = "joint '" + track.joint + "' has no channel '" + track.channel + "'";
    return std::nullopt;
}

TrackCurve track_curve(const checked::Track& track, double script_rate, const CompileOptions& options,
                       std::vector<SynthesisNote>* notes) {
    if (track.form == checked::TrackForm::constant) {
        TrackCurve curve;
        curve.constant = track.initial;
        return curve;
    }
    if (options.method == Method::paper) return paper_curve(track, script_rate, options.paper, notes);
    SmoothOptions smooth = options.smooth;
    smooth.free_ends = options.ends == Ends::free ||
                       (options.ends == Ends::free_translations && track.kind == checked::ChannelKind::translation);
    return smooth_curve(track, script_rate, smooth, notes);
}

double action_seconds(const checked::Action& action, double script_rate) {
    for (const checked::Track& t : action.tracks)
        if (t.form == checked::TrackForm::quantitative) return t.total_frames() / script_rate;
    return action.frames ? *action.frames / script_rate : 0;  // a pose held that long, or a single frame
}

void sample(const TrackCurve& curve, double rate, std::size_t frames, double* out, std::size_t stride) {
    std::size_t piece = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        double t = static_cast<double>(f) / rate;
        if (curve.pieces.empty()) {
            out[f * stride] = curve.constant;
            continue;
        }
        while (piece + 1 < curve.pieces.size() && t >= curve.pieces[piece + 1].start) ++piece;
        const Piece& p = curve.pieces[piece];
        out[f * stride] = p.value(std::min(t - p.start, p.duration));
    }
}

double output_frames(const checked::Script& script, const checked::Action& action, const CompileOptions& options) {
    const double rate = options.rate > 0 ? options.rate : script.rate;
    return std::floor(action_seconds(action, script.rate) * rate + 1e-9) + 1;
}

runtime::Motion compile_action(const checked::Script& script, const checked::Action& action,
                               const runtime::Skeleton& skeleton, const CompileOptions& options,
                               std::vector<TrackNote>* notes) {
    const double rate = options.rate > 0 ? options.rate : script.rate;
    runtime::Motion motion{skeleton, {}};
    runtime::Clip& clip = motion.clip;
    clip.frame_time = 1 / rate;
    clip.frames = static_cast<std::size_t>(output_frames(script, action, options));
    clip.channels = skeleton.channel_count();
    clip.values.assign(clip.frames * clip.channels, 0.0);
    // rest values
    std::vector<std::size_t> offsets = skeleton.channel_offsets();
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
        for (std::size_t c = 0; c < skeleton.joints[j].channels.size(); ++c) {
            runtime::ChannelType type = skeleton.joints[j].channels[c];
            if (runtime::is_rotation(type)) continue;
            double rest = skeleton.joints[j].offset[static_cast<int>(runtime::axis_of(type))];
            for (std::size_t f = 0; f < clip.frames; ++f) clip.at(f, offsets[j] + c) = rest;
        }
    for (const checked::Track& track : action.tracks) {
        std::string error;
        std::optional<std::size_t> column = column_of(skeleton, track, error);
        if (!column) continue;  // contract: does not happen
        std::vector<SynthesisNote> track_notes;
        TrackCurve curve = track_curve(track, script.rate, options, &track_notes);
        sample(curve, rate, clip.frames, clip.values.data() + *column, clip.channels);
        if (notes)
            for (SynthesisNote& n : track_notes) notes->push_back({track.joint + "." + track.channel, std::move(n)});
    }
    return motion;
}

}  // namespace hal::compiler
