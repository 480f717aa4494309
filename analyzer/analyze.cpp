#include "analyzer/analyze.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "runtime/forward_kinematics.hpp"

namespace hal::analyzer {
namespace {

// The script's rate: the clip's, to 6 significant digits, so that a BVH
// Frame Time of 0.00833333 reads as rate 120.
double script_rate(double rate) { return std::stod(fmt::format("{:.6g}", rate)); }

std::string describe(const AnalyzeOptions& o) {
    std::string artifact = o.segments.unit == SegmentOptions::Unit::frames ? fmt::format("{:g}f", o.segments.artifact)
                                                                           : fmt::format("{:g}ms", o.segments.artifact);
    std::string holds = o.holds.speed > 0 ? fmt::format("; holds: speed < {:g} deg/s or {:g} of height/s for >= {}",
                                                        o.holds.speed, o.holds.speed * o.holds.height_per_degree, artifact)
                                          : "";
    std::string bound = std::isfinite(o.fidelity.mean) || std::isfinite(o.fidelity.max)
                            ? fmt::format(" while the error stays within mean {:g} deg, max {:g} deg", o.fidelity.mean, o.fidelity.max)
                            : "";
    std::string cutoff = o.cutoff.per_dof ? fmt::format("per DOF {:g} to {:g} Hz (meta cutoffs)", o.cutoff.min_hz, o.cutoff.max_hz)
                                          : fmt::format("{:g} Hz", o.lowpass.cutoff_hz);
    std::string glitches = o.glitches.rotation > 0 || o.glitches.translation > 0
                               ? fmt::format("glitches: one-frame spikes >= {:g} deg or {:g} of height repaired (meta glitches); ",
                                             o.glitches.rotation, o.glitches.translation)
                               : "";
    return fmt::format("{}lowpass {} (rolloff {:g}); artifacts: runs < {}, strokes < {:g} of range, speed bumps < {:g} "
                       "of peak speed{}{}; constant when range <= {:g} deg or {:g} of height; {} decimals",
                       glitches, cutoff, o.lowpass.rolloff, artifact, o.segments.min_swing, o.segments.min_speed_swing,
                       bound, holds, o.track.rotation_tolerance, o.track.translation_tolerance, o.track.decimals);
}

}  // namespace

AnalyzeOptions default_analysis() {
    AnalyzeOptions o;
    o.holds.speed = default_hold_speed;
    o.fidelity = default_fidelity;
    o.cutoff = default_cutoff_choice;
    o.glitches = default_glitches;
    return o;
}

AnalyzeOptions words_analysis() { return AnalyzeOptions{}; }

AnalyzeOptions paper_segmentation() {
    AnalyzeOptions o;
    o.segments.min_swing = 0;
    o.segments.min_speed_swing = 0;
    return o;
}

LowpassOptions lowpass_for(std::span<const double> curve, double rate, const AnalyzeOptions& options) {
    LowpassOptions o = options.lowpass;
    if (options.cutoff.per_dof) o.cutoff_hz = choose_cutoff(curve, rate, o.rolloff, options.cutoff);
    return o;
}

Analysis analyze(const runtime::Motion& motion, std::span<const Dof> dofs, const AnalyzeOptions& options,
                 const ScriptOrigin& origin) {
    std::vector<Dof> every;
    if (dofs.empty()) {
        every = all_dofs(motion.skeleton);
        dofs = every;
    }
    const double rate = motion.clip.rate();
    const double height = runtime::skeleton_height(motion.skeleton);

    Analysis result;
    checked::Script& script = result.script;
    script.rate = script_rate(rate);
    script.skeleton = origin.skeleton;
    if (!origin.source.empty()) script.meta.emplace_back("source", origin.source);
    script.meta.emplace_back("analysis", describe(options));
    checked::Action action;
    action.name = origin.action;

    SegmentOptions segment_options = options.segments;
    segment_options.min_displacement = std::max(segment_options.min_displacement, min_segment_displacement(options.track.decimals));
    for (Curve& curve : curves_of(motion, dofs)) {
        {
            const bool rotation = curve.dof.kind == checked::ChannelKind::rotation;
            const double threshold = rotation ? options.glitches.rotation : options.glitches.translation * height;
            if (threshold > 0)
                for (const Glitch& g : repair_glitches(curve.values, threshold))
                    result.glitches.push_back({action.tracks.size(), g});
        }
        const LowpassOptions lowpass_options = lowpass_for(curve.values, rate, options);
        result.cutoffs.push_back(lowpass_options.cutoff_hz);
        std::vector<double> filtered = lowpass(curve.values, rate, lowpass_options);
        double tolerance = curve.dof.kind == checked::ChannelKind::rotation ? options.track.rotation_tolerance
                                                                             : options.track.translation_tolerance * height;
        bool rotation = curve.dof.kind == checked::ChannelKind::rotation;
        segment_options.hold_speed = options.holds.speed * (rotation ? 1 : options.holds.height_per_degree * height);
        const double degree = rotation ? 1 : std::numbers::pi / 180 * height / 2;  // FidelityOptions
        segment_options.max_mean_error = options.fidelity.mean * degree;
        segment_options.max_error = options.fidelity.max * degree;
        std::vector<Segment> segments;
        auto [low, high] = std::minmax_element(filtered.begin(), filtered.end());
        if (filtered.size() >= 2 && *high - *low > tolerance) segments = segment(filtered, rate, segment_options);
        if (segments.size() == 1 && segments[0].kineteme == Kineteme::H) segments.clear();  // at rest throughout
        if (segments.empty()) {
            action.tracks.push_back(constant_track(curve.dof, filtered, options.track.decimals));
        } else {
            action.tracks.push_back(quantitative_track(curve.dof, filtered, segments, options.track.decimals));
            result.counts.atoms += segments.size();
            std::size_t holds = static_cast<std::size_t>(
                std::count_if(segments.begin(), segments.end(), [](const Segment& s) { return s.kineteme == Kineteme::H; }));
            result.counts.holds += holds;
            if (holds > 0) script.version = 2;
        }
        result.counts.samples += curve.values.size();
        ++result.counts.dofs;
    }
    if (!result.glitches.empty()) {  // what was repaired (glitches.hpp)
        std::string glitches;
        for (const Analysis::DofGlitch& g : result.glitches) {
            const checked::Track& t = action.tracks[g.track];
            glitches += fmt::format("{}{}.{} frame {} ({:+.4g})", glitches.empty() ? "" : ", ", t.joint, t.channel,
                                    g.glitch.frame, g.glitch.size);
        }
        script.meta.emplace_back("glitches", glitches);
    }
    if (options.cutoff.per_dof) {  // which cutoff each track was filtered with
        std::string cutoffs;
        for (std::size_t i = 0; i < action.tracks.size(); ++i)
            cutoffs += fmt::format("{}{}.{} {:g}", i ? ", " : "", action.tracks[i].joint, action.tracks[i].channel,
                                   result.cutoffs[i]);
        script.meta.emplace_back("cutoffs", cutoffs);
    }
    script.actions.push_back(std::move(action));
    return result;
}

}  // namespace hal::analyzer
