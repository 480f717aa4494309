// Low-pass filtering of one curve in the frequency domain, as the paper
// does, with edges that do not ring:
//
//   1. the line through the first and last samples is taken out, so the rest
//      is zero at both ends;
//   2. that rest is extended by odd reflection into one period of a periodic
//      signal, continuous in value and slope (what the FFT assumes);
//   3. Eigen's FFT; gains of 1 up to the cutoff, 0 above cutoff·(1 + rolloff),
//      a raised cosine between (a brick wall rings);
//   4. the inverse FFT, cut back to the curve's length, plus the line.
//
// A straight line (a constant included) passes unchanged.
#pragma once

#include <span>
#include <vector>

namespace hal::analyzer {

struct LowpassOptions {
    double cutoff_hz = 6;   // frequencies kept entirely
    double rolloff = 0.25;  // width of the transition, as a fraction of the cutoff
};

// `rate` is the curve's sampling rate in Hz. Contract: rate > 0,
// cutoff_hz > 0, rolloff >= 0. Curves of fewer than 3 samples are returned
// as they are.
std::vector<double> lowpass(std::span<const double> curve, double rate, const LowpassOptions& options = {});

}  // namespace hal::analyzer
