#include "controllers/model/car_state_space.h"

#include <stdexcept>

namespace elevsim {

std::string output_name(Output o) {
  switch (o) {
    case Output::CarDisplacement: return "x_c";
    case Output::Tilt: return "theta";
    case Output::CarAcceleration: return "a_com";
    case Output::TiltAcceleration: return "theta_ddot";
    case Output::FloorAcceleration: return "a_floor";
    case Output::CarVelocity: return "v_c";
    case Output::TiltRate: return "theta_dot";
    case Output::Shoe1: return "x1";
    case Output::Shoe2: return "x2";
    case Output::Shoe3: return "x3";
    case Output::Shoe4: return "x4";
  }
  throw std::logic_error("unknown output");
}

std::vector<Output> paper_outputs() {
  return {Output::CarDisplacement, Output::Tilt, Output::CarAcceleration, Output::TiltAcceleration};
}

Eigen::PermutationMatrix<kStates> paper_state_order() {
  // X(2j) = q_j, X(2j+1) = q_j'  with [q; q'] indexed 0..5 and 6..11
  Eigen::PermutationMatrix<kStates> P;
  for (int j = 0; j < 6; ++j) {
    P.indices()(j) = 2 * j;
    P.indices()(6 + j) = 2 * j + 1;
  }
  return P;
}

Eigen::MatrixXd StateSpace::B() const {
  Eigen::MatrixXd b(A.rows(), B_rail.cols() + B_u.cols());
  b << B_rail, B_u;
  return b;
}

Eigen::MatrixXd StateSpace::D() const {
  Eigen::MatrixXd d(C.rows(), D_rail.cols() + D_u.cols());
  d << D_rail, D_u;
  return d;
}

StateSpace make_state_space(const CarParameters& p, const std::vector<Output>& outputs) {
  const CarDynamics dyn = make_car_dynamics(p);
  const Matrix6d Minv = dyn.M.inverse();  // diagonal

  // first-order form in z = [q; q']:  z' = F z + G_rail r + G_u u
  Eigen::Matrix<double, 12, 12> F = Eigen::Matrix<double, 12, 12>::Zero();
  F.topRightCorner<6, 6>().setIdentity();
  F.bottomLeftCorner<6, 6>() = -Minv * dyn.K;
  F.bottomRightCorner<6, 6>() = -Minv * dyn.C;
  Eigen::Matrix<double, 12, 8> G_rail = Eigen::Matrix<double, 12, 8>::Zero();
  G_rail.bottomLeftCorner<6, 4>() = Minv * dyn.K_r;
  G_rail.bottomRightCorner<6, 4>() = Minv * dyn.C_r;
  Eigen::Matrix<double, 12, 4> G_u = Eigen::Matrix<double, 12, 4>::Zero();
  G_u.bottomRows<6>() = Minv * dyn.B_u;

  // accelerations q'' = rows 6..11 of the first-order form
  auto acc_row = [&](int j, Eigen::RowVectorXd& c, Eigen::RowVectorXd& dr, Eigen::RowVectorXd& du) {
    c = F.row(6 + j);
    dr = G_rail.row(6 + j);
    du = G_u.row(6 + j);
  };

  const int ny = static_cast<int>(outputs.size());
  Eigen::MatrixXd Cz = Eigen::MatrixXd::Zero(ny, 12);
  Eigen::MatrixXd Dr = Eigen::MatrixXd::Zero(ny, 8);
  Eigen::MatrixXd Du = Eigen::MatrixXd::Zero(ny, 4);
  for (int k = 0; k < ny; ++k) {
    Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(12), dr = Eigen::RowVectorXd::Zero(8),
                       du = Eigen::RowVectorXd::Zero(4);
    switch (outputs[k]) {
      case Output::CarDisplacement: c(0) = 1; break;
      case Output::Tilt: c(1) = 1; break;
      case Output::CarVelocity: c(6) = 1; break;
      case Output::TiltRate: c(7) = 1; break;
      case Output::Shoe1: c(2) = 1; break;
      case Output::Shoe2: c(3) = 1; break;
      case Output::Shoe3: c(4) = 1; break;
      case Output::Shoe4: c(5) = 1; break;
      case Output::CarAcceleration: acc_row(0, c, dr, du); break;
      case Output::TiltAcceleration: acc_row(1, c, dr, du); break;
      case Output::FloorAcceleration: {
        // a point at height z on the car moves x_c + z theta (small angle)
        Eigen::RowVectorXd c1, dr1, du1;
        acc_row(0, c, dr, du);
        acc_row(1, c1, dr1, du1);
        c += p.floor_height * c1;
        dr += p.floor_height * dr1;
        du += p.floor_height * du1;
        break;
      }
    }
    Cz.row(k) = c;
    Dr.row(k) = dr;
    Du.row(k) = du;
  }

  // change of coordinates X = P z (paper's interleaved ordering)
  const auto P = paper_state_order();
  StateSpace ss;
  ss.A = P * F * P.transpose();
  ss.B_rail = P * G_rail;
  ss.B_u = P * G_u;
  ss.C = Cz * P.transpose();
  ss.D_rail = Dr;
  ss.D_u = Du;
  ss.outputs = outputs;
  return ss;
}

}  // namespace elevsim
