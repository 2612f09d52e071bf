#pragma once
// ISO 2631-1 / ISO 8041 frequency weightings Wd (horizontal) and Wk (vertical),
// as the standard defines them in the Laplace domain,
//   H(s) = Hh(s) Hl(s) Ht(s) Hs(s)
//   Hh: high-pass band limit  s^2 / (s^2 + w1 s/Q1 + w1^2),     f1 = 0.4 Hz, Q1 = 1/sqrt(2)
//   Hl: low-pass band limit   w2^2 / (s^2 + w2 s/Q2 + w2^2),    f2 = 100 Hz, Q2 = 1/sqrt(2)
//   Ht: acceleration-velocity transition (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)
//   Hs: upward step (Wk only) (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2)
// Wd: f3 = f4 = 2 Hz, Q4 = 0.63.  Wk: f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz,
// Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91.
// The digital filter is a cascade of biquads, each the bilinear transform of
// one analogue factor, prewarped at that factor's own corner frequency, so each
// corner lands exactly; the magnitude error elsewhere is tested against the
// analogue definition over 0.5-80 Hz.

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace elevsim {

enum class Weighting { Wd, Wk };
std::string weighting_name(Weighting w);

// analogue H(j 2 pi f) of the standard
std::complex<double> weighting_analog(Weighting w, double f_hz);

class WeightingFilter {
 public:
  WeightingFilter(Weighting w, double fs_hz);
  std::vector<double> apply(const std::vector<double>& x) const;  // from rest
  std::complex<double> response(double f_hz) const;               // digital H(e^{j w T})

 private:
  struct Biquad {
    double b0, b1, b2, a1, a2;  // a0 = 1
  };
  std::vector<Biquad> sections_;
  double fs_;
};

// second-order Butterworth low-pass (bilinear, prewarped at the corner), for an
// optional band limit of the analysis (elevsim ride --lowpass)
std::vector<double> butterworth_lowpass(const std::vector<double>& x, double fs_hz, double corner_hz);

}  // namespace elevsim
