#pragma once
// Skyhook's gains as one table of {key, unit, meaning, range, member, search
// range}: SkyhookOptions' own validation, the ga-skyhook tuner
// (controllers/tuning/ga_skyhook_tuning) and the ga_skyhook_gains.json reader and
// writer (cases/controller_files) all read it.

#include <string>
#include <vector>

#include "controllers/laws/skyhook_controller.h"

namespace elevsim {

struct SkyhookGain {
  std::string key;      // as in ga_skyhook_gains.json
  std::string unit;     // SI unit
  std::string meaning;  // a few words, with the symbol of docs/control.md 5b
  bool zero_allowed;    // the range is [0, inf) (else (0, inf))
  double SkyhookOptions::*member;
  // ga-skyhook's search: log10 of the value (in unit) within [log10_lo, log10_hi];
  // not tuned: the hand value stays
  bool tuned;
  double log10_lo, log10_hi;

  // empty when v is allowed, else what is allowed ("must be positive (s)")
  std::string check(double v) const;
};

// c_x, c_theta, tau_s (tuned), tilt_tau_s (not tuned: the GA's training loop
// has no inclinometer coupling to tell it what a corner costs)
const std::vector<SkyhookGain>& skyhook_gains();

}  // namespace elevsim
