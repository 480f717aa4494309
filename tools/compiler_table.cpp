// hal_compiler_table [--analysis default|words|paper] [--cutoff HZ]...
//                    [--min-swing F] [--min-speed-swing F] [--max-mean-error DEG]
//                    [--max-error DEG] [--hold-speed DEG/S]
//                    [--paper-margin M] [--smooth-margin M] [--continuity N]
//                    [--ends rest|free-translations|free] [--mocap DIR]
// The measurement behind docs/compiler.md, a table like the paper's Table 2.
// For the eight stand-ins of the paper's compression table and the 20 CMU
// walks of ../shared/mocap/README.md ("Useful sets"), each analysed with
// the one analysis of hal analyze and hal roundtrip (analyzer::default_analysis;
// or the words preset, the paper's segmentation, another low-pass cutoff or
// other artifact rules) and compiled back with both synthesis methods
// (compiler::round_trip), it prints one markdown row per clip:
//   frames, rate, atoms, atoms per DOF-second, script size / file size (%),
//   the paper's Table 2 error for the action a stand-in replaces,
//   per method: mean and max angle error (degrees, every rotation DOF and
//   frame, against the unfiltered capture) and mean joint position error (%
//   of the skeleton's size);
//   the mean angle error of what the synthesis is given, the analyzer's
//   filtered curves (a constant track's value where it is constant);
// then per method the medians of the per-clip mean angle and joint position
// errors over the 8 stand-ins and over all 28 clips (the paper's median:
// 0.823°), and the velocity and acceleration continuity of the same scripts'
// curves: at every atom border of every quantitative track, |Δx'| / peak |x'|
// and |Δx''| / peak |x''| of that track (exact, from the quartics). With
// several --cutoff, one table each and a summary. Deterministic output.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "compiler/compile.hpp"
#include "compiler/roundtrip.hpp"
#include "corpus/corpus.hpp"

namespace fs = std::filesystem;
using namespace hal;

