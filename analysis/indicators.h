#pragma once
// The paper's vibration indicators (Tables 1, 3-5): time-domain maximum and
// RMS, and the peak of the frequency-domain curve (FP).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/welch_psd.h"

namespace elevsim {

struct Indicator {
  double max = 0;         // max |x| over the window (signal unit)
  double rms = 0;         // RMS over the window (signal unit)
  double fp = 0;          // peak of the one-sided Welch PSD (unit^2/Hz)
  double fp_hz = 0;       // frequency of that peak (Hz)
  double band_lo_hz = 0;  // band holding the central 90% of the signal's energy:
  double band_hi_hz = 0;  //   5% of the PSD integral below lo, 5% above hi (Hz)
};

Indicator compute_indicator(const std::vector<double>& x, double fs_hz, const WelchOptions& opt = {});

nlohmann::json to_json(const Indicator& ind);

}  // namespace elevsim
