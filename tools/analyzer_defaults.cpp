// hal_analyzer_defaults [MOCAP_DIR]: the measurement behind the analyzer's
// default cutoff and artifact threshold (docs/analyzer.md). On the walks of
// the 20 CMU subjects of ../shared/mocap/README.md, for each cutoff and
// threshold it prints:
//   - residual: RMS of (raw - filtered) over every rotation DOF, degrees;
//   - atoms per DOF-second over every quantitative rotation track;
//   - cyclic: of the 80 hip and knee flexion words (left and right), how many
//     repeat with one period per gait cycle (the period's duration within 25%
//     of the cycle found by autocorrelation of the hip curve);
//   - hip, knee: how many of the 20 subjects share the most common cycle unit
//     (left side), and that unit.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analyzer/analyze.hpp"
#include "analyzer/cyclic_word.hpp"
#include "corpus/corpus.hpp"

namespace fs = std::filesystem;
using namespace hal;

namespace {

struct Row {
    double residual_sq = 0;
    std::size_t residual_n = 0;
    std::size_t atoms = 0;
    double dof_seconds = 0;
    int cyclic = 0;
    std::map<std::string, int> hip, knee;
};

std::pair<std::string, int> most_common(const std::map<std::string, int>& m) {
    std::pair<std::string, int> best{"", 0};
    for (const auto& [w, n] : m)
        if (n > best.second) best = {w, n};
    return best;
}

}  // namespace

void print_row(const std::vector<runtime::Motion>& motions, const analyzer::AnalyzeOptions& o) {
    Row row;
    for (const runtime::Motion& m : motions) {
        std::vector<analyzer::Dof> dofs = analyzer::all_dofs(m.skeleton);
        analyzer::Analysis a = analyzer::analyze(m, dofs, o, {});
        std::vector<analyzer::Curve> curves = analyzer::curves_of(m, dofs);
        double seconds = static_cast<double>(m.clip.frames - 1) / m.clip.rate();
        double cycle = 0;
        for (const analyzer::Curve& c : curves)
            if (c.dof.joint == "lfemur" && c.dof.channel_name == "rx") cycle = analyzer::cycle_seconds(c.values, m.clip.rate());
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const analyzer::Curve& c = curves[i];
            const checked::Track& t = a.script.actions[0].tracks[i];
            if (c.dof.kind != checked::ChannelKind::rotation) continue;
            std::vector<double> f = analyzer::lowpass(c.values, m.clip.rate(), o.lowpass);
            for (std::size_t k = 0; k < f.size(); ++k) row.residual_sq += (c.values[k] - f[k]) * (c.values[k] - f[k]);
            row.residual_n += f.size();
            if (t.form == checked::TrackForm::quantitative) {
                row.atoms += t.atoms.size();
                row.dof_seconds += seconds;
            }
            bool hip = (c.dof.joint == "lfemur" || c.dof.joint == "rfemur") && c.dof.channel_name == "rx";
            bool knee = (c.dof.joint == "ltibia" || c.dof.joint == "rtibia") && c.dof.channel_name == "rx";
            if (!hip && !knee) continue;
            analyzer::Repetition r = analyzer::repetition(t, m.clip.rate(), cycle);
            if (r.repeats) ++row.cyclic;
            if (c.dof.joint == "lfemur") ++row.hip[r.unit];
            if (c.dof.joint == "ltibia") ++row.knee[r.unit];
        }
    }
    auto [hw, hn] = most_common(row.hip);
    auto [kw, kn] = most_common(row.knee);
    fmt::print("| {:g} | {:g} | {:g} | {:g} | {:.3f} | {:.2f} | {} | {} {} | {} {} |\n", o.lowpass.cutoff_hz, o.segments.artifact,
               o.segments.min_swing, o.segments.min_speed_swing, std::sqrt(row.residual_sq / static_cast<double>(row.residual_n)),
               static_cast<double>(row.atoms) / row.dof_seconds, row.cyclic, hn, hw.substr(0, 16), kn, kw.substr(0, 16));
}

int main(int argc, char** argv) {
    std::vector<runtime::Motion> motions;
    for (const char* w : corpus::walks()) {
        auto m = corpus::load_cmu_trial(w);
        if (!m) {
            fmt::print(stderr, "cannot read walk {} under {} (set HAL_MOCAP_DIR)\n", w, corpus::dir().string());
            return 1;
        }
        motions.push_back(std::move(*m));
    }
    fmt::print("| cutoff Hz | artifacts < ms | min swing | min speed swing | residual deg RMS | atoms / DOF-s | cyclic (of 80) | hip (of 20) | knee (of 20) |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|\n");
    if (argc == 5) {
        analyzer::AnalyzeOptions o;
        o.lowpass.cutoff_hz = std::stod(argv[1]);
        o.segments.artifact = std::stod(argv[2]);
        o.segments.min_swing = std::stod(argv[3]);
        o.segments.min_speed_swing = std::stod(argv[4]);
        print_row(motions, o);
        return 0;
    }
    for (double cutoff : {4.0, 5.0, 6.0, 8.0})
        for (double threshold : {0.0, 50.0, 100.0})
            for (double swing : {0.0, 0.05, 0.1})
                for (double speed : {0.0, 0.3, 0.5, 0.6}) {
                    analyzer::AnalyzeOptions o;
                    o.lowpass.cutoff_hz = cutoff;
                    o.segments.artifact = threshold;
                    o.segments.min_swing = swing;
                    o.segments.min_speed_swing = speed;
                    print_row(motions, o);
                }
    return 0;
}
