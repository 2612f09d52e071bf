#pragma once
// The design model of a setup's design basis (--design-model, ControllerSetup::
// design_basis), the one model lqg and ga-lqr are designed on and the GA's
// training loop (controllers/tuning/training_loop) closes around:
//   Analytic:   analytic_design_model, the analytic car (paper Eq. 4);
//   Identified: identified_design_model of the model identified on the car
//               (ControllerSetup::identified, the one IM-SMC is designed on),
//               made continuous (to_continuous) and, when the identification
//               recorded block means, with point-sampled outputs
//               (with_point_sampled_outputs), as IM-SMC uses it.
// Both at the setup's control period with its actuator lag.

#include "controllers/controller_registry.h"
#include "controllers/model/car_parameters.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

// throws std::invalid_argument for the identified basis without an identified
// model, or with one that lacks an output the design needs (naming it)
DesignModel basis_design_model(const CarParameters& p, const ControllerSetup& s);

}  // namespace elevsim
