#include "controllers/laws/passive_controller.h"

namespace elevsim {

void PassiveController::compute(const Measurement&, Forces& u) { u.fill(0.0); }

}  // namespace elevsim
