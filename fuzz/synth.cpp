// Fuzz target `synth`, structure-aware: the bytes choose a VALID script
// (below), which must check, and which is compiled with both syntheses
// (compiler/compile.hpp) under options the bytes choose too. Contract:
//   - the generated text parses and checks (the generator keeps every rule);
//   - compile_action returns normally (it throws on a broken contract) with
//     output_frames(...) frames, and no sample is NaN or infinite;
//   - every sample of a quantitative track lies within the values of the
//     atom it falls in: between the atom's start value s and s + D. This is
//     what the mathematics guarantees, not a margin: both syntheses give each
//     atom x = s + D q(u), q(0) = 0, q(1) = 1, with q' > 0 on the open
//     interval (paper_synthesis.hpp: the kineteme's velocity sign is kept
//     inside the atom and never relaxed; smooth_synthesis.hpp: q'/… ≥ margin
//     through the Bernstein hull, checked exactly, else the fallback quartic
//     that meets it with margin 0.5; the out-of-range fallbacks are the
//     straight line or the constant start value). q is monotone, so the
//     quartic never overshoots its atom's borders. The only slack is the
//     evaluation's rounding: 1e-9 of the largest of |s|, |s + D| and |D|
//     (what tests/unit/compiler_fuzz_test.cpp allows at the borders). At a
//     border instant the sample may belong to either atom. Past the track's
//     end the sample is the last border value (within the same slack);
//   - a constant track's samples are its value, exactly; a channel no track
//     drives keeps its rest value exactly: 0 for a rotation, the joint's
//     offset along the axis for a position channel.
//
// The script, as the bytes give it (a byte past the end reads as 0):
//   hal 2, rate from {1, 24, 29.97, 30, 60, 120, 1000} or any in [1, 1000]
//   (3 decimals); one action of 1 to 4 tracks on distinct channels of a
//   two-joint skeleton (9 channels); every quantitative track lasts the same
//   T frames, T in [1, 1200], split into at most 64 atoms of 1 to 300 whole
//   frames; words follow the allowed transitions only (B→G, G→B|R|H, R→Y,
//   Y→R|B|H, H→B|R; any first kineteme, a lone H included); displacements
//   m·10^e with m in [1, 9.9] and e in [-6, 4], of the kineteme's velocity
//   sign (a hold has none); initial values 0 or ±m·10^e, e in [-3, 3]; one
//   track in eight is a constant (`= value`).
// Options: paper margin in (0, 0.5]; smooth continuity 0..2, sign points
// 4..64, margin in (0, 0.5], ends rest | free-translations | free; output
// rate the script's, one of {1, 24, 120, 1000} or any in [1, 1000], capped so
// that a motion has at most 20,000 frames (or the script's).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "compiler/compile.hpp"
#include "fuzz/fuzz_support.hpp"
#include "grammar/checker.hpp"
#include "runtime/skeleton.hpp"

