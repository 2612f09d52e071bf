#include "analysis/band_rms.h"

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <stdexcept>

#include "analysis/welch_psd.h"

namespace elevsim {

std::vector<double> band_rms(const std::vector<double>& x, double ds,
                             const std::vector<std::pair<double, double>>& bands) {
  const size_t n = x.size();
  if (n < 4 || !(ds > 0)) throw std::invalid_argument("band_rms: need 4 or more samples at a positive spacing");
  double mean = 0;
  for (double v : x) mean += v;
  mean /= n;
  double* in = fftw_alloc_real(n);
  fftw_complex* out = fftw_alloc_complex(n / 2 + 1);
  if (!in || !out) throw std::bad_alloc();
  fftw_plan plan;
  {
    std::lock_guard lock(fftw_planner_mutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
  }
  for (size_t k = 0; k < n; ++k) in[k] = x[k] - mean;
  fftw_execute(plan);
  std::vector<double> rms;
  for (const auto& [lo, hi] : bands) {
    // wavenumber of bin k: k / (n ds) cycles/m; wavelength n ds / k
    double s = 0;
    for (size_t k = 1; k <= n / 2; ++k) {
      const double wavelength = n * ds / k;
      if (wavelength < lo || wavelength > hi) continue;
      const double p = out[k][0] * out[k][0] + out[k][1] * out[k][1];
      s += (2 * k == n ? 1.0 : 2.0) * p;  // both sides of the spectrum, Nyquist once
    }
    rms.push_back(std::sqrt(s) / n);
  }
  {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(out);
  return rms;
}

}  // namespace elevsim
