#include "plugin/controller_host.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "controllers/laws/passive_controller.h"
#include "plugin/engine_simulation.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

// a controller with state, so that a call routed to the wrong simulation shows:
// u_i = -g theta_dot h_i plus a term that counts its own ticks
class CountingDamper final : public Controller {
 public:
  explicit CountingDamper(double gain) : gain_(gain) {}
  std::string name() const override { return "counting-damper"; }
  std::string sensors_used() const override { return "tilt rate gyro"; }
  void reset() override { ticks = 0; }
  void compute(const Measurement& y, Forces& u) override {
    ++ticks;
    const double h[4] = {2.0, -1.5, 2.0, -1.5};
    for (int i = 0; i < 4; ++i) u[i] = -gain_ * y.theta_dot * h[i] - 1e3 * y.gap[i] + 1e-3 * (ticks % 7);
    last_t = y.t;
  }
  long ticks = 0;
  double last_t = -1;

 private:
  double gain_;
};

using test::half_millisecond_car_model;
using test::rail_for;

ENGINE_TEST(ControllerHost, TwoSimulationsOnTwoThreadsEqualTheirSerialRuns) {
  const EngineModel light = EngineModel::load(half_millisecond_car_model()), heavy = EngineModel::load("", {"heavy"});
  const auto rail_a = rail_for(light, 3, 1), rail_b = rail_for(heavy, 3, 2);
  SimulationOptions o;
  o.duration_s = 3;
  auto run = [&](const EngineModel& e, const RailExcitation& r, double gain) {
    CountingDamper c(gain);
    return simulate_engine(e, &c, r, o);
  };
  const Table serial_a = run(light, *rail_a, 4e4), serial_b = run(heavy, *rail_b, 9e4);
  Table par_a, par_b;
  std::thread ta([&] { par_a = run(light, *rail_a, 4e4); });
  std::thread tb([&] { par_b = run(heavy, *rail_b, 9e4); });
  ta.join();
  tb.join();
  EXPECT_EQ(par_a.columns, serial_a.columns);
  EXPECT_EQ(par_b.columns, serial_b.columns);
  EXPECT_NE(serial_a.column("u1"), serial_b.column("u1"));
  EXPECT_EQ(ControllerHost::bound_count(), 0);
}

ENGINE_TEST(ControllerHost, TicksAtTheControlRateWithZeroOrderHold) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  CountingDamper c(1e4);
  HostOptions o;
  o.control_rate_hz = 500;  // 2 ms period = 4 physics steps
  o.actuator_lag_s = 0;     // the held forces go straight to the engine
  ControllerHost host(e, d.get(), &c, *rail, o);
  const int steps = 400;  // 0.2 s
  for (int s = 0; s < steps; ++s) {
    mj_step(e.model(), d.get());
    // within a period the held forces stay; ticks fall on multiples of 2 ms
    EXPECT_NEAR(std::fmod(c.last_t + 1e-12, 0.002), 0.0, 1e-9);
  }
  EXPECT_EQ(c.ticks, steps / 4);
  // calling mj_forward again at the same time does not tick again (idempotent)
  const long before = c.ticks;
  mj_forward(e.model(), d.get());
  mj_forward(e.model(), d.get());
  EXPECT_EQ(c.ticks, before + 1);  // t = 0.2 s is a tick time: the first call ticks, the second holds
  const Forces held = host.held_forces();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d->ctrl[e.idx().act_guide[i]], held[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(host.applied_forces()[i], held[i]);
}

// remembers the time of each tick, and nothing else (long runs)
class TickTimes final : public Controller {
 public:
  std::string name() const override { return "tick-times"; }
  std::string sensors_used() const override { return "none"; }
  void reset() override { t.clear(); }
  void compute(const Measurement& y, Forces& u) override {
    t.push_back(y.t);
    u.fill(0);
  }
  std::vector<double> t;
};

