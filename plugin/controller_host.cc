#include "plugin/controller_host.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <shared_mutex>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "common/input_error.h"

namespace elevsim {

namespace {

constexpr uint64_t kForceStream = 0x9e3779b97f4a7c15ULL;  // the force sensors' and second accelerometers' stream
constexpr uint64_t kMapStream = 0xc2b2ae3d27d4eb4fULL;    // the rail map's errors

std::shared_mutex& registry_mutex() {
  static std::shared_mutex m;
  return m;
}
std::unordered_map<const mjData*, ControllerHost*>& registry() {
  static std::unordered_map<const mjData*, ControllerHost*> r;
  return r;
}
// counts the registry's changes (a bind, an unbind), under its lock
std::atomic<uint64_t>& registry_version() {
  static std::atomic<uint64_t> v{0};
  return v;
}

void route_control(const mjModel* m, mjData* d) {
  // a thread steps one mjData at a time, four calls a step: the host found for
  // the last one is kept while the registry has not changed since
  thread_local const mjData* last_d = nullptr;
  thread_local ControllerHost* last_host = nullptr;
  thread_local uint64_t last_version = ~uint64_t{0};
  const uint64_t version = registry_version().load(std::memory_order_acquire);
  if (d != last_d || version != last_version) {
    std::shared_lock lock(registry_mutex());
    auto it = registry().find(d);
    last_host = it == registry().end() ? nullptr : it->second;  // null: not ours
    last_d = d;
    last_version = version;  // read before the look-up: a change since then looks again
  }
  if (last_host) last_host->on_control(m, d);
}

void install_callback_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mjcb_control && mjcb_control != route_control)
      throw std::logic_error("mjcb_control is already taken by another component");
    mjcb_control = route_control;
  });
}

}  // namespace

void check_host_timing(double control_rate_hz, double delay_s, double timestep_s) {
  if (!(control_rate_hz > 0) || !std::isfinite(control_rate_hz))
    throw InputError::about_fields("{control_rate_hz} must be positive (Hz)");
  const double period = 1.0 / control_rate_hz, ratio = period / timestep_s;
  if (ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    std::ostringstream m;
    m << "{control_rate_hz} " << control_rate_hz << ": the control period 1/rate must be a whole number of the "
      << "engine's timesteps (" << timestep_s << " s), e.g. " << 1.0 / timestep_s << " Hz";
    throw InputError::about_fields(m.str());
  }
  if (!(delay_s >= 0)) throw InputError::about_fields("{delay_s} must be non-negative (s)");
  const double ticks = delay_s / period;
  if (std::abs(ticks - std::round(ticks)) > 1e-6) {
    std::ostringstream m;
    m << "{delay_s} " << delay_s << " s: use a whole number of control periods (" << period << " s)";
    throw InputError::about_fields(m.str());
  }
}

