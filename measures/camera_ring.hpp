// A circle of virtual pinhole cameras around a motion (the paper's
// view-invariance set-up): every camera looks at one target point, the
// centre of the axis-aligned box holding the motion's 3D trajectories, with
// the skeleton's vertical axis up.
//
// Geometry. Let u be the (unit) up axis, and e1, e2 the horizontal basis:
// e1 = the world axis least aligned with u (X first on a tie), made
// orthogonal to u; e2 = u × e1 (so e1, e2, u is right-handed: for u = Z this
// is X, Y, Z, the paper's v(θ) = [r cos θ + cx, r sin θ + cy, cz]; for the
// Y-up CMU/BVH data it is X, −Z, Y). Camera i of n sits at
//     centre_i = target + r (cos θ_i e1 + sin θ_i e2) + h u,
//     θ_i = start + 360° · i / n,
// and looks at the target.
//
// Camera frame and projection. forward = (target − centre) / |…|,
// right = forward × up / |…|, image up = right × forward. A world point p at
// depth z = (p − centre)·forward > 0 projects to
//     x = f (p − centre)·right / z,   y = f (p − centre)·image_up / z,
// image coordinates with the principal point (the image centre) at (0, 0),
// x to the right and y upward, in the focal length's unit (pixels when f is
// in pixels). Points with z <= 0 (behind the camera or in its plane) have no
// image: project() returns nullopt, and the measures mark those frames
// degenerate (representative.hpp).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace hal::measures {

// One 3D point per frame.
using Trajectory = std::vector<Eigen::Vector3d>;

struct Camera {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::UnitX();
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();        // image up, in the world
    Eigen::Vector3d forward = -Eigen::Vector3d::UnitZ();  // viewing direction
    double focal_length = 1500;

    // (p − centre)·forward: positive in front of the camera.
    double depth(const Eigen::Vector3d& p) const { return (p - centre).dot(forward); }
    // The image of p, or nullopt when depth(p) <= 0.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p) const;
};

// A camera at `centre` looking at `target`, with `up` projecting upward.
// Contract: target != centre, up not parallel to target − centre, focal > 0.
Camera look_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
               double focal_length);

struct Box {
    Eigen::Vector3d lo, hi;
    Eigen::Vector3d centre() const { return (lo + hi) / 2; }
    double largest_extent() const { return (hi - lo).maxCoeff(); }
};

// The axis-aligned box holding every point of every trajectory.
// Contract: at least one point.
Box bounding_box(std::span<const Trajectory> trajectories);

struct CameraRingOptions {
    std::size_t count = 8;        // cameras on the circle
    double radius = 0;            // circle radius; 0: 3 × the box's largest extent
    double height = 0;            // camera centres above the target along `up` (the paper: 0)
    double focal_length = 1500;   // image units per unit of (lateral offset / depth)
    double start_degrees = 0;     // θ of camera 0
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // the skeleton's vertical axis (CMU ASF/AMC, BVH: Y)
};

struct CameraRing {
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // unit
    Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = -Eigen::Vector3d::UnitZ();  // horizontal basis
    double radius = 0, height = 0;
    std::vector<Camera> cameras;       // camera i at θ_i
    std::vector<double> angles_degrees;  // θ_i
};

// The ring around `target`; `extent` stands for the box's largest extent
// when options.radius is 0. Contract: count >= 1, the radius used is > 0,
// up != 0, focal_length > 0.
CameraRing camera_ring(const Eigen::Vector3d& target, double extent, const CameraRingOptions& options = {});

// The ring around the box of `trajectories` (target: its centre).
CameraRing camera_ring(std::span<const Trajectory> trajectories, const CameraRingOptions& options = {});

// The images of a trajectory in one camera: nullopt where the point is not in
// front of it.
std::vector<std::optional<Eigen::Vector2d>> project(const Camera& camera, const Trajectory& trajectory);

}  // namespace hal::measures
