// Each DOF's low-pass cutoff from its own signal, by residual analysis
// (Winter, "Biomechanics and Motor Control of Human Movement", 4th ed.,
// §3.4.4.3): the RMS residual R(f) = RMS(curve - lowpass(curve, f)) falls
// with f; where only noise is left it falls along a straight line, whose
// value at f = 0 estimates the noise's RMS. The cutoff is the lowest f whose
// residual is down to that estimate: below it the filter removes signal as
// well as noise. Clamped to [min_hz, max_hz].
//
// Here: R(f) on a grid of `step` Hz from min_hz (lowpass_residuals: one
// transform for all of them); the noise line fitted by least squares to R
// at 11 points evenly spread over [rate / 6, rate / 3] (the upper two thirds of the band below the
// Nyquist frequency's two thirds, where a capture at 120 fps has no
// movement left); a curve whose line meets 0 or below at f = 0 (no noise
// measurable) gets max_hz.
#pragma once

#include <span>

namespace hal::analyzer {

struct CutoffChoice {
    bool per_dof = false;  // off: LowpassOptions::cutoff_hz for every DOF
    double min_hz = 4;     // the cutoff the words were tuned with (docs/analyzer.md)
    double max_hz = 12;
    double step = 0.5;
};

// Contract: rate > 0, 0 < min_hz <= max_hz, step > 0, rolloff >= 0.
double choose_cutoff(std::span<const double> curve, double rate, double rolloff, const CutoffChoice& choice);

}  // namespace hal::analyzer