ControllerHost::ControllerHost(const EngineModel& engine, mjData* d, Controller* controller, const RailExcitation& rail,
                               HostOptions opt)
    : engine_(engine), d_(d), controller_(controller), rail_(rail), tick_sensors_(engine.model(), engine.idx()) {
  const double h = engine.timestep();
  check_host_timing(opt.control_rate_hz, opt.delay_s, h);
  period_ = 1.0 / opt.control_rate_hz;
  rk4_ = engine.model()->opt.integrator == mjINT_RK4;
  t0_ = d->time;
  last_call_ = d->time;
  opt_ = opt;
  if (opt.noise.on) {
    if (!(opt.noise.accel >= 0 && opt.noise.tilt >= 0 && opt.noise.rate >= 0 && opt.noise.gap >= 0 &&
          opt.noise.force >= 0))
      throw InputError("sensor noise densities must be non-negative");
    const double k = std::sqrt(opt.control_rate_hz / 2);  // density -> std of one sample
    sd_accel_ = opt.noise.accel * k;
    sd_tilt_ = opt.noise.tilt * k;
    sd_rate_ = opt.noise.rate * k;
    sd_gap_ = opt.noise.gap * k;
    sd_force_ = opt.noise.force * k;
  }
  rng_.seed(opt.noise.seed);
  rng_force_.seed(opt.noise.seed ^ kForceStream);
  rng_map_.seed(opt.rail_map.seed ^ kMapStream);
  const SensorResponse& r = opt.sensors;
  for (double f : {r.accel_hz, r.tilt_hz, r.rate_hz, r.gap_hz, r.force_hz})
    if (!(f >= 0) || !std::isfinite(f)) throw InputError("sensor bandwidths must be finite and non-negative (Hz)");
  const double gravity = -engine.model()->opt.gravity[2];
  if (r.tilt_reads_lateral_acceleration && !(gravity > 0))
    throw InputError("an inclinometer needs gravity along -z in the model");
  sensor_chain_ = SensorChain(r, period_, gravity);
  if (!(opt.rail_map.error_m >= 0) || !std::isfinite(opt.rail_map.error_m))
    throw InputError::about_fields("{rail_map_error_m} must be a finite non-negative number (m)");
  if (!std::isfinite(opt.rail_map.shift_s))
    throw InputError::about_fields("{rail_map_shift_s} must be a finite number (s)");
  const EngineIndices& x = engine.idx();
  truth_qpos_ = {x.qpos_x, x.qpos_tilt, x.qpos_shoe[0], x.qpos_shoe[1], x.qpos_shoe[2], x.qpos_shoe[3]};
  const mjModel* m = engine.model();
  for (int k = 0; k < 6; ++k)  // slide and hinge joints: one dof each
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_qposadr[j] == truth_qpos_[k]) truth_dof_[k] = m->jnt_dofadr[j];
  delayed_.resize(static_cast<size_t>(std::lround(opt.delay_s / period_)) + 1);
  if (!(opt.actuator_lag_s >= 0)) throw InputError::about_fields("{actuator_lag_s} must be non-negative (s)");
  lag_a_ = opt.actuator_lag_s > 0 ? std::exp(-h / opt.actuator_lag_s) : 0.0;
  for (double b : {opt.noise.bias.accel_mps2, opt.noise.bias.tilt_rad, opt.noise.bias.rate_radps})
    if (!(b >= 0) || !std::isfinite(b)) throw InputError("sensor offsets must be finite and non-negative");
  offsets_ = SensorOffsets::draw(opt.noise.bias, opt.noise.seed);
  if (controller_) controller_->reset();
  install_callback_once();
  std::unique_lock lock(registry_mutex());
  if (!registry().emplace(d, this).second) throw std::logic_error("this mjData already has a controller bound");
  registry_version().fetch_add(1, std::memory_order_release);
}

void ControllerHost::restart(double t) {
  t0_ = t;
  tick_deferred_ = false;
  tick_k_ = 0;
  step_k_ = 0;
  held_.fill(0);
  applied_.fill(0);
  lag_state_.fill(0);
  command_.fill(0);
  step_start_time_ = t;
  ring_ = 0;
  ring_filled_ = false;
  rng_.seed(opt_.noise.seed);
  rng_force_.seed(opt_.noise.seed ^ kForceStream);
  rng_map_.seed(opt_.rail_map.seed ^ kMapStream);
  normal_.reset();
  normal_force_.reset();
  normal_map_.reset();
  sensor_chain_.reset();
  offsets_ = SensorOffsets::draw(opt_.noise.bias, opt_.noise.seed);
  if (controller_) controller_->reset();
}

ControllerHost::~ControllerHost() {
  std::unique_lock lock(registry_mutex());
  registry().erase(d_);
  registry_version().fetch_add(1, std::memory_order_release);
}

int ControllerHost::bound_count() {
  std::shared_lock lock(registry_mutex());
  return static_cast<int>(registry().size());
}

void ControllerHost::capture_tick(const mjData* d) {
  tick_time_ = d->time;
  if (!controller_->uses_truth()) return;
  for (int k = 0; k < 6; ++k) {
    tick_truth_[2 * k] = d->qpos[truth_qpos_[k]];
    tick_truth_[2 * k + 1] = d->qvel[truth_dof_[k]];
  }
  for (int i = 0; i < 4; ++i) {  // the rail at the tick, played back just before
    tick_truth_[12 + i] = rail_now_.x[i];
    tick_truth_[16 + i] = rail_now_.v[i];
  }
}

