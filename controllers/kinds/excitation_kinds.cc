#include "controllers/identification/excitation_controller.h"
#include "controllers/kinds/kind_parts.h"
#include "controllers/kinds/kinds.h"

namespace elevsim {

namespace {

ControllerEntry excitation_kind(ExcitationController::Kind kind) {
  const bool prbs = kind == ExcitationController::Kind::Prbs;
  ControllerEntry c = kind_entry(prbs ? "prbs" : "multisine",
                                 std::string("open-loop ") + (prbs ? "PRBS" : "multisine") +
                                     " excitation of the actuators (+-100 N), to record an identification experiment");
  c.excitation = true;
  c.make = [kind](const CarParameters&, const ControllerSetup& s) {
    return std::make_unique<ExcitationController>(kind, 100.0, s.seed);
  };
  return c;
}

}  // namespace

ControllerEntry prbs_kind() { return excitation_kind(ExcitationController::Kind::Prbs); }
ControllerEntry multisine_kind() { return excitation_kind(ExcitationController::Kind::Multisine); }

}  // namespace elevsim
