// Throughput of the BVH reader (bytes per second of the whole file; the
// MOTION section is all but a few kB of it) on a generated ~20 MB file held
// in memory, and on the largest BVH of the motion-capture corpus when it is
// present ($HAL_MOCAP_DIR or ../shared/mocap); of checking without keeping the
// values (hal info), the line table, and of the writer (whole, and through a
// chunked buffer as hal convert writes) and its value text.
// Run: build/bench/hal_bench_runtime --benchmark_filter=Bvh
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "corpus/corpus.hpp"
#include "runtime/bvh.hpp"
#include "runtime/value_text.hpp"

namespace {

// A Daz-friendly-like file: a root with 6 channels and 42 joints with 3
// (132 channels), values printed with 6 significant digits like the corpus.
std::string generated_bvh(std::size_t target_bytes) {
    std::string s =
        "HIERARCHY\nROOT hip\n{\n\tOFFSET 0 0 0\n"
        "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n";
    const int joints = 42;
    for (int j = 0; j < joints; ++j) {
        std::string indent(static_cast<std::size_t>(j % 6) + 1, '\t');
        s += fmt::format("{}JOINT j{}\n{}{{\n{}\tOFFSET 0 {} -0.73152\n{}\tCHANNELS 3 Zrotation Xrotation Yrotation\n",
                         indent, j, indent, indent, 10.5 + j, indent);
        if (j % 6 == 5) {
            s += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET 1 0 0\n" + indent + "\t}\n";
            for (int k = 5; k >= 0; --k) s += std::string(static_cast<std::size_t>(k) + 1, '\t') + "}\n";
        }
    }
    s += "}\n";
    const std::size_t channels = 6 + 3 * joints;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> value(-180, 180);
    std::string frames;
    std::size_t count = 0;
    while (s.size() + frames.size() < target_bytes) {
        for (std::size_t c = 0; c < channels; ++c) {
            double v = value(rng);
            if (c % 7 == 3) v *= 1e-15;  // the corpus has many tiny values like 2.91706e-15
            fmt::format_to(std::back_inserter(frames), "{}{:.6g}", c ? " " : "", v);
        }
        frames += '\n';
        ++count;
    }
    return s + fmt::format("MOTION\nFrames:\t{}\nFrame Time:\t0.00833333\n", count) + frames;
}

const std::string& generated() {
    static const std::string text = generated_bvh(20'000'000);
    return text;
}

// The largest *.bvh of the corpus, or an empty string.
const std::string& largest_corpus_bvh(std::string* name = nullptr) {
    static std::string text, path;
    static bool looked = false;
    if (!looked) {
        looked = true;
        std::error_code ec;
        std::uintmax_t best = 0;
        if (std::filesystem::is_directory(hal::corpus::dir(), ec))
            for (const auto& e : std::filesystem::recursive_directory_iterator(hal::corpus::dir(), ec))
                if (e.path().extension() == ".bvh" && e.file_size() > best) {
                    best = e.file_size();
                    path = e.path().string();
                }
        if (!path.empty()) {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream s;
            s << in.rdbuf();
            text = s.str();
        }
    }
    if (name) *name = path;
    return text;
}

void read_benchmark(benchmark::State& state, const std::string& text) {
    hal::SourceFile file("bench.bvh", text);
    for (auto _ : state) {
        hal::Diagnostics diagnostics;
        auto motion = hal::runtime::read_bvh(file, diagnostics);
        benchmark::DoNotOptimize(motion);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_BvhReadGenerated(benchmark::State& state) { read_benchmark(state, generated()); }
BENCHMARK(BM_BvhReadGenerated)->Unit(benchmark::kMillisecond);

// What hal info does: every frame read and checked, no value kept.
void BM_BvhCheckGeneratedValuesUnkept(benchmark::State& state) {
    hal::SourceFile file("bench.bvh", generated());
    hal::runtime::BvhReadOptions options;
    options.keep_values = false;
    for (auto _ : state) {
        hal::Diagnostics diagnostics;
        auto motion = hal::runtime::read_bvh(file, diagnostics, options);
        benchmark::DoNotOptimize(motion);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * generated().size()));
}
BENCHMARK(BM_BvhCheckGeneratedValuesUnkept)->Unit(benchmark::kMillisecond);

// The line table every SourceFile builds (a diagnostic's line and column).
void BM_SourceFileLineTable(benchmark::State& state) {
    for (auto _ : state) {
        hal::SourceFile file("bench.bvh", std::shared_ptr<const void>(), generated());
        benchmark::DoNotOptimize(file.line_count());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * generated().size()));
}
BENCHMARK(BM_SourceFileLineTable)->Unit(benchmark::kMillisecond);

void BM_BvhReadLargestCorpusFile(benchmark::State& state) {
    const std::string& text = largest_corpus_bvh();
    if (text.empty()) {
        state.SkipWithError("motion-capture corpus not found (set HAL_MOCAP_DIR)");
        return;
    }
    read_benchmark(state, text);
}
BENCHMARK(BM_BvhReadLargestCorpusFile)->Unit(benchmark::kMillisecond);

void BM_BvhWriteGenerated(benchmark::State& state) {
    hal::SourceFile file("bench.bvh", generated());
    hal::Diagnostics diagnostics;
    auto motion = hal::runtime::read_bvh(file, diagnostics);
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::string text = hal::runtime::write_bvh(*motion);
        bytes = text.size();
        benchmark::DoNotOptimize(text);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_BvhWriteGenerated)->Unit(benchmark::kMillisecond);

// The same text through a 1 MiB buffer handed on (and dropped) chunk by
// chunk, as hal convert writes its file.
void BM_BvhWriteGeneratedChunked(benchmark::State& state) {
    hal::SourceFile file("bench.bvh", generated());
    hal::Diagnostics diagnostics;
    auto motion = hal::runtime::read_bvh(file, diagnostics);
    std::size_t bytes = 0;
    for (auto _ : state) {
        bytes = 0;
        hal::runtime::TextSink sink([&bytes](std::string_view piece) { bytes += piece.size(); });
        hal::runtime::write_bvh(*motion, sink);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_BvhWriteGeneratedChunked)->Unit(benchmark::kMillisecond);

// One value's text (the writers' fixed 6 decimals), on the generated file's values.
void BM_AppendValue(benchmark::State& state) {
    hal::SourceFile file("bench.bvh", generated());
    hal::Diagnostics diagnostics;
    const std::optional<hal::runtime::Motion> motion = hal::runtime::read_bvh(file, diagnostics);
    const std::vector<double>& values = motion->clip.values;
    std::string out;
    for (auto _ : state) {
        out.clear();
        for (double v : values) hal::runtime::append_value(out, v);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * values.size()));
}
BENCHMARK(BM_AppendValue)->Unit(benchmark::kMillisecond);

}  // namespace

// The main of hal_bench_runtime (every runtime benchmark links into it). The
// BVH figures are only meaningful on files that read without diagnostics:
// refuse to run otherwise.
int main(int argc, char** argv) {
    for (const std::string* text : {&generated(), &largest_corpus_bvh()}) {
        if (text->empty()) continue;
        hal::SourceFile file("bench.bvh", *text);
        hal::Diagnostics diagnostics;
        if (!hal::runtime::read_bvh(file, diagnostics)) {
            std::fprintf(stderr, "a benchmark BVH does not read (%zu diagnostics)\n", diagnostics.size());
            return 1;
        }
    }
    std::string corpus_file;
    largest_corpus_bvh(&corpus_file);
    std::fprintf(stderr, "largest corpus BVH: %s\n", corpus_file.empty() ? "(corpus absent)" : corpus_file.c_str());
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
