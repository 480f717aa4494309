// Mirroring helpers shared by the tests of runtime/mirror.hpp and of the
// notation's `mirror` (compose_mirror_test.cpp).
#pragma once

#include <Eigen/Core>

#include "runtime/mirror.hpp"
#include "runtime/skeleton.hpp"

namespace hal::test {

// `s` made symmetric by its own map: each right joint's offset (and end
// site) the reflection of its left partner's, each joint without partner
// moved onto the plane through 0 (so the symmetrized plane is at 0).
inline runtime::Skeleton symmetrized(const runtime::Skeleton& s, const runtime::MirrorMap& map) {
    runtime::Skeleton out = s;
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - 2 * map.normal * map.normal.transpose();
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        int k = map.partner[j];
        runtime::Joint& joint = out.joints[j];
        if (k == static_cast<int>(j)) {
            joint.offset = (joint.offset + m * joint.offset) / 2;
            if (joint.end_site) joint.end_site = Eigen::Vector3d((*joint.end_site + m * *joint.end_site) / 2);
        } else if (k > static_cast<int>(j)) {
            out.joints[k].offset = m * joint.offset;
            if (joint.end_site && out.joints[k].end_site) out.joints[k].end_site = Eigen::Vector3d(m * *joint.end_site);
        }
    }
    return out;
}

}  // namespace hal::test
