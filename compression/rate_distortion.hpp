// Rate–distortion points: one compression method at one setting applied to
// one capture — its size in bytes and its error against the capture
// (metrics::motion_error, docs/error_metrics.md) — and the sweeps that make
// each method's curve (docs/compression.md).
//
// Every method keeps every DOF of the skeleton, works on the unwrapped
// curves (analyzer::curves_of), and is rebuilt at the capture's frames:
//   piecewise_linear   online simplification per DOF (piecewise_linear.hpp)
//   uniform_linear     uniform keys, quantized, linear interpolation (uniform_keys.hpp)
//   uniform_cubic      the same keys, cubic interpolation
//   kinetology         analyze → script (its meta lines left out: provenance,
//                      not motion) → hal's binary codec (codec/encode.hpp,
//                      lossless or with quantization steps) → decode → compile
//                      (compiler/compile.hpp) at the capture's rate.
// Thresholds and steps are stated in degrees; for translation DOFs they are
// scaled by `degree_length`: the distance a point at half the skeleton's
// size moves when turned by 1° (π/180 × size / 2), so one number means the
// same displacement at a typical limb for both kinds of channel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analyzer/analyze.hpp"
#include "codec/layout.hpp"
#include "compiler/compile.hpp"
#include "compression/uniform_keys.hpp"
#include "metrics/motion_error.hpp"

namespace hal::compression {

enum class Method { piecewise_linear, uniform_linear, uniform_cubic, kinetology };

std::string_view method_name(Method method);  // "piecewise-linear", "uniform-linear", "uniform-cubic", "kinetology"

struct KinetologySetting {
    analyzer::AnalyzeOptions analysis;
    double value_step = 0;  // degrees (translations: × degree_length); 0: lossless values
    double time_step = 0;   // frames; 0: lossless durations
    compiler::Method synthesis = compiler::Method::smooth;
};

struct Setting {
    Method method = Method::kinetology;
    double threshold = 0;  // piecewise_linear: mean error per segment, degrees
    UniformKeys keys;      // uniform_linear, uniform_cubic
    KinetologySetting kinetology;

    std::string label() const;  // "threshold 0.5°", "every 4 frames, 12 bits", "4 Hz, swings 0/0, step 0.1°, smooth"
};

// A capture prepared once for many settings.
struct Capture {
    std::string name;
    runtime::Motion motion;
    std::uintmax_t file_bytes = 0;           // the capture file's size
    std::vector<analyzer::Curve> curves;     // every DOF, unwrapped
    double degree_length = 0;                // π/180 × skeleton size / 2

    // Contract: motion has at least 2 frames.
    Capture(std::string name, runtime::Motion motion, std::uintmax_t file_bytes);
    std::size_t dofs() const { return curves.size(); }
    double seconds() const;                  // (frames − 1) / rate
};

struct Point {
    Setting setting;
    std::size_t bytes = 0;
    metrics::MotionError error;

    double percent_of_file(const Capture& c) const;      // 100 × bytes / file bytes
    double bits_per_dof_second(const Capture& c) const;  // 8 × bytes / (DOFs × seconds)
    double ratio_to_float32(const Capture& c) const;     // 4 × DOFs × frames / bytes
};

// Applies `setting` to the capture. Throws std::runtime_error when the
// kinetology codec refuses the script (it should not: that is a bug).
Point measure(const Capture& capture, const Setting& setting);

// The settings each method's curve is drawn from (docs/compression.md).
std::vector<Setting> sweep(Method method);

// The points no other point beats on both size and mean angle error (no
// other is at most as large and at most as wrong, one of them strictly),
// by size ascending: a method's curve.
std::vector<Point> pareto_front(std::vector<Point> points);

// The mean angle error of a front at `percent` of the file: interpolated
// linearly in log(size) between its neighbouring points; beyond its largest
// point, that point's error (more bytes buy the method nothing more); NaN
// below its smallest.
double error_at(const std::vector<Point>& front, const Capture& capture, double percent);

}  // namespace hal::compression
