#include "compression/rate_distortion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "codec/decode.hpp"
#include "codec/encode.hpp"
#include "compression/piecewise_linear.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::compression {

std::string_view method_name(Method method) {
    switch (method) {
    case Method::piecewise_linear: return "piecewise-linear";
    case Method::uniform_linear: return "uniform-linear";
    case Method::uniform_cubic: return "uniform-cubic";
    case Method::kinetology: break;
    }
    return "kinetology";
}

std::string Setting::label() const {
    switch (method) {
    case Method::piecewise_linear: return fmt::format("threshold {:g}°", threshold);
    case Method::uniform_linear:
    case Method::uniform_cubic:
        return keys.bits ? fmt::format("every {} frames, {} bits", keys.spacing, keys.bits)
                         : fmt::format("every {} frames, float32", keys.spacing);
    case Method::kinetology: break;
    }
    const KinetologySetting& k = kinetology;
    std::string step = k.value_step > 0 ? fmt::format("step {:g}°", k.value_step) : "lossless";
    if (k.time_step > 0) step += fmt::format(", {:g} frames", k.time_step);
    return fmt::format("{:g} Hz, swings {:g}/{:g}, {}, {}", k.analysis.lowpass.cutoff_hz, k.analysis.segments.min_swing,
                       k.analysis.segments.min_speed_swing, step, compiler::method_name(k.synthesis));
}

Capture::Capture(std::string name_, runtime::Motion motion_, std::uintmax_t file_bytes_)
    : name(std::move(name_)), motion(std::move(motion_)), file_bytes(file_bytes_) {
    curves = analyzer::curves_of(motion, analyzer::all_dofs(motion.skeleton));
    degree_length = std::numbers::pi / 180 * runtime::skeleton_height(motion.skeleton) / 2;
}

double Capture::seconds() const { return static_cast<double>(motion.clip.frames - 1) * motion.clip.frame_time; }

double Point::percent_of_file(const Capture& c) const {
    return 100.0 * static_cast<double>(bytes) / static_cast<double>(c.file_bytes);
}

double Point::bits_per_dof_second(const Capture& c) const {
    return 8.0 * static_cast<double>(bytes) / (static_cast<double>(c.dofs()) * c.seconds());
}

double Point::ratio_to_float32(const Capture& c) const {
    return 4.0 * static_cast<double>(c.dofs() * c.motion.clip.frames) / static_cast<double>(bytes);
}

namespace {

// The capture with each DOF's column replaced by `rebuilt[i]`.
runtime::Clip with_curves(const Capture& c, const std::vector<std::vector<double>>& rebuilt) {
    runtime::Clip clip = c.motion.clip;
    for (std::size_t i = 0; i < c.curves.size(); ++i)
        for (std::size_t f = 0; f < clip.frames; ++f) clip.at(f, c.curves[i].dof.column) = rebuilt[i][f];
    return clip;
}

Point keyed(const Capture& c, const Setting& s) {
    const std::size_t frames = c.motion.clip.frames;
    std::vector<KeyedCurve> keys;
    std::vector<std::vector<double>> rebuilt;
    for (const analyzer::Curve& curve : c.curves) {
        if (s.method == Method::piecewise_linear) {
            double scale = curve.dof.kind == checked::ChannelKind::rotation ? 1 : c.degree_length;
            keys.push_back(simplify_online(curve.values, s.threshold * scale));
        } else {
            keys.push_back(uniform_keys(curve.values, s.keys));
        }
        rebuilt.push_back(interpolate(keys.back(), frames,
                                      s.method == Method::uniform_cubic ? Interpolation::cubic : Interpolation::linear));
    }
    Point p{s, 0, {}};
    p.bytes = s.method == Method::piecewise_linear ? piecewise_linear_bytes(keys)
                                                   : uniform_keys_bytes(c.dofs(), frames, s.keys);
    p.error = metrics::motion_error(c.motion, c.curves, with_curves(c, rebuilt));
    return p;
}

Point kinetology(const Capture& c, const Setting& s) {
    const KinetologySetting& k = s.kinetology;
    analyzer::Analysis analysis = analyzer::analyze(c.motion, {}, k.analysis, {});
    checked::Script script = std::move(analysis.script);
    script.meta.clear();
    codec::EncodeOptions options;
    options.verify = false;
    if (k.value_step > 0) {
        options.steps.rotation = k.value_step;
        options.steps.translation = k.value_step * c.degree_length;
    }
    if (k.time_step > 0) options.steps.time = k.time_step;
    codec::EncodeResult encoded = codec::encode(script, options);
    if (!encoded.bytes) throw std::runtime_error(c.name + ": the codec refused the script: " + encoded.error);
    codec::DecodeResult decoded = codec::decode(*encoded.bytes);
    if (!decoded.script)
        throw std::runtime_error(c.name + ": the codec cannot read its own output: " + decoded.error.message);
    compiler::CompileOptions compile;
    compile.method = k.synthesis;
    compile.rate = c.motion.clip.rate();
    const checked::Script& back = *decoded.script;
    runtime::Motion rebuilt = compiler::compile_action(back, back.actions.front(), c.motion.skeleton, compile);
    Point p{s, encoded.bytes->size(), {}};
    p.error = metrics::motion_error(c.motion, c.curves, rebuilt.clip);
    return p;
}

}  // namespace

Point measure(const Capture& capture, const Setting& setting) {
    return setting.method == Method::kinetology ? kinetology(capture, setting) : keyed(capture, setting);
}

std::vector<Setting> sweep(Method method) {
    std::vector<Setting> out;
    Setting s;
    s.method = method;
    if (method == Method::piecewise_linear) {
        for (double t : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0}) {
            s.threshold = t;
            out.push_back(s);
        }
    } else if (method != Method::kinetology) {
        for (std::size_t spacing : {1, 2, 3, 4, 6, 8, 12, 16, 24, 32})
            for (int bits : {6, 8, 10, 12, 16}) {
                s.keys = {spacing, bits};
                out.push_back(s);
            }
    } else {
        for (double cutoff : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0})
            for (bool swings : {false, true})
                for (double step : {0.0, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0})
                    for (compiler::Method synthesis : {compiler::Method::smooth, compiler::Method::paper}) {
                        KinetologySetting& k = s.kinetology;
                        k.analysis = analyzer::AnalyzeOptions{};
                        k.analysis.lowpass.cutoff_hz = cutoff;
                        if (!swings) k.analysis.segments.min_swing = k.analysis.segments.min_speed_swing = 0;
                        k.value_step = step;
                        k.synthesis = synthesis;
                        out.push_back(s);
                    }
    }
    return out;
}

std::vector<Point> pareto_front(std::vector<Point> points) {
    std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
        return a.bytes != b.bytes ? a.bytes < b.bytes : a.error.mean_angle < b.error.mean_angle;
    });
    std::vector<Point> front;
    for (Point& p : points)
        if (front.empty() || p.error.mean_angle < front.back().error.mean_angle) front.push_back(std::move(p));
    return front;
}

double error_at(const std::vector<Point>& front, const Capture& capture, double percent) {
    for (std::size_t i = 0; i + 1 < front.size(); ++i) {
        double a = front[i].percent_of_file(capture), b = front[i + 1].percent_of_file(capture);
        if (percent < a || percent > b) continue;
        double u = (std::log(percent) - std::log(a)) / (std::log(b) - std::log(a));
        return front[i].error.mean_angle + u * (front[i + 1].error.mean_angle - front[i].error.mean_angle);
    }
    if (!front.empty() && percent >= front.back().percent_of_file(capture)) return front.back().error.mean_angle;
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace hal::compression