Measurement ControllerHost::measure(const mjtNum* s) {
  const EngineIndices& x = engine_.idx();
  Measurement y;
  y.t = tick_time_;
  y.a_com = s[x.s_acc_com];  // body-frame x: also reads -g sin(theta)
  y.a_floor = s[x.s_acc_floor];
  y.theta = s[x.s_tilt];
  y.theta_dot = s[x.s_tilt_rate + 1];
  for (int i = 0; i < 4; ++i) y.gap[i] = x.gap_sign[i] * (s[x.s_gap[i]] - x.gap_rest[i]);
  for (int i = 0; i < 4; ++i) y.force[i] = s[x.s_force[i]];
  sensor_chain_.apply(y);  // what each sensor sees, through its bandwidth, before its noise
  offsets_.add_to(y);      // each sensor's offset (the second accelerometer pair shares the first pair's)
  y.a_com_2 = y.a_com;
  y.a_floor_2 = y.a_floor;
  if (opt_.noise.on) {
    y.a_com += sd_accel_ * normal_(rng_);
    y.a_floor += sd_accel_ * normal_(rng_);
    y.theta += sd_tilt_ * normal_(rng_);
    y.theta_dot += sd_rate_ * normal_(rng_);
    for (int i = 0; i < 4; ++i) y.gap[i] += sd_gap_ * normal_(rng_);
    // the adaptation's sensors: a stream of their own, so that the law's noise is unchanged
    for (int i = 0; i < 4; ++i) y.force[i] += sd_force_ * normal_force_(rng_force_);
    y.a_com_2 += sd_accel_ * normal_force_(rng_force_);
    y.a_floor_2 += sd_accel_ * normal_force_(rng_force_);
  }
  if (controller_->uses_truth()) {
    for (int k = 0; k < 12; ++k) y.truth_state[k] = tick_truth_[k];
    for (int k = 0; k < 8; ++k) y.truth_rail[k] = tick_truth_[12 + k];
  }
  if (controller_->uses_rail_map()) {
    // the map at the position the car believes it is at: the rail (or the map's own
    // source) shifted, and the map's own error
    const RailExcitation& map = opt_.rail_map.source ? *opt_.rail_map.source : rail_;
    map.at(tick_time_ + opt_.rail_map.shift_s, rail_map_);
    const double e = opt_.rail_map.error_m, ev = e * 2 * M_PI * 30;  // the rate's error over the rail's 30 Hz band
    for (int i = 0; i < 4; ++i) {
      y.rail_map[i] = rail_map_.x[i] + e * normal_map_(rng_map_);
      y.rail_map[4 + i] = rail_map_.v[i] + ev * normal_map_(rng_map_);
    }
  }
  // measurement delay: the controller sees the sample of delay_ticks ticks ago
  if (delayed_.size() == 1) return y;
  if (!ring_filled_) {
    for (auto& e : delayed_) e = y;
    ring_filled_ = true;
  }
  delayed_[ring_] = y;
  ring_ = (ring_ + 1) % delayed_.size();
  return delayed_[ring_];  // the oldest entry
}

// MuJoCo evaluates this callback before the actuation and the accelerations
// of the forward pass, and computes the acceleration-stage sensors
// (accelerometers, actuator forces) after it; RK4's inner stages skip the
// sensors altogether. At a step start d->sensordata's accelerometers and force
// sensors are therefore those of the previous step, h late, while its position
// and velocity sensors are current: a controller reading them would see its
// accelerometers one physics step late, a delay that grows with the timestep
// (scripts/dev/bench-timestep.sh: LQG's acceleration RMS was 18 % off at 0.5 ms against 50 us).
// The sample at the tick is therefore taken on d itself, with only the stages
// the callback comes before: the measured position and velocity sensors
// (recomputed, for a caller that skipped them), then actuation, acceleration,
// constraint and the measured acceleration sensors with the actuators' force
// acting at tau (the lag's state at the step start, or the command held so far
// when there is no lag) and the rail at tau (set above). MuJoCo redoes those
// stages with the new command once the callback returns, so they leave nothing
// behind; the position and velocity stages are not repeated (a whole forward
// pass on a copy cost a third of the engine's step), and only the sensors a tick
// reads are computed (plugin/tick_sensors.h).
// With RK4 and an actuator lag the tick at a step's start need not sample the
// sensors itself. The force acting at the step's start is the lag's state
// f_s, which no new command moves (the lag is continuous), so MuJoCo's own
// actuation, acceleration and sensor stages after this call compute exactly
// the sample: the car's sensors at the tick, with the force acting there. The
// controller then runs at the step's next call (its second RK4 stage, where
// the sensors are skipped and sensordata still holds the step start's), and
// its command acts from that stage on, as it would have from the start: the
// force of the first stage is f_s either way. The sample's cost (MuJoCo's
// actuation and acceleration stages twice, the sites' kinematics) is saved.
bool ControllerHost::defer_tick(const mjModel* m, bool new_step) const {
  return rk4_ && lag_a_ > 0 && opt_.sample_at_tick && new_step && !(m->opt.disableflags & mjDSBL_SENSOR);
}

