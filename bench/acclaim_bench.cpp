// Throughput of the AMC reader (bytes per second of the whole file) on a
// generated ~20 MB AMC held in memory, over a CMU-like generated skeleton,
// and on the largest AMC of the motion-capture corpus when it is present
// ($HAL_MOCAP_DIR or ../shared/mocap; its ASF is the one in its folder); and
// of the AMC writer. Part of hal_bench_runtime (whose main is in
// bvh_bench.cpp). Run: build/bench/hal_bench_runtime --benchmark_filter=Amc
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "corpus/corpus.hpp"
#include "runtime/acclaim.hpp"

namespace {

namespace fs = std::filesystem;
using hal::runtime::Skeleton;

// 30 bones in 6 chains under the root, with the corpus's dof mix: 3, 1, 2, 1,
// 2 and 0 rotation dof (28 bone lines a frame besides the root, 62 channels).
std::string generated_asf() {
    const char* dofs[] = {"rx ry rz", "rx", "rx rz", "ry", "ry rz", ""};
    std::string s =
        ":version 1.10\n:name generated\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n"
        ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n"
        ":bonedata\n";
    std::string hierarchy = ":hierarchy\n  begin\n    root";
    std::string links;
    for (int b = 0; b < 30; ++b) {
        std::string dof = dofs[b % 6];
        std::string pairs;
        for (std::size_t k = 0; k < (dof.size() + 1) / 3; ++k) pairs += k ? " (-90 90)" : "(-180.0 180.0)";
        s += fmt::format(
            "  begin\n    id {}\n    name bone{}\n    direction 0.34202 -0.939693 0\n"
            "    length 7.5\n    axis 0 0 {} XYZ\n{}  end\n",
            b + 1, b, b % 3 * 10, dof.empty() ? "" : fmt::format("    dof {}\n    limits {}\n", dof, pairs));
        if (b % 5 == 0) hierarchy += fmt::format(" bone{}", b);
        else links += fmt::format("    bone{} bone{}\n", b - 1, b);
    }
    return s + hierarchy + "\n" + links + "  end\n";
}

const Skeleton& generated_skeleton() {
    static const Skeleton skeleton = [] {
        hal::SourceFile file("generated.asf", generated_asf());
        hal::Diagnostics diagnostics;
        std::optional<Skeleton> s = hal::runtime::read_asf(file, diagnostics);
        if (!s) {
            std::fprintf(stderr, "the generated ASF does not read (%zu diagnostics)\n", diagnostics.size());
            std::exit(1);
        }
        return *s;
    }();
    return skeleton;
}

// Values printed with 6 significant digits like the corpus, some tiny ones
// with 3-digit exponents (-3.22404e-015 in the CMU files).
std::string generated_amc(std::size_t target_bytes) {
    const Skeleton& skeleton = generated_skeleton();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> value(-180, 180);
    std::string s = "#!OML:ASF generated.asf\n:FULLY-SPECIFIED\n:DEGREES\n";
    for (std::size_t frame = 1; s.size() < target_bytes; ++frame) {
        fmt::format_to(std::back_inserter(s), "{}\n", frame);
        for (const auto& joint : skeleton.joints) {
            if (joint.channels.empty()) continue;
            s += joint.name;
            for (std::size_t c = 0; c < joint.channels.size(); ++c) {
                double v = value(rng);
                if (c == 1 && joint.channels.size() == 2)
                    fmt::format_to(std::back_inserter(s), " {:.5f}e-015", v / 100);
                else fmt::format_to(std::back_inserter(s), " {:.6g}", v);
            }
            s += '\n';
        }
    }
    return s;
}

const std::string& generated() {
    static const std::string text = generated_amc(20'000'000);
    return text;
}

// The largest *.amc of the corpus and the skeleton from its folder's ASF;
// an empty text when the corpus is absent.
struct CorpusAmc {
    std::string path, text;
    std::optional<Skeleton> skeleton;
};

const CorpusAmc& largest_corpus_amc() {
    static const CorpusAmc amc = [] {
        CorpusAmc result;
        std::error_code ec;
        std::uintmax_t best = 0;
        if (fs::is_directory(hal::corpus::dir(), ec))
            for (const auto& e : fs::recursive_directory_iterator(hal::corpus::dir(), ec))
                if (e.path().extension() == ".amc" && e.file_size() > best) {
                    best = e.file_size();
                    result.path = e.path().string();
                }
        if (result.path.empty()) return result;
        result.text = hal::corpus::read_text(result.path);
        for (const auto& e : fs::directory_iterator(fs::path(result.path).parent_path()))
            if (e.path().extension() == ".asf") {
                hal::SourceFile file(e.path().string(), hal::corpus::read_text(e.path()));
                hal::Diagnostics diagnostics;
                result.skeleton = hal::runtime::read_asf(file, diagnostics);
            }
        return result;
    }();
    return amc;
}

// Only meaningful on files that read without diagnostics: fails otherwise.
void read_benchmark(benchmark::State& state, const Skeleton& skeleton, const std::string& text) {
    hal::SourceFile file("bench.amc", text);
    {
        hal::Diagnostics diagnostics;
        if (!hal::runtime::read_amc(file, skeleton, diagnostics)) {
            state.SkipWithError(fmt::format("the AMC does not read ({} diagnostics)", diagnostics.size()).c_str());
            return;
        }
    }
    for (auto _ : state) {
        hal::Diagnostics diagnostics;
        auto clip = hal::runtime::read_amc(file, skeleton, diagnostics);
        benchmark::DoNotOptimize(clip);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_AmcReadGenerated(benchmark::State& state) { read_benchmark(state, generated_skeleton(), generated()); }
BENCHMARK(BM_AmcReadGenerated)->Unit(benchmark::kMillisecond);

void BM_AmcReadLargestCorpusFile(benchmark::State& state) {
    const CorpusAmc& amc = largest_corpus_amc();
    if (amc.text.empty()) {
        state.SkipWithError("motion-capture corpus not found (set HAL_MOCAP_DIR)");
        return;
    }
    if (!amc.skeleton) {
        state.SkipWithError(("the ASF next to " + amc.path + " does not read").c_str());
        return;
    }
    state.SetLabel(fs::path(amc.path).filename().string());
    read_benchmark(state, *amc.skeleton, amc.text);
}
BENCHMARK(BM_AmcReadLargestCorpusFile)->Unit(benchmark::kMillisecond);

void BM_AmcWriteGenerated(benchmark::State& state) {
    hal::SourceFile file("bench.amc", generated());
    hal::Diagnostics diagnostics;
    auto clip = hal::runtime::read_amc(file, generated_skeleton(), diagnostics);
    if (!clip) {
        state.SkipWithError("the generated AMC does not read");
        return;
    }
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::string text = hal::runtime::write_amc(generated_skeleton(), *clip);
        bytes = text.size();
        benchmark::DoNotOptimize(text);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_AmcWriteGenerated)->Unit(benchmark::kMillisecond);

}  // namespace
