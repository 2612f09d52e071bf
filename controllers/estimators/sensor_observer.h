#pragma once
// A steady-state Kalman filter's model of the car with its sensors as the host
// delivers them (controllers/sensor_chain.h): each measured row through its
// sensor's first-order low-pass. LQG's and GA-LQR's filter (SensorObserver)
// and IM-SMC's and GA-SMC's are built on it.
//
// The model: z(k+1) = A z_k + Bu u_k + Br r_k, and what the sensors see at tick
// k, x_k = C z_k + D u_{k-1} (the command of the tick before acts at the tick).
// A row with a low-pass of corner f_c > 0 delivers (FirstOrderLowPass)
//   y_k = a y_{k-1} + (c - a) x_{k-1} + (1 - c) x_k,
// so the filter's state appends, for each filtered row j, its sensor's output
// and input of the tick before, p_j = y_{k-1} and q_j = x_{k-1}:
//   zeta_k = [z_k; p; q],
//   zeta(k+1) = Ao zeta_k + Bo u_k + Eo u_{k-1} + Bro r_k,  y_k = Co zeta_k + Do u_{k-1}.
// Rows without a low-pass are the model's. No low-pass at all: zeta = z, the
// matrices are the model's and Eo = 0.
// A model whose outputs see the rail directly (an identified model's own
// coordinates fold the rail's rate into the state: x_k = C z_k + D u_{k-1} +
// Dr r_k) delivers y_k = ... + Dro r_k, and its filtered rows carry r_k into
// p and q through Bro: the same tick's r_k is then process noise and sensor
// noise at once, which the filter takes as their cross-covariance.
// A sensor's offset (SensorBias) is one more state per row that has one, b_r,
// constant in the model (a slow random walk in the filter's process noise) and
// added to the row: y_r += b_r (with_sensor_offsets). The control laws read
// z alone, so an offset the filter has found does not reach the force.

#include <Eigen/Dense>
#include <vector>

namespace elevsim {

struct SensorObserverModel {
  Eigen::MatrixXd A, Bu, Eu, Br, C, D;  // Ao, Bo, Eo, Bro, Co, Do above
  Eigen::MatrixXd Dr;                   // Dro: the rail's feedthrough into y_k (rows of C x r); empty: none
  int model_states = 0;                 // z's size; the state has 2 * filtered more, then the offsets
  int filtered = 0;                     // rows with a low-pass
  std::vector<double> offset_sd;        // the offset states' standard deviations (the last states)
  int states() const { return static_cast<int>(A.rows()); }
};

// the model with each row r's sensor low-pass of corner corner_hz[r] (0: none)
// at the sample period dt, Dr the rail's feedthrough into the rows (empty:
// none); throws std::invalid_argument for sizes that differ
SensorObserverModel with_sensor_lowpasses(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bu,
                                          const Eigen::MatrixXd& Br, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D,
                                          const std::vector<double>& corner_hz, double dt,
                                          const Eigen::MatrixXd& Dr = {});

// the model with an offset state for each row r with offset_sd[r] > 0 (the row's
// sensor offset's standard deviation, in its unit), appended after the others
SensorObserverModel with_sensor_offsets(SensorObserverModel m, const std::vector<double>& offset_sd);

// a filter solved in scaled units needs the appended states' scale too: each
// filtered row's typical size |C_r diag(t)| from the scale t of z, each offset's
// standard deviation
Eigen::VectorXd observer_state_scale(const SensorObserverModel& m, const Eigen::VectorXd& model_scale);

// the offset states' process noise in those units: a random walk that moves an
// offset by its standard deviation in kBiasWalk_s, per sample of period dt
// (the variance, added to the scaled W's diagonal)
void add_offset_walk(const SensorObserverModel& m, double dt, Eigen::MatrixXd& scaled_W);

// The filter at run time, in the predictor-corrector form
//   zeta_{k|k} = zeta_{k|k-1} + L (y_k - C zeta_{k|k-1} - D u_{k-1}),
//   zeta_{k+1|k} = A zeta_{k|k} + Bu u_k + Eu u_{k-1} + M e_k,
// e_k the tick's innovation and M the process noise's estimate from it (a
// model with a rail feedthrough; empty: none, KalmanFilterGains::M).
// Allocates nothing after construction.
class SensorObserver {
 public:
  SensorObserver() = default;
  SensorObserver(SensorObserverModel m, Eigen::MatrixXd L, Eigen::MatrixXd M = {});
  void reset();
  // the estimate at this tick from its measurements y (rows of C)
  const Eigen::VectorXd& correct(const Eigen::VectorXd& y);
  // to the next tick, with this tick's command u
  void predict(const Eigen::VectorXd& u);
  const Eigen::VectorXd& estimate() const { return post_; }
  const SensorObserverModel& model() const { return m_; }
  const Eigen::MatrixXd& gain() const { return L_; }
  const Eigen::MatrixXd& noise_gain() const { return M_; }  // M; empty: none

 private:
  SensorObserverModel m_;
  Eigen::MatrixXd L_, M_;
  Eigen::VectorXd prior_, post_, e_, u_prev_;
};

}  // namespace elevsim