ENGINE_TEST(ControllerHost, TicksStayOnTheControlGridOverLongRuns) {
  // MuJoCo's time and the tick schedule each gather rounding error step by step;
  // over minutes that error outgrows a tolerance tied to it, and a tick fired a
  // physics step late: an extra half-millisecond delay from then on
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto none = make_rail("none", RailContext{});
  DataPtr d = e.make_data();
  TickTimes c;
  HostOptions o;
  o.noise.on = false;
  ControllerHost host(e, d.get(), &c, *none, o);
  const long steps = 2 * 300000;  // 300 s
  for (long s = 0; s < steps; ++s) mj_step(e.model(), d.get());
  ASSERT_EQ(c.t.size(), 300000u);
  long off_grid = 0;
  for (size_t k = 0; k < c.t.size(); ++k)
    if (std::abs(c.t[k] - 1e-3 * static_cast<double>(k)) > 1e-4) ++off_grid;  // 1e-4 s: a fifth of a physics step
  EXPECT_EQ(off_grid, 0) << "first tick off the grid at t = " << [&] {
    for (size_t k = 0; k < c.t.size(); ++k)
      if (std::abs(c.t[k] - 1e-3 * static_cast<double>(k)) > 1e-4) return c.t[k];
    return -1.0;
  }();
}

ENGINE_TEST(ControllerHost, TimeGoingBackRestartsTheSchedule) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  CountingDamper c(1e4);
  ControllerHost host(e, d.get(), &c, *rail);
  for (int s = 0; s < 100; ++s) mj_step(e.model(), d.get());
  mj_resetData(e.model(), d.get());  // back to t = 0
  mj_step(e.model(), d.get());
  EXPECT_EQ(c.ticks, 1);  // the controller was reset, then ticked at t = 0
  EXPECT_EQ(c.last_t, 0.0);
}

ENGINE_TEST(ControllerHost, ARunAfterAResetRepeatsTheFirstExactly) {
  // sensor noise, the 5 ms lag and a delay: all of the host's state restarts
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  CountingDamper c(1e4);
  HostOptions o;
  o.delay_s = 0.002;
  ControllerHost host(e, d.get(), &c, *rail, o);
  auto record = [&] {
    std::vector<double> u;
    for (int s = 0; s < 600; ++s) {
      mj_step(e.model(), d.get());
      u.push_back(host.applied_forces()[0]);
      u.push_back(d->qpos[e.idx().qpos_x]);
    }
    return u;
  };
  const std::vector<double> first = record();
  mj_resetData(e.model(), d.get());
  const std::vector<double> second = record();
  EXPECT_EQ(first, second);
  EXPECT_NE(first[2 * 300], 0.0);  // the controller did act
}

ENGINE_TEST(ControllerHost, UnboundDataIsLeftAlone) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  DataPtr bound = e.make_data(), other = e.make_data();
  PassiveController p;
  ControllerHost host(e, bound.get(), &p, *rail);
  other->ctrl[e.idx().act_rail_x[0]] = 1.25e-3;
  mj_step(e.model(), other.get());
  EXPECT_EQ(other->ctrl[e.idx().act_rail_x[0]], 1.25e-3);  // not overwritten by the rail playback
  mj_step(e.model(), bound.get());
  RailSample r;
  rail->at(bound->time, r);  // last stage of the step is at the new time
  EXPECT_EQ(bound->ctrl[e.idx().act_rail_x[0]], r.x[0]);
  EXPECT_THROW(ControllerHost(e, bound.get(), &p, *rail), std::logic_error);
}

ENGINE_TEST(ControllerHost, ControlPeriodMustBeAMultipleOfTheTimestep) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  PassiveController p;
  for (double rate_hz : {3000.0, 700.0}) {
    HostOptions o;
    o.control_rate_hz = rate_hz;
    EXPECT_ANY_THROW(ControllerHost(e, d.get(), &p, *rail, o)) << rate_hz;
  }
}

