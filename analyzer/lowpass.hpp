// Low-pass filtering of one curve in the frequency domain, as the paper
// does, with edges that do not ring:
//
//   1. the line through the first and last samples is taken out, so the rest
//      is zero at both ends;
//   2. that rest is extended by odd reflection into one period of a periodic
//      signal, continuous in value and slope (what a Fourier series assumes);
//      the spectrum of that extension is the DST-I of the rest, computed
//      with FFTW (any length in O(n log n));
//   3. gains of 1 up to the cutoff, 0 above cutoff·(1 + rolloff), a raised
//      cosine between (a brick wall rings);
//   4. the inverse transform (the DST-I again, scaled), plus the line.
//
// Safe to call from several threads at once.
//
// FFTW is several times slower on lengths with large prime factors, so the
// curve is first continued past its end by point reflection about its last
// sample (the same mirroring the odd extension does) to the smallest length
// whose period 2(length - 1) factors into 2, 3, 5 and 7 — at most 9% longer;
// the result is cut back to the curve's length. On such lengths the method
// is exactly steps 1-4: harmonics of the odd extension are kept or removed
// to rounding.
//
// A straight line (a constant included) passes unchanged.
#pragma once

#include <span>
#include <vector>

namespace hal::analyzer {

struct LowpassOptions {
    double cutoff_hz = 4;   // frequencies kept entirely (default: docs/analyzer.md)
    double rolloff = 0.25;  // width of the transition, as a fraction of the cutoff
};

// `rate` is the curve's sampling rate in Hz. Contract: rate > 0,
// cutoff_hz > 0, rolloff >= 0. Curves of fewer than 3 samples are returned
// as they are.
std::vector<double> lowpass(std::span<const double> curve, double rate, const LowpassOptions& options = {});

// What lowpass would take away, for each of `cutoffs` (Hz, with `rolloff`):
// the RMS of curve - lowpass(curve), from one transform (Parseval: the
// DST-I is orthogonal, so the energy removed is that of the gains' (1 - g)
// share of the spectrum), over the curve as the transform sees it (continued
// to its length, steps above). Curves of fewer than 3 samples: zeros.
std::vector<double> lowpass_residuals(std::span<const double> curve, double rate, std::span<const double> cutoffs,
                                      double rolloff);

}  // namespace hal::analyzer
