#include "runtime/rotation.hpp"

#include <cmath>

namespace hal::runtime {
namespace {

constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

char letter(Axis a) { return "XYZ"[static_cast<int>(a)]; }

}  // namespace

std::string RotationOrder::name() const {
    return {letter(axes[0]), letter(axes[1]), letter(axes[2])};
}

std::optional<RotationOrder> RotationOrder::from_name(std::string_view letters) {
    if (letters.size() != 3) return std::nullopt;
    RotationOrder order;
    bool seen[3] = {false, false, false};
    for (int i = 0; i < 3; ++i) {
        char c = static_cast<char>(letters[i] & ~0x20);  // upper case
        if (c < 'X' || c > 'Z' || seen[c - 'X']) return std::nullopt;
        seen[c - 'X'] = true;
        order.axes[i] = static_cast<Axis>(c - 'X');
    }
    return order;
}

const std::array<RotationOrder, 6>& all_rotation_orders() {
    using A = Axis;
    static const std::array<RotationOrder, 6> orders = {{
        {{A::X, A::Y, A::Z}}, {{A::X, A::Z, A::Y}}, {{A::Y, A::X, A::Z}},
        {{A::Y, A::Z, A::X}}, {{A::Z, A::X, A::Y}}, {{A::Z, A::Y, A::X}},
    }};
    return orders;
}

Eigen::Matrix3d axis_rotation(Axis axis, double degrees) {
    Eigen::Vector3d unit = Eigen::Vector3d::Zero();
    unit[static_cast<int>(axis)] = 1;
    return Eigen::AngleAxisd(degrees / degrees_per_radian, unit).toRotationMatrix();
}

Eigen::Matrix3d rotation_matrix(const RotationOrder& order, const Eigen::Vector3d& a) {
    return axis_rotation(order.axes[0], a[0]) * axis_rotation(order.axes[1], a[1]) *
           axis_rotation(order.axes[2], a[2]);
}

// For R = R_i(a)·R_j(b)·R_k(c) with (i, j, k) a permutation of the axes and
// s = +1 for an even permutation, -1 for an odd one:
//   R(i,k) = s·sin b,  R(j,k) = -s·cos b·sin a,  R(k,k) = cos a·cos b,
//   R(i,j) = -s·cos b·sin c,  R(i,i) = cos b·cos c.
Eigen::Vector3d euler_angles(const RotationOrder& order, const Eigen::Matrix3d& r) {
    int i = static_cast<int>(order.axes[0]);
    int j = static_cast<int>(order.axes[1]);
    int k = static_cast<int>(order.axes[2]);
    double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    double sin_b = std::clamp(s * r(i, k), -1.0, 1.0);
    double b = std::asin(sin_b);
    double a, c;
    if (std::abs(sin_b) < 1 - 1e-12) {
        a = std::atan2(-s * r(j, k), r(k, k));
        c = std::atan2(-s * r(i, j), r(i, i));
    } else {
        // gimbal lock: only a ± c is defined; take a = 0, so R = R_j(b)·R_k(c)
        // and row j of R is row j of R_k(c): R(j,i) = s·sin c, R(j,j) = cos c
        a = 0;
        c = std::atan2(s * r(j, i), r(j, j));
    }
    return Eigen::Vector3d(a, b, c) * degrees_per_radian;
}

}  // namespace hal::runtime
