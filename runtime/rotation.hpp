// Euler rotations with an explicit order. A RotationOrder lists three
// distinct axes in matrix-product order: {Z, X, Y} means R = Rz(a0)·Rx(a1)·Ry(a2)
// acting on column vectors — the BVH reading of "Zrotation Xrotation
// Yrotation". (Acclaim ASF "axis XYZ" applies X first: that is {Z, Y, X}.)
// Angles are in degrees.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace hal::runtime {

enum class Axis { X = 0, Y = 1, Z = 2 };

struct RotationOrder {
    std::array<Axis, 3> axes{Axis::Z, Axis::X, Axis::Y};

    // "ZXY" for {Z, X, Y}.
    std::string name() const;
    // From three distinct letters X/Y/Z (any case) in product order.
    static std::optional<RotationOrder> from_name(std::string_view letters);
    bool operator==(const RotationOrder&) const = default;
};

// The six orders, for tests and conversions.
const std::array<RotationOrder, 6>& all_rotation_orders();

Eigen::Matrix3d axis_rotation(Axis axis, double degrees);

// R = R(axes[0], angles[0]) · R(axes[1], angles[1]) · R(axes[2], angles[2]).
Eigen::Matrix3d rotation_matrix(const RotationOrder& order, const Eigen::Vector3d& angles_deg);

// The angles (degrees, per axis of `order`) with rotation_matrix(order, a) == r
// for a proper rotation r. The middle angle is in [-90, 90]; the others in
// (-180, 180]. At the singularity (middle angle ±90) the first angle is 0.
Eigen::Vector3d euler_angles(const RotationOrder& order, const Eigen::Matrix3d& r);

}  // namespace hal::runtime