namespace {

struct ClipSpec {
    const char* name;      // "02_03", "bd_squat"
    const char* action;    // what it shows
    const char* amc;       // below the corpus
    const char* asf;
    double paper_error;    // Table 2's average error for the action it stands in for; < 0: none
};

// The stand-ins, in Table 2's order (../shared/mocap/README.md).
const ClipSpec stand_ins[] = {
    {"02_03", "run/jog", "cmu-amc/02/02_03.amc", "cmu-amc/02/02.asf", 0.868},
    {"135_04", "kick", "cmu-amc/135/135_04.amc", "cmu-amc/135/135.asf", 1.378},
    {"14_37", "answer phone → drink soda", "cmu-amc/14/14_37.amc", "cmu-amc/14/14.asf", 0.363},
    {"02_01", "walk", "cmu-amc/02/02_01.amc", "cmu-amc/02/02.asf", 0.613},
    {"16_03", "jump twist → high jump", "cmu-amc/16/16_03.amc", "cmu-amc/16/16.asf", 1.694},
    {"05_02", "russian dance → dance", "cmu-amc/05/05_02.amc", "cmu-amc/05/05.asf", 1.804},
    {"bd_squat", "weight lift → squat (HDM05)", "hdm05/bd/HDM_bd_squat1Reps_001_120.amc", "hdm05/bd/HDM_bd.asf", 0.598},
    {"127_21", "miscellaneous → run, jump, stop", "cmu-amc/127/127_21.amc", "cmu-amc/127/127.asf", 0.778},
};
constexpr double paper_median = 0.823;
constexpr double paper_median_size = 3.698;

struct Loaded {
    std::string name, action, amc, asf_name;
    double paper_error = -1;
    bool stand_in = false;
    runtime::Motion motion;
    std::uintmax_t bytes = 0;
};

std::optional<Loaded> load(const fs::path& root, const std::string& name, const std::string& action, const std::string& amc,
                           const std::string& asf, double paper_error, bool stand_in) {
    // every clip here is 120 fps (CMU's 60 fps subjects are not among them; HDM05 is 120)
    std::optional<runtime::Motion> motion = corpus::load_acclaim(root / asf, root / amc);
    if (!motion) return std::nullopt;
    std::error_code ec;
    std::uintmax_t bytes = fs::file_size(root / amc, ec);
    return Loaded{name, action, amc, fs::path(asf).filename().string(), paper_error, stand_in, std::move(*motion), ec ? 0 : bytes};
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double mean(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

double quantile(std::vector<double> v, double q) {  // nearest rank
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(i, 1, v.size()) - 1];
}

// max |x^(k)| over the piece, exact: at the ends and where x^(k+1) = 0
// (k = 1: a quadratic; k = 2: a line).
double peak_abs(const compiler::Piece& p, int k) {
    double T = p.duration;
    double best = std::max(std::abs(p.derivative(k, 0)), std::abs(p.derivative(k, T)));
    auto at = [&](double tau) {
        if (tau > 0 && tau < T) best = std::max(best, std::abs(p.derivative(k, tau)));
    };
    if (k == 2) {  // x''' = 6 c3 + 24 c4 τ
        if (p.c[4] != 0) at(-6 * p.c[3] / (24 * p.c[4]));
    } else {  // x'' = 2 c2 + 6 c3 τ + 12 c4 τ²
        double a = 12 * p.c[4], b = 6 * p.c[3], c = 2 * p.c[2];
        if (a == 0) {
            if (b != 0) at(-c / b);
        } else {
            double disc = b * b - 4 * a * c;
            if (disc >= 0) {
                double s = std::sqrt(disc);
                double q = -0.5 * (b + std::copysign(s, b));
                at(q / a);
                if (q != 0) at(c / q);
            }
        }
    }
    return best;
}

struct Continuity {
    std::size_t borders = 0, inflections = 0, extrema = 0;
    std::vector<double> dv_inflection, dv_all, da_extremum, da_all;
};

bool is_extremum(Kineteme a, Kineteme b) {
    return (a == Kineteme::G && b == Kineteme::R) || (a == Kineteme::Y && b == Kineteme::B);
}

void measure_continuity(const checked::Script& script, const compiler::CompileOptions& options, Continuity& out) {
    for (const checked::Track& track : script.actions.front().tracks) {
        if (track.form != checked::TrackForm::quantitative || track.atoms.size() < 2) continue;
        compiler::TrackCurve curve = compiler::track_curve(track, script.rate, options);
        double peak_v = 0, peak_a = 0;
        for (const compiler::Piece& p : curve.pieces) {
            peak_v = std::max(peak_v, peak_abs(p, 1));
            peak_a = std::max(peak_a, peak_abs(p, 2));
        }
        for (std::size_t k = 0; k + 1 < curve.pieces.size(); ++k) {
            const compiler::Piece &l = curve.pieces[k], &r = curve.pieces[k + 1];
            double dv = std::abs(r.derivative(1, 0) - l.derivative(1, l.duration)) / peak_v;
            double da = std::abs(r.derivative(2, 0) - l.derivative(2, l.duration)) / peak_a;
            ++out.borders;
            out.dv_all.push_back(dv);
            out.da_all.push_back(da);
            if (is_extremum(track.atoms[k].kineteme, track.atoms[k + 1].kineteme)) {
                ++out.extrema;
                out.da_extremum.push_back(da);
            } else {
                ++out.inflections;
                out.dv_inflection.push_back(dv);
            }
        }
    }
}

std::size_t count_above(const std::vector<double>& v, double x) {
    return static_cast<std::size_t>(std::count_if(v.begin(), v.end(), [x](double d) { return d > x; }));
}

struct Summary {
    double cutoff;
    double atoms_per_dof_second;  // over the 28 clips: all atoms / all DOF-seconds
    double median_size_stand_ins;
    double median[2][2];  // [method][0: stand-ins, 1: all]
    double max_dv[2];
    double smooth_share[2];  // [method] inflections with Δv > 1% of peak, fraction
    double position[2];      // [method] median joint position error over all 28, %
};

const compiler::Method methods[] = {compiler::Method::paper, compiler::Method::smooth};

Summary run_table(const std::vector<Loaded>& clips, double cutoff, analyzer::AnalyzeOptions analysis,
                  const compiler::CompileOptions& compile) {
    analysis.lowpass.cutoff_hz = cutoff;
    auto same = [&](const analyzer::AnalyzeOptions& o) {
        return cutoff == o.lowpass.cutoff_hz && analysis.segments.min_swing == o.segments.min_swing &&
               analysis.segments.min_speed_swing == o.segments.min_speed_swing &&
               analysis.cutoff.per_dof == o.cutoff.per_dof && analysis.cutoff.max_hz == o.cutoff.max_hz &&
               analysis.fidelity.mean == o.fidelity.mean && analysis.fidelity.max == o.fidelity.max &&
               analysis.holds.speed == o.holds.speed;
    };
    const bool bounded = std::isfinite(analysis.fidelity.mean) || std::isfinite(analysis.fidelity.max);
    fmt::print("### Analyzer cutoff {}, min swing {:g}, min speed swing {:g}{}, hold speed {:g} deg/s{}\n\n",
               analysis.cutoff.per_dof
                   ? fmt::format("per DOF {:g}-{:g} Hz", analysis.cutoff.min_hz, analysis.cutoff.max_hz)
                   : fmt::format("{:g} Hz", cutoff),
               analysis.segments.min_swing, analysis.segments.min_speed_swing,
               bounded ? fmt::format(" within mean {:g} deg, max {:g} deg", analysis.fidelity.mean, analysis.fidelity.max)
                       : std::string(),
               analysis.holds.speed,
               same(analyzer::default_analysis()) ? " (the default analysis: hal analyze, hal roundtrip)"
               : same(analyzer::words_analysis()) ? " (the words preset, --words)"
               : same(analyzer::paper_segmentation()) ? " (the paper's segmentation)"
                                                      : "");
    fmt::print("| clip | action | frames | rate | atoms | atoms / DOF-s | script / file | paper's error ° (Table 2) "
               "| mean ° paper | mean ° smooth | max ° paper | max ° smooth | joint pos. % paper | joint pos. % smooth | filtered curve's mean ° |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> means[2][2], positions[2][2];  // [method][stand-ins, all]
    std::vector<double> sizes, filtered_means[2];
    Continuity continuity[2];
    double atoms = 0, dof_seconds = 0;
    for (const Loaded& c : clips) {
        // as `hal analyze` writes it for a script beside the capture
        analyzer::ScriptOrigin origin{"clip_" + c.name, c.amc, c.asf_name};
        compiler::RoundTrip r[2];
        for (int m = 0; m < 2; ++m) {
            compiler::CompileOptions options = compile;
            options.method = methods[m];
            r[m] = compiler::round_trip(c.motion, {}, analysis, options, origin);
            means[m][1].push_back(r[m].error.mean_angle);
            positions[m][1].push_back(100 * r[m].error.mean_position / r[m].error.height);
            if (c.stand_in) {
                means[m][0].push_back(r[m].error.mean_angle);
                positions[m][0].push_back(100 * r[m].error.mean_position / r[m].error.height);
            }
        }
        // the same analysis (deterministic), for the curves' continuity and
        // for the error of what the synthesis is given: the filtered curve
        // (a constant track's value where the track is constant)
        analyzer::Analysis a = analyzer::analyze(c.motion, {}, analysis, origin);
        std::vector<analyzer::Dof> dofs = analyzer::all_dofs(c.motion.skeleton);
        std::vector<analyzer::Curve> curves = analyzer::curves_of(c.motion, dofs);
        double filtered_sum = 0;
        std::size_t filtered_n = 0;
        for (std::size_t i = 0; i < curves.size(); ++i) {
            if (curves[i].dof.kind != checked::ChannelKind::rotation) continue;
            const checked::Track& t = a.script.actions.front().tracks[i];
            analyzer::LowpassOptions lowpass = analysis.lowpass;
            lowpass.cutoff_hz = a.cutoffs[i];  // the one the analysis chose (per DOF, or the one cutoff)
            std::vector<double> f = analyzer::lowpass(curves[i].values, c.motion.clip.rate(), lowpass);
            for (std::size_t k = 0; k < f.size(); ++k)
                filtered_sum += std::abs(curves[i].values[k] - (t.form == checked::TrackForm::constant ? t.initial : f[k]));
            filtered_n += f.size();
        }
        double filtered = filtered_n ? filtered_sum / static_cast<double>(filtered_n) : 0;
        filtered_means[1].push_back(filtered);
        if (c.stand_in) filtered_means[0].push_back(filtered);
        for (int m = 0; m < 2; ++m) {
            compiler::CompileOptions options = compile;
            options.method = methods[m];
            measure_continuity(a.script, options, continuity[m]);
        }
        double size = 100.0 * static_cast<double>(r[0].script.size()) / static_cast<double>(c.bytes);
        if (c.stand_in) sizes.push_back(size);
        atoms += static_cast<double>(r[0].total_atoms);
        dof_seconds += static_cast<double>(r[0].atoms.size()) * r[0].seconds;
        std::string paper = c.paper_error >= 0 ? fmt::format("{:.3f}", c.paper_error) : "—";
        fmt::print("| {} | {} | {} | {:g} | {} | {:.2f} | {:.2f}% | {} | {:.3f} | {:.3f} | {:.2f} | {:.2f} | {:.3f} | {:.3f} | {:.3f} |\n", c.name,
                   c.action, c.motion.clip.frames, c.motion.clip.rate(), r[0].total_atoms, r[0].atoms_per_dof_second(), size, paper,
                   r[0].error.mean_angle, r[1].error.mean_angle, r[0].error.max_angle, r[1].error.max_angle,
                   100 * r[0].error.mean_position / r[0].error.height,
                   100 * r[1].error.mean_position / r[1].error.height, filtered);
        std::fflush(stdout);
    }
    Summary s{cutoff, atoms / dof_seconds, median(sizes), {}, {}, {}, {}};
    fmt::print("\nMedian of the per-clip mean angle errors (degrees):\n\n");
    fmt::print("| clips | paper | smooth | the paper's Table 2 | the filtered curves |\n|---|---|---|---|---|\n");
    for (int set = 0; set < 2; ++set) {
        for (int m = 0; m < 2; ++m) s.median[m][set] = median(means[m][set]);
        fmt::print("| {} | {:.3f} | {:.3f} | {} | {:.3f} |\n", set == 0 ? "the 8 stand-ins" : "all 28", s.median[0][set],
                   s.median[1][set], set == 0 ? fmt::format("{:.3f}", paper_median) : "—", median(filtered_means[set]));
    }
    fmt::print("\nMedian of the per-clip mean joint position errors (% of the skeleton's size):\n\n");
    fmt::print("| clips | paper | smooth |\n|---|---|---|\n");
    for (int set = 0; set < 2; ++set)
        fmt::print("| {} | {:.3f} | {:.3f} |\n", set == 0 ? "the 8 stand-ins" : "all 28", median(positions[0][set]),
                   median(positions[1][set]));
    for (int m = 0; m < 2; ++m) s.position[m] = median(positions[m][1]);
    fmt::print("\nMedian script / file size over the 8 stand-ins: {:.2f}% (the paper's median compression rate: {:.3f}%); "
               "atoms per DOF-second over all 28: {:.2f}.\n",
               s.median_size_stand_ins, paper_median_size, s.atoms_per_dof_second);
    fmt::print("\nContinuity of the same scripts' curves, at every atom border of every quantitative track of the 28 "
               "scripts: jumps of the velocity and of the acceleration, relative to the track's peak |x'| and peak |x''|:\n\n");
    fmt::print("| method | borders | inflection borders | max Δv / peak v (all borders) | mean Δv / peak v (inflections) "
               "| median | 95th pct | inflections with Δv > 1% | > 10% | extremum borders | max Δa / peak a | median Δa / peak a (extrema) "
               "| extrema with Δa > 1% |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int m = 0; m < 2; ++m) {
        const Continuity& c = continuity[m];
        s.max_dv[m] = c.dv_all.empty() ? 0 : *std::max_element(c.dv_all.begin(), c.dv_all.end());
        s.smooth_share[m] = static_cast<double>(count_above(c.dv_inflection, 0.01)) / static_cast<double>(c.inflections);
        fmt::print("| {} | {} | {} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {} ({:.1f}%) | {} ({:.1f}%) | {} | {:.3g} | {:.3g} | {} ({:.1f}%) |\n",
                   compiler::method_name(methods[m]), c.borders, c.inflections, s.max_dv[m], mean(c.dv_inflection), median(c.dv_inflection),
                   quantile(c.dv_inflection, 0.95), count_above(c.dv_inflection, 0.01),
                   100.0 * static_cast<double>(count_above(c.dv_inflection, 0.01)) / static_cast<double>(c.inflections),
                   count_above(c.dv_inflection, 0.1),
                   100.0 * static_cast<double>(count_above(c.dv_inflection, 0.1)) / static_cast<double>(c.inflections), c.extrema,
                   c.da_all.empty() ? 0 : *std::max_element(c.da_all.begin(), c.da_all.end()), median(c.da_extremum),
                   count_above(c.da_extremum, 0.01),
                   100.0 * static_cast<double>(count_above(c.da_extremum, 0.01)) / static_cast<double>(c.extrema));
    }
    fmt::print("\n");
    return s;
}

int usage(const char* argv0) {
    fmt::print(stderr,
               "usage: {} [--analysis default|words|paper] [--cutoff HZ]... [--min-swing F] [--min-speed-swing F] [--max-mean-error DEG] [--max-error DEG] [--hold-speed DEG/S] [--paper-margin M] [--smooth-margin M] [--continuity 0|1|2] [--ends E] [--mocap DIR]\n"
               "  --analysis A       the analysis to start from: default (hal analyze's and hal roundtrip's), words, or\n"
               "                     paper (the duration rule alone); the options below change it (given after it)\n"
               "  --cutoff HZ        the analyzer's low-pass cutoff (default {:g}); repeat for one table each and a summary\n"
               "  --min-swing F, --min-speed-swing F  the analyzer's artifact thresholds, in [0, 1) (defaults {:g}, {:g})\n"
               "  --max-mean-error DEG, --max-error DEG, --hold-speed DEG/S  the fidelity bound and the holds\n"
               "  --paper-margin M   paper synthesis margin, in (0, 0.5] (default {:.4g})\n"
               "  --smooth-margin M  smooth synthesis margin, in (0, 0.5] (default {:g})\n"
               "  --continuity N     smooth synthesis continuity (default {})\n"
               "  --ends E           smooth synthesis's track ends: rest, free-translations or free (default {})\n",
               argv0, analyzer::LowpassOptions{}.cutoff_hz, analyzer::SegmentOptions{}.min_swing,
               analyzer::SegmentOptions{}.min_speed_swing, compiler::PaperOptions{}.margin, compiler::SmoothOptions{}.margin,
               compiler::SmoothOptions{}.continuity, compiler::ends_name(compiler::CompileOptions{}.ends));
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path root = corpus::dir();
    std::vector<double> cutoffs;
    compiler::CompileOptions compile;
    analyzer::AnalyzeOptions analysis = analyzer::default_analysis();
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--per-dof-cutoff") {
            analysis.cutoff.per_dof = true;
            continue;
        }
        if (a == "--max-cutoff" && i + 1 < argc) {
            analysis.cutoff.max_hz = std::stod(argv[++i]);
            continue;
        }
        if (a == "--analysis" && i + 1 < argc) {
            std::string v = argv[++i];
            if (v == "default") analysis = analyzer::default_analysis();
            else if (v == "words") analysis = analyzer::words_analysis();
            else if (v == "paper") analysis = analyzer::paper_segmentation();
            else {
                fmt::print(stderr, "--analysis: '{}' is not default, words or paper\n", v);
                return 2;
            }
            continue;
        }
        if (a == "--ends" && i + 1 < argc) {
            std::optional<compiler::Ends> ends = compiler::ends_from_name(argv[++i]);
            if (!ends) {
                fmt::print(stderr, "--ends: '{}' is not rest, free-translations or free\n", argv[i]);
                return 2;
            }
            compile.ends = *ends;
            continue;
        }
        bool numeric = a == "--cutoff" || a == "--paper-margin" || a == "--smooth-margin" || a == "--continuity" ||
                       a == "--min-swing" || a == "--min-speed-swing" || a == "--max-mean-error" || a == "--max-error" ||
                       a == "--hold-speed";
        if ((numeric || a == "--mocap") && i + 1 < argc) {
            std::string v = argv[++i];
            if (a == "--mocap") {
                root = v;
                continue;
            }
            std::size_t used = 0;
            double x = 0;
            try {
                x = std::stod(v, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            bool ok = used == v.size() && !std::isnan(x) && (std::isfinite(x) || a == "--max-mean-error" || a == "--max-error");
            if (a == "--cutoff") ok = ok && x > 0;
            else if (a == "--continuity") ok = ok && (x == 0 || x == 1 || x == 2);
            else if (a == "--min-swing" || a == "--min-speed-swing") ok = ok && x >= 0 && x < 1;
            else if (a == "--max-mean-error" || a == "--max-error" || a == "--hold-speed") ok = ok && x >= 0;
            else ok = ok && x > 0 && x <= 0.5;
            if (!ok) {
                fmt::print(stderr, "{}: '{}' is out of range\n", a, v);
                return 2;
            }
            if (a == "--cutoff") cutoffs.push_back(x), analysis.cutoff.per_dof = false;
            else if (a == "--min-swing") analysis.segments.min_swing = x;
            else if (a == "--min-speed-swing") analysis.segments.min_speed_swing = x;
            else if (a == "--max-mean-error") analysis.fidelity.mean = x;
            else if (a == "--max-error") analysis.fidelity.max = x;
            else if (a == "--hold-speed") analysis.holds.speed = x;
            else if (a == "--paper-margin") compile.paper.margin = x;
            else if (a == "--smooth-margin") compile.smooth.margin = x;
            else compile.smooth.continuity = static_cast<int>(x);
        } else {
            return usage(argv[0]);
        }
    }
    if (cutoffs.empty()) cutoffs.push_back(analysis.lowpass.cutoff_hz);

    std::vector<Loaded> clips;
    for (const ClipSpec& c : stand_ins) {
        auto l = load(root, c.name, c.action, c.amc, c.asf, c.paper_error, true);
        if (!l) {
            fmt::print(stderr, "cannot read {} under {} (set HAL_MOCAP_DIR or --mocap)\n", c.amc, root.string());
            return 1;
        }
        clips.push_back(std::move(*l));
    }
    for (const char* w : corpus::walks()) {
        std::string trial = w, subject = trial.substr(0, trial.find('_'));
        std::string amc = "cmu-amc/" + subject + "/" + trial + ".amc", asf = "cmu-amc/" + subject + "/" + subject + ".asf";
        auto l = load(root, trial, subject == "37" ? "walk (slow)" : "walk", amc, asf, -1, false);
        if (!l) {
            fmt::print(stderr, "cannot read {} under {} (set HAL_MOCAP_DIR or --mocap)\n", amc, root.string());
            return 1;
        }
        clips.push_back(std::move(*l));
    }
    fmt::print("## hal_compiler_table: {} stand-ins for the paper's Table 2 and {} CMU walks; all DOFs; errors against the "
               "unfiltered capture\n\n",
               std::size(stand_ins), corpus::walks().size());
    fmt::print("Synthesis options: paper margin {:.4g}; smooth margin {:g}, continuity {}, {} sign points, {}.\n\n",
               compile.paper.margin, compile.smooth.margin, compile.smooth.continuity, compile.smooth.sign_points,
               compiler::ends_name(compile.ends));
    std::vector<Summary> summaries;
    for (double cutoff : cutoffs) summaries.push_back(run_table(clips, cutoff, analysis, compile));
    if (summaries.size() > 1) {
        fmt::print("### Summary\n\n| cutoff Hz | atoms / DOF-s (28 clips) | median script / file (8) | median mean ° paper (8) "
                   "| median mean ° smooth (8) | median mean ° paper (28) | median mean ° smooth (28) "
                   "| median joint pos. % paper (28) | median joint pos. % smooth (28) "
                   "| inflections with Δv > 1% of peak v, paper | the same, smooth |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const Summary& s : summaries)
            fmt::print("| {:g} | {:.2f} | {:.2f}% | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.3f} | {:.3f} | {:.1f}% | {:.1f}% |\n", s.cutoff,
                       s.atoms_per_dof_second, s.median_size_stand_ins, s.median[0][0], s.median[1][0], s.median[0][1],
                       s.median[1][1], s.position[0], s.position[1], 100 * s.smooth_share[0], 100 * s.smooth_share[1]);
        fmt::print("\nThe paper's median of the per-clip mean errors: {:.3f}°; its median compression rate {:.3f}%.\n", paper_median,
                   paper_median_size);
    }
    return 0;
}
