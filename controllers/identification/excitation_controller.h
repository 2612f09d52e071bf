#pragma once
// Identification excitation through the guide-shoe actuators (elevsim identify):
//  - prbs: each actuator independently +-amplitude, held for `hold_s`, the sign
//    drawn at random (seeded) at each switch;
//  - multisine: per actuator a sum of sines at 0.2..40 Hz (log-spaced, random
//    phases, seeded), scaled so that its peak is `amplitude`.
// The amplitude must stay inside the actuators' force limit.

#include <cstdint>
#include <random>
#include <vector>

#include "controllers/controller.h"

namespace elevsim {

class ExcitationController final : public Controller {
 public:
  enum class Kind { Prbs, Multisine };
  ExcitationController(Kind kind, double amplitude_n, uint64_t seed, double hold_s = 0.02);
  std::string name() const override { return kind_ == Kind::Prbs ? "excitation-prbs" : "excitation-multisine"; }
  std::string sensors_used() const override { return "none (open-loop excitation)"; }
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;

 private:
  Kind kind_;
  double amplitude_, hold_;
  uint64_t seed_;
  std::mt19937_64 rng_;
  long switches_ = 0;  // the next switch is at switches_ hold_
  Forces level_{};
  struct Tone {
    double f_hz, phase;
  };
  std::vector<std::vector<Tone>> tones_;  // per actuator
  double multisine_scale_ = 1;
};

}  // namespace elevsim
