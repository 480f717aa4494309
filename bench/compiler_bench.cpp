// Compile throughput for a 62-DOF script: the analyzer's script of CMU
// 16_15.amc (a walk, $HAL_MOCAP_DIR or ../shared/mocap), or, when the corpus
// is absent, a generated 62-DOF script of the same shape (1,000 frames at
// 120 fps, ~22 frames an atom) on a generated skeleton. In output samples/s
// (frames × DOFs of the script), one thread:
//   BM_CompileAction/paper, /smooth  compile_action: every track's curve and
//                                    its sampling into a clip, at the script's rate;
//   BM_Curves/paper, /smooth         the synthesis alone (track_curve of
//                                    every track); also atoms/s;
//   BM_Sample/paper, /smooth         the sampling alone (sample() of curves
//                                    made beforehand) into a clip's columns.
// Run: build/bench/hal_bench_compiler
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "corpus/corpus.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hal;

struct Input {
    runtime::Skeleton skeleton;
    checked::Script script;
    std::string origin;  // what the script is
    std::size_t dofs = 0, frames = 0, atoms = 0;
};

std::optional<Input> from_corpus() {
    std::optional<runtime::Motion> motion = corpus::load_cmu_trial("16_15");
    if (!motion) return std::nullopt;
    analyzer::Analysis a = analyzer::analyze(*motion, {}, {}, {"clip_16_15", "16_15.amc", "16.asf"});
    return Input{motion->skeleton, std::move(a.script), "CMU 16_15.amc analysed with the defaults", 0, 0, 0};
}

// 62 channels: a root with 3 positions and 3 rotations, 18 joints with 3
// rotations, one with 2; one quantitative track each, random valid words.
Input generated() {
    using runtime::ChannelType;
    Input in;
    runtime::Joint root;
    root.name = "root";
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                     ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    in.skeleton.joints.push_back(root);
    for (int j = 1; j <= 19; ++j) {
        runtime::Joint joint;
        joint.name = "j" + std::to_string(j);
        joint.parent = j - 1;
        joint.offset = {0, 1, 0};
        joint.channels = {ChannelType::Zrotation, ChannelType::Xrotation};
        if (j < 19) joint.channels.push_back(ChannelType::Yrotation);
        in.skeleton.joints.push_back(joint);
    }
    in.script.rate = 120;
    checked::Action action;
    action.name = "generated";
    std::mt19937 rng(16015);
    const int successors[4][2] = {{1, 1}, {0, 2}, {3, 3}, {2, 0}};  // B G R Y
    const int total = 999;  // frames - 1
    for (const runtime::Joint& joint : in.skeleton.joints)
        for (ChannelType type : joint.channels) {
            checked::Track t;
            t.joint = joint.name;
            t.channel = std::string(runtime::bvh_name(type));
            t.kind = runtime::is_rotation(type) ? checked::ChannelKind::rotation : checked::ChannelKind::translation;
            t.initial = std::uniform_real_distribution<double>(-30, 30)(rng);
            int k = std::uniform_int_distribution<int>(0, 3)(rng);
            for (int left = total; left > 0;) {
                int f = std::min(left, std::uniform_int_distribution<int>(8, 36)(rng));
                left -= f;
                Kineteme kin = static_cast<Kineteme>(k);
                t.atoms.push_back({kin, double(f), velocity_sign(kin) * std::uniform_real_distribution<double>(0.5, 20)(rng)});
                t.word.push_back(kin);
                k = successors[k][std::uniform_int_distribution<int>(0, 1)(rng)];
            }
            action.tracks.push_back(std::move(t));
        }
    in.script.actions.push_back(std::move(action));
    in.origin = "a generated 62-DOF script (no corpus under " + corpus::dir().string() + ")";
    return in;
}

const Input& input() {
    static const Input in = [] {
        Input i = from_corpus().value_or(generated());
        const checked::Action& a = i.script.actions.front();
        i.dofs = a.tracks.size();
        i.frames = static_cast<std::size_t>(compiler::action_seconds(a, i.script.rate) * i.script.rate + 1e-9) + 1;
        for (const checked::Track& t : a.tracks) i.atoms += t.atoms.size();
        return i;
    }();
    return in;
}

compiler::CompileOptions options_of(compiler::Method method) {
    compiler::CompileOptions o;
    o.method = method;
    return o;
}

void label(benchmark::State& state) {
    const Input& in = input();
    state.SetLabel(in.origin + ", " +
                   std::to_string(in.dofs) + " DOFs, " + std::to_string(in.frames) + " frames, " + std::to_string(in.atoms) +
                   " atoms");
}

void BM_CompileAction(benchmark::State& state, compiler::Method method) {
    const Input& in = input();
    compiler::CompileOptions o = options_of(method);
    std::size_t samples = 0;
    for (auto _ : state) {
        runtime::Motion m = compiler::compile_action(in.script, in.script.actions.front(), in.skeleton, o);
        benchmark::DoNotOptimize(m.clip.values.data());
        samples += m.clip.frames * in.dofs;
    }
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
    label(state);
}
BENCHMARK_CAPTURE(BM_CompileAction, paper, compiler::Method::paper)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAction, smooth, compiler::Method::smooth)->Unit(benchmark::kMillisecond);

void BM_Curves(benchmark::State& state, compiler::Method method) {
    const Input& in = input();
    compiler::CompileOptions o = options_of(method);
    std::size_t samples = 0, atoms = 0;
    for (auto _ : state) {
        for (const checked::Track& t : in.script.actions.front().tracks) {
            compiler::TrackCurve c = compiler::track_curve(t, in.script.rate, o);
            benchmark::DoNotOptimize(c.pieces.data());
        }
        samples += in.frames * in.dofs;
        atoms += in.atoms;
    }
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
    state.counters["atoms/s"] = benchmark::Counter(static_cast<double>(atoms), benchmark::Counter::kIsRate);
    label(state);
}
BENCHMARK_CAPTURE(BM_Curves, paper, compiler::Method::paper)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Curves, smooth, compiler::Method::smooth)->Unit(benchmark::kMillisecond);

void BM_Sample(benchmark::State& state, compiler::Method method) {
    const Input& in = input();
    compiler::CompileOptions o = options_of(method);
    std::vector<compiler::TrackCurve> curves;
    for (const checked::Track& t : in.script.actions.front().tracks) curves.push_back(compiler::track_curve(t, in.script.rate, o));
    std::vector<double> clip(in.frames * in.dofs);
    std::size_t samples = 0;
    for (auto _ : state) {
        for (std::size_t c = 0; c < curves.size(); ++c) compiler::sample(curves[c], in.script.rate, in.frames, clip.data() + c, in.dofs);
        benchmark::DoNotOptimize(clip.data());
        benchmark::ClobberMemory();
        samples += in.frames * in.dofs;
    }
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
    label(state);
}
BENCHMARK_CAPTURE(BM_Sample, paper, compiler::Method::paper)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sample, smooth, compiler::Method::smooth)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