namespace hal::fuzz {
namespace {

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    unsigned byte() { return at_ < size_ ? data_[at_++] : 0u; }
    unsigned u16() { return byte() << 8 | byte(); }
    unsigned below(unsigned n) { return n <= 256 ? byte() % n : u16() % n; }  // [0, n)
    double unit() { return u16() / 65535.0; }                                 // [0, 1]

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

struct ChannelName {
    const char* joint;
    const char* channel;
};
constexpr ChannelName channel_names[] = {
    {"root", "Xposition"}, {"root", "Yposition"}, {"root", "Zposition"}, {"root", "Zrotation"}, {"root", "Xrotation"},
    {"root", "Yrotation"}, {"arm", "Xrotation"},  {"arm", "Yrotation"},  {"arm", "Zrotation"},
};

runtime::Skeleton two_joints() {
    using runtime::ChannelType;
    runtime::Skeleton s;
    runtime::Joint root;
    root.name = "root";
    root.offset = {0.5, 1.5, -2.5};
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                     ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    runtime::Joint arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.offset = {0, 3, 0};
    arm.channels = {ChannelType::Xrotation, ChannelType::Yrotation, ChannelType::Zrotation};
    arm.end_site = Eigen::Vector3d(0, 2, 0);
    s.joints = {root, arm};
    return s;
}

// m·10^e, m in [1, 9.9] by tenths, e in [lo, hi], as the notation writes it.
std::string magnitude(Bytes& b, int lo, int hi) {
    unsigned tenths = 10 + b.below(90);
    int e = lo + static_cast<int>(b.below(static_cast<unsigned>(hi - lo + 1)));
    return fmt::format("{}.{}e{}", tenths / 10, tenths % 10, e);
}

std::string script_text(Bytes& b) {
    static const char* const common_rates[] = {"1", "24", "29.97", "30", "60", "120", "1000"};
    unsigned r = b.below(8);
    std::string rate = r < 7 ? common_rates[r] : fmt::format("{:.3f}", 1 + 999 * b.unit());
    std::string s = "hal 2\nrate " + rate + "\naction a\n";
    unsigned total = 1 + b.below(1200);
    std::vector<int> order{0, 1, 2, 3, 4, 5, 6, 7, 8};
    for (int i = 8; i > 0; --i) std::swap(order[i], order[b.below(static_cast<unsigned>(i + 1))]);
    unsigned tracks = 1 + b.below(4);
    for (unsigned t = 0; t < tracks; ++t) {
        const ChannelName& c = channel_names[order[t]];
        std::string initial = b.below(4) == 0 ? "0" : (b.byte() & 1 ? "-" : "") + magnitude(b, -3, 3);
        s += fmt::format("  {}.{} ", c.joint, c.channel);
        if (b.below(8) == 0) {
            s += "= " + initial + "\n";
            continue;
        }
        s += initial + " |";
        // successors of B G R Y H (kineteme.hpp's allowed transitions)
        static const char letters[] = {'B', 'G', 'R', 'Y', 'H'};
        static const std::vector<int> successors[] = {{1}, {0, 2, 4}, {3}, {2, 0, 4}, {0, 2}};
        int k = static_cast<int>(b.below(5));
        unsigned left = total;
        for (unsigned count = 0; left > 0; ++count) {
            unsigned least = std::max(1u, (left + (63 - count)) / (64 - count));  // at most 64 atoms
            unsigned most = std::min(300u, left);
            unsigned frames = least + b.below(most - least + 1);
            left -= frames;
            s += fmt::format(" {} {}f", letters[k], frames);
            if (letters[k] != 'H') s += std::string(k < 2 ? " +" : " -") + magnitude(b, -6, 4);
            const std::vector<int>& next = successors[k];
            k = next[b.below(static_cast<unsigned>(next.size()))];
        }
        s += "\n";
    }
    return s + "end\n";
}

compiler::CompileOptions options_from(Bytes& b, compiler::Method method, const checked::Script& script,
                                      const checked::Action& action) {
    compiler::CompileOptions o;
    o.method = method;
    o.paper.margin = std::max(1e-3, 0.5 * b.unit());
    o.smooth.continuity = static_cast<int>(b.below(3));
    o.smooth.sign_points = 4 + static_cast<int>(b.below(61));
    o.smooth.margin = std::max(1e-3, 0.5 * b.unit());
    o.ends = static_cast<compiler::Ends>(b.below(3));
    static const double rates[] = {1, 24, 120, 1000};
    unsigned r = b.below(6);
    o.rate = r == 0 ? 0 : r < 5 ? rates[r - 1] : 1 + 999 * b.unit();
    if (compiler::output_frames(script, action, o) > 20000) o.rate = 0;
    return o;
}

double rest_value(const runtime::Skeleton& skeleton, std::size_t column) {
    std::size_t at = 0;
    for (const runtime::Joint& j : skeleton.joints)
        for (runtime::ChannelType c : j.channels) {
            if (at++ != column) continue;
            if (c == runtime::ChannelType::Xposition) return j.offset.x();
            if (c == runtime::ChannelType::Yposition) return j.offset.y();
            if (c == runtime::ChannelType::Zposition) return j.offset.z();
            return 0;
        }
    fail("a column of the skeleton");
}

void require_within_atoms(const checked::Track& track, double script_rate, const runtime::Clip& clip, std::size_t column,
                          const std::string& what) {
    std::vector<double> start{0}, value{track.initial};  // border times (s) and values
    for (const checked::Atom& a : track.atoms) {
        start.push_back(start.back() + a.frames / script_rate);
        value.push_back(value.back() + a.displacement);
    }
    double rate = clip.rate();
    std::size_t k = 0;  // the first atom that ends at or after the sample's instant (times increase)
    for (std::size_t f = 0; f < clip.frames; ++f) {
        double t = f / rate, x = clip.at(f, column);
        double eps = 1e-12 * std::max(1.0, t);
        while (k < track.atoms.size() && start[k + 1] + eps < t) ++k;
        double lo = INFINITY, hi = -INFINITY, scale = 0;
        for (std::size_t j = k; j < track.atoms.size() && start[j] - eps <= t; ++j)  // k, and k + 1 at a border
            if (t <= start[j + 1] + eps) {
                lo = std::min({lo, value[j], value[j + 1]});
                hi = std::max({hi, value[j], value[j + 1]});
                scale = std::max({scale, std::abs(value[j]), std::abs(value[j + 1]), std::abs(track.atoms[j].displacement)});
            }
        if (k == track.atoms.size()) lo = hi = value.back(), scale = std::abs(value.back());  // past the end
        double slack = 1e-9 * scale + 1e-300;
        require(lo - slack <= x && x <= hi + slack, "every sample within its atom's values",
                fmt::format("{} {}.{} frame {} (t = {} s): {} outside [{}, {}]", what, track.joint, track.channel, f, t, x, lo, hi));
    }
}

void compile_and_bound(const checked::Script& script, const runtime::Skeleton& skeleton, const compiler::CompileOptions& o) {
    const checked::Action& action = script.actions.front();
    std::string what = std::string(compiler::method_name(o.method));
    runtime::Motion m = compiler::compile_action(script, action, skeleton, o);
    const runtime::Clip& clip = m.clip;
    require(static_cast<double>(clip.frames) == compiler::output_frames(script, action, o), "output_frames frames", what);
    require(clip.channels == skeleton.channel_count() && clip.values.size() == clip.frames * clip.channels,
            "a clip of the skeleton's channels", what);
    for (double v : clip.values) require(std::isfinite(v), "no sample is NaN or infinite", what);
    std::vector<bool> driven(clip.channels, false);
    for (const checked::Track& track : action.tracks) {
        std::string error;
        std::optional<std::size_t> column = compiler::column_of(skeleton, track, error);
        require(column.has_value(), "every generated track is on the skeleton", error);
        driven[*column] = true;
        if (track.form == checked::TrackForm::constant) {
            for (std::size_t f = 0; f < clip.frames; ++f)
                require(clip.at(f, *column) == track.initial, "a constant track's samples are its value", what);
        } else {
            require_within_atoms(track, script.rate, clip, *column, what);
        }
    }
    for (std::size_t c = 0; c < clip.channels; ++c) {
        if (driven[c]) continue;
        double rest = rest_value(skeleton, c);
        for (std::size_t f = 0; f < clip.frames; ++f)
            require(clip.at(f, c) == rest, "a channel no track drives keeps its rest value", what);
    }
}

}  // namespace
}  // namespace hal::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    static const runtime::Skeleton skeleton = fuzz::two_joints();
    fuzz::Bytes bytes(data, size);
    std::string text = fuzz::script_text(bytes);
    SourceFile file("synth.hal", text);
    Diagnostics diagnostics;
    std::optional<checked::Script> script = parse_and_check(file, diagnostics);
    std::ostringstream report;
    for (const Diagnostic& d : diagnostics.items()) render_text(report, file, d);
    fuzz::require(script.has_value(), "the generated script checks", report.str() + text);
    for (compiler::Method method : {compiler::Method::paper, compiler::Method::smooth})
        fuzz::compile_and_bound(*script, skeleton, fuzz::options_from(bytes, method, *script, script->actions.front()));
    return 0;
}
