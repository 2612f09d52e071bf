#include "controllers/estimators/load_correction.h"

#include <algorithm>
#include <stdexcept>

namespace elevsim {

int name_index(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

ContinuousModel correct_for_load(const ContinuousModel& cm, const std::vector<std::string>& outputs,
                                 const std::array<double, 4>& h, const LoadOverModel& load) {
  // the scales of the car's rows: rho_F = m0/m_c, rho_M = I0/I_c
  const double rho_f = 1 / load.mass, rho_m = 1 / load.inertia;
  const int n = static_cast<int>(cm.Ac.rows());
  const std::vector<std::string> pos = {"x_c", "theta", "gap1", "gap2", "gap3", "gap4"};
  Eigen::MatrixXd Cq(6, n);
  for (int r = 0; r < 6; ++r) {
    const int o = name_index(outputs, pos[r]);
    if (o < 0 || n != 12)
      throw std::invalid_argument(
          "adaptation needs an identified model of order 12 with the outputs x_c, theta and "
          "gap1..gap4 (its physical coordinates)");
    Cq.row(r) = cm.C.row(o);
  }
  // q = P [x_c, theta, gap_1..4]: x_i = gap_i + x_c + h_i theta
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(6, 6);
  for (int i = 0; i < 4; ++i) {
    P(2 + i, 0) = 1;
    P(2 + i, 1) = h[i];
  }
  Eigen::MatrixXd T(12, n);
  T.topRows(6) = P * Cq;
  T.bottomRows(6) = P * Cq * cm.Ac;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(T);
  if (!lu.isInvertible() || lu.rcond() < 1e-12)
    throw std::invalid_argument("adaptation: the identified model's physical coordinates are singular");
  Eigen::VectorXd s = Eigen::VectorXd::Ones(12);
  s(6) = rho_f;
  s(7) = rho_m;
  // Q = T^{-1} (S - I) T: the change of the state derivative
  const Eigen::MatrixXd dS = (s.array() - 1).matrix().asDiagonal();
  const Eigen::MatrixXd Q = lu.solve(dS * T);
  ContinuousModel out = cm;
  out.Ac += Q * cm.Ac;
  out.Bc += Q * cm.Bc;
  // the measured accelerations: the net force and moment are functions of the
  // gaps and forces, the same for both loads, so a_com = F/m_c and theta'' = M/I_c
  // scale as the car's rows
  const int ia = name_index(outputs, "a_com"), it = name_index(outputs, "theta_ddot");
  if (ia >= 0) {
    out.C.row(ia) *= rho_f;
    out.D.row(ia) *= rho_f;
  }
  if (it >= 0) {
    out.C.row(it) *= rho_m;
    out.D.row(it) *= rho_m;
  }
  return out;
}

}  // namespace elevsim
