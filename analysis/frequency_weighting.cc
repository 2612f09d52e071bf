#include "analysis/frequency_weighting.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace elevsim {

namespace {

constexpr double kQ1 = 0.70710678118654752;  // 1/sqrt(2): second-order Butterworth band limits

// one analogue factor (c2 s^2 + c1 s + c0) / (d2 s^2 + d1 s + d0) with the
// frequency at which to prewarp it
struct AnalogFactor {
  double c2, c1, c0, d2, d1, d0, prewarp_hz;
  std::complex<double> at(std::complex<double> s) const {
    return (c2 * s * s + c1 * s + c0) / (d2 * s * s + d1 * s + d0);
  }
};

std::vector<AnalogFactor> factors(Weighting wt) {
  auto w = [](double f) { return 2 * std::numbers::pi * f; };
  const double w1 = w(0.4), w2 = w(100);
  std::vector<AnalogFactor> f = {
      {1, 0, 0, 1, w1 / kQ1, w1 * w1, 0.4},          // Hh
      {0, 0, w2 * w2, 1, w2 / kQ1, w2 * w2, 100.0},  // Hl
  };
  if (wt == Weighting::Wd) {
    const double w3 = w(2.0), w4 = w(2.0), Q4 = 0.63;
    f.push_back({0, 1 / w3, 1, 1 / (w4 * w4), 1 / (Q4 * w4), 1, 2.0});  // Ht
  } else {
    const double w3 = w(12.5), w4 = w(12.5), Q4 = 0.63;
    f.push_back({0, 1 / w3, 1, 1 / (w4 * w4), 1 / (Q4 * w4), 1, 12.5});  // Ht
    const double w5 = w(2.37), Q5 = 0.91, w6 = w(3.35), Q6 = 0.91;
    f.push_back({1, w5 / Q5, w5 * w5, 1, w6 / Q6, w6 * w6, 3.35});  // Hs
  }
  return f;
}

}  // namespace

std::string weighting_name(Weighting w) { return w == Weighting::Wd ? "Wd" : "Wk"; }

std::complex<double> weighting_analog(Weighting w, double f_hz) {
  const std::complex<double> s(0, 2 * std::numbers::pi * f_hz);
  std::complex<double> h = 1;
  for (const auto& f : factors(w)) h *= f.at(s);
  return h;
}

WeightingFilter::WeightingFilter(Weighting w, double fs_hz) : fs_(fs_hz) {
  if (!(fs_hz > 250)) throw std::invalid_argument("frequency weighting needs a sample rate above 250 Hz");
  for (const auto& f : factors(w)) {
    // bilinear s = K (1 - z^-1)/(1 + z^-1), K chosen so that the prewarp frequency maps exactly
    const double w0 = 2 * std::numbers::pi * f.prewarp_hz;
    const double K = w0 / std::tan(w0 / (2 * fs_hz));
    const double K2 = K * K;
    const double B0 = f.c2 * K2 + f.c1 * K + f.c0, B1 = 2 * (f.c0 - f.c2 * K2), B2 = f.c2 * K2 - f.c1 * K + f.c0;
    const double A0 = f.d2 * K2 + f.d1 * K + f.d0, A1 = 2 * (f.d0 - f.d2 * K2), A2 = f.d2 * K2 - f.d1 * K + f.d0;
    sections_.push_back({B0 / A0, B1 / A0, B2 / A0, A1 / A0, A2 / A0});
  }
}

std::vector<double> WeightingFilter::apply(const std::vector<double>& x) const {
  std::vector<double> y = x;
  for (const auto& q : sections_) {
    double z1 = 0, z2 = 0;  // transposed direct form II
    for (double& v : y) {
      const double in = v;
      const double out = q.b0 * in + z1;
      z1 = q.b1 * in - q.a1 * out + z2;
      z2 = q.b2 * in - q.a2 * out;
      v = out;
    }
  }
  return y;
}

std::complex<double> WeightingFilter::response(double f_hz) const {
  const std::complex<double> z = std::polar(1.0, 2 * std::numbers::pi * f_hz / fs_);
  const std::complex<double> zi = 1.0 / z;
  std::complex<double> h = 1;
  for (const auto& q : sections_) h *= (q.b0 + q.b1 * zi + q.b2 * zi * zi) / (1.0 + q.a1 * zi + q.a2 * zi * zi);
  return h;
}

std::vector<double> butterworth_lowpass(const std::vector<double>& x, double fs_hz, double corner_hz) {
  if (!(corner_hz > 0 && corner_hz < fs_hz / 2)) throw std::invalid_argument("low-pass corner must be below fs/2");
  const double w0 = 2 * std::numbers::pi * corner_hz, K = w0 / std::tan(w0 / (2 * fs_hz)), K2 = K * K;
  const double c0 = w0 * w0, d1 = w0 / kQ1, d0 = w0 * w0;  // w0^2 / (s^2 + w0 s/Q + w0^2)
  const double A0 = K2 + d1 * K + d0;
  const double b0 = c0 / A0, b1 = 2 * c0 / A0, b2 = c0 / A0, a1 = 2 * (d0 - K2) / A0, a2 = (K2 - d1 * K + d0) / A0;
  std::vector<double> y(x.size());
  double z1 = 0, z2 = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double out = b0 * x[i] + z1;
    z1 = b1 * x[i] - a1 * out + z2;
    z2 = b2 * x[i] - a2 * out;
    y[i] = out;
  }
  return y;
}

}  // namespace elevsim
