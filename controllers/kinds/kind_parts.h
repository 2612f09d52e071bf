#pragma once
// What the kinds' files share: an entry with its name and help, the setup's
// effort scale checked, and a tuned part's values a kind cannot run without.

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "controllers/controller_registry.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/lqg_controller.h"

namespace elevsim {

inline ControllerEntry kind_entry(std::string name, std::string help) {
  ControllerEntry e;
  e.name = std::move(name);
  e.help = std::move(help);
  return e;
}

// ControllerSetup::effort_scale; throws std::invalid_argument unless positive and finite
inline double checked_effort_scale(const ControllerSetup& s) {
  if (!(s.effort_scale > 0) || !std::isfinite(s.effort_scale))
    throw std::invalid_argument("the effort scale must be a positive number");
  return s.effort_scale;
}

// the tuned values of type T, which the law `name` cannot run without
template <class T>
const T& tuned_or_throw(const ControllerSetup& s, const std::string& name, const std::string& what) {
  const T* t = s.tuned.find<T>();
  if (!t) throw std::invalid_argument(name + " needs its tuned " + what);
  return *t;
}

// the effort knob (ControllerEntry::effort_knob) of every law on LQR weights
inline constexpr const char* kLqrEffortKnob = "the control weight r / k^2";
// the LQR weights with the control weight r / k^2 (k the setup's effort
// scale): cheaper force, more of it (lqr_kinds.cc)
LqrWeights scaled_lqr_weights(LqrWeights w, const ControllerSetup& s);

// the sliding-mode law's options `o` with the identified model's reading
// (block means, the car it describes) taken from the setup (im_smc_kinds.cc)
ImSmcOptions with_identified_reading(ImSmcOptions o, const IdentifiedReading& r);

}  // namespace elevsim
