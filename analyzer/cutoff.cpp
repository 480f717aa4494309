#include "analyzer/cutoff.hpp"

#include <algorithm>
#include <vector>

#include "analyzer/lowpass.hpp"

namespace hal::analyzer {

double choose_cutoff(std::span<const double> curve, double rate, double rolloff, const CutoffChoice& choice) {
    const double fit_from = rate / 6, fit_to = rate / 3, fit_step = (fit_to - fit_from) / 10;
    std::vector<double> grid;
    for (double f = choice.min_hz; f <= choice.max_hz + 1e-9; f += choice.step) grid.push_back(f);
    const std::size_t searched = grid.size();
    for (double f = fit_from; f <= fit_to + 1e-9; f += fit_step) grid.push_back(f);
    std::vector<double> residual = lowpass_residuals(curve, rate, grid, rolloff);
    // the noise line, by least squares over the fit's grid points
    double n = 0, sf = 0, sr = 0, sff = 0, sfr = 0;
    for (std::size_t i = searched; i < grid.size(); ++i) {
        n += 1;
        sf += grid[i];
        sr += residual[i];
        sff += grid[i] * grid[i];
        sfr += grid[i] * residual[i];
    }
    const double denominator = n * sff - sf * sf;
    if (n < 2 || denominator <= 0) return choice.max_hz;
    const double slope = (n * sfr - sf * sr) / denominator;
    const double noise = (sr - slope * sf) / n;  // the line at f = 0
    if (!(noise > 0)) return choice.max_hz;
    for (std::size_t i = 0; i < searched; ++i)
        if (residual[i] <= noise) return grid[i];
    return choice.max_hz;
}

}  // namespace hal::analyzer
