#include "analyzer/lowpass.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;

double gain(double frequency, const LowpassOptions& o) {
    double stop = o.cutoff_hz * (1 + o.rolloff);
    if (frequency <= o.cutoff_hz) return 1;
    if (frequency >= stop) return 0;
    return 0.5 * (1 + std::cos(pi * (frequency - o.cutoff_hz) / (stop - o.cutoff_hz)));
}

}  // namespace

std::vector<double> lowpass(std::span<const double> curve, double rate, const LowpassOptions& options) {
    const std::size_t n = curve.size();
    if (n < 3) return {curve.begin(), curve.end()};
    const double first = curve.front(), last = curve.back();
    auto line = [&](std::size_t i) { return first + (last - first) * static_cast<double>(i) / static_cast<double>(n - 1); };

    // one period of the odd extension: d[0..n-1], then -d[n-2..1]
    const std::size_t period = 2 * (n - 1);
    std::vector<double> extended(period);
    for (std::size_t i = 0; i < n; ++i) extended[i] = curve[i] - line(i);
    for (std::size_t k = 1; k + 1 < n; ++k) extended[n - 1 + k] = -extended[n - 1 - k];

    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, extended);
    for (std::size_t k = 0; k < spectrum.size(); ++k) {
        std::size_t bin = std::min(k, period - k);  // negative frequencies mirror positive ones
        spectrum[k] *= gain(static_cast<double>(bin) * rate / static_cast<double>(period), options);
    }
    std::vector<double> filtered;
    fft.inv(filtered, spectrum);

    std::vector<double> result(n);
    for (std::size_t i = 0; i < n; ++i) result[i] = filtered[i] + line(i);
    return result;
}

}  // namespace hal::analyzer
