#include "measures/representative.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "analyzer/derivatives.hpp"

namespace hal::measures {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double degrees_per_radian = 180 / std::numbers::pi;

// Values at frames where `valid` is false, bridged linearly between the
// nearest valid frames (held beyond the first and the last). Contract: at
// least one valid frame.
void bridge(std::vector<double>& values, const std::vector<bool>& valid) {
    const std::size_t n = values.size();
    std::size_t previous = n;  // the last valid frame seen, n: none yet
    for (std::size_t k = 0; k < n; ++k) {
        if (!valid[k]) continue;
        if (previous == n) {
            for (std::size_t j = 0; j < k; ++j) values[j] = values[k];
        } else if (k > previous + 1) {
            double step = (values[k] - values[previous]) / static_cast<double>(k - previous);
            for (std::size_t j = previous + 1; j < k; ++j) values[j] = values[previous] + step * static_cast<double>(j - previous);
        }
        previous = k;
    }
    for (std::size_t j = previous + 1; j < n; ++j) values[j] = values[previous];
}

}  // namespace

ViewFunction external_function(const Camera& camera, const Trajectory& trajectory, double rate,
                               const CurvatureOptions& options) {
    const std::size_t n = trajectory.size();
    ViewFunction f;
    f.values.assign(n, nan);
    f.degenerate.assign(n, true);
    if (n == 0) return f;

    std::vector<double> x(n, 0), y(n, 0);
    std::vector<bool> in_front(n, false);
    bool any = false;
    for (std::size_t k = 0; k < n; ++k)
        if (std::optional<Eigen::Vector2d> p = camera.project(trajectory[k])) {
            x[k] = p->x();
            y[k] = p->y();
            in_front[k] = any = true;
        }
    if (!any) return f;
    bridge(x, in_front);
    bridge(y, in_front);
    if (options.lowpass) {
        x = analyzer::lowpass(x, rate, *options.lowpass);
        y = analyzer::lowpass(y, rate, *options.lowpass);
    }
    analyzer::Derivatives dx = analyzer::derivatives(x, rate), dy = analyzer::derivatives(y, rate);

    // mean image speed over the frames that have central differences
    std::size_t first = n >= 3 ? 1 : 0, last = n >= 3 ? n - 2 : n - 1;
    double sum = 0;
    for (std::size_t k = first; k <= last; ++k) sum += std::hypot(dx.velocity[k], dy.velocity[k]);
    const double mean_speed = sum / static_cast<double>(last - first + 1);
    const bool moves = mean_speed > 0;
    const double c = options.time_scale > 0 ? options.time_scale : mean_speed;

    for (std::size_t k = 0; k < n; ++k) {
        double x1 = dx.velocity[k], y1 = dy.velocity[k], x2 = dx.acceleration[k], y2 = dy.acceleration[k];
        double cross = x1 * y2 - y1 * x2;
        double speed2 = x1 * x1 + y1 * y1;
        bool degenerate = !in_front[k] || !moves;
        double value = nan;
        if (options.kind == CurvatureKind::spatio_temporal) {
            if (c > 0)
                value = std::sqrt(c * c * (x2 * x2 + y2 * y2) + cross * cross) / std::pow(speed2 + c * c, 1.5);
        } else {
            if (speed2 > 0) value = cross / std::pow(speed2, 1.5);
            if (!(std::sqrt(speed2) >= options.min_speed_ratio * mean_speed)) degenerate = true;
        }
        f.values[k] = value;
        f.degenerate[k] = degenerate || !std::isfinite(value);
    }
    return f;
}

ViewFunction internal_function(const Camera& camera, const Limb& limb, const AngleOptions& options) {
    const std::size_t n = limb.joint.size();
    ViewFunction f;
    f.values.assign(n, nan);
    f.degenerate.assign(n, true);
    double previous = nan;  // the last finite signed value, for unwrapping
    for (std::size_t k = 0; k < n; ++k) {
        std::optional<Eigen::Vector2d> a = camera.project(limb.proximal[k]), j = camera.project(limb.joint[k]),
                                       b = camera.project(limb.distal[k]);
        if (!a || !j || !b) continue;
        Eigen::Vector2d u = *a - *j, w = *b - *j;
        double z = camera.depth(limb.joint[k]);
        // |projected axis| over the image length of the same axis seen square
        // on at the joint's depth
        auto ratio = [&](const Eigen::Vector2d& image, const Eigen::Vector3d& axis) {
            double full = camera.focal_length * axis.norm() / z;
            return full > 0 ? image.norm() / full : 0.0;
        };
        bool degenerate = ratio(u, limb.proximal[k] - limb.joint[k]) < options.min_axis_ratio ||
                          ratio(w, limb.distal[k] - limb.joint[k]) < options.min_axis_ratio;
        double cross = u.x() * w.y() - u.y() * w.x(), dot = u.dot(w);
        if (u.norm() == 0 || w.norm() == 0) {
            f.degenerate[k] = true;
            continue;
        }
        double value;
        if (options.kind == AngleKind::interior) {
            value = std::atan2(std::abs(cross), dot) * degrees_per_radian;
            if (value < options.collinear_degrees || value > 180 - options.collinear_degrees) degenerate = true;
        } else {
            value = std::atan2(cross, dot) * degrees_per_radian;
            if (std::isfinite(previous)) value += 360 * std::round((previous - value) / 360);
            previous = value;
        }
        f.values[k] = value;
        f.degenerate[k] = degenerate;
    }
    return f;
}

std::optional<LimbJoints> limb_joints(const runtime::Skeleton& skeleton, std::string_view joint, std::string_view child) {
    int j = skeleton.find(joint);
    if (j < 0 || skeleton.joints[j].parent < 0) return std::nullopt;
    LimbJoints limb{skeleton.joints[j].parent, j, -1};
    std::vector<int> children;
    for (std::size_t k = 0; k < skeleton.joints.size(); ++k)
        if (skeleton.joints[k].parent == j) children.push_back(static_cast<int>(k));
    if (!child.empty()) {
        int c = skeleton.find(child);
        if (c < 0 || skeleton.joints[c].parent != j) return std::nullopt;
        limb.distal = c;
    } else if (children.size() == 1) {
        limb.distal = children[0];
    } else if (!children.empty() || !skeleton.joints[j].end_site) {
        return std::nullopt;
    }
    return limb;
}

Trajectory joint_trajectory(std::span<const runtime::Pose> poses, int joint) {
    Trajectory t;
    t.reserve(poses.size());
    for (const runtime::Pose& p : poses) t.push_back(p.joints.at(joint));
    return t;
}

Trajectory end_site_trajectory(const runtime::Skeleton& skeleton, std::span<const runtime::Pose> poses, int joint) {
    std::size_t index = 0;  // end sites are stored in joint order
    for (int k = 0; k < joint; ++k)
        if (skeleton.joints[k].end_site) ++index;
    Trajectory t;
    t.reserve(poses.size());
    for (const runtime::Pose& p : poses) t.push_back(p.end_sites.at(index));
    return t;
}

Limb limb_trajectories(const runtime::Skeleton& skeleton, std::span<const runtime::Pose> poses, const LimbJoints& limb) {
    return {joint_trajectory(poses, limb.proximal), joint_trajectory(poses, limb.joint),
            limb.distal >= 0 ? joint_trajectory(poses, limb.distal) : end_site_trajectory(skeleton, poses, limb.joint)};
}

}  // namespace hal::measures
