#pragma once
// RMS of a uniformly sampled profile within wavelength bands (FFT, Parseval):
// for a profile x over height at spacing ds, the RMS of its part with
// wavelengths in [lo, hi] m, its mean removed.

#include <utility>
#include <vector>

namespace elevsim {

std::vector<double> band_rms(const std::vector<double>& x, double ds,
                             const std::vector<std::pair<double, double>>& wavelength_bands_m);

}  // namespace elevsim
