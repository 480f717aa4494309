// hal_hold_table [--hold-speed DEG/S]... [--mocap DIR]
// The measurement behind the hold speed of docs/analyzer.md ("Holds"). For
// the eight stand-ins of the paper's Table 2 and the 20 CMU walks of
// ../shared/mocap/README.md ("Useful sets"), every DOF, it analyses each clip
// with hal analyze's artifact rules (analyzer::AnalyzeOptions) and with hal
// roundtrip's (analyzer::paper_segmentation), each with every hold speed given
// (default 0 1 2 5 10 deg/s; 0 = no holds), compiles the script back with the
// default synthesis (smooth, compiler::CompileOptions) at the capture's rate
// (compiler::round_trip) and prints, per analysis and hold speed:
//   holds: H atoms written, over all 28 scripts, and the tracks having one;
//   the share of the quantitative tracks' frames they cover;
//   atoms (holds included), and atoms and script bytes saved against no holds;
//   the median over the 8 stand-ins and over all 28 of the per-clip mean
//   angle error (degrees, every rotation DOF and frame, against the
//   unfiltered capture) and of the per-clip mean joint position error (% of
//   the skeleton's size);
//   how many clips' mean angle error rises by more than 0.01° against no
//   holds, and the largest rise of a clip's mean angle error and of its joint
//   position error (0 when none rises).
// For the 20 walks and hal analyze's analysis, also the cyclic measure of
// hal_analyzer_defaults (docs/analyzer.md, "Defaults, by measurement"): of
// the 80 hip and knee flexion words, how many repeat once per gait cycle, and
// how many left hips and left knees share the most common cycle word. Then
// one row per clip for each analysis and speed. Deterministic output.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "analyzer/cyclic_word.hpp"
#include "compiler/roundtrip.hpp"
#include "corpus/corpus.hpp"

namespace fs = std::filesystem;
using namespace hal;

namespace {

struct Clip {
    std::string name;
    bool stand_in;
    runtime::Motion motion;
};

// The stand-ins, in Table 2's order (tools/clips/stand_ins.txt).
const std::pair<const char*, const char*> stand_ins[] = {
    {"cmu-amc/02/02_03.amc", "cmu-amc/02/02.asf"},     {"cmu-amc/135/135_04.amc", "cmu-amc/135/135.asf"},
    {"cmu-amc/14/14_37.amc", "cmu-amc/14/14.asf"},     {"cmu-amc/02/02_01.amc", "cmu-amc/02/02.asf"},
    {"cmu-amc/16/16_03.amc", "cmu-amc/16/16.asf"},     {"cmu-amc/05/05_02.amc", "cmu-amc/05/05.asf"},
    {"hdm05/bd/HDM_bd_squat1Reps_001_120.amc", "hdm05/bd/HDM_bd.asf"}, {"cmu-amc/127/127_21.amc", "cmu-amc/127/127.asf"},
};

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Result {  // one clip, one analysis, one hold speed
    std::size_t holds = 0, tracks_with_holds = 0, atoms = 0;
    double hold_frames = 0, track_frames = 0;
    double angle = 0, position = 0;  // mean angle error (deg), mean joint position error (% of size)
    std::size_t bytes = 0;
};

Result measure(const Clip& c, const analyzer::AnalyzeOptions& analysis) {
    Result r;
    compiler::RoundTrip trip = compiler::round_trip(c.motion, {}, analysis, {}, {"clip", "", ""});
    r.atoms = trip.total_atoms;
    r.angle = trip.error.mean_angle;
    r.position = 100 * trip.error.mean_position / trip.error.height;
    r.bytes = trip.script.size();
    analyzer::Analysis a = analyzer::analyze(c.motion, {}, analysis, {"clip", "", ""});
    for (const checked::Track& t : a.script.actions.front().tracks) {
        if (t.form != checked::TrackForm::quantitative) continue;
        std::size_t here = 0;
        for (const checked::Atom& atom : t.atoms) {
            r.track_frames += atom.frames;
            if (atom.kineteme == Kineteme::H) {
                ++here;
                r.hold_frames += atom.frames;
            }
        }
        r.holds += here;
        r.tracks_with_holds += here > 0;
    }
    return r;
}

// The cyclic measure of tools/analyzer_defaults.cpp on the walks.
struct Cyclic {
    int cyclic = 0;
    std::map<std::string, int> hip, knee;
};

Cyclic cyclic(const std::vector<Clip>& clips, const analyzer::AnalyzeOptions& o) {
    Cyclic out;
    for (const Clip& c : clips) {
        if (c.stand_in) continue;  // the 20 walks (02_01, a stand-in too, is among them)
        const runtime::Motion& m = c.motion;
        std::vector<analyzer::Dof> dofs = analyzer::all_dofs(m.skeleton);
        analyzer::Analysis a = analyzer::analyze(m, dofs, o, {});
        std::vector<analyzer::Curve> curves = analyzer::curves_of(m, dofs);
        double cycle = 0;
        for (const analyzer::Curve& k : curves)
            if (k.dof.joint == "lfemur" && k.dof.channel_name == "rx") cycle = analyzer::cycle_seconds(k.values, m.clip.rate());
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const analyzer::Dof& d = curves[i].dof;
            bool hip = (d.joint == "lfemur" || d.joint == "rfemur") && d.channel_name == "rx";
            bool knee = (d.joint == "ltibia" || d.joint == "rtibia") && d.channel_name == "rx";
            if (!hip && !knee) continue;
            analyzer::Repetition r = analyzer::repetition(a.script.actions[0].tracks[i], m.clip.rate(), cycle);
            out.cyclic += r.repeats;
            if (d.joint == "lfemur") ++out.hip[r.unit];
            if (d.joint == "ltibia") ++out.knee[r.unit];
        }
    }
    return out;
}

