// Analysis throughput on the CMU AMC set of the motion-capture corpus
// ($HAL_MOCAP_DIR or ../shared/mocap, cmu-amc/<subject>/*.amc with the ASF
// of their folder):
//   BM_Analyze        analyze() alone on clips held in memory: samples/s
//                     (frames × DOFs), one thread; /0 the default analysis
//                     (the fidelity-bounded swing rules and holds), /1 the
//                     words preset (the swing rules unbounded, no holds: the
//                     analysis before the bound);
//   BM_Lowpass, BM_Segment  its two costly steps, samples/s;
//   BM_AnalyzeFiles   end to end per file — read ASF and AMC, analyze,
//                     write the script text: files/s and samples/s.
// Run: build/bench/hal_bench_analyzer
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyzer/analyze.hpp"
#include "grammar/script_writer.hpp"
#include "corpus/corpus.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hal;

struct AmcFile {
    fs::path amc, asf;
};

const std::vector<AmcFile>& amc_files() {
    static const std::vector<AmcFile> files = [] {
        std::vector<AmcFile> out;
        fs::path root = corpus::dir() / "cmu-amc";
        if (!fs::exists(root)) return out;
        for (const auto& e : fs::recursive_directory_iterator(root))
            if (e.path().extension() == ".amc") {
                fs::path dir = e.path().parent_path();
                out.push_back({e.path(), dir / (dir.filename().string() + ".asf")});
            }
        std::sort(out.begin(), out.end(), [](const AmcFile& a, const AmcFile& b) { return a.amc < b.amc; });
        return out;
    }();
    return files;
}

std::optional<runtime::Motion> load(const AmcFile& f) { return corpus::load_acclaim(f.asf, f.amc); }

const std::vector<runtime::Motion>& motions() {
    static const std::vector<runtime::Motion> all = [] {
        std::vector<runtime::Motion> out;
        for (const AmcFile& f : amc_files())
            if (auto m = load(f)) out.push_back(std::move(*m));
        return out;
    }();
    return all;
}

bool require_corpus(benchmark::State& state) {
    if (!motions().empty()) return true;
    state.SkipWithError(("no CMU AMC clips under " + corpus::dir().string() + " (set HAL_MOCAP_DIR)").c_str());
    return false;
}

std::size_t samples_of(const runtime::Motion& m) { return m.clip.frames * m.skeleton.channel_count(); }

void BM_Analyze(benchmark::State& state) {
    if (!require_corpus(state)) return;
    const analyzer::AnalyzeOptions options = state.range(0) == 0 ? analyzer::default_analysis() : analyzer::words_analysis();
    state.SetLabel(state.range(0) == 0 ? "default" : "words");
    std::size_t samples = 0;
    for (auto _ : state)
        for (const runtime::Motion& m : motions()) {
            analyzer::Analysis a = analyzer::analyze(m, {}, options, {});
            benchmark::DoNotOptimize(a.counts.atoms);
            samples += samples_of(m);
        }
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Analyze)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The curves of every clip, unwrapped, held in memory.
const std::vector<std::pair<double, std::vector<double>>>& all_curves() {
    static const std::vector<std::pair<double, std::vector<double>>> curves = [] {
        std::vector<std::pair<double, std::vector<double>>> out;
        for (const runtime::Motion& m : motions())
            for (analyzer::Curve& c : analyzer::curves_of(m, analyzer::all_dofs(m.skeleton)))
                out.emplace_back(m.clip.rate(), std::move(c.values));
        return out;
    }();
    return curves;
}

void BM_Lowpass(benchmark::State& state) {
    if (!require_corpus(state)) return;
    std::size_t samples = 0;
    for (auto _ : state)
        for (const auto& [rate, values] : all_curves()) {
            benchmark::DoNotOptimize(analyzer::lowpass(values, rate).data());
            samples += values.size();
        }
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Lowpass)->Unit(benchmark::kMillisecond);

void BM_Segment(benchmark::State& state) {
    if (!require_corpus(state)) return;
    std::vector<std::pair<double, std::vector<double>>> filtered;
    for (const auto& [rate, values] : all_curves()) filtered.emplace_back(rate, analyzer::lowpass(values, rate));
    analyzer::SegmentOptions options = analyzer::AnalyzeOptions{}.segments;
    options.min_displacement = analyzer::min_segment_displacement(3);
    std::size_t samples = 0;
    for (auto _ : state)
        for (const auto& [rate, values] : filtered) {
            benchmark::DoNotOptimize(analyzer::segment(values, rate, options).size());
            samples += values.size();
        }
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Segment)->Unit(benchmark::kMillisecond);

void BM_AnalyzeFiles(benchmark::State& state) {
    if (!require_corpus(state)) return;
    std::size_t files = 0, samples = 0;
    for (auto _ : state)
        for (const AmcFile& f : amc_files()) {
            std::optional<runtime::Motion> m = load(f);
            if (!m) continue;
            analyzer::Analysis a = analyzer::analyze(*m, {}, {}, {"clip", f.amc.filename().string(), f.asf.filename().string()});
            benchmark::DoNotOptimize(write_script(a.script).size());
            ++files;
            samples += samples_of(*m);
        }
    state.counters["files/s"] = benchmark::Counter(static_cast<double>(files), benchmark::Counter::kIsRate);
    state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AnalyzeFiles)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
