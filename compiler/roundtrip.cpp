#include "compiler/roundtrip.hpp"

#include <algorithm>
#include <cmath>

#include "grammar/script_writer.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::compiler {

analyzer::AnalyzeOptions roundtrip_analysis() {
    analyzer::AnalyzeOptions options;
    options.segments.min_swing = 0;
    options.segments.min_speed_swing = 0;
    return options;
}

double RoundTrip::atoms_per_dof_second() const {
    return dofs.empty() || seconds <= 0 ? 0 : static_cast<double>(atoms) / (static_cast<double>(dofs.size()) * seconds);
}

RoundTrip round_trip(const runtime::Motion& capture, std::span<const analyzer::Dof> dofs,
                     const analyzer::AnalyzeOptions& analysis, const CompileOptions& compile,
                     const analyzer::ScriptOrigin& origin) {
    std::vector<analyzer::Dof> every;
    if (dofs.empty()) {
        every = analyzer::all_dofs(capture.skeleton);
        dofs = every;
    }
    RoundTrip r;
    analyzer::Analysis a = analyzer::analyze(capture, dofs, analysis, origin);
    r.script = write_script(a.script);
    r.atoms = a.counts.atoms;
    const runtime::Clip& clip = capture.clip;
    r.seconds = static_cast<double>(clip.frames - 1) * clip.frame_time;

    // compiled at the capture's own rate, so that frame f meets frame f; DOFs
    // that were not analysed keep the capture's values
    CompileOptions options = compile;
    options.rate = clip.rate();
    const checked::Action& action = a.script.actions.front();
    r.compiled = compile_action(a.script, action, capture.skeleton, options);
    runtime::Clip& out = r.compiled.clip;
    const std::size_t frames = std::min(out.frames, clip.frames);
    std::vector<analyzer::Curve> curves = analyzer::curves_of(capture, dofs);
    std::vector<bool> analysed(clip.channels, false);
    for (const analyzer::Dof& d : dofs) analysed[d.column] = true;
    for (std::size_t f = 0; f < out.frames; ++f)
        for (std::size_t c = 0; c < clip.channels; ++c)
            if (!analysed[c]) out.at(f, c) = clip.at(std::min(f, clip.frames - 1), c);

    double angle_sum = 0;
    std::size_t angle_count = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const analyzer::Curve& curve = curves[i];
        DofError e{curve.dof.joint + "." + curve.dof.channel_name, curve.dof.kind,
                   action.tracks[i].atoms.size(), 0, 0};
        double sum = 0;
        for (std::size_t f = 0; f < frames; ++f) {
            double d = std::abs(out.at(f, curve.dof.column) - curve.values[f]);
            sum += d;
            e.max = std::max(e.max, d);
        }
        e.mean = frames ? sum / static_cast<double>(frames) : 0;
        if (e.kind == checked::ChannelKind::rotation) {
            angle_sum += sum;
            angle_count += frames;
            r.max_angle = std::max(r.max_angle, e.max);
        }
        r.dofs.push_back(e);
    }
    r.mean_angle = angle_count ? angle_sum / static_cast<double>(angle_count) : 0;

    runtime::ForwardKinematics fk_in(capture.skeleton), fk_out(r.compiled.skeleton);
    runtime::Pose p_in, p_out;
    double position_sum = 0;
    std::size_t position_count = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        fk_in.pose(clip.frame(f), p_in);
        fk_out.pose(out.frame(f), p_out);
        for (std::size_t j = 0; j < p_in.joints.size(); ++j) {
            double d = (p_in.joints[j] - p_out.joints[j]).norm();
            position_sum += d;
            r.max_position = std::max(r.max_position, d);
            ++position_count;
        }
    }
    r.mean_position = position_count ? position_sum / static_cast<double>(position_count) : 0;
    r.height = runtime::skeleton_height(capture.skeleton);
    return r;
}

}  // namespace hal::compiler
