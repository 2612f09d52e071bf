#include "controllers/model/design_basis.h"

#include <stdexcept>

#include "controllers/identification/model_resampling.h"

namespace elevsim {

DesignModel basis_design_model(const CarParameters& p, const ControllerSetup& s) {
  if (s.design_basis == DesignBasis::Analytic) return analytic_design_model(p, s.control_period_s, s.actuator_lag_s);
  if (!s.identified) throw std::invalid_argument("the identified design basis needs an identified model");
  ContinuousModel cm = to_continuous(*s.identified);
  // the identification's block means (elevsim identify, IM-SMC's experiment), as IM-SMC corrects them
  if (s.identified_reading.block_mean_outputs)
    cm = with_point_sampled_outputs(cm, s.identified->dt, s.identified_reading.block_mean_subsample_s);
  return identified_design_model(cm, s.identified_outputs, p, s.control_period_s, s.actuator_lag_s);
}

}  // namespace elevsim
