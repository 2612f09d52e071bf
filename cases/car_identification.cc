#include "cases/car_identification.h"

#include "controllers/identification/lifted_realisation.h"
#include "controllers/identification/sensor_outputs.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

CarModel identify_car_model(const ExperimentData& d, const CarModelOptions& o) {
  CarModel m;
  m.real = identify_realisation(d.F, d.Y, d.dt, d.input_names, o.realisation);
  if (o.eq15) {  // the paper's Eq. (15) at p = 2 (p ny >= 12), realised (Ho-Kalman)
    const HankelToeplitzModel ls = identify_lifted_ls(d.F, d.Y, d.input_names, {2, 0.0});
    const Eigen::VectorXd sf = (d.F.colwise().squaredNorm() / d.F.rows()).cwiseSqrt().transpose();
    const Eigen::VectorXd sy = (d.Y.colwise().squaredNorm() / d.Y.rows()).cwiseSqrt().transpose();
    LiftedRealisationOptions lo;
    lo.order = static_cast<int>(m.real.model.A.rows());
    m.real.model = realise_lifted(ls, d.dt, sf, sy, lo).model;
  }
  m.model = m.real.model;
  m.outputs = d.output_names;
  if (o.from_sensors) {  // theta and x_c'' as rows of the model (controllers/identification/sensor_outputs.h)
    try {
      const CarOutputs co = car_outputs_from_sensors(m.real.model, d.output_names, kGravity);
      m.model = co.model;
      m.outputs = co.outputs;
      m.tilt_direct_residual = co.tilt_direct_residual;
    } catch (const std::exception& e) {
      throw CarOutputsError(e.what());
    }
  }
  return m;
}

}  // namespace elevsim
