#include "runtime/body_axes.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "runtime/forward_kinematics.hpp"
#include "runtime/mirror.hpp"

namespace hal::runtime {
namespace {

// The axis `v` lies on, when it lies on one exactly.
std::optional<int> axis_of_unit(const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a)
        if (std::abs(v[a]) == 1 && v[(a + 1) % 3] == 0 && v[(a + 2) % 3] == 0) return a;
    return std::nullopt;
}

}  // namespace

std::optional<BodyAxes> body_axes(const Skeleton& skeleton) {
    const auto& joints = skeleton.joints;
    const int count = static_cast<int>(joints.size());
    if (count == 0) return std::nullopt;
    std::string error;
    std::optional<MirrorMap> map = mirror_map(skeleton, {}, error);
    if (!map) return std::nullopt;
    std::optional<int> left_axis = axis_of_unit(map->normal);
    if (!left_axis) return std::nullopt;

    const Pose pose = rest_pose(skeleton);
    std::vector<Eigen::Vector3d> tips(count);  // a joint's end site, else the joint
    Eigen::Vector3d lo = pose.joints[0], hi = pose.joints[0];
    for (int j = 0, e = 0; j < count; ++j) {
        tips[j] = pose.joints[j];
        if (joints[j].end_site) tips[j] = pose.end_sites[e++];
        lo = lo.cwiseMin(pose.joints[j]).cwiseMin(tips[j]);
        hi = hi.cwiseMax(pose.joints[j]).cwiseMax(tips[j]);
    }
    const Eigen::Vector3d extent = hi - lo;
    const double size = extent.maxCoeff() > 0 ? extent.maxCoeff() : 1.0;

    // up: the longer of the two other axes, clearly
    int b = (*left_axis + 1) % 3, c = (*left_axis + 2) % 3;
    int up_axis = extent[b] >= extent[c] ? b : c, forward_axis = up_axis == b ? c : b;
    if (extent[up_axis] < 1.5 * extent[forward_axis]) return std::nullopt;

    std::vector<std::vector<int>> children(count);
    for (int j = 0; j < count; ++j)
        if (joints[j].parent >= 0) children[joints[j].parent].push_back(j);
    int hub = 0;
    while (children[hub].size() == 1) hub = children[hub].front();
    double spine = 0;
    for (int child : children[hub]) {
        if (map->partner[child] != child) continue;
        // its subtree: the joints whose chain of parents reaches it (parents come first)
        std::vector<bool> inside(count, false);
        inside[child] = true;
        double sum = 0;
        int n = 0;
        for (int j = child; j < count; ++j) {
            if (j != child && !(joints[j].parent >= 0 && inside[joints[j].parent])) continue;
            inside[j] = true;
            sum += pose.joints[j][up_axis] - pose.joints[hub][up_axis];
            ++n;
        }
        spine += sum / n;
    }
    if (std::abs(spine) <= 1e-6 * size) return std::nullopt;
    const double up_sign = spine > 0 ? 1.0 : -1.0;

    // forward: each side's lowest leaf's last bone (end site − joint, else joint − parent)
    const Eigen::Vector3d left = map->normal;
    int lowest[2] = {-1, -1};  // [0] left side, [1] right side
    for (int j = 0; j < count; ++j) {
        if (!children[j].empty() || joints[j].parent < 0 || map->partner[j] == j) continue;
        double side = left.dot(tips[j]) - map->offset;
        if (side == 0) continue;
        int& best = lowest[side > 0 ? 0 : 1];
        if (best < 0 || up_sign * tips[j][up_axis] < up_sign * tips[best][up_axis]) best = j;
    }
    double forward_sign = 0;
    for (int foot : lowest) {
        if (foot < 0) return std::nullopt;
        const Eigen::Vector3d& base = joints[foot].end_site ? pose.joints[foot] : pose.joints[joints[foot].parent];
        Eigen::Vector3d toe = tips[foot] - base;
        if (!(std::abs(toe[forward_axis]) > 0.25 * toe.norm())) return std::nullopt;
        double sign = toe[forward_axis] > 0 ? 1.0 : -1.0;
        if (forward_sign != 0 && sign != forward_sign) return std::nullopt;
        forward_sign = sign;
    }

    BodyAxes axes;
    axes.left = left;
    axes.up = up_sign * Eigen::Vector3d::Unit(up_axis);
    axes.forward = forward_sign * Eigen::Vector3d::Unit(forward_axis);
    axes.midline = map->offset;
    return axes;
}

}  // namespace hal::runtime
