// The random rail generators: white (temporal), psd (spatial), joints (spatial).
#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>

#include "analysis/welch_psd.h"
#include "common/input_error.h"
#include "plugin/rail_sources.h"

namespace elevsim {

namespace {

double param(const TermParams& p, const std::string& key, double fallback) {
  auto it = p.find(key);
  return it == p.end() ? fallback : it->second;
}

// Gaussian noise of n samples at spacing d whose spectrum is the square root of
// `shape(f)` (f in cycles per unit of d), scaled to the given RMS exactly.
std::vector<double> shaped_noise(size_t n, double d, double rms, uint64_t seed, auto shape) {
  const size_t nf = n / 2 + 1;
  fftw_complex* spec = fftw_alloc_complex(nf);
  double* out = fftw_alloc_real(n);
  if (!spec || !out) throw std::bad_alloc();
  fftw_plan plan;
  {
    std::lock_guard lock(fftw_planner_mutex());
    plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), spec, out, FFTW_ESTIMATE);
  }
  GaussianSource g(seed);
  for (size_t k = 0; k < nf; ++k) {
    const double f = k / (n * d);
    const double a = std::sqrt(std::max(0.0, shape(f)));
    spec[k][0] = a * g.next();
    spec[k][1] = a * g.next();
  }
  spec[0][1] = 0;
  fftw_execute(plan);
  {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  std::vector<double> x(out, out + n);
  fftw_free(out);
  fftw_free(spec);
  double mean = 0, ss = 0;
  for (double v : x) mean += v;
  mean /= n;
  for (double& v : x) {
    v -= mean;
    ss += v * v;
  }
  const double scale = ss > 0 ? rms / std::sqrt(ss / n) : 0.0;
  for (double& v : x) v *= scale;
  return x;
}

std::vector<double> grid(size_t n, double start, double d) {
  std::vector<double> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = start + i * d;
  return s;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError::about_fields("{spec}: " + InputError::literal(what));
}

// the generators keep their profiles in memory: bound the sample count
size_t checked_samples(double count, const std::string& term) {
  constexpr double kMax = 5e7;  // 400 MB per profile
  if (!(count <= kMax))
    throw InputError::about_fields("{spec} " + InputError::literal(term) + ": the profile would need " +
                                   std::to_string(count) +
                                   " samples (limit 5e7); shorten {duration_s} or lower {speed_mps}");
  return static_cast<size_t>(count);
}

}  // namespace

std::unique_ptr<RailExcitation> make_white(const TermParams& p, const RailContext& ctx, uint64_t seed) {
  const double rms = param(p, "rms", kDefaultWhiteRms);
  const double fmin = param(p, "fmin", 0.5), fmax = param(p, "fmax", 30.0);
  require(rms >= 0, "white: rms must be >= 0 (m)");
  require(fmin >= 0 && fmax > fmin, "white: need 0 <= fmin < fmax (Hz)");
  const double fs = 2000.0;  // generation rate (Hz); the spline interpolates between samples
  require(fmax < fs / 4, "white: fmax must be below 500 Hz");
  const size_t n = checked_samples(std::ceil((ctx.duration_s + 1.0) * fs) + 1, "white");
  require(std::floor(fmax * (n / fs)) >= std::ceil(fmin * (n / fs)),
          "white: the band fmin..fmax holds no frequency bin of the generated record; widen it");
  std::array<HermiteSpline, 4> x;
  for (int i = 0; i < 4; ++i) {
    auto band = [&](double f) { return (f >= fmin && f <= fmax) ? 1.0 : 0.0; };
    x[i] = HermiteSpline(grid(n, 0.0, 1.0 / fs), shaped_noise(n, 1.0 / fs, rms, seed * 4 + i, band));
  }
  char what[160];
  std::snprintf(what, sizeof what, "white noise %.3g m RMS, %.3g-%.3g Hz, independent at each roller", rms, fmin, fmax);
  return std::make_unique<TimeSignalRail>(std::move(x), what);
}

std::unique_ptr<RailExcitation> make_psd(const TermParams& p, const RailContext& ctx, uint64_t seed) {
  const double rms = param(p, "rms", 1.0e-4), lmin = param(p, "lmin", 0.2), lmax = param(p, "lmax", 20.0);
  const double slope = param(p, "slope", 2.0);
  require(rms >= 0, "psd: rms must be >= 0 (m)");
  require(lmin > 0 && lmax > lmin, "psd: need 0 < lmin < lmax (m)");
  const double ds = std::min(0.005, lmin / 8);
  const SpatialSpan span = spatial_span(ctx);
  const size_t n = checked_samples(std::ceil((span.hi - span.lo) / ds) + 1, "psd");
  std::array<HermiteSpline, 2> rails;
  for (int r = 0; r < 2; ++r) {
    // one-sided displacement PSD S(n) ~ n^-slope on 1/lmax <= n <= 1/lmin (n in cycles/m)
    auto shape = [&](double f) { return (f >= 1 / lmax && f <= 1 / lmin) ? std::pow(f * lmax, -slope) : 0.0; };
    rails[r] = HermiteSpline(grid(n, span.lo, ds), shaped_noise(n, ds, rms, seed * 2 + r + 1000003, shape));
  }
  char what[200];
  std::snprintf(what, sizeof what,
                "spatial random profile %.3g m RMS, wavelengths %.3g-%.3g m, PSD ~ n^-%.3g at %.3g m/s", rms, lmin,
                lmax, slope, ctx.speed_mps);
  return std::make_unique<SpatialRail>(std::move(rails[0]), std::move(rails[1]), span.s0, ctx, what);
}

