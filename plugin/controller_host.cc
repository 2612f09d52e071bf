#include "plugin/controller_host.h"

#include <cmath>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <unordered_map>

#include "analysis/input_error.h"

namespace elevsim {

namespace {

std::shared_mutex& registry_mutex() {
  static std::shared_mutex m;
  return m;
}
std::unordered_map<const mjData*, ControllerHost*>& registry() {
  static std::unordered_map<const mjData*, ControllerHost*> r;
  return r;
}

void route_control(const mjModel* m, mjData* d) {
  ControllerHost* host = nullptr;
  {
    std::shared_lock lock(registry_mutex());
    auto it = registry().find(d);
    if (it == registry().end()) return;  // not ours
    host = it->second;
  }
  host->on_control(m, d);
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

ControllerHost::ControllerHost(const EngineModel& engine, mjData* d, Controller* controller,
                               const RailExcitation& rail, HostOptions opt)
    : engine_(engine), d_(d), controller_(controller), rail_(rail) {
  const double h = engine.timestep();
  if (!(opt.control_rate_hz > 0)) throw InputError("--control-rate must be positive (Hz)");
  period_ = 1.0 / opt.control_rate_hz;
  const double ratio = period_ / h;
  if (ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    throw InputError("--control-rate: the control period 1/rate must be a multiple of the timestep " +
                     std::to_string(h) + " s");
  rk4_ = engine.model()->opt.integrator == mjINT_RK4;
  next_tick_ = d->time;
  last_call_ = d->time;
  if (controller_) controller_->reset();
  install_callback_once();
  std::unique_lock lock(registry_mutex());
  if (!registry().emplace(d, this).second) throw std::logic_error("this mjData already has a controller bound");
}

ControllerHost::~ControllerHost() {
  std::unique_lock lock(registry_mutex());
  registry().erase(d_);
}

int ControllerHost::bound_count() {
  std::shared_lock lock(registry_mutex());
  return static_cast<int>(registry().size());
}

Measurement ControllerHost::measure(const mjData* d) const {
  const EngineIndices& x = engine_.idx();
  const mjtNum* s = d->sensordata;
  Measurement y;
  y.t = d->time;
  y.a_com = s[x.s_acc_com];        // body-frame x: also reads -g sin(theta)
  y.a_floor = s[x.s_acc_floor];
  y.theta = s[x.s_tilt];
  y.theta_dot = s[x.s_tilt_rate + 1];
  for (int i = 0; i < 4; ++i) y.gap[i] = x.gap_sign[i] * (s[x.s_gap[i]] - x.gap_rest[i]);
  return y;
}

void ControllerHost::on_control(const mjModel*, mjData* d) {
  const EngineIndices& x = engine_.idx();
  const double tau = d->time;
  const double tol = 1e-9 * engine_.timestep();

  // rail playback at the stage time (a pure function of time: idempotent)
  rail_.at(tau, rail_now_);
  for (int i = 0; i < 4; ++i) {
    d->ctrl[x.act_rail_x[i]] = rail_now_.x[i];
    d->ctrl[x.act_rail_v[i]] = rail_now_.v[i];
  }

  // sampled-data controller with zero-order hold
  bool step_start = !rk4_ || std::abs(tau - last_call_) <= tol;
  if (tau < last_call_ - tol) {  // time went back: restart the schedule here
    next_tick_ = tau;
    step_start = true;
  }
  last_call_ = tau;
  if (controller_ && step_start && tau >= next_tick_ - 1e-6 * period_) {
    controller_->compute(measure(d), held_);
    ++ticks_;
    while (next_tick_ <= tau + 1e-6 * period_) next_tick_ += period_;
  }
  for (int i = 0; i < 4; ++i) d->ctrl[x.act_guide[i]] = held_[i];
}

}  // namespace elevsim