std::pair<std::string, int> most_common(const std::map<std::string, int>& m) {
    std::pair<std::string, int> best{"", 0};
    for (const auto& [w, n] : m)
        if (n > best.second) best = {w, n};
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path root = corpus::dir();
    std::vector<double> speeds;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--mocap" && i + 1 < argc) {
            root = argv[++i];
        } else if (a == "--hold-speed" && i + 1 < argc) {
            char* end = nullptr;
            double v = std::strtod(argv[++i], &end);
            if (*end != '\0' || !std::isfinite(v) || v < 0) {
                fmt::print(stderr, "--hold-speed: '{}' is not a speed (0 or more)\n", argv[i]);
                return 2;
            }
            speeds.push_back(v);
        } else {
            fmt::print(stderr, "usage: {} [--hold-speed DEG/S]... [--mocap DIR]\n", argv[0]);
            return 2;
        }
    }
    if (speeds.empty()) speeds = {0, 1, 2, 5, 10};
    if (speeds.front() != 0) speeds.insert(speeds.begin(), 0);  // the reference

    std::vector<Clip> clips;
    for (const auto& [amc, asf] : stand_ins) {
        std::optional<runtime::Motion> m = corpus::load_acclaim(root / asf, root / amc);
        if (!m) {
            fmt::print(stderr, "cannot read {} under {} (set HAL_MOCAP_DIR or --mocap)\n", amc, root.string());
            return 1;
        }
        clips.push_back({fs::path(amc).stem().string(), true, std::move(*m)});
    }
    for (const char* w : corpus::walks()) {
        std::string trial = w, subject = trial.substr(0, trial.find('_'));
        std::optional<runtime::Motion> m = corpus::load_acclaim(root / ("cmu-amc/" + subject + "/" + subject + ".asf"),
                                                                root / ("cmu-amc/" + subject + "/" + trial + ".amc"));
        if (!m) {
            fmt::print(stderr, "cannot read walk {} under {} (set HAL_MOCAP_DIR or --mocap)\n", trial, root.string());
            return 1;
        }
        clips.push_back({trial, false, std::move(*m)});
    }

    struct Analysis {
        const char* name;
        analyzer::AnalyzeOptions options;
    };
    const Analysis analyses[] = {{"hal analyze's", analyzer::AnalyzeOptions{}},
                                 {"hal roundtrip's", analyzer::paper_segmentation()}};
    fmt::print("## hal_hold_table: {} stand-ins and {} CMU walks, every DOF; smooth synthesis; errors against the "
               "unfiltered capture\n\n",
               std::size(stand_ins), corpus::walks().size());
    // results[analysis][speed][clip]
    std::vector<std::vector<std::vector<Result>>> results;
    for (const Analysis& an : analyses) {
        results.emplace_back();
        for (double speed : speeds) {
            analyzer::AnalyzeOptions o = an.options;
            o.holds.speed = speed;
            std::vector<Result> row;
            for (const Clip& c : clips) row.push_back(measure(c, o));
            results.back().push_back(std::move(row));
        }
    }
    for (std::size_t a = 0; a < std::size(analyses); ++a) {
        fmt::print("### {} analysis\n\n", analyses[a].name);
        fmt::print("| hold speed deg/s | holds | tracks with holds | frames in holds | atoms | atoms saved | script bytes saved "
                   "| median mean ° (8) | median mean ° (28) | median joint pos. % (8) | median joint pos. % (28) "
                   "| clips whose mean ° rises > 0.01° | largest rise of a clip's mean ° | largest rise of a clip's joint pos. % |\n");
        fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        const std::vector<Result>& none = results[a][0];
        std::size_t atoms_none = 0, bytes_none = 0;
        for (const Result& r : none) {
            atoms_none += r.atoms;
            bytes_none += r.bytes;
        }
        for (std::size_t s = 0; s < speeds.size(); ++s) {
            const std::vector<Result>& rs = results[a][s];
            std::size_t holds = 0, tracks = 0, atoms = 0, bytes = 0, risen = 0;
            double hold_frames = 0, track_frames = 0, worst_angle = 0, worst_position = 0;
            std::vector<double> angle[2], position[2];
            for (std::size_t i = 0; i < rs.size(); ++i) {
                const Result& r = rs[i];
                holds += r.holds;
                tracks += r.tracks_with_holds;
                atoms += r.atoms;
                bytes += r.bytes;
                hold_frames += r.hold_frames;
                track_frames += r.track_frames;
                for (int set = 0; set < 2; ++set)
                    if (set == 1 || clips[i].stand_in) {
                        angle[set].push_back(r.angle);
                        position[set].push_back(r.position);
                    }
                double da = r.angle - none[i].angle, dp = r.position - none[i].position;
                risen += da > 0.01;
                worst_angle = std::max(worst_angle, da);
                worst_position = std::max(worst_position, dp);
            }
            auto saved = [](std::size_t before, std::size_t after) {
                return 100.0 * (static_cast<double>(before) - static_cast<double>(after)) / static_cast<double>(before);
            };
            fmt::print("| {:g} | {} | {} | {:.2f}% | {} | {:.2f}% | {:.2f}% | {:.4f} | {:.4f} | {:.3f} | {:.3f} | {} | {:.4f} | {:.3f} |\n",
                       speeds[s], holds, tracks, track_frames > 0 ? 100 * hold_frames / track_frames : 0.0, atoms,
                       saved(atoms_none, atoms), saved(bytes_none, bytes), median(angle[0]), median(angle[1]),
                       median(position[0]), median(position[1]), risen, worst_angle, worst_position);
        }
        fmt::print("\n");
    }
    fmt::print("### Gait words of the 20 walks, hal analyze's analysis\n\n");
    fmt::print("| hold speed deg/s | cyclic (of 80) | hip (of 20) | knee (of 20) |\n|---|---|---|---|\n");
    for (double speed : speeds) {
        analyzer::AnalyzeOptions o = analyses[0].options;
        o.holds.speed = speed;
        Cyclic c = cyclic(clips, o);
        auto [hw, hn] = most_common(c.hip);
        auto [kw, kn] = most_common(c.knee);
        fmt::print("| {:g} | {} | {} {} | {} {} |\n", speed, c.cyclic, hn, hw.substr(0, 16), kn, kw.substr(0, 16));
    }
    fmt::print("\n");
    for (std::size_t a = 0; a < std::size(analyses); ++a) {
        fmt::print("### Per clip, {} analysis: holds, atoms, mean °, joint pos. % by hold speed\n\n", analyses[a].name);
        fmt::print("| clip |");
        for (double speed : speeds) fmt::print(" {:g} deg/s |", speed);
        fmt::print("\n|---|");
        for (std::size_t s = 0; s < speeds.size(); ++s) fmt::print("---|");
        fmt::print("\n");
        for (std::size_t i = 0; i < clips.size(); ++i) {
            fmt::print("| {} |", clips[i].name);
            for (std::size_t s = 0; s < speeds.size(); ++s) {
                const Result& r = results[a][s][i];
                fmt::print(" {} H, {} atoms, {:.3f}°, {:.3f}% |", r.holds, r.atoms, r.angle, r.position);
            }
            fmt::print("\n");
        }
        fmt::print("\n");
    }
    return 0;
}
