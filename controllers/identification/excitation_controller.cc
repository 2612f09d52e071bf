#include "controllers/identification/excitation_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace elevsim {

ExcitationController::ExcitationController(Kind kind, double amplitude_n, uint64_t seed, double hold_s)
    : kind_(kind), amplitude_(amplitude_n), hold_(hold_s), seed_(seed) {
  reset();
}

void ExcitationController::reset() {
  rng_.seed(seed_);
  switches_ = 0;
  level_.fill(0);
  tones_.assign(kShoes, {});
  const int count = 40;
  for (int i = 0; i < kShoes; ++i)
    for (int k = 0; k < count; ++k) {
      const double f = 0.2 * std::pow(40.0 / 0.2, k / (count - 1.0));
      tones_[i].push_back({f, 2 * std::numbers::pi * ((rng_() >> 11) * 0x1.0p-53)});
    }
  // peak of the sum over a long stretch, for the scale
  double peak = 0;
  for (double t = 0; t < 20; t += 1e-3) {
    double s = 0;
    for (const auto& tone : tones_[0]) s += std::sin(2 * std::numbers::pi * tone.f_hz * t + tone.phase);
    peak = std::max(peak, std::abs(s));
  }
  multisine_scale_ = peak > 0 ? 1.0 / (1.05 * peak) : 1.0;
  rng_.seed(seed_ * 7919 + 1);
}

void ExcitationController::compute(const Measurement& y, Forces& u) {
  if (kind_ == Kind::Prbs) {
    // switch k is at k hold_, counted (a sum of holds drifts, and so does the
    // engine's time: a tolerance of 1e-3 holds covers both for any run)
    if (y.t >= static_cast<double>(switches_) * hold_ - 1e-3 * hold_) {
      for (int i = 0; i < kShoes; ++i) level_[i] = (rng_() & 1) ? amplitude_ : -amplitude_;
      ++switches_;
    }
    u = level_;
    return;
  }
  for (int i = 0; i < kShoes; ++i) {
    double s = 0;
    for (const auto& tone : tones_[i]) s += std::sin(2 * std::numbers::pi * tone.f_hz * y.t + tone.phase);
    u[i] = std::clamp(amplitude_ * multisine_scale_ * s, -amplitude_, amplitude_);
  }
}

}  // namespace elevsim
