#include "controllers/kinds/kind_parts.h"
#include "controllers/kinds/kinds.h"
#include "controllers/laws/hinf_controller.h"
#include "controllers/model/design_basis.h"

namespace elevsim {

ControllerEntry hinf_kind() {
  ControllerEntry c = kind_entry("hinf",
                                 "H-infinity output feedback from the car's sensors (SLICOT SB10DD), LQG's weights, "
                                 "a 25 % input uncertainty and a washout of the offset sensors");
  c.uses_design_basis = c.in_benchmark = true;
  c.effort_knob = kLqrEffortKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    HinfOptions o;
    o.weights = scaled_lqr_weights(o.weights, s);
    return std::make_unique<HinfController>(basis_design_model(p, s), p, s.noise, o);
  };
  c.colour = "#009E73";
  return c;
}

}  // namespace elevsim
