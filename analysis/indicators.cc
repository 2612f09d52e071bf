#include "analysis/indicators.h"

#include <cmath>

namespace elevsim {

Indicator compute_indicator(const std::vector<double>& x, double fs_hz, const WelchOptions& opt) {
  Indicator r;
  double ss = 0;
  for (double v : x) {
    r.max = std::max(r.max, std::abs(v));
    ss += v * v;
  }
  r.rms = std::sqrt(ss / x.size());

  const Spectrum s = welch_psd(x, fs_hz, opt);
  size_t kp = 1;  // skip DC: the mean is removed per segment
  for (size_t k = 1; k < s.psd.size(); ++k)
    if (s.psd[k] > s.psd[kp]) kp = k;
  r.fp = s.psd[kp];
  r.fp_hz = s.f_hz[kp];

  // cumulative energy by the trapezoid-free rectangle rule (bins of width df)
  double total = 0;
  for (double p : s.psd) total += p;
  double cum = 0;
  bool lo_set = false;
  r.band_hi_hz = s.f_hz.back();
  for (size_t k = 0; k < s.psd.size(); ++k) {
    cum += s.psd[k];
    if (!lo_set && cum >= 0.05 * total) {
      r.band_lo_hz = s.f_hz[k];
      lo_set = true;
    }
    if (cum >= 0.95 * total) {
      r.band_hi_hz = s.f_hz[k];
      break;
    }
  }
  return r;
}

nlohmann::json to_json(const Indicator& ind) {
  return {{"max", ind.max},
          {"rms", ind.rms},
          {"fp", ind.fp},
          {"fp_hz", ind.fp_hz},
          {"band_hz", {ind.band_lo_hz, ind.band_hi_hz}}};
}

}  // namespace elevsim
