#include "measures/camera_ring.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace hal::measures {

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& p) const {
    Eigen::Vector3d q = p - centre;
    double z = q.dot(forward);
    if (!(z > 0)) return std::nullopt;
    return Eigen::Vector2d(focal_length * q.dot(right) / z, focal_length * q.dot(up) / z);
}

Camera look_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
               double focal_length) {
    Camera c;
    c.centre = centre;
    c.forward = (target - centre).normalized();
    c.right = c.forward.cross(up).normalized();
    c.up = c.right.cross(c.forward);
    c.focal_length = focal_length;
    return c;
}

Box bounding_box(std::span<const Trajectory> trajectories) {
    Box box{Eigen::Vector3d::Constant(INFINITY), Eigen::Vector3d::Constant(-INFINITY)};
    for (const Trajectory& t : trajectories)
        for (const Eigen::Vector3d& p : t) {
            box.lo = box.lo.cwiseMin(p);
            box.hi = box.hi.cwiseMax(p);
        }
    return box;
}

CameraRing camera_ring(const Eigen::Vector3d& target, double extent, const CameraRingOptions& options) {
    CameraRing ring;
    ring.target = target;
    ring.up = options.up.normalized();
    Eigen::Index least = 0;
    ring.up.cwiseAbs().minCoeff(&least);  // the first of equal minima
    Eigen::Vector3d axis = Eigen::Vector3d::Unit(least);
    ring.e1 = (axis - axis.dot(ring.up) * ring.up).normalized();
    ring.e2 = ring.up.cross(ring.e1);
    ring.radius = options.radius > 0 ? options.radius : 3 * extent;
    ring.height = options.height;
    for (std::size_t i = 0; i < options.count; ++i) {
        double degrees = options.start_degrees + 360.0 * static_cast<double>(i) / static_cast<double>(options.count);
        double theta = degrees * std::numbers::pi / 180;
        Eigen::Vector3d centre =
            target + ring.radius * (std::cos(theta) * ring.e1 + std::sin(theta) * ring.e2) + ring.height * ring.up;
        ring.cameras.push_back(look_at(centre, target, ring.up, options.focal_length));
        ring.angles_degrees.push_back(degrees);
    }
    return ring;
}

CameraRing camera_ring(std::span<const Trajectory> trajectories, const CameraRingOptions& options) {
    Box box = bounding_box(trajectories);
    return camera_ring(box.centre(), box.largest_extent(), options);
}

std::vector<std::optional<Eigen::Vector2d>> project(const Camera& camera, const Trajectory& trajectory) {
    std::vector<std::optional<Eigen::Vector2d>> images;
    images.reserve(trajectory.size());
    for (const Eigen::Vector3d& p : trajectory) images.push_back(camera.project(p));
    return images;
}

}  // namespace hal::measures
