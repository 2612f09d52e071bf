#pragma once
// H-infinity output feedback from the car's sensors ("hinf"): the robust law
// of the literature the paper sets itself against (its refs. 9-12),
// synthesised by SLICOT SB10DD (controllers/laws/hinf_synthesis.h) on the
// design basis's model (the analytic car or the identified one) with the
// actuator lag, and the sensors as the host delivers them (the inclinometer's
// coupling, each sensor's low-pass: delivered_sensor_model).
//
// The generalized plant, in the units LQG's Riccati equations use
// (design_state_scale; forces per kForceScale, measurements per their noise):
//   state  s = [zeta; u_{k-1}; l]: the sensor model's state, the command of
//          the tick before (the sensors see it: y_k = C zeta + D u_{k-1}), and
//          the washout's low-pass states l of the sensors with an offset;
//   w = [rail x_r, v_r at their rms; sensor noise, one sample's sd each;
//        a small process noise on zeta (as LQG's filter); w_D, the input
//        uncertainty's signal];
//   z = [LQG's weighted performance outputs sqrt(q_i) perf_i / scale_i;
//        sqrt(r) u / kForceScale; delta u / kForceScale];
//   y = the eight sensors, those with an offset (accelerometers, tilt sensor,
//       gyro) through a first-order washout y - l, l(k+1) = a l + (1 - a) y.
// The uncertainty channel: the force applied is u + delta |u| w_D, a
// multiplicative input uncertainty of weight delta (HinfOptions::
// input_uncertainty). The washout keeps an offset out of the force: its gain
// at 0 Hz is zero. With the weights of LQG and gamma -> infinity the design is
// the H2 (LQG) one; gamma is taken a factor above the least the bisection
// finds (docs/control.md "H-infinity").

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/laws/hinf_synthesis.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

struct HinfOptions {
  LqrWeights weights;               // on the performance outputs and the force: LQG's hand weights
  double input_uncertainty = 0.25;  // delta: covers a lag 0.8-1.2 x tau, |tau - tau'| / tau' <= 0.25
  double washout_hz = 0.1;          // the offset sensors' washout corner (Hz)
  double gamma_factor = 1.2;        // gamma = factor x the least admissible gamma
  double process_sd = 1e-4;         // the small process noise on every scaled state (LQG's filter's 1e-8 variance)
};

// the plant above, for tests and the synthesis
GeneralizedPlant hinf_generalized_plant(const DesignModel& dm, const NoiseModel& noise, const HinfOptions& o);

// rows of the generalized plant's w and z, by name, for tests and reports
struct HinfChannels {
  int rail = 0, noise = 0, process = 0, uncertainty = 0;  // first column of each block of w
  int perf = 0, force = 0, uncertainty_out = 0;           // first row of each block of z
};
HinfChannels hinf_channels(const DesignModel& dm, const NoiseModel& noise);

class HinfController final : public Controller {
 public:
  HinfController(const DesignModel& dm, const CarParameters& p, const NoiseModel& noise, const HinfOptions& o,
                 std::string name = "hinf");
  std::string name() const override { return name_; }
  std::string sensors_used() const override;
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;
  std::string diagnostics_key() const override { return "hinf"; }
  std::vector<DiagnosticValue> diagnostic_values() const override;
  // the closed loop of the generalized plant and the controller
  double design_loop_spectral_radius() const override { return design_rho_; }

  const HinfSynthesis& synthesis() const { return syn_; }
  // the H-infinity norm of the loop the input uncertainty closes (w_D -> z_D,
  // on a frequency grid): below 1, the design model's loop stays stable for
  // every force error (I + delta Delta) u with ||Delta|| <= 1; 0 without the channel
  double uncertainty_loop_gain() const { return uncertainty_loop_gain_; }
  const GeneralizedPlant& plant() const { return plant_; }

 private:
  GeneralizedPlant plant_;
  HinfSynthesis syn_;
  std::string name_;
  std::array<double, kShoes> u_max_{};
  std::vector<int> washed_;  // sensor rows through the washout
  double washout_a_ = 0;     // its low-pass decay per tick
  double uncertainty_loop_gain_ = 0;
  double design_rho_ = 0;
  Eigen::VectorXd y_scale_inv_;  // 1 / one sample's noise sd, per sensor
  // preallocated (compute() does not allocate)
  Eigen::VectorXd x_, x_next_, l_, y_, us_;
};

}  // namespace elevsim