// a controller that commands a fixed force and remembers what it saw
class Recorder final : public Controller {
 public:
  explicit Recorder(double force, bool truth = false, bool map = false) : force_(force), truth_(truth), map_(map) {}
  std::string name() const override { return "recorder"; }
  std::string sensors_used() const override { return "all"; }
  bool uses_truth() const override { return truth_; }
  bool uses_rail_map() const override { return map_; }
  void reset() override { seen.clear(); }
  void compute(const Measurement& y, Forces& u) override {
    seen.push_back(y);
    u.fill(force_);
  }
  std::vector<Measurement> seen;

 private:
  double force_;
  bool truth_, map_;
};

HostOptions quiet_host() {
  HostOptions o;
  o.noise.on = false;
  o.actuator_lag_s = 0;
  return o;
}

ENGINE_TEST(ControllerHost, ForceSensorsReadTheForceActingAtTheTick) {
  // a 100 N step through the 5 ms lag, f(t) = 100 (1 - exp(-t / T)): the tick at
  // t_k reads f(t_k), the force acting at that instant, before its own command
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 1, 1);
  DataPtr d = e.make_data();
  Recorder c(100.0);
  HostOptions o = quiet_host();
  o.actuator_lag_s = 0.005;
  ControllerHost host(e, d.get(), &c, *rail, o);
  for (int s = 0; s < 40; ++s) mj_step(e.model(), d.get());
  ASSERT_EQ(c.seen.size(), static_cast<size_t>(std::lround(40 * e.timestep() / 1e-3)));
  for (size_t k = 0; k < c.seen.size(); ++k)
    EXPECT_NEAR(c.seen[k].force[2], 100.0 * (1 - std::exp(-c.seen[k].t / 0.005)), 1e-9) << k;
  EXPECT_GT(c.seen.back().force[2], 50.0);                // the lag's rise, seen
  EXPECT_EQ(c.seen.back().a_com_2, c.seen.back().a_com);  // noise off: the second pair reads the first
}

ENGINE_TEST(ControllerHost, ActuatorLagIsTheFirstOrderStepResponse) {
  // the force MuJoCo integrates is the lag's exact response at every RK4 stage;
  // after step s the last stage was at t = (s + 1) h
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 1, 1);
  DataPtr d = e.make_data();
  Recorder c(100.0);  // a 100 N step at t = 0
  HostOptions o = quiet_host();
  o.actuator_lag_s = 0.005;
  ControllerHost host(e, d.get(), &c, *rail, o);
  const double h = e.timestep();
  for (int s = 0; s < 40; ++s) {
    mj_step(e.model(), d.get());
    const double expected = 100.0 * (1 - std::exp(-(s + 1) * h / 0.005));
    ASSERT_NEAR(host.applied_forces()[0], expected, 1e-9) << "step " << s;
    ASSERT_NEAR(d->actuator_force[e.idx().act_guide[0]], expected, 1e-9);
  }
}

ENGINE_TEST(ControllerHost, AccelerometersReadTheAccelerationAtTheTick) {
  // MuJoCo computes its accelerometers after the control callback; the host's
  // sample must still be the acceleration at the tick, not the step before's.
  // The recorder of a run (mj_step's own sensors at each step start) is the
  // independent reading: passive car, no force, no noise, so both see the same car.
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  Recorder c(0.0);
  ControllerHost host(e, d.get(), &c, *rail, quiet_host());
  const EngineIndices& x = e.idx();
  const int steps_per_tick = static_cast<int>(std::lround(1e-3 / e.timestep()));
  std::vector<double> a_com, a_floor;  // at each step start
  for (int s = 0; s < 2000; ++s) {
    mj_step(e.model(), d.get());  // forward at s h: sensors at s h, then integrate
    if (s % steps_per_tick == 0) {
      a_com.push_back(d->sensordata[x.s_acc_com]);
      a_floor.push_back(d->sensordata[x.s_acc_floor]);
    }
  }
  ASSERT_EQ(c.seen.size(), a_com.size());
  double largest = 0;
  for (size_t k = 1; k < c.seen.size(); ++k) {
    EXPECT_NEAR(c.seen[k].a_com, a_com[k], 1e-12 + 1e-9 * std::abs(a_com[k])) << k;
    EXPECT_NEAR(c.seen[k].a_floor, a_floor[k], 1e-12 + 1e-9 * std::abs(a_floor[k])) << k;
    largest = std::max(largest, std::abs(a_com[k]));
  }
  EXPECT_GT(largest, 1e-3);  // the rail did move the car
}

