// Composition throughput (compose/), one thread:
//   BM_ExpandRepeat       compose::expand of 'play cycle repeat 10000', the
//                         cycle a 62-DOF action: every track of the
//                         analyzer's script of CMU 16_15.amc (a walk,
//                         $HAL_MOCAP_DIR or ../shared/mocap) made to loop —
//                         its atoms of about one gait cycle (132 frames),
//                         up to one whose kineteme may precede the first
//                         (classify), the falls scaled so that it closes, its
//                         time scaled to 132 frames — or,
//                         without the corpus, a generated 62-DOF cycle of the
//                         same shape; atoms/s (atoms of the expansion) and
//                         items/s (cycles, one per repeat);
//   BM_ExpandMirrored     the same with 'mirror phase 0.5' before the repeat;
//   BM_FrontEndComposed   parse + check + expand of a composed file (the
//                         cycle, its left/right side and its middle, and an
//                         action playing a walk of 20 cycles — the side, its
//                         mirror half a cycle later, the middle — faster, then
//                         through a transition and a hold into 20 slowed,
//                         scaled cycles): bytes/s of the text, atoms/s of the
//                         expansion.
// The expansion is the flat script hal compile synthesizes (hal expand).
// Run: build/bench/hal_bench_compose
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "analyzer/analyze.hpp"
#include "compose/expand.hpp"
#include "compose/program.hpp"
#include "compose/skeleton_facts.hpp"
#include "corpus/corpus.hpp"
#include "grammar/script_writer.hpp"
#include "runtime/mirror.hpp"

