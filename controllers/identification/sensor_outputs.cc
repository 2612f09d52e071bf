#include "controllers/identification/sensor_outputs.h"

#include <stdexcept>

#include "controllers/estimators/load_correction.h"
#include "controllers/identification/model_resampling.h"

namespace elevsim {

CarOutputs car_outputs_from_sensors(const DiscreteStateSpace& id, const std::vector<std::string>& outputs, double g) {
  if (static_cast<long>(outputs.size()) != id.C.rows())
    throw std::invalid_argument("output names (" + std::to_string(outputs.size()) + ") do not match the rows of C (" +
                                std::to_string(id.C.rows()) + ")");
  const int ias = name_index(outputs, "a_com_sensor"), itt = name_index(outputs, "theta_ddot"),
            itd = name_index(outputs, "theta_dot");
  if (ias < 0 || itt < 0 || itd < 0)
    throw std::invalid_argument("the car's outputs from its sensors need a_com_sensor, theta_ddot and theta_dot");
  if (!(g > 0)) throw std::invalid_argument("gravity must be positive");
  const ContinuousModel cm = to_continuous(id);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(cm.Ac.transpose());
  if (!lu.isInvertible())
    throw std::invalid_argument("the identified model has a pole at s = 0: no tilt from the gyro");
  // C_theta Ac = C_td  <=>  Ac^T C_theta^T = C_td^T
  const Eigen::RowVectorXd Ctheta = lu.solve(id.C.row(itd).transpose()).transpose();

  const long n = id.A.rows(), nu = id.B.cols();
  std::vector<int> gaps;
  for (int i = 0; i < static_cast<int>(outputs.size()); ++i)
    if (outputs[static_cast<size_t>(i)].rfind("gap", 0) == 0) gaps.push_back(i);
  const long ny = 3 + static_cast<long>(gaps.size());
  CarOutputs out;
  out.model = id;
  out.model.C.resize(ny, n);
  out.model.D = Eigen::MatrixXd::Zero(ny, nu);
  out.model.C.row(0) = Ctheta;  // theta: no feedthrough
  out.model.C.row(1) = id.C.row(ias) + g * Ctheta;
  out.model.D.row(1) = id.D.row(ias);
  out.model.C.row(2) = id.C.row(itt);
  out.model.D.row(2) = id.D.row(itt);
  out.outputs = {"theta", "a_com", "theta_ddot"};
  for (size_t k = 0; k < gaps.size(); ++k) {
    out.model.C.row(3 + static_cast<long>(k)) = id.C.row(gaps[k]);
    out.model.D.row(3 + static_cast<long>(k)) = id.D.row(gaps[k]);
    out.outputs.push_back(outputs[static_cast<size_t>(gaps[k])]);
  }
  const double rate_change = (id.C.row(itd) * cm.Bc).norm() * id.dt;
  out.tilt_direct_residual = rate_change > 0 ? (Ctheta * cm.Bc).norm() / rate_change : 0;
  return out;
}

}  // namespace elevsim