ENGINE_TEST(ControllerHost, CommandsAreLimitedToTheActuatorRating) {
  const EngineModel e = EngineModel::load("", {"light", 0, 0, 120.0});  // --force-limit 120
  EXPECT_EQ(e.parameters().u_max[2], 120.0);
  const auto rail = rail_for(e, 1, 1);
  DataPtr d = e.make_data();
  Recorder c(-500.0);
  ControllerHost host(e, d.get(), &c, *rail, quiet_host());
  for (int s = 0; s < 4; ++s) mj_step(e.model(), d.get());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d->actuator_force[e.idx().act_guide[i]], -120.0);
  EXPECT_EQ(host.held_forces()[0], -500.0);
}

ENGINE_TEST(ControllerHost, MeasurementDelayIsWholeControlPeriods) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 1, 1);
  DataPtr d = e.make_data();
  Recorder c(0.0, true);
  HostOptions o = quiet_host();
  o.delay_s = 0.003;  // three ticks at 1 kHz
  ControllerHost host(e, d.get(), &c, *rail, o);
  EXPECT_EQ(host.delay_ticks(), 3);
  for (int s = 0; s < 200; ++s) mj_step(e.model(), d.get());
  ASSERT_EQ(c.seen.size(), 100u);
  for (size_t k = 3; k < c.seen.size(); ++k) {
    EXPECT_NEAR(c.seen[k].t, 1e-3 * (k - 3), 1e-12);
    RailSample r;
    rail->at(c.seen[k].t, r);
    EXPECT_NEAR(c.seen[k].truth_rail[0], r.x[0], 1e-15);
  }
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(c.seen[k].t, 0.0);  // before the buffer fills: the first sample
}

ENGINE_TEST(ControllerHost, TruthIsTheEngineStateOnlyForAReference) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 1, 1);
  DataPtr d = e.make_data();
  Recorder oracle(0.0, true);
  ControllerHost host(e, d.get(), &oracle, *rail, quiet_host());
  for (int s = 0; s < 201; ++s) mj_step(e.model(), d.get());
  // the last tick (t = 0.1 s) read the state at the start of step 200
  const Measurement& y = oracle.seen.back();
  EXPECT_NEAR(y.t, 0.1, 1e-12);
  EXPECT_NE(y.truth_state[0], 0.0);
  EXPECT_NE(y.truth_state[9], 0.0);  // x_3'
  DataPtr d2 = e.make_data();
  Recorder plain(0.0, false);
  {
    ControllerHost h2(e, d2.get(), &plain, *rail, quiet_host());
    for (int s = 0; s < 201; ++s) mj_step(e.model(), d2.get());
  }
  for (double v : plain.seen.back().truth_state) EXPECT_EQ(v, 0.0);
  // same rail, no forces: both runs are the same trajectory
  EXPECT_EQ(y.theta, plain.seen.back().theta);
  EXPECT_NEAR(y.truth_state[2], y.theta, 1e-15);  // quiet tilt sensor reads the joint angle
}

