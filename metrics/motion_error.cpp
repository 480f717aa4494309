#include "metrics/motion_error.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/forward_kinematics.hpp"

namespace hal::metrics {

MotionError motion_error(const runtime::Motion& capture, std::span<const analyzer::Curve> curves,
                         const runtime::Clip& reconstructed) {
    const runtime::Clip& clip = capture.clip;
    MotionError r;
    r.frames = std::min(reconstructed.frames, clip.frames);
    double angle_sum = 0;
    std::size_t angle_count = 0;
    for (const analyzer::Curve& curve : curves) {
        DofError e{curve.dof.joint + "." + curve.dof.channel_name, curve.dof.kind, 0, 0};
        double sum = 0;
        for (std::size_t f = 0; f < r.frames; ++f) {
            double d = std::abs(reconstructed.at(f, curve.dof.column) - curve.values[f]);
            sum += d;
            e.max = std::max(e.max, d);
        }
        e.mean = r.frames ? sum / static_cast<double>(r.frames) : 0;
        if (e.kind == checked::ChannelKind::rotation) {
            angle_sum += sum;
            angle_count += r.frames;
            r.max_angle = std::max(r.max_angle, e.max);
        }
        r.dofs.push_back(std::move(e));
    }
    r.mean_angle = angle_count ? angle_sum / static_cast<double>(angle_count) : 0;

    runtime::ForwardKinematics fk(capture.skeleton);
    runtime::Pose original, rebuilt;
    std::vector<double> distances;
    distances.reserve(r.frames * capture.skeleton.joints.size());
    for (std::size_t f = 0; f < r.frames; ++f) {
        fk.pose(clip.frame(f), original);
        fk.pose(reconstructed.frame(f), rebuilt);
        for (std::size_t j = 0; j < original.joints.size(); ++j)
            distances.push_back((original.joints[j] - rebuilt.joints[j]).norm());
    }
    if (!distances.empty()) {
        double sum = 0;
        for (double d : distances) sum += d;
        r.mean_position = sum / static_cast<double>(distances.size());
        r.max_position = *std::max_element(distances.begin(), distances.end());
        // the smallest distance with at least 99% of them at or below it
        std::size_t k = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(distances.size()))) - 1;
        std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k), distances.end());
        r.p99_position = distances[k];
    }
    r.height = runtime::skeleton_height(capture.skeleton);
    return r;
}

}  // namespace hal::metrics
