#include "analysis/welch_psd.h"

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace elevsim {

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

Spectrum welch_psd(const std::vector<double>& x, double fs_hz, const WelchOptions& opt) {
  if (x.size() < 8) throw std::invalid_argument("welch_psd: fewer than 8 samples");
  if (!(fs_hz > 0)) throw std::invalid_argument("welch_psd: sample rate must be positive");
  const int n = std::min<int>(opt.segment, static_cast<int>(x.size()));
  const int step = std::max(1, static_cast<int>(std::lround(n * (1.0 - opt.overlap))));
  const int nf = n / 2 + 1;

  std::vector<double> w(n);
  double wss = 0;
  for (int i = 0; i < n; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / n);  // periodic Hann
    wss += w[i] * w[i];
  }

  double* buf = fftw_alloc_real(n);
  fftw_complex* spec = fftw_alloc_complex(nf);
  if (!buf || !spec) throw std::bad_alloc();
  fftw_plan plan;
  {
    std::lock_guard lock(fftw_planner_mutex());
    plan = fftw_plan_dft_r2c_1d(n, buf, spec, FFTW_ESTIMATE);
  }

  Spectrum s;
  s.psd.assign(nf, 0.0);
  int segments = 0;
  for (size_t start = 0; start + n <= x.size(); start += step) {
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += x[start + i];
    mean /= n;
    for (int i = 0; i < n; ++i) buf[i] = (x[start + i] - mean) * w[i];
    fftw_execute(plan);
    for (int k = 0; k < nf; ++k) s.psd[k] += spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1];
    ++segments;
  }
  {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(buf);
  fftw_free(spec);

  // density scaling: |X|^2 / (fs sum w^2), doubled except at DC and Nyquist
  const double scale = 1.0 / (fs_hz * wss * segments);
  s.f_hz.resize(nf);
  for (int k = 0; k < nf; ++k) {
    s.f_hz[k] = k * fs_hz / n;
    const bool edge = (k == 0) || (n % 2 == 0 && k == nf - 1);
    s.psd[k] *= scale * (edge ? 1.0 : 2.0);
  }
  return s;
}

}  // namespace elevsim