const mjData* ControllerHost::sample_sensors(const mjModel* m, mjData* d) {
  const EngineIndices& x = engine_.idx();
  for (int i = 0; i < 4; ++i) d->ctrl[x.act_guide[i]] = lag_a_ > 0 ? lag_state_[i] : command_[i];
  tick_sensors_.sample(m, d);
  return d;
}

void ControllerHost::on_control(const mjModel* m, mjData* d) {
  const EngineIndices& x = engine_.idx();
  const double tau = d->time;
  const double tol = 1e-9 * engine_.timestep();

  // rail playback at the stage time (a pure function of time: idempotent)
  if (tau != rail_time_) {
    rail_.at(tau, rail_now_);
    rail_time_ = tau;
  }
  for (int i = 0; i < 4; ++i) {
    d->ctrl[x.act_rail_x[i]] = rail_now_.x[i];
    d->ctrl[x.act_rail_v[i]] = rail_now_.v[i];
  }

  // sampled-data controller with zero-order hold
  bool step_start = !rk4_ || std::abs(tau - last_call_) <= tol;
  if (tau < last_call_ - tol) {  // time went back (mj_resetData): a new run from here
    restart(tau);
    step_start = true;
  }
  last_call_ = tau;
  // The schedules count ticks and steps from t0_ (an accumulated sum of periods
  // drifts). MuJoCo's time gathers rounding error step by step too: ~1e-9 s after
  // 170 s, where a tolerance of 1e-6 periods once let a tick slip a whole physics
  // step. Step starts are h apart, so a quarter of h tells them apart for any run.
  const double h = engine_.timestep();
  const double slack = 0.25 * h;
  // force limit and first-order lag f' = (cmd - f) / T: the force at the step
  // start, then, at every stage of the step, its exact relaxation towards the
  // step's command, a pure function of the stage time (idempotent), which RK4
  // integrates as the continuous force the design models assume
  const bool new_step = step_start && tau >= t0_ + static_cast<double>(step_k_) * h - slack;
  if (new_step) {
    if (step_k_ > 0 && lag_a_ > 0)
      for (int i = 0; i < 4; ++i) lag_state_[i] = command_[i] + (lag_state_[i] - command_[i]) * lag_a_;
    step_start_time_ = tau;
    while (t0_ + static_cast<double>(step_k_) * h <= tau + slack) ++step_k_;
  }
  const auto hold_command = [&] {  // the step's command: the controller's, within the force limit
    const CarParameters& p = engine_.parameters();
    for (int i = 0; i < 4; ++i) command_[i] = std::clamp(held_[i], -p.u_max[i], p.u_max[i]);
  };
  if (tick_deferred_) {
    // the tick at the step's start, computed now on the sensors MuJoCo computed
    // there (see defer_tick); its command is the step's from this stage on
    tick_deferred_ = false;
    controller_->compute(measure(d->sensordata), held_);
    ++ticks_;
    hold_command();
  }
  bool at_tick_force = false;  // this call's force is the lag's at the step start, whatever the command
  if (controller_ && step_start && tau >= t0_ + static_cast<double>(tick_k_) * period_ - slack) {
    capture_tick(d);
    if (defer_tick(m, new_step)) {
      tick_deferred_ = true;
      at_tick_force = true;
    } else {
      controller_->compute(measure(opt_.sample_at_tick ? sample_sensors(m, d)->sensordata : d->sensordata), held_);
      ++ticks_;
    }
    while (t0_ + static_cast<double>(tick_k_) * period_ <= tau + slack) ++tick_k_;
  }
  if (new_step) hold_command();
  // the factor exp(-(tau - t_s) / T), kept for the repeated stage time; with the
  // lag settled on its command (f_s = u at every shoe, as on a passive car) the
  // force is u + (+-0) whatever the (positive) factor, so none is computed
  if (lag_a_ > 0 && tau - step_start_time_ != relax_dt_ && lag_state_ != command_) {
    relax_dt_ = tau - step_start_time_;
    relax_ = relax_dt_ == 0 ? 1.0 : std::exp(-relax_dt_ / opt_.actuator_lag_s);  // exp(-0) is 1
  }
  const double relax = lag_a_ > 0 ? relax_ : 0.0;
  if (at_tick_force)
    applied_ = lag_state_;
  else
    for (int i = 0; i < 4; ++i) applied_[i] = command_[i] + (lag_state_[i] - command_[i]) * relax;
  for (int i = 0; i < 4; ++i) d->ctrl[x.act_guide[i]] = applied_[i];
}

}  // namespace elevsim
