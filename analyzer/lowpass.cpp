#include "analyzer/lowpass.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>

namespace hal::analyzer {
namespace {

constexpr double pi = 3.14159265358979323846;

double gain(double frequency, const LowpassOptions& o) {
    double stop = o.cutoff_hz * (1 + o.rolloff);
    if (frequency <= o.cutoff_hz) return 1;
    if (frequency >= stop) return 0;
    return 0.5 * (1 + std::cos(pi * (frequency - o.cutoff_hz) / (stop - o.cutoff_hz)));
}

struct FftwFree {
    void operator()(double* p) const { fftw_free(p); }
};
using Buffer = std::unique_ptr<double[], FftwFree>;

Buffer allocate(std::size_t n) { return Buffer(fftw_alloc_real(n)); }

// The DST-I plan of each size, made once (FFTW's planner is not
// thread-safe: a mutex guards it) and run on any thread with fftw_execute_r2r
// on buffers from fftw_alloc_real (same alignment as the planning buffers).
// The plans, and FFTW's own memory, are released at exit.
class Plans {
public:
    ~Plans() {
        for (auto& [size, plan] : plans_) fftw_destroy_plan(plan);
        fftw_cleanup();
    }
    fftw_plan dst(std::size_t size) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = plans_.find(size);
        if (it != plans_.end()) return it->second;
        Buffer in = allocate(size), out = allocate(size);
        fftw_plan plan = fftw_plan_r2r_1d(static_cast<int>(size), in.get(), out.get(), FFTW_RODFT00, FFTW_ESTIMATE);
        plans_.emplace(size, plan);
        return plan;
    }

private:
    std::mutex mutex_;
    std::map<std::size_t, fftw_plan> plans_;
};

fftw_plan dst_plan(std::size_t size) {
    static Plans plans;
    return plans.dst(size);
}

bool seven_smooth(std::size_t m) {
    for (std::size_t p : {2, 3, 5, 7})
        while (m % p == 0) m /= p;
    return m == 1;
}

// The filtered curve's length: the smallest at least n whose odd extension's
// period 2(length - 1) factors into 2, 3, 5 and 7 (FFTW is several times
// slower on lengths with large prime factors).
std::size_t transform_length(std::size_t n) {
    std::size_t m = n;
    while (!seven_smooth(m - 1)) ++m;
    return m;
}

}  // namespace

// The odd extension of the detrended curve r (r[0] = r[n-1] = 0) has period
// P = 2(n-1); its spectrum is the DST-I of r[1..n-2]: coefficient k is the
// sine with k+1 half-periods over the curve, frequency (k+1)·rate/P. The
// DST-I is its own inverse up to the factor P.
namespace {

// The detrended curve's DST-I (steps 1-2 above) in `b`, of the curve
// continued to the transform's length n; `a` is the scratch buffer of the
// same size.
struct Spectrum {
    std::size_t n = 0;        // the transform's curve length
    double first = 0, last = 0;
    double period = 0;        // 2(n - 1)
    fftw_plan plan = nullptr;
    double* a = nullptr;
    double* b = nullptr;
    double line(std::size_t i) const { return first + (last - first) * static_cast<double>(i) / static_cast<double>(n - 1); }
};

Spectrum spectrum(std::span<const double> original) {
    const std::size_t length = original.size();
    Spectrum s;
    // the curve, continued by point reflection about its last sample to the
    // transform's length: the mirroring the odd extension does at the ends
    s.n = transform_length(length);
    thread_local std::vector<double> curve;
    curve.assign(original.begin(), original.end());
    for (std::size_t j = 1; length + j <= s.n; ++j)  // n - length < length - 1 (7-smooth numbers are dense)
        curve.push_back(2 * original[length - 1] - original[length - 1 - j]);
    s.first = curve.front();
    s.last = curve.back();
    const std::size_t size = s.n - 2;
    s.period = 2.0 * static_cast<double>(s.n - 1);
    s.plan = dst_plan(size);
    thread_local std::size_t capacity = 0;
    thread_local Buffer a, b;
    if (capacity < size) {
        a = allocate(size);
        b = allocate(size);
        capacity = size;
    }
    s.a = a.get();
    s.b = b.get();
    for (std::size_t j = 0; j < size; ++j) s.a[j] = curve[j + 1] - s.line(j + 1);
    fftw_execute_r2r(s.plan, s.a, s.b);
    return s;
}

}  // namespace

std::vector<double> lowpass(std::span<const double> original, double rate, const LowpassOptions& options) {
    const std::size_t length = original.size();
    if (length < 3) return {original.begin(), original.end()};
    Spectrum s = spectrum(original);
    const std::size_t n = s.n, size = n - 2;
    for (std::size_t k = 0; k < size; ++k) s.b[k] *= gain(static_cast<double>(k + 1) * rate / s.period, options) / s.period;
    fftw_execute_r2r(s.plan, s.b, s.a);

    std::vector<double> result(length);
    result[0] = s.first;
    for (std::size_t j = 1; j < length && j < n - 1; ++j) result[j] = s.a[j - 1] + s.line(j);
    if (length == n) result[n - 1] = s.last;
    return result;
}

std::vector<double> lowpass_residuals(std::span<const double> original, double rate, std::span<const double> cutoffs,
                                      double rolloff) {
    std::vector<double> rms(cutoffs.size(), 0.0);
    if (original.size() < 3) return rms;
    Spectrum s = spectrum(original);
    const std::size_t size = s.n - 2;
    // above[k]: the energy of coefficients k.. (removed whole by any gain of 0 there)
    std::vector<double> above(size + 1, 0.0);
    for (std::size_t k = size; k-- > 0;) above[k] = above[k + 1] + s.b[k] * s.b[k];
    auto frequency = [&](std::size_t k) { return static_cast<double>(k + 1) * rate / s.period; };
    for (std::size_t c = 0; c < cutoffs.size(); ++c) {
        const LowpassOptions o{cutoffs[c], rolloff};
        const double stop = o.cutoff_hz * (1 + o.rolloff);
        // coefficients up to the cutoff are kept (gain 1), from the stop band on removed (gain 0)
        std::size_t k = static_cast<std::size_t>(std::max(0.0, std::floor(o.cutoff_hz * s.period / rate) - 1));
        while (k < size && frequency(k) <= o.cutoff_hz) ++k;
        double energy = 0;
        for (; k < size && frequency(k) < stop; ++k) {
            double removed = (1 - gain(frequency(k), o)) * s.b[k];
            energy += removed * removed;
        }
        energy += above[k];
        // Σ x² = Σ X² / P for the DST-I pair above, over the n samples (the ends are 0)
        rms[c] = std::sqrt(energy / s.period / static_cast<double>(s.n));
    }
    return rms;
}

}  // namespace hal::analyzer
