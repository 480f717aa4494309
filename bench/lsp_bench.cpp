// hal lsp's latency: a change to a 5,000-line script (1,000 actions of three
// tracks against examples/skeletons/humanoid.bvh) through the server — the
// incremental edit, the whole front end as hal check (parse, check,
// skeleton, composition), the diagnostics written as JSON-RPC — per change.
// BM_LspChangeValid: the script stays valid; BM_LspChangeErrors: one error
// per action (1,000 diagnostics published per change).
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <ostream>
#include <streambuf>
#include <string>

#include <nlohmann/json.hpp>

#include "lsp/server.hpp"

namespace {

struct Discard : std::streambuf {
    std::size_t bytes = 0;
    int overflow(int c) override {
        ++bytes;
        return c;
    }
    std::streamsize xsputn(const char*, std::streamsize n) override {
        bytes += static_cast<std::size_t>(n);
        return n;
    }
};

std::string script(bool errors) {
    std::string text = "hal 1\nrate 120\nskeleton \"skeletons/humanoid.bvh\"\n";
    for (int a = 0; a < 1000; ++a) {
        text += fmt::format("action a{}\n", a);
        text += "  LeftHip.Xrotation   -30.0 | B 26f +15.0  G 40f +25.0  R 26f -22.0  Y 40f -18.0\n";
        text += errors ? "  RightHip.Xrotation   10.0 | R 26f -22.0  G 22f +21.0  B 44f +18.0  G 40f +25.0\n"
                       : "  RightHip.Xrotation   10.0 | R 26f -22.0  Y 22f -21.0  B 44f +18.0  G 40f +25.0\n";
        text += "  Spine.Xrotation    =   3.0\n";
        text += "end\n";
    }
    return text;
}

void change_latency(benchmark::State& state, bool errors) {
    using nlohmann::json;
    Discard sink;
    std::ostream out(&sink);
    hal::lsp::Server server(out);
    std::string uri = "file://" + std::string(HAL_EXAMPLES_DIR) + "/bench_5000_lines.hal";
    server.handle(json({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", {{"capabilities", json::object()}}}}).dump());
    std::string text = script(errors);
    server.handle(json({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"},
                        {"params", {{"textDocument", {{"uri", uri}, {"languageId", "hal"}, {"version", 1}, {"text", text}}}}}})
                      .dump());
    int version = 1;
    for (auto _ : state) {
        // retype the last digit of the rate: "rate 120" <-> "rate 121"... kept at a valid rate
        ++version;
        json change = {{"jsonrpc", "2.0"},
                       {"method", "textDocument/didChange"},
                       {"params",
                        {{"textDocument", {{"uri", uri}, {"version", version}}},
                         {"contentChanges",
                          json::array({{{"range", {{"start", {{"line", 1}, {"character", 7}}}, {"end", {{"line", 1}, {"character", 8}}}}},
                                        {"text", version % 2 ? "0" : "1"}}})}}}};
        server.handle(change.dump());
    }
    state.counters["lines"] = static_cast<double>(std::count(text.begin(), text.end(), '\n'));
    state.counters["bytes_out_per_change"] = static_cast<double>(sink.bytes) / static_cast<double>(version);
    state.SetItemsProcessed(state.iterations());
}

void BM_LspChangeValid(benchmark::State& state) { change_latency(state, false); }
void BM_LspChangeErrors(benchmark::State& state) { change_latency(state, true); }
BENCHMARK(BM_LspChangeValid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LspChangeErrors)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
