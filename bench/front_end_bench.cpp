// Throughput of the notation's front end: parse (text -> AST) and check
// (AST -> checked script) of a generated, valid ~10 MB script. Reported as
// bytes per second; run: build/bench/hal_bench_front_end
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdio>
#include <random>
#include <string>

#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"

namespace {

// Actions of 60 tracks, each 200 atoms of one gait-like cycle pattern with
// varied numbers, 8 atoms per line: the shape the analyzer writes.
std::string generated_script(std::size_t target_bytes) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> frames(3, 30), tenths(1, 400);
    const char cycle[] = {'B', 'G', 'R', 'Y'};
    std::string s = "hal 1\nrate 120\nskeleton \"skeletons/humanoid.bvh\"\nmeta source \"generated\"\n\n";
    for (int action = 0; s.size() < target_bytes; ++action) {
        s += "action a" + std::to_string(action) + "\n";
        std::vector<int> durations(200);
        for (int& d : durations) d = frames(rng);
        for (int track = 0; track < 60; ++track) {
            s += "  joint" + std::to_string(track) + ".Xrotation  -12.5 |";
            for (int k = 0; k < 200; ++k) {
                if (k && k % 8 == 0) s += "\n      |";
                char letter = cycle[k % 4];
                int t = tenths(rng);
                s += fmt::format("  {} {}f {}{}.{}", letter, durations[k], letter == 'B' || letter == 'G' ? '+' : '-',
                                 t / 10, t % 10);
            }
            s += "\n";
        }
        s += "end\n\n";
    }
    return s;
}

const std::string& script() {
    static const std::string text = generated_script(10'000'000);
    return text;
}

void BM_ParseAndCheck(benchmark::State& state) {
    hal::SourceFile file("bench.hal", script());
    for (auto _ : state) {
        hal::Diagnostics diagnostics;
        auto checked = hal::parse_and_check(file, diagnostics);
        benchmark::DoNotOptimize(checked);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * script().size()));
    state.counters["MB"] = static_cast<double>(script().size()) / 1e6;
}
BENCHMARK(BM_ParseAndCheck)->Unit(benchmark::kMillisecond);

void BM_Parse(benchmark::State& state) {
    hal::SourceFile file("bench.hal", script());
    for (auto _ : state) {
        hal::Diagnostics diagnostics;
        auto ast = hal::parse(file, diagnostics);
        benchmark::DoNotOptimize(ast);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * script().size()));
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);

void BM_Format(benchmark::State& state) {
    hal::SourceFile file("bench.hal", script());
    hal::Diagnostics diagnostics;
    auto ast = hal::parse(file, diagnostics);
    for (auto _ : state) benchmark::DoNotOptimize(hal::format(ast));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * script().size()));
}
BENCHMARK(BM_Format)->Unit(benchmark::kMillisecond);

}  // namespace

// The benchmark is only meaningful on a valid script: refuse to run otherwise.
int main(int argc, char** argv) {
    hal::SourceFile file("bench.hal", script());
    hal::Diagnostics diagnostics;
    if (!hal::parse_and_check(file, diagnostics)) {
        std::fprintf(stderr, "the generated script does not check (%zu diagnostics)\n", diagnostics.size());
        return 1;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