ENGINE_TEST(ControllerHost, RailMapIsTheRailShiftedWithItsOwnErrorAndOnlyForAMapUser) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = rail_for(e, 2, 1);
  auto run = [&](bool map, double shift_s, double error_m, uint64_t seed, bool sensor_noise = false) {
    DataPtr d = e.make_data();
    Recorder c(0.0, false, map);
    HostOptions o = quiet_host();
    o.noise.on = sensor_noise;
    o.rail_map = {shift_s, error_m, seed};
    ControllerHost host(e, d.get(), &c, *rail, o);
    for (int s = 0; s < 2001; ++s) mj_step(e.model(), d.get());
    return c.seen;  // 1001 ticks, t = 0 .. 1 s
  };
  // exact and shifted maps: the rail itself, at t and at t + shift
  for (double shift : {0.0, 0.004}) {
    const auto seen = run(true, shift, 0, 1);
    ASSERT_EQ(seen.size(), 1001u);
    for (const Measurement& y : seen) {
      RailSample r;
      rail->at(y.t + shift, r);
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(y.rail_map[i], r.x[i]);
        EXPECT_EQ(y.rail_map[4 + i], r.v[i]);
      }
    }
  }
  // the map's own error: white, 2e-5 m RMS (and 2e-5 * 2 pi 30 m/s on the rate), seeded
  const double err = 2e-5;
  const auto noisy = run(true, 0, err, 1), again = run(true, 0, err, 1), other = run(true, 0, err, 2);
  double sx = 0, sv = 0;
  long n = 0;
  for (const Measurement& y : noisy) {
    RailSample r;
    rail->at(y.t, r);
    for (int i = 0; i < 4; ++i, ++n) {
      sx += std::pow(y.rail_map[i] - r.x[i], 2);
      sv += std::pow(y.rail_map[4 + i] - r.v[i], 2);
    }
  }
  EXPECT_NEAR(std::sqrt(sx / n), err, 0.05 * err);  // 4004 samples: the RMS to about 1%
  EXPECT_NEAR(std::sqrt(sv / n), err * 2 * M_PI * 30, 0.05 * err * 2 * M_PI * 30);
  for (size_t k = 0; k < noisy.size(); ++k) EXPECT_EQ(noisy[k].rail_map, again[k].rail_map);
  EXPECT_NE(noisy[500].rail_map[0], other[500].rail_map[0]);
  // a controller without a map sees none, and the map's errors leave the other sensors' noise alone
  const auto plain = run(false, 0.004, err, 1, true), mapped = run(true, 0.004, err, 1, true);
  for (const Measurement& y : plain)
    for (double v : y.rail_map) EXPECT_EQ(v, 0.0);
  EXPECT_NE(plain.back().gap, noisy.back().gap);  // the sensor noise is on here
  for (size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(plain[k].gap, mapped[k].gap);
    EXPECT_EQ(plain[k].a_com, mapped[k].a_com);
    EXPECT_EQ(plain[k].force, mapped[k].force);
  }
  // bad options are refused
  DataPtr d = e.make_data();
  Recorder c(0.0, false, true);
  HostOptions bad = quiet_host();
  bad.rail_map.error_m = -1e-5;
  EXPECT_THROW(ControllerHost(e, d.get(), &c, *rail, bad), std::exception);
}

ENGINE_TEST(ControllerHost, SensorNoiseHasTheDocumentedDensityAndIsSeeded) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto none = make_rail("none", RailContext{});
  auto run = [&](uint64_t seed, bool on) {
    DataPtr d = e.make_data();
    Recorder c(0.0);
    HostOptions o;
    o.noise.on = on;
    o.noise.seed = seed;
    ControllerHost host(e, d.get(), &c, *none, o);
    for (int s = 0; s < 20000; ++s) mj_step(e.model(), d.get());
    return c.seen;
  };
  const auto a = run(5, true), b = run(5, true), c = run(6, true), q = run(5, false);
  ASSERT_EQ(a.size(), 10000u);
  double ss_acc = 0, ss_gap = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].a_com, b[k].a_com);  // same seed, same noise
    ss_acc += std::pow(a[k].a_com - q[k].a_com, 2);
    ss_gap += std::pow(a[k].gap[1] - q[k].gap[1], 2);
  }
  EXPECT_NE(a[10].a_com, c[10].a_com);
  // std of one sample = density sqrt(fc / 2); 10000 samples: 1.4% standard error
  const SensorNoise n;
  EXPECT_NEAR(std::sqrt(ss_acc / a.size()), n.accel * std::sqrt(500.0), 0.05 * n.accel * std::sqrt(500.0));
  EXPECT_NEAR(std::sqrt(ss_gap / a.size()), n.gap * std::sqrt(500.0), 0.05 * n.gap * std::sqrt(500.0));
}

}  // namespace
}  // namespace elevsim
