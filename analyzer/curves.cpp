#include "analyzer/curves.hpp"

#include <cassert>
#include <cmath>


namespace hal::analyzer {

std::vector<Dof> all_dofs(const runtime::Skeleton& skeleton) {
    std::vector<Dof> dofs;
    std::vector<std::size_t> offsets = skeleton.channel_offsets();
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
        const runtime::Joint& joint = skeleton.joints[j];
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
            runtime::ChannelType type = joint.channels[c];
            dofs.push_back({joint.name, type, std::string(skeleton.channel_name(type)),
                            runtime::is_rotation(type) ? checked::ChannelKind::rotation
                                                       : checked::ChannelKind::translation,
                            offsets[j] + c});
        }
    }
    return dofs;
}

// Each column is read and unwrapped on its own, with the rule of
// runtime::unwrap_rotations: a value moves by the whole turns that bring it
// within 180° of the previous frame's.
std::vector<Curve> curves_of(const runtime::Motion& motion, std::span<const Dof> dofs) {
    const runtime::Clip& clip = motion.clip;
    std::vector<Curve> curves;
    curves.reserve(dofs.size());
    for (const Dof& dof : dofs) {
        assert(dof.column < clip.channels);  // contract: a DOF of motion.skeleton
        Curve curve{dof, std::vector<double>(clip.frames)};
        std::vector<double>& v = curve.values;
        for (std::size_t f = 0; f < clip.frames; ++f) v[f] = clip.at(f, dof.column);
        if (dof.kind == checked::ChannelKind::rotation)
            for (std::size_t f = 1; f < clip.frames; ++f) {
                double step = v[f] - v[f - 1];
                if (step > 180 || step < -180) v[f] -= 360.0 * std::round(step / 360.0);
            }
        curves.push_back(std::move(curve));
    }
    return curves;
}

}  // namespace hal::analyzer
