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

// a skyhook kind: its effort knob, and `make` on the gains `gains` takes from the setup
ControllerEntry skyhook_family(const std::string& name, std::string help, std::string colour,
                               SkyhookOptions (*gains)(const ControllerSetup&)) {
  ControllerEntry c = kind_entry(name, std::move(help));
  c.effort_knob = kSkyhookKnob;
  c.colour = std::move(colour);
  c.make = [name, gains](const CarParameters& p, const ControllerSetup& s) {
    return std::make_unique<SkyhookController>(p, s.control_period_s, scaled_gains(gains(s), s), name);
  };
  return c;
}

}  // namespace

ControllerEntry skyhook_kind() {
  ControllerEntry c = skyhook_family(
      "skyhook",
      "skyhook damping of the car's absolute velocity and tilt rate from its accelerometers "
      "(the industry's active roller guides), their gravity reading corrected with a gyro-based tilt; hand gains",
      "#E69F00", [](const ControllerSetup& s) { return s.hand.get<SkyhookOptions>(); });
  c.in_benchmark = true;
  return c;
}

ControllerEntry skyhook_no_tilt_kind() {
  ControllerEntry c =
      skyhook_family("skyhook-no-tilt", "skyhook with its tilt damping off (c_theta = 0): what damping the tilt adds",
                     "#117733", [](const ControllerSetup& s) {
                       SkyhookOptions o = s.hand.get<SkyhookOptions>();
                       o.c_theta = 0;
                       return o;
                     });
  c.ablation = true;
  return c;
}

ControllerEntry ga_skyhook_kind() {
  ControllerEntry c = skyhook_family(
      "ga-skyhook", "skyhook with its gains tuned by the GA, with GA-LQR's budget and training rail", "#999933",
      [](const ControllerSetup& s) { return tuned_or_throw<SkyhookOptions>(s, "ga-skyhook", "gains"); });
  c.in_benchmark = true;
  c.tuned = &ga_skyhook_gains_part();
  return c;
}

}  // namespace elevsim
