#include "controllers/laws/skyhook_gains.h"

#include <cmath>

namespace elevsim {

std::string SkyhookGain::check(double v) const {
  const bool in = std::isfinite(v) && (zero_allowed ? v >= 0 : v > 0);
  return in ? std::string()
            : std::string("must be ") + (zero_allowed ? "zero or positive" : "positive") + " (" + unit + ")";
}

const std::vector<SkyhookGain>& skyhook_gains() {
  // search ranges two decades either side of the hand gains (c_x 1.2e4, c_theta
  // 2.4e4) and of tau (1 s: corners 0.005..5 Hz)
  static const std::vector<SkyhookGain> t = {
      {"c_x", "N s/m", "skyhook damping of translation c_x", true, &SkyhookOptions::c_x, true, 2, 6},
      {"c_theta", "N m s/rad", "skyhook damping of tilt c_theta", true, &SkyhookOptions::c_theta, true, 2.4, 6.4},
      {"tau_s", "s", "leaky integrators' time constant tau", false, &SkyhookOptions::tau_s, true, -1.5, 1.5},
      {"tilt_tau_s", "s", "complementary tilt's time constant tau_c (0: the inclinometer alone)", true,
       &SkyhookOptions::tilt_tau_s, false, 0, 0},
  };
  return t;
}

}  // namespace elevsim
