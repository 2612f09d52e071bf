#include "controllers/identification/online_identifier.h"

#include <stdexcept>

#include "controllers/model/control_design_model.h"  // kGravity

namespace elevsim {

namespace {

RlsOptions rls_options(const OnlineIdentifierOptions& o, double dt) {
  if (o.p < 1 || o.decimation < 1) throw std::invalid_argument("online identification: p and decimation must be >= 1");
  if (!(o.memory_s > dt)) throw std::invalid_argument("online identification: the memory must exceed the sample time");
  return forgetting_rls(dt, o.memory_s, o.initial_p, o.max_trace);
}
}  // namespace

OnlineIdentifier::OnlineIdentifier(std::unique_ptr<Controller> inner, double control_period_s, double floor_height_m,
                                   const OnlineIdentifierOptions& opt)
    : inner_(std::move(inner)),
      opt_(opt),
      dt_(control_period_s * opt.decimation),
      floor_height_(floor_height_m),
      rls_(regressors(), kOutputs, rls_options(opt, dt_)),
      window_(kInputs, kOutputs, opt.p) {
  if (!inner_) throw std::invalid_argument("online identification needs a controller to watch");
  if (!(floor_height_m != 0))
    throw std::invalid_argument("online identification: the floor accelerometer's height is 0");
  reset();
}

std::string OnlineIdentifier::sensors_used() const {
  return inner_->sensors_used() +
         "; online identification: actuator force sensors, tilt sensor, accelerometers at the centre of mass and the "
         "floor, and the rail at the rollers from a rail map (a known input)";
}

void OnlineIdentifier::reset() {
  inner_->reset();
  rls_.reset();
  f_sum_.setZero();
  y_sum_.setZero();
  in_block_ = 0;
  window_.reset();
  updates_ = 0;
  y_now_.setZero();
  error_si_.setZero();
}

void OnlineIdentifier::compute(const Measurement& y, Forces& u) {
  inner_->compute(y, u);
  // this tick's inputs (the forces as applied, the mapped rail) and outputs, scaled
  for (int i = 0; i < 4; ++i) {
    f_sum_(i) += y.force[i] / kForceScale;
    f_sum_(4 + i) += y.rail_map[i] / kRailScale;
  }
  y_sum_(0) += y.theta / kOutputScale[0];
  y_sum_(1) += (y.a_com + kGravity * y.theta) / kOutputScale[1];
  y_sum_(2) += (y.a_floor - y.a_com) / floor_height_ / kOutputScale[2];
  if (++in_block_ < opt_.decimation) return;
  const double w = 1.0 / opt_.decimation;
  y_now_ = y_sum_ * w;
  const Eigen::Matrix<double, kInputs, 1> f_now = f_sum_ * w;
  const Eigen::VectorXd& phi = window_.regressor(f_now);
  if (window_.full()) {  // a full window of the past
    rls_.update(phi, y_now_);
    for (int o = 0; o < kOutputs; ++o) error_si_(o) = rls_.error()(o) * kOutputScale[o];
    ++updates_;
  }
  window_.push(f_now, y_now_);
  f_sum_.setZero();
  y_sum_.setZero();
  in_block_ = 0;
}

std::vector<DiagnosticColumn> OnlineIdentifier::diagnostic_columns() const {
  std::vector<DiagnosticColumn> c = inner_->diagnostic_columns();
  c.push_back({"rls_error_theta", [this] { return error_si_(0); }});
  c.push_back({"rls_error_xddot_c", [this] { return error_si_(1); }});
  c.push_back({"rls_error_theta_ddot", [this] { return error_si_(2); }});
  return c;
}

}  // namespace elevsim
