// Forward kinematics throughput on a 31-joint skeleton (the CMU ASF layout:
// a root with 6 channels, 30 bones with up to 3 rotations and an axis
// pre-rotation each), in frames per second.
#include <benchmark/benchmark.h>

#include <random>

#include "runtime/forward_kinematics.hpp"

namespace {

using namespace hal::runtime;

Motion cmu_like_motion(std::size_t frames) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(-60, 60), unit(-1, 1);
    Motion m;
    Joint root;
    root.name = "root";
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                     ChannelType::Xrotation, ChannelType::Yrotation, ChannelType::Zrotation};
    root.rotation_order = *RotationOrder::from_name("ZYX");
    m.skeleton.joints.push_back(root);
    for (int b = 1; b <= 30; ++b) {
        Joint j;
        j.name = "bone" + std::to_string(b);
        j.parent = b <= 5 ? b - 1 : (b - 1) / 2;  // a spine, then branching limbs
        j.offset = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 5;
        j.channels = {ChannelType::Xrotation, ChannelType::Yrotation, ChannelType::Zrotation};
        j.rotation_order = *RotationOrder::from_name("ZYX");
        j.pre = rotation_matrix(j.rotation_order, {angle(rng), angle(rng), angle(rng)});
        if (b > 20) j.end_site = Eigen::Vector3d(1, 0, 0);
        m.skeleton.joints.push_back(j);
    }
    m.clip.channels = m.skeleton.channel_count();
    m.clip.frames = frames;
    for (std::size_t i = 0; i < frames * m.clip.channels; ++i) m.clip.values.push_back(angle(rng));
    return m;
}

void BM_ForwardKinematics31Joints(benchmark::State& state) {
    Motion m = cmu_like_motion(1000);
    ForwardKinematics fk(m.skeleton);
    Pose pose;
    for (auto _ : state) {
        for (std::size_t f = 0; f < m.clip.frames; ++f) {
            fk.pose(m.clip.frame(f), pose);
            benchmark::DoNotOptimize(pose.joints.data());
        }
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * m.clip.frames));
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations() * m.clip.frames),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ForwardKinematics31Joints)->Unit(benchmark::kMillisecond);

}  // namespace
