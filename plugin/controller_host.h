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
//  - time may jump back (mj_resetData): that starts a new run there, with the
//    controller reset, the lag at rest, the delay line empty and the noise
//    streams from their seeds, so the run repeats the first exactly. (So a
//    bound mjData is not the one to take finite differences on.)
// Acceleration sensors (and the actuator force sensors) are computed by MuJoCo
// after the control callback, and RK4's inner stages skip the sensors, so
// d->sensordata holds the previous step's values of those at a tick. A tick
// therefore reads the sensors at the tick's state, rail and acting force: what
// the car's sensors read at that instant, whatever the timestep. With RK4 and
// an actuator lag (the default) the force acting at a step's start does not
// depend on the new command, so MuJoCo's own stages after the step's first
// call compute exactly that sample, and the controller runs at the step's
// second call (defer_tick in the .cc); otherwise the tick computes the
// sensors it reads on d itself (plugin/tick_sensors.h).
//
// What a real car adds, all per mjData (no shared state):
//  - sensor noise: white Gaussian, given as a one-sided density; the standard
//    deviation of one sample at control rate fc is density * sqrt(fc / 2);
//  - the sensors' bandwidths (a sensor set's SensorResponse): a first-order
//    low-pass per sensor on what it sees, before its noise, advanced once per
//    tick (FirstOrderLowPass); with the coupling on, the tilt sensor is an
//    inclinometer that reads theta - a_lat / g through its low-pass, a_lat the
//    car's lateral acceleration at the centre of mass (from the accelerometer's
//    true reading). None of it for a
//    SensorResponse{} (the `ideal` set): the measurement is then as before;
//  - sensor offsets (SensorNoise::bias): each accelerometer's, the tilt
//    sensor's and the gyro's zero offset, constant over a run, drawn at each
//    restart from the noise seed's own stream and added with the noise;
//  - a measurement delay of whole control periods (a ring buffer);
//  - the force limit (the model's forcerange) on the command, then a first-order
//    actuator lag tau, f' = (u - f) / tau, by its exact solution: at each stage
//    time t_s + c h of a step MuJoCo gets u + (f_s - u) exp(-c h / tau), and the
//    step start advances f_{s+1} = a f_s + (1 - a) u, a = exp(-h / tau); so the
//    integrator sees the continuous force, as the design models assume.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "controllers/controller.h"
#include "controllers/instrumentation.h"
#include "controllers/sensor_chain.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"
#include "plugin/tick_sensors.h"

namespace elevsim {

// the noise the host adds to the car's sensors: the densities of
// controllers/instrumentation.h (the force sensors on a random stream of their own)
struct SensorNoise : SensorDensities {
  bool on = true;
  uint64_t seed = 1;  // same seed, same noise (and the same offsets)
  SensorBias bias;    // the offsets' standard deviations, drawn once per run; {}: none
};

// a rail map, for a controller that uses one: the rail recorded on an earlier run
// and looked up at the car's position. Its errors: the position registration,
// as a time (s; at v m/s it is v times that in metres), and the map's own error
// (white, RMS per control sample, in m and, scaled by the rail's rate, m/s).
// A source of its own (a map learned on an earlier trip, registered by height
// along this trip) replaces the played rail; the shift and error still apply to it.
struct RailMapOptions {
  double shift_s = 0.001;  // 4 mm at 4 m/s
  double error_m = 2e-5;   // about 10% of the default rail's 1.9e-4 m RMS
  uint64_t seed = 1;
  const RailExcitation* source = nullptr;  // the map read at t + shift_s; null: the rail played back
};

struct HostOptions {
  double control_rate_hz = 1000;  // controller tick rate (Hz); 1/rate must be a multiple of the timestep
  SensorNoise noise;
  double delay_s = 0;                             // measurement delay (s), whole control periods
  double actuator_lag_s = kDefaultActuatorLag_s;  // first-order actuator time constant (s); 0: none
  RailMapOptions rail_map;
  SensorResponse sensors;  // the sensors' bandwidths and the inclinometer's coupling; {}: none
  // true: every sensor read from a forward pass at the tick (what a car's sensors
  // read then); false: d->sensordata as MuJoCo left it (its accelerometers and
  // force sensors a step late), for tests that write sensordata themselves
  bool sample_at_tick = true;
};

// the host's timing, checked before any work (cases/case_options'
// check_control_rate) and again by the host: a positive rate whose period is a
// whole number of engine timesteps, a non-negative delay of whole periods; an
// InputError naming the field otherwise
void check_host_timing(double control_rate_hz, double delay_s, double timestep_s);

class ControllerHost {
 public:
  // controller may be null (rail playback only). Binds d; throws if d is bound.
  ControllerHost(const EngineModel& engine, mjData* d, Controller* controller, const RailExcitation& rail,
                 HostOptions opt = {});
  ~ControllerHost();  // unbinds
  ControllerHost(const ControllerHost&) = delete;
  ControllerHost& operator=(const ControllerHost&) = delete;