namespace {

using namespace hal;

constexpr double cycle_frames = 132;

struct Input {
    runtime::Skeleton skeleton;
    checked::Script cycle;  // "cycle", and its "side" and "middle" (input())
    std::string origin;
    std::size_t dofs = 0, atoms = 0;
};

// A track made to loop: its first atoms, as many as last at least `frames`
// and then as many more as it takes for the last one kept to be allowed to
// precede the first (classify: the word wraps around), rises and falls
// balanced, time scaled to `frames`. A constant track stays.
checked::Track looped(checked::Track t, double frames) {
    if (t.form != checked::TrackForm::quantitative) return t;
    std::size_t n = 0;
    double covered = 0;
    while (n < t.atoms.size() && (n < 2 || covered < frames)) covered += t.atoms[n++].frames;
    while (n < t.atoms.size()) {
        Transition wrap = classify(t.atoms[n - 1].kineteme, t.atoms[0].kineteme);
        if (wrap == Transition::allowed || wrap == Transition::repeated) break;
        ++n;
    }
    t.atoms.resize(n);
    double rise = 0, fall = 0;
    for (const checked::Atom& a : t.atoms) (a.displacement > 0 ? rise : fall) += std::fabs(a.displacement);
    Transition wrap = classify(t.atoms.back().kineteme, t.atoms.front().kineteme);
    if (rise == 0 || fall == 0 || (wrap != Transition::allowed && wrap != Transition::repeated)) {
        // no loop in the word: a plain cycle of its size instead
        double size = std::max(rise, fall);
        t.atoms = {{Kineteme::B, 1, size / 2},
                   {Kineteme::G, 1, size / 2},
                   {Kineteme::R, 1, -size / 2},
                   {Kineteme::Y, 1, -size / 2}};
        fall = rise = size;
    }
    double total = t.total_frames();
    for (checked::Atom& a : t.atoms) {
        if (a.displacement < 0) a.displacement *= rise / fall;
        a.frames *= frames / total;
    }
    t.word.clear();
    for (const checked::Atom& a : t.atoms) t.word.push_back(a.kineteme);
    return t;
}

std::optional<Input> from_corpus() {
    std::optional<runtime::Motion> motion = corpus::load_cmu_trial("16_15");
    if (!motion) return std::nullopt;
    analyzer::Analysis a = analyzer::analyze(*motion, {}, {}, {"cycle", "16_15.amc", "16.asf"});
    Input in{motion->skeleton, std::move(a.script), "a cycle from CMU 16_15.amc's analysis", 0, 0};
    for (checked::Track& t : in.cycle.actions.front().tracks) t = looped(t, cycle_frames);
    return in;
}

// 62 channels on a symmetric generated skeleton: a root with 3 positions
// and 3 rotations, a spine of 4 joints with 3 rotations, and two limbs (left
// and right) of 8 joints, 6 with 3 rotations and 2 with 2; random loopable
// words.
Input generated() {
    using runtime::ChannelType;
    Input in;
    auto add = [&](std::string name, int parent, Eigen::Vector3d offset, std::vector<ChannelType> channels) {
        runtime::Joint j;
        j.name = std::move(name);
        j.parent = parent;
        j.offset = offset;
        j.channels = std::move(channels);
        in.skeleton.joints.push_back(j);
        return static_cast<int>(in.skeleton.joints.size()) - 1;
    };
    const std::vector<ChannelType> rot = {ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    int parent = add("root", -1, {0, 0, 0},
                     {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition, ChannelType::Zrotation,
                      ChannelType::Xrotation, ChannelType::Yrotation});
    for (int i = 0; i < 4; ++i) parent = add("spine" + std::to_string(i), parent, {0, 1, 0}, rot);
    for (double side : {1.0, -1.0}) {
        int p = 0;
        for (int i = 0; i < 8; ++i)
            p = add((side > 0 ? "Left" : "Right") + std::string("Limb") + std::to_string(i), p,
                    {i == 0 ? side : 0.0, -1, 0},
                    i >= 6 ? std::vector<ChannelType>{ChannelType::Zrotation, ChannelType::Xrotation} : rot);
    }
    in.cycle.rate = 120;
    checked::Action action;
    action.name = "cycle";
    std::mt19937 rng(16015);
    const int successors[4][2] = {{1, 1}, {0, 2}, {3, 3}, {2, 0}};  // B G R Y
    for (const runtime::Joint& joint : in.skeleton.joints)
        for (ChannelType type : joint.channels) {
            checked::Track t;
            t.joint = joint.name;
            t.channel = std::string(runtime::bvh_name(type));
            t.kind = runtime::is_rotation(type) ? checked::ChannelKind::rotation : checked::ChannelKind::translation;
            t.initial = std::uniform_real_distribution<double>(-30, 30)(rng);
            int k = std::uniform_int_distribution<int>(0, 3)(rng);
            for (int left = 150; left > 0;) {
                int f = std::min(left, std::uniform_int_distribution<int>(8, 36)(rng));
                left -= f;
                Kineteme kin = static_cast<Kineteme>(k);
                t.atoms.push_back(
                    {kin, double(f), velocity_sign(kin) * std::uniform_real_distribution<double>(0.5, 20)(rng)});
                t.word.push_back(kin);
                k = successors[k][std::uniform_int_distribution<int>(0, 1)(rng)];
            }
            action.tracks.push_back(looped(std::move(t), cycle_frames));
        }
    in.cycle.actions.push_back(std::move(action));
    in.origin = "a generated 62-DOF cycle (no corpus under " + corpus::dir().string() + ")";
    return in;
}

// The cycle's tracks also split in two actions: "side", the DOFs of the
// first joint of each left/right pair (runtime/mirror.hpp), and "middle",
// those of the joints without a partner, so that a walk can be composed
// from one side, its mirror and the middle.
const Input& input() {
    static const Input in = [] {
        Input i = from_corpus().value_or(generated());
        i.cycle.skeleton.clear();
        i.cycle.version = 1;
        checked::Action& cycle = i.cycle.actions.front();
        cycle.name = "cycle";
        for (const checked::Track& t : cycle.tracks) i.atoms += t.atoms.size();
        i.dofs = cycle.tracks.size();
        std::string error;
        std::optional<runtime::MirrorMap> map = runtime::mirror_map(i.skeleton, {}, error);
        if (!map) throw std::runtime_error("the benchmark's skeleton does not mirror: " + error);
        checked::Action side{"side", {}}, middle{"middle", {}};
        for (const checked::Track& t : cycle.tracks) {
            int j = i.skeleton.find(t.joint), k = map->partner[static_cast<std::size_t>(j)];
            if (k == j)
                middle.tracks.push_back(t);
            else if (j < k)
                side.tracks.push_back(t);
        }
        i.cycle.actions.push_back(std::move(side));
        i.cycle.actions.push_back(std::move(middle));
        return i;
    }();
    return in;
}

// The cycle's text, with `head` (version 2 lines and actions) before it.
std::string script_text(const std::string& actions) {
    std::string cycle = write_script(input().cycle);
    std::string body = cycle.substr(cycle.find("\naction "));
    return "hal 2\nrate " + std::to_string(static_cast<int>(input().cycle.rate)) + "\n" + actions + body;
}

struct Loaded {
    compose::Program program;
    compose::SkeletonFacts facts;
};

std::unique_ptr<Loaded> load(const std::string& text) {
    auto l = std::make_unique<Loaded>();
    Diagnostics d;
    compose::ReadText none = [](const std::string&, std::string& error) -> std::optional<std::string> {
        error = "no imports here";
        return std::nullopt;
    };
    l->program = compose::load_program(SourceFile("bench.hal", text), none, d);
    l->facts = compose::skeleton_facts(&input().skeleton,
                                       l->program.main().script ? &*l->program.main().script : nullptr, true, d);
    if (d.has_errors()) throw std::runtime_error("the benchmark's script does not check: " + d.items().front().message);
    return l;
}

std::size_t atoms_of(const checked::Script& s) {
    std::size_t n = 0;
    for (const checked::Track& t : s.actions.front().tracks) n += t.atoms.size();
    return n;
}

void expand_repeat(benchmark::State& state, const std::string& modifiers) {
    const int repeats = 10000;
    std::unique_ptr<Loaded> l =
        load(script_text("\naction many\n  play cycle " + modifiers + "repeat " + std::to_string(repeats) + "\nend\n"));
    std::size_t atoms = 0, cycles = 0;
    for (auto _ : state) {
        Diagnostics d;
        std::optional<checked::Script> flat = compose::expand(l->program, "many", l->facts, d);
        if (!flat) {
            state.SkipWithError("expansion failed");
            return;
        }
        atoms += atoms_of(*flat);
        cycles += repeats;
        benchmark::DoNotOptimize(flat->actions.data());
    }
    state.counters["atoms/s"] = benchmark::Counter(static_cast<double>(atoms), benchmark::Counter::kIsRate);
    state.SetItemsProcessed(static_cast<int64_t>(cycles));
    state.SetLabel(input().origin + ", " + std::to_string(input().dofs) + " DOFs, " + std::to_string(input().atoms) +
                   " atoms a cycle, " + std::to_string(repeats) + " cycles");
}

void BM_ExpandRepeat(benchmark::State& state) { expand_repeat(state, ""); }
BENCHMARK(BM_ExpandRepeat)->Unit(benchmark::kMillisecond);

void BM_ExpandMirrored(benchmark::State& state) { expand_repeat(state, "mirror phase 0.5 "); }
BENCHMARK(BM_ExpandMirrored)->Unit(benchmark::kMillisecond);

void BM_FrontEndComposed(benchmark::State& state) {
    const std::string text = script_text(R"(
action routine
  play both speed 1.25
  then transition 0.5s
  then hold 0.25s
  then transition 0.5s
  then cycle speed 0.5 amplitude 0.8 repeat 20
end

action both
  play side repeat 20
  play side mirror phase 0.5 repeat 20
  play middle repeat 20
end
)");
    std::size_t bytes = 0, atoms = 0;
    for (auto _ : state) {
        Diagnostics d;
        compose::ReadText none = [](const std::string&, std::string&) -> std::optional<std::string> {
            return std::nullopt;
        };
        compose::Program program = compose::load_program(SourceFile("bench.hal", text), none, d);
        compose::SkeletonFacts facts = compose::skeleton_facts(
            &input().skeleton, program.main().script ? &*program.main().script : nullptr, true, d);
        std::optional<checked::Script> flat = compose::expand(program, "routine", facts, d);
        if (!flat) {
            state.SkipWithError(d.size() ? d.items().front().message.c_str() : "expansion failed");
            return;
        }
        bytes += text.size();
        atoms += atoms_of(*flat);
        benchmark::DoNotOptimize(flat->actions.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(bytes));
    state.counters["atoms/s"] = benchmark::Counter(static_cast<double>(atoms), benchmark::Counter::kIsRate);
    state.SetLabel(input().origin + ", " + std::to_string(text.size()) + " bytes");
}
BENCHMARK(BM_FrontEndComposed)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
