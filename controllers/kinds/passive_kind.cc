#include "controllers/kinds/kind_parts.h"
#include "controllers/kinds/kinds.h"
#include "controllers/laws/passive_controller.h"

namespace elevsim {

ControllerEntry passive_kind() {
  ControllerEntry c = kind_entry("passive", "no active force (the paper's passive car)");
  c.baseline = c.in_benchmark = c.in_compare = true;
  c.make = [](const CarParameters&, const ControllerSetup&) { return std::make_unique<PassiveController>(); };
  c.colour = "#000000";
  return c;
}

}  // namespace elevsim
