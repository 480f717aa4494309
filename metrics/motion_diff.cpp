#include "metrics/motion_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runtime/forward_kinematics.hpp"
#include "runtime/unwrap.hpp"

namespace hal::metrics {
namespace {

using runtime::ChannelType;
using runtime::Joint;
using runtime::Skeleton;

std::string parent_name(const Skeleton& s, const Joint& j) {
    return j.parent < 0 ? std::string() : s.joints[static_cast<std::size_t>(j.parent)].name;
}

bool has_channel(const Joint& j, ChannelType t) { return std::find(j.channels.begin(), j.channels.end(), t) != j.channels.end(); }

bool has_rotation(const Joint& j) { return std::any_of(j.channels.begin(), j.channels.end(), runtime::is_rotation); }

// The joint's rotation order restricted to the axes it has rotation
// channels for ("ZX" for Zrotation and Xrotation in ZXY order): a missing
// axis's angle is 0 wherever the order puts it.
std::string turn_order(const Joint& j) {
    static constexpr char letters[] = {'X', 'Y', 'Z'};
    std::string order;
    for (runtime::Axis axis : j.rotation_order.axes) {
        auto rotates = [axis](ChannelType t) { return runtime::is_rotation(t) && runtime::axis_of(t) == axis; };
        if (std::any_of(j.channels.begin(), j.channels.end(), rotates)) order += letters[static_cast<int>(axis)];
    }
    return order;
}

// What differs between joint `ja` of a and its namesake `jb` of b, or "".
std::string joint_mismatch(const Skeleton& a, const Joint& ja, const Skeleton& b, const Joint& jb, std::string_view an,
                           std::string_view bn) {
    const std::string pa = parent_name(a, ja), pb = parent_name(b, jb);
    if (pa != pb) {
        if (pa.empty()) return fmt::format("joint '{}' is the root in {}, a child of '{}' in {}", ja.name, an, pb, bn);
        if (pb.empty()) return fmt::format("joint '{}' is a child of '{}' in {}, the root in {}", ja.name, pa, an, bn);
        return fmt::format("joint '{}' is a child of '{}' in {}, of '{}' in {}", ja.name, pa, an, pb, bn);
    }
    for (ChannelType t : ja.channels)
        if (!has_channel(jb, t))
            return fmt::format("joint '{}' has channel {} in {}, not in {}", ja.name, a.channel_name(t), an, bn);
    for (ChannelType t : jb.channels)
        if (!has_channel(ja, t))
            return fmt::format("joint '{}' has channel {} in {}, not in {}", ja.name, b.channel_name(t), bn, an);
    if (const std::string oa = turn_order(ja), ob = turn_order(jb); oa != ob)
        return fmt::format("joint '{}' turns in {} order in {}, {} in {}: its angles are not comparable", ja.name, oa, an,
                           ob, bn);
    if (has_rotation(ja) && (ja.pre - jb.pre).cwiseAbs().maxCoeff() > 1e-9)
        return fmt::format("joint '{}' turns about other axes (ASF axis) in {} than in {}: its angles are not comparable",
                           ja.name, bn, an);
    return {};
}

}  // namespace

SkeletonMatch match_skeletons(const Skeleton& a, const Skeleton& b, std::string_view an, std::string_view bn) {
    SkeletonMatch m;
    std::vector<int> namesakes;
    for (const Joint& ja : a.joints) {
        int k = b.find(ja.name);
        if (k < 0) {
            m.mismatch = fmt::format("joint '{}' of {} is not in {}", ja.name, an, bn);
            return m;
        }
        m.mismatch = joint_mismatch(a, ja, b, b.joints[static_cast<std::size_t>(k)], an, bn);
        if (!m.mismatch.empty()) return m;
        namesakes.push_back(k);
    }
    for (const Joint& jb : b.joints)
        if (a.find(jb.name) < 0) {
            m.mismatch = fmt::format("joint '{}' of {} is not in {}", jb.name, bn, an);
            return m;
        }
    const std::vector<std::size_t> b_offsets = b.channel_offsets();
    const double tolerance = 1e-6 * runtime::skeleton_height(a);
    for (std::size_t i = 0; i < a.joints.size(); ++i) {
        const Joint& ja = a.joints[i];
        const std::size_t k = static_cast<std::size_t>(namesakes[i]);
        const Joint& jb = b.joints[k];
        for (ChannelType t : ja.channels) {
            auto at = std::find(jb.channels.begin(), jb.channels.end(), t);
            m.columns.push_back(b_offsets[k] + static_cast<std::size_t>(at - jb.channels.begin()));
        }
        // a position channel replaces its axis of the offset: that axis is not the bone's
        Eigen::Vector3d difference = ja.offset - jb.offset;
        for (ChannelType t : ja.channels)
            if (!runtime::is_rotation(t)) difference[static_cast<int>(runtime::axis_of(t))] = 0;
        const double distance = difference.norm();
        if (distance > tolerance) {
            if (m.offsets_differ++ == 0) m.first_offset = ja.name;
            m.max_offset = std::max(m.max_offset, distance);
        }
    }
    return m;
}

runtime::Clip align_columns(const runtime::Clip& clip, const SkeletonMatch& match) {
    runtime::Clip out;
    out.frame_time = clip.frame_time;
    out.frames = clip.frames;
    out.channels = match.columns.size();
    out.values.resize(out.frames * out.channels);
    for (std::size_t f = 0; f < out.frames; ++f)
        for (std::size_t c = 0; c < out.channels; ++c) out.at(f, c) = clip.at(f, match.columns[c]);
    return out;
}

bool same_rate(double frame_time_a, double frame_time_b) {
    return std::abs(frame_time_a - frame_time_b) <= 1e-5 * std::max(frame_time_a, frame_time_b);
}

runtime::Clip resample(const runtime::Skeleton& skeleton, const runtime::Clip& clip, double frame_time) {
    constexpr double snap = 1e-9;  // of a source frame
    runtime::Clip source = clip;
    runtime::unwrap_rotations(skeleton, source);
    const double step = frame_time / clip.frame_time;  // source frames per output frame
    const double last = static_cast<double>(clip.frames - 1);
    std::size_t frames = static_cast<std::size_t>(std::floor(last / step + snap)) + 1;
    while (frames > 1 && static_cast<double>(frames - 1) * step > last + snap) --frames;
    runtime::Clip out;
    out.frame_time = frame_time;
    out.frames = frames;
    out.channels = clip.channels;
    out.values.resize(frames * clip.channels);
    for (std::size_t k = 0; k < frames; ++k) {
        const double s = static_cast<double>(k) * step;
        double whole = std::floor(s);
        double u = s - whole;
        if (u > 1 - snap) {
            whole += 1;
            u = 0;
        } else if (u < snap) {
            u = 0;
        }
        std::size_t i = std::min(static_cast<std::size_t>(whole), clip.frames - 1);
        if (i == clip.frames - 1) u = 0;
        for (std::size_t c = 0; c < clip.channels; ++c) {
            const double v0 = source.at(i, c);
            out.at(k, c) = u == 0 ? v0 : v0 + (source.at(i + 1, c) - v0) * u;
        }
    }
    return out;
}

MotionDiff diff_motions(const runtime::Motion& a, const runtime::Motion& b, std::span<const analyzer::Dof> dofs) {
    const SkeletonMatch match = match_skeletons(a.skeleton, b.skeleton);
    MotionDiff d;
    runtime::Motion ma{a.skeleton, a.clip};
    runtime::Clip cb = align_columns(b.clip, match);
    d.frame_time = ma.clip.frame_time;
    if (!same_rate(ma.clip.frame_time, cb.frame_time)) {
        if (ma.clip.frame_time < cb.frame_time) {
            ma.clip = resample(a.skeleton, ma.clip, cb.frame_time);
            d.resampled = MotionDiff::Resampled::a;
            d.frame_time = cb.frame_time;
        } else {
            cb = resample(a.skeleton, cb, ma.clip.frame_time);
            d.resampled = MotionDiff::Resampled::b;
        }
    }
    d.frames_a = ma.clip.frames;
    d.frames_b = cb.frames;
    const std::size_t frames = std::min(d.frames_a, d.frames_b);
    for (runtime::Clip* clip : {&ma.clip, &cb}) {
        clip->frames = frames;
        clip->values.resize(frames * clip->channels);
    }

    const std::vector<analyzer::Dof> all = analyzer::all_dofs(a.skeleton);
    const std::vector<analyzer::Curve> curves = analyzer::curves_of(ma, all);
    std::vector<bool> compared(all.size(), dofs.empty());
    for (const analyzer::Dof& dof : dofs) compared[dof.column] = true;
    for (const analyzer::Curve& curve : curves) {
        const std::size_t c = curve.dof.column;
        for (std::size_t f = 0; f < frames; ++f) {
            double& value = cb.at(f, c);
            if (!compared[c]) value = ma.clip.at(f, c);
            else if (curve.dof.kind == checked::ChannelKind::rotation)
                value -= 360.0 * std::round((value - curve.values[f]) / 360.0);
        }
    }
    std::vector<analyzer::Curve> selected;
    if (dofs.empty()) {
        selected = curves;
    } else {
        for (const analyzer::Dof& dof : dofs) selected.push_back(curves[dof.column]);
    }
    d.error = motion_error(ma, selected, cb);
    return d;
}

}  // namespace hal::metrics
