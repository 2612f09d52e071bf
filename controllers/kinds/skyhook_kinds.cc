#include "controllers/kinds/kind_parts.h"
#include "controllers/kinds/kinds.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/tuning/ga_skyhook_tuning.h"

namespace elevsim {

namespace {

constexpr const char* kSkyhookKnob = "the skyhook gains c_x, c_theta x k";

SkyhookOptions scaled_gains(SkyhookOptions o, const ControllerSetup& s) {
  const double k = checked_effort_scale(s);
  o.c_x *= k;
  o.c_theta *= k;
  return o;
}

}  // namespace

ControllerEntry skyhook_kind() {
  ControllerEntry c = kind_entry(
      "skyhook",
      "skyhook damping of the car's absolute velocity and tilt rate from its accelerometers "
      "(the industry's active roller guides), their gravity reading corrected with a gyro-based tilt; hand gains");
  c.in_benchmark = true;
  c.effort_knob = kSkyhookKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    return std::make_unique<SkyhookController>(p, s.control_period_s, scaled_gains(s.hand.get<SkyhookOptions>(), s));
  };
  c.colour = "#E69F00";
  return c;
}

ControllerEntry skyhook_no_tilt_kind() {
  ControllerEntry c =
      kind_entry("skyhook-no-tilt", "skyhook with its tilt damping off (c_theta = 0): what damping the tilt adds");
  c.ablation = true;
  c.effort_knob = kSkyhookKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    SkyhookOptions o = s.hand.get<SkyhookOptions>();
    o.c_theta = 0;
    return std::make_unique<SkyhookController>(p, s.control_period_s, scaled_gains(o, s), "skyhook-no-tilt");
  };
  c.colour = "#117733";
  return c;
}

ControllerEntry ga_skyhook_kind() {
  ControllerEntry c =
      kind_entry("ga-skyhook", "skyhook with its gains tuned by the GA, with GA-LQR's budget and training rail");
  c.in_benchmark = true;
  c.tuned = &ga_skyhook_gains_part();
  c.effort_knob = kSkyhookKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    const SkyhookOptions& gains = tuned_or_throw<SkyhookOptions>(s, "ga-skyhook", "gains");
    return std::make_unique<SkyhookController>(p, s.control_period_s, scaled_gains(gains, s), "ga-skyhook");
  };
  c.colour = "#999933";
  return c;
}

}  // namespace elevsim
