#include "cli/analysis_options.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

namespace hal::cli {
namespace {

std::string duration_text(const analyzer::SegmentOptions& s) {
    return fmt::format("{}{}", s.artifact, s.unit == analyzer::SegmentOptions::Unit::frames ? "f" : "ms");
}

// "50ms", "0.05s" or "6f" into `segments`.
bool parse_duration(const std::string& text, analyzer::SegmentOptions& segments) {
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || !std::isfinite(value) || value < 0) return false;
    std::string_view unit(end, text.data() + text.size());
    if (unit == "ms") segments.unit = analyzer::SegmentOptions::Unit::milliseconds;
    else if (unit == "s") segments.unit = analyzer::SegmentOptions::Unit::milliseconds, value *= 1000;
    else if (unit == "f") segments.unit = analyzer::SegmentOptions::Unit::frames;
    else return false;
    segments.artifact = value;
    return true;
}

bool non_negative(double v) { return !std::isnan(v) && v >= 0; }

}  // namespace

void add_analysis_options(CLI::App* sub, AnalysisOptions& o) {
    const analyzer::AnalyzeOptions defaults = analyzer::default_analysis();
    analyzer::AnalyzeOptions& a = o.analysis;
    o.glitch_given =
        sub->add_option("--glitch", o.glitch,
                        fmt::format("A sample that jumps this far into one frame and as far back out is a capture glitch,\n"
                                    "reported (meta glitches) and replaced by its neighbours' mean before filtering\n"
                                    "(degrees; translations: {:g} of the skeleton's height per {:g} degrees; 0: off) "
                                    "(default: {:g})",
                                    defaults.glitches.translation, defaults.glitches.rotation, defaults.glitches.rotation))
            ->type_name("DEG");
    o.cutoff_given =
        sub->add_option("--cutoff", a.lowpass.cutoff_hz,
                        fmt::format("Low-pass cutoff, one for every DOF: frequencies kept entirely (default: each DOF's "
                                    "own,\nfrom {:g} to {:g} Hz, by residual analysis)",
                                    defaults.cutoff.min_hz, defaults.cutoff.max_hz))
            ->type_name("HZ");
    sub->add_option("--rolloff", a.lowpass.rolloff,
                    fmt::format("Width of the filter's transition above the cutoff, as a fraction of it "
                                "(default: {})",
                                defaults.lowpass.rolloff))
        ->type_name("F");
    sub->add_option("--min-atom", o.min_atom,
                    fmt::format("Movements shorter than this are noise, merged into their neighbours:\n"
                                "milliseconds (50ms), seconds (0.05s) or frames (6f) (default: {})",
                                duration_text(defaults.segments)))
        ->type_name("DURATION");
    sub->add_option("--min-swing", a.segments.min_swing,
                    fmt::format("Back-and-forth movements smaller than this fraction of a DOF's range may be noise "
                                "(default: {})",
                                defaults.segments.min_swing))
        ->type_name("F");
    sub->add_option("--min-speed-swing", a.segments.min_speed_swing,
                    fmt::format("Bumps of speed inside one rise or fall smaller than this fraction of the DOF's peak "
                                "speed may be noise (default: {})",
                                defaults.segments.min_speed_swing))
        ->type_name("F");
    o.mean_given = sub->add_option("--max-mean-error", a.fidelity.mean,
                                   fmt::format("The two rules above remove a movement only while the reconstruction's "
                                               "mean error stays\nbelow this (degrees; translations: the length of a "
                                               "degree at half the skeleton's height) (default: {:g})",
                                               defaults.fidelity.mean))
                       ->type_name("DEG");
    o.max_given = sub->add_option("--max-error", a.fidelity.max,
                                  fmt::format("... and its error at every frame below this (degrees, as above) "
                                              "(default: {:g})",
                                              defaults.fidelity.max))
                      ->type_name("DEG");
    sub->add_flag("--words", o.words,
                  "The paper's coarser words, as the measures use them: one cutoff (4 Hz), every movement the\n"
                  "two rules call noise removed whatever it costs, no holds and no glitch repair (unless\n"
                  "--max-mean-error, --max-error, --hold-speed or --glitch is given too)");
    o.hold_given =
        sub->add_option("--hold-speed", a.holds.speed,
                        fmt::format("A DOF slower than this for at least --min-atom is at rest: a hold, H (notation 2).\n"
                                    "In degrees per second; translations: this × {:g} of the skeleton's height per "
                                    "second.\n0: no holds, a notation 1 script (default: {:g})",
                                    defaults.holds.height_per_degree, defaults.holds.speed))
            ->type_name("DEG/S");
    sub->add_option("--constant-below", a.track.rotation_tolerance,
                    fmt::format("A rotation whose range is at most this is written as constant (default: {})",
                                defaults.track.rotation_tolerance))
        ->type_name("DEG");
    sub->add_option("--decimals", a.track.decimals,
                    fmt::format("Decimal places of the values written, 0 to 9 (default: {})", defaults.track.decimals))
        ->type_name("N");
}

