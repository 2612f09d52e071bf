#pragma once
// Continuous state-space form of the car (paper Eq. 4):
//
//   X' = A X + B_rail r + B_u u,     Y = C X + D_rail r + D_u u
//
// X = [x_c, x_c', theta_c, theta_c', x_1, x_1', ..., x_4, x_4']   (paper's ordering, 12)
// r = [x_r1..x_r4, v_r1..v_r4]  rail displacement (m) and velocity (m/s) at the rollers (8)
// u = [u_1..u_4]                 guide-shoe actuator forces (N) (4)

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "controllers/model/car_dynamics.h"

namespace elevsim {

inline constexpr int kStates = 12;
inline constexpr int kRailInputs = 8;
inline constexpr int kForceInputs = 4;

// Measurable quantities; the paper's output Y is the first four.
enum class Output {
  CarDisplacement,    // x_c (m)
  Tilt,               // theta_c (rad)
  CarAcceleration,    // x_c'' at the centre of mass (m/s^2)
  TiltAcceleration,   // theta_c'' (rad/s^2)
  FloorAcceleration,  // lateral acceleration at the floor centre (m/s^2)
  CarVelocity,        // x_c' (m/s)
  TiltRate,           // theta_c' (rad/s)
  Shoe1,
  Shoe2,
  Shoe3,
  Shoe4,  // roller displacements x_i (m)
};
std::string output_name(Output o);
std::vector<Output> paper_outputs();  // [x_c, theta_c, x_c'', theta_c'']

struct StateSpace {
  Eigen::MatrixXd A;       // n x n
  Eigen::MatrixXd B_rail;  // n x 8
  Eigen::MatrixXd B_u;     // n x 4
  Eigen::MatrixXd C;       // ny x n
  Eigen::MatrixXd D_rail;  // ny x 8
  Eigen::MatrixXd D_u;     // ny x 4
  std::vector<Output> outputs;

  // [B_rail B_u] and [D_rail D_u]: inputs ordered [r; u]
  Eigen::MatrixXd B() const;
  Eigen::MatrixXd D() const;
};

StateSpace make_state_space(const CarParameters& p, const std::vector<Output>& outputs = paper_outputs());

// permutation from [q; q'] to the paper's interleaved state X
Eigen::PermutationMatrix<kStates> paper_state_order();

}  // namespace elevsim
