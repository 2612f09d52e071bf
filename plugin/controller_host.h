#pragma once
// Hosts a Controller and a rail excitation on one mjData, inside MuJoCo's
// control callback. MuJoCo 2.2.2 has no engine-plugin API, only the global
// mjcb_control, which takes no user pointer and is called several times per
// step (in mj_forward and at each RK4 stage, at times t, t+h/2, t+h/2, t+h).
// So:
//  - the callback is installed once; each call is routed by its mjData* to the
//    host bound to it, and a call for an unbound mjData returns at once;
//  - the rail actuators get x_r(tau), v_r(tau) at the stage time tau, so the
//    rail is a continuous input of the integrator;
//  - the controller ticks at its own rate (zero-order hold), only at the start
//    of a physics step (RK4: a call at the same time as the previous call; the
//    last stage of a step and the next step's mj_forward share that time), and
//    a tick is computed once: repeated calls reuse the held forces;
//  - time may jump back (reset, finite differences): the schedule restarts there.
// Acceleration sensors are computed by MuJoCo after the control callback, so a
// tick sees accelerometers of the previous physics step (one timestep of delay).

#include <mujoco/mujoco.h>

#include "controllers/controller.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace elevsim {

struct HostOptions {
  double control_rate_hz = 1000;  // controller tick rate (Hz); 1/rate must be a multiple of the timestep
};

class ControllerHost {
 public:
  // controller may be null (rail playback only). Binds d; throws if d is bound.
  ControllerHost(const EngineModel& engine, mjData* d, Controller* controller, const RailExcitation& rail,
                 HostOptions opt = {});
  ~ControllerHost();  // unbinds
  ControllerHost(const ControllerHost&) = delete;
  ControllerHost& operator=(const ControllerHost&) = delete;

  long ticks() const { return ticks_; }
  const Forces& held_forces() const { return held_; }
  static int bound_count();  // number of mjData currently bound (for tests)

  void on_control(const mjModel* m, mjData* d);  // called through the router

 private:
  Measurement measure(const mjData* d) const;

  const EngineModel& engine_;
  mjData* d_;
  Controller* controller_;
  const RailExcitation& rail_;
  double period_;
  bool rk4_;
  // sampled-data state of this simulation (not static)
  double next_tick_;
  double last_call_;
  Forces held_{};
  long ticks_ = 0;
  RailSample rail_now_;
};

}  // namespace elevsim
