#include "plugin/controller_host.h"

#include <gtest/gtest.h>

#include <thread>

#include "controllers/passive_controller.h"
#include "plugin/engine_simulation.h"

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

std::unique_ptr<RailExcitation> rail_for(const EngineModel& e, double duration, uint64_t seed) {
  RailContext c;
  c.duration_s = duration;
  c.h = e.parameters().h;
  c.seed = seed;
  return make_rail("white", c);
}

TEST(ControllerHost, TwoSimulationsOnTwoThreadsEqualTheirSerialRuns) {
  const EngineModel light = EngineModel::load(""), heavy = EngineModel::load("", {"heavy"});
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

TEST(ControllerHost, TicksAtTheControlRateWithZeroOrderHold) {
  const EngineModel e = EngineModel::load("");
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  CountingDamper c(1e4);
  ControllerHost host(e, d.get(), &c, *rail, {500.0});  // 2 ms period = 4 physics steps
  const int steps = 400;                                 // 0.2 s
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
}

TEST(ControllerHost, TimeGoingBackRestartsTheSchedule) {
  const EngineModel e = EngineModel::load("");
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  CountingDamper c(1e4);
  ControllerHost host(e, d.get(), &c, *rail);
  for (int s = 0; s < 100; ++s) mj_step(e.model(), d.get());
  mj_resetData(e.model(), d.get());  // back to t = 0
  const long before = c.ticks;
  mj_step(e.model(), d.get());
  EXPECT_EQ(c.ticks, before + 1);
  EXPECT_EQ(c.last_t, 0.0);
}

TEST(ControllerHost, UnboundDataIsLeftAlone) {
  const EngineModel e = EngineModel::load("");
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

TEST(ControllerHost, ControlPeriodMustBeAMultipleOfTheTimestep) {
  const EngineModel e = EngineModel::load("");
  const auto rail = rail_for(e, 2, 1);
  DataPtr d = e.make_data();
  PassiveController p;
  EXPECT_ANY_THROW(ControllerHost(e, d.get(), &p, *rail, {3000.0}));
  EXPECT_ANY_THROW(ControllerHost(e, d.get(), &p, *rail, {700.0}));
}

}  // namespace
}  // namespace elevsim
