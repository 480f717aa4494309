#include "runtime/unwrap.hpp"

#include <cmath>

namespace hal::runtime {

void unwrap_rotations(const Skeleton& skeleton, Clip& clip) {
    std::size_t c = 0;
    for (const Joint& joint : skeleton.joints)
        for (ChannelType type : joint.channels) {
            if (is_rotation(type))
                for (std::size_t f = 1; f < clip.frames; ++f) {
                    double previous = clip.at(f - 1, c);
                    double& value = clip.at(f, c);
                    value -= 360.0 * std::round((value - previous) / 360.0);
                }
            ++c;
        }
}

}  // namespace hal::runtime