std::string finish_analysis_options(AnalysisOptions& o) {
    analyzer::AnalyzeOptions& a = o.analysis;
    if (!non_negative(o.glitch)) return "--glitch must be 0 or more";
    if (o.glitch_given->count()) {
        const analyzer::GlitchOptions d = analyzer::default_glitches;
        a.glitches = {o.glitch, o.glitch * d.translation / d.rotation};
    }
    if (o.cutoff_given->count()) a.cutoff.per_dof = false;
    if (o.words) {
        const analyzer::AnalyzeOptions words = analyzer::words_analysis();
        a.cutoff = words.cutoff;
        if (!o.glitch_given->count()) a.glitches = words.glitches;
        if (!o.mean_given->count()) a.fidelity.mean = words.fidelity.mean;
        if (!o.max_given->count()) a.fidelity.max = words.fidelity.max;
        if (!o.hold_given->count()) a.holds.speed = words.holds.speed;
    }
    if (!(std::isfinite(a.lowpass.cutoff_hz) && a.lowpass.cutoff_hz > 0)) return "--cutoff must be above 0";
    if (!(std::isfinite(a.lowpass.rolloff) && a.lowpass.rolloff >= 0)) return "--rolloff must be 0 or more";
    if (!(std::isfinite(a.track.rotation_tolerance) && a.track.rotation_tolerance >= 0))
        return "--constant-below must be 0 or more";
    if (!(std::isfinite(a.segments.min_swing) && a.segments.min_swing >= 0)) return "--min-swing must be 0 or more";
    if (!(std::isfinite(a.segments.min_speed_swing) && a.segments.min_speed_swing >= 0))
        return "--min-speed-swing must be 0 or more";
    if (!non_negative(a.fidelity.mean)) return "--max-mean-error must be 0 or more";
    if (!non_negative(a.fidelity.max)) return "--max-error must be 0 or more";
    if (!(std::isfinite(a.holds.speed) && a.holds.speed >= 0)) return "--hold-speed must be 0 or more";
    if (a.track.decimals < 0 || a.track.decimals > 9) return "--decimals must be from 0 to 9";
    if (!o.min_atom.empty() && !parse_duration(o.min_atom, a.segments))
        return fmt::format("--min-atom '{}' is not a duration: write milliseconds (50ms), seconds (0.05s) "
                           "or frames (6f)",
                           o.min_atom);
    return {};
}

std::string analysis_summary(const analyzer::AnalyzeOptions& a) {
    const std::string cutoff = a.cutoff.per_dof ? fmt::format("cutoff per DOF {:g}-{:g} Hz", a.cutoff.min_hz, a.cutoff.max_hz)
                                                : fmt::format("cutoff {:g} Hz", a.lowpass.cutoff_hz);
    std::string bound = std::isfinite(a.fidelity.mean) || std::isfinite(a.fidelity.max)
                            ? fmt::format(" within mean {:g}, max {:g} deg", a.fidelity.mean, a.fidelity.max)
                            : " (no bound: words)";
    return fmt::format("{}, min swing {:g}, min speed swing {:g}{}{}", cutoff, a.segments.min_swing, a.segments.min_speed_swing, bound,
                       a.holds.speed > 0 ? fmt::format(", holds below {:g} deg/s", a.holds.speed) : "");
}

}  // namespace hal::cli