  long ticks() const { return ticks_; }
  const Forces& held_forces() const { return held_; }  // the controller's command (N)
  // after limit and lag, as last given to MuJoCo (N): at the step's last RK4 stage, t + h, after mj_step
  const Forces& applied_forces() const { return applied_; }
  int delay_ticks() const { return static_cast<int>(delayed_.size()) - 1; }
  static int bound_count();  // number of mjData currently bound (for tests)

  void on_control(const mjModel* m, mjData* d);  // called through the router

 private:
  // the tick's time, and the truth a controller that uses it reads, at the tick
  void capture_tick(const mjData* d);
  // the measurement of the tick captured last, from the sensors in sensordata
  Measurement measure(const mjtNum* sensordata);
  // true: the tick at this step start is computed at the step's next call, on
  // the sensors MuJoCo computes after this one (see the .cc)
  bool defer_tick(const mjModel* m, bool new_step) const;
  // the engine's sensors at the tick instant, on d (see sample_sensors in the .cc)
  const mjData* sample_sensors(const mjModel* m, mjData* d);
  void restart(double t);

  const EngineModel& engine_;
  mjData* d_;
  Controller* controller_;
  const RailExcitation& rail_;
  double period_;
  bool rk4_;
  // sampled-data state of this simulation (not static)
  double t0_;        // the schedules' origin (the run's start)
  long tick_k_ = 0;  // the next control tick is at t0_ + tick_k_ period_
  double last_call_;
  Forces held_{};
  long ticks_ = 0;
  RailSample rail_now_;
  // what a real car adds
  HostOptions opt_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::normal_distribution<double> normal_force_{0.0, 1.0};  // its own: a distribution caches a draw
  std::mt19937_64 rng_force_;                                // the force sensors' noise: a stream of its own
  std::mt19937_64 rng_map_;                                  // the rail map's error: another
  std::normal_distribution<double> normal_map_{0.0, 1.0};
  RailSample rail_map_;
  double sd_accel_ = 0, sd_tilt_ = 0, sd_rate_ = 0, sd_gap_ = 0, sd_force_ = 0;  // per-sample noise (SI)
  // the inclinometer's coupling and the sensors' low-passes (the second
  // accelerometers read the first ones' filtered signal, with noise of their own)
  SensorChain sensor_chain_;
  SensorOffsets offsets_;             // this run's sensor offsets, drawn again at each restart
  std::vector<Measurement> delayed_;  // ring buffer, delay_ticks + 1 entries
  size_t ring_ = 0;
  bool ring_filled_ = false;
  double lag_a_ = 0;            // exp(-h / tau)
  Forces lag_state_{};          // the lag's force f at the start of the step (N)
  Forces command_{};            // the command the force relaxes to over the step, limited (N)
  double step_start_time_ = 0;  // the step's start (s)
  long step_k_ = 0;             // the next physics-step start is at t0_ + step_k_ h
  Forces applied_{};
  std::array<int, 6> truth_qpos_{}, truth_dof_{};  // x_c, theta, x_1..x_4
  // RK4 calls twice at each of two times a step (the two middle stages, and the
  // last stage and the next step's start): the rail and the lag's relaxation of
  // the last call's time are kept, pure functions of it
  double rail_time_ = std::numeric_limits<double>::quiet_NaN();  // the time rail_now_ was played at (s)
  double relax_dt_ = std::numeric_limits<double>::quiet_NaN();   // tau - step start of relax_ (s)
  double relax_ = 1;                                             // exp(-relax_dt_ / lag)
  TickSensors tick_sensors_;
  bool tick_deferred_ = false;           // a tick waits for the step's next call (defer_tick)
  double tick_time_ = 0;                 // the last tick's time (s)
  std::array<double, 20> tick_truth_{};  // at it, for a controller that uses the truth: state, rail x, rail v
};

}  // namespace elevsim
