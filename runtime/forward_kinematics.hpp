// Forward kinematics: world position and rotation of every joint (and
// end site) on a frame, by the model in skeleton.hpp.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "runtime/clip.hpp"

namespace hal::runtime {

struct Pose {
    std::vector<Eigen::Vector3d> joints;     // one per skeleton joint
    std::vector<Eigen::Matrix3d> rotations;  // world rotation of each joint
    std::vector<Eigen::Vector3d> end_sites;  // one per joint with an end site, in joint order
};

class ForwardKinematics {
public:
    explicit ForwardKinematics(const Skeleton& skeleton);

    // The pose for one frame of channel values (skeleton.channel_count() of
    // them); nullptr gives the rest pose (every channel 0).
    void pose(const double* frame, Pose& out) const;

private:
    const Skeleton& skeleton_;
    std::vector<std::size_t> offsets_;
};

// Every frame's pose.
std::vector<Pose> poses(const Motion& motion);

// Size of the skeleton: the largest extent, over the three axes, of the box
// holding its rest pose (joints and end sites) — its height for a skeleton
// that rests standing, its span for one that rests in a T-pose or lying
// along an axis (Bandai). The scale that position tolerances are stated
// against.
double skeleton_height(const Skeleton& skeleton);

// The box holding the rest pose (joints and end sites): its size along X, Y
// and Z; zero for a skeleton without joints. Y is up (BVH and CMU's ASF), so
// extent.y() is the height a person standing in the rest pose has (hal info's
// "height"), and the larger of x and z its span across (a T-pose's arm span).
Eigen::Vector3d rest_extent(const Skeleton& skeleton);

}  // namespace hal::runtime