std::unique_ptr<RailExcitation> make_joints(const TermParams& p, const RailContext& ctx, uint64_t seed) {
  const double length = param(p, "length", 5.0), step = param(p, "step", 2.0e-4);
  const double kink = param(p, "kink", 2.0e-4), blend = param(p, "blend", 0.02);
  // a kink common to every joint (rails bowed the same way in each section): a
  // periodic profile, so lines at n / length in the spectrum; 0 keeps the random signs alone
  const double kink_mean = param(p, "kink_mean", 0.0);
  require(length > 0, "joints: length must be positive (m)");
  require(step >= 0 && kink >= 0, "joints: step and kink must be >= 0");
  require(blend > 0 && blend < length / 4, "joints: need 0 < blend < length/4 (m)");
  const SpatialSpan span = spatial_span(ctx);
  const double ds = std::min(0.002, blend / 5);
  const size_t n = checked_samples(std::ceil((span.hi - span.lo) / ds) + 1, "joints");
  checked_samples((span.hi - span.lo) / length, "joints");
  std::array<HermiteSpline, 2> rails;
  std::array<std::vector<double>, 2> joint_heights;
  GaussianSource g(seed * 7 + 2000003);
  for (int r = 0; r < 2; ++r) {
    // joints at s_j = phase + j length; section j is offset by o_j ~ U(-step/2, step/2),
    // so adjacent sections differ by at most `step`; at each joint the two
    // sections meet at an angle of 2 kappa_j (kappa_j = +-kink), straightening
    // linearly towards the section midpoints
    const double phase = g.uniform() * length;
    const int first = static_cast<int>(std::floor((span.lo - phase) / length)) - 1;
    const int last = static_cast<int>(std::ceil((span.hi - phase) / length)) + 1;
    std::vector<double> offset, kappa;
    for (int j = first; j <= last; ++j) {
      if (phase + j * length >= span.lo && phase + j * length <= span.hi)
        joint_heights[r].push_back(phase + j * length);
      offset.push_back((g.uniform() - 0.5) * step);
      kappa.push_back(kink_mean + (g.uniform() < 0.5 ? -kink : kink));
    }
    const std::vector<double> s = grid(n, span.lo, ds);
    std::vector<double> y(n);
    for (size_t i = 0; i < n; ++i) {
      const double u = (s[i] - phase) / length;
      const int j = static_cast<int>(std::floor(u));  // section index
      const double local = (u - j) * length;          // position inside section j (m)
      const size_t a = j - first, b = a + 1;          // section j and the next
      const auto smooth = [](double x) { return 0.5 - 0.5 * std::cos(std::numbers::pi * x); };
      double value = offset[a];
      // step to the next section, blended over [J - blend, J + blend]
      if (local > length - blend) value += (offset[b] - offset[a]) * smooth((local - (length - blend)) / (2 * blend));
      // tail of the step from the previous section
      if (local < blend && a > 0) value -= (offset[a] - offset[a - 1]) * (1 - smooth((local + blend) / (2 * blend)));
      // kink at each bounding joint: slope -+kappa at the joint, smoothly zero at the midpoints
      const auto bump = [&](double dist) {
        const double d = std::min(1.0, dist / (length / 2));
        return (length / 4) * (1 - d) * (1 - d);
      };
      value += kappa[a] * bump(local) + kappa[b] * bump(length - local);
      y[i] = value;
    }
    rails[r] = HermiteSpline(s, y);
  }
  char what[200];
  if (kink_mean != 0)
    std::snprintf(what, sizeof what, "rail joints every %.3g m, steps up to %.3g m, kinks %.3g +- %.3g rad", length,
                  step, kink_mean, kink);
  else
    std::snprintf(what, sizeof what, "rail joints every %.3g m, steps up to %.3g m, kinks %.3g rad", length, step,
                  kink);
  auto rail = std::make_unique<SpatialRail>(std::move(rails[0]), std::move(rails[1]), span.s0, ctx, what);
  rail->set_joints(std::move(joint_heights));
  return rail;
}

}  // namespace elevsim
