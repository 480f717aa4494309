#include "runtime/forward_kinematics.hpp"

#include <algorithm>

namespace hal::runtime {

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton)
    : skeleton_(skeleton), offsets_(skeleton.channel_offsets()) {}

void ForwardKinematics::pose(const double* frame, Pose& out) const {
    const auto& joints = skeleton_.joints;
    out.joints.resize(joints.size());
    out.rotations.resize(joints.size());
    out.end_sites.clear();
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const Joint& joint = joints[j];
        Eigen::Vector3d translation = joint.offset;
        Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // per axis X, Y, Z
        if (frame) {
            const double* values = frame + offsets_[j];
            for (std::size_t c = 0; c < joint.channels.size(); ++c) {
                int axis = static_cast<int>(axis_of(joint.channels[c]));
                if (is_rotation(joint.channels[c])) angles[axis] = values[c];
                else translation[axis] = values[c];  // position channels replace the offset
            }
        }
        const RotationOrder& order = joint.rotation_order;
        Eigen::Vector3d ordered(angles[static_cast<int>(order.axes[0])], angles[static_cast<int>(order.axes[1])],
                                angles[static_cast<int>(order.axes[2])]);
        Eigen::Matrix3d local = joint.pre * rotation_matrix(order, ordered) * joint.pre.transpose();
        if (joint.parent < 0) {
            out.joints[j] = translation;
            out.rotations[j] = local;
        } else {
            out.joints[j] = out.joints[joint.parent] + out.rotations[joint.parent] * translation;
            out.rotations[j] = out.rotations[joint.parent] * local;
        }
        if (joint.end_site) out.end_sites.push_back(out.joints[j] + out.rotations[j] * *joint.end_site);
    }
}

std::vector<Pose> poses(const Motion& motion) {
    ForwardKinematics fk(motion.skeleton);
    std::vector<Pose> result(motion.clip.frames);
    for (std::size_t f = 0; f < motion.clip.frames; ++f) fk.pose(motion.clip.frame(f), result[f]);
    return result;
}

double skeleton_height(const Skeleton& skeleton) { return rest_extent(skeleton).maxCoeff(); }

Eigen::Vector3d rest_extent(const Skeleton& skeleton) {
    Pose rest;
    ForwardKinematics(skeleton).pose(nullptr, rest);
    if (rest.joints.empty()) return Eigen::Vector3d::Zero();
    Eigen::Vector3d lo = rest.joints[0], hi = rest.joints[0];
    auto extend = [&](const Eigen::Vector3d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    for (const auto& p : rest.joints) extend(p);
    for (const auto& p : rest.end_sites) extend(p);
    return hi - lo;
}

}  // namespace hal::runtime
