// The sensor sets in the host: the ideal set leaves the measurement as it was,
// the bandwidths and the inclinometer's coupling in closed form, the noise at
// its density; and --sensors on the command line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "cases/case_options.h"
#include "controllers/instrumentation.h"
#include "plugin/controller_host.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

using test::half_millisecond_car_model;

// commands nothing and keeps every measurement, across resets too
class Readings final : public Controller {
 public:
  std::string name() const override { return "readings"; }
  std::string sensors_used() const override { return "all"; }
  void reset() override {}
  void compute(const Measurement& y, Forces& u) override {
    seen.push_back(y);
    u.fill(0);
  }
  std::vector<Measurement> seen;
};

HostOptions with_set(const std::string& name, bool noise) {
  HostOptions o;
  const SensorSet& s = sensor_set(name);
  static_cast<SensorDensities&>(o.noise) = s.density;
  o.sensors = s.response;
  o.noise.on = noise;
  o.noise.seed = 11;
  return o;
}

std::vector<Measurement> run(const EngineModel& e, const RailExcitation& rail, const HostOptions& o, int steps) {
  DataPtr d = e.make_data();
  Readings c;
  ControllerHost host(e, d.get(), &c, rail, o);
  for (int s = 0; s < steps; ++s) mj_step(e.model(), d.get());
  return c.seen;
}

// the host's ticks on sensors that read what is written into sensordata: the
// accelerometer at the centre of mass a_com (m/s^2), the tilt theta (rad), the rest zero
std::vector<Measurement> held(const EngineModel& e, HostOptions o, double a_com, double theta, int ticks) {
  const auto none = make_rail("none", RailContext{});
  DataPtr d = e.make_data();
  Readings c;
  o.sample_at_tick = false;  // the readings written below, not a forward pass's
  ControllerHost host(e, d.get(), &c, *none, o);
  const EngineIndices& x = e.idx();
  for (int k = 0; k < ticks; ++k) {
    d->time = k / o.control_rate_hz;
    mju_zero(d->sensordata, e.model()->nsensordata);
    d->sensordata[x.s_acc_com] = a_com;
    d->sensordata[x.s_tilt] = theta;
    host.on_control(e.model(), d.get());  // RK4: a step starts where the last call was
    host.on_control(e.model(), d.get());
  }
  return c.seen;
}

void expect_same(const Measurement& a, const Measurement& b, size_t k) {
  ASSERT_EQ(a.t, b.t) << k;
  ASSERT_EQ(a.a_com, b.a_com) << k;
  ASSERT_EQ(a.a_floor, b.a_floor) << k;
  ASSERT_EQ(a.theta, b.theta) << k;
  ASSERT_EQ(a.theta_dot, b.theta_dot) << k;
  ASSERT_EQ(a.a_com_2, b.a_com_2) << k;
  ASSERT_EQ(a.a_floor_2, b.a_floor_2) << k;
  for (int i = 0; i < kShoes; ++i) {
    ASSERT_EQ(a.gap[i], b.gap[i]) << k;
    ASSERT_EQ(a.force[i], b.force[i]) << k;
  }
}

ENGINE_TEST(SensorSetHost, IdealLeavesTheMeasurementAsItWas) {
  // the ideal set against the host's defaults (the earlier code path, no sensor
  // set), noise on, on a white rail: bit for bit
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = test::rail_for(e, 1, 3);
  HostOptions before;
  before.noise.seed = 11;
  const auto a = run(e, *rail, before, 1000), b = run(e, *rail, with_set("ideal", true), 1000);
  ASSERT_EQ(a.size(), 500u);
  ASSERT_EQ(b.size(), a.size());
  for (size_t k = 0; k < a.size(); ++k) expect_same(a[k], b[k], k);
  // noise off, the ideal set reads the engine's sensors themselves, at once
  const auto q = held(e, with_set("ideal", false), 0.3, 1e-4, 3);
  for (const Measurement& y : q) {
    EXPECT_EQ(y.a_com, 0.3);
    EXPECT_EQ(y.theta, 1e-4);
  }
}

ENGINE_TEST(SensorSetHost, OffsetsAreDrawnPerSeedHeldOverTheRunAndAdded) {
  // noise off, no bandwidths: each reading is the sensor's value plus its
  // offset, the same at every tick, the same again for the same
  // seed, another for another seed; the offsets' spread is the set's
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  HostOptions o = with_set("ideal", false);
  o.noise.bias = sensor_set("typical").bias;
  const auto a = held(e, o, 0.3, 1e-4, 4), again = held(e, o, 0.3, 1e-4, 4);
  ASSERT_EQ(a.size(), 4u);
  const double b_com = a[0].a_com - 0.3, b_tilt = a[0].theta - 1e-4;
  EXPECT_NE(b_com, 0.0);
  EXPECT_NE(b_tilt, 0.0);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].a_com, a[0].a_com) << k;
    EXPECT_EQ(a[k].theta, a[0].theta) << k;
    EXPECT_EQ(again[k].a_com, a[k].a_com) << k;
    EXPECT_NE(a[k].a_floor, 0.0) << k;         // its own offset, on a reading of zero
    EXPECT_EQ(a[k].a_com_2, a[k].a_com) << k;  // the second pair shares the first pair's
  }
  // over 400 seeds the offsets' standard deviation is the set's, within 15 %
  double s_com = 0, s_tilt = 0, s_rate = 0;
  const int seeds = 400;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.noise.seed = seed;
    const Measurement y = held(e, o, 0, 0, 1).front();
    s_com += y.a_com * y.a_com, s_tilt += y.theta * y.theta, s_rate += y.theta_dot * y.theta_dot;
  }
  const SensorBias& want = sensor_set("typical").bias;
  EXPECT_NEAR(std::sqrt(s_com / seeds), want.accel_mps2, 0.15 * want.accel_mps2);
  EXPECT_NEAR(std::sqrt(s_tilt / seeds), want.tilt_rad, 0.15 * want.tilt_rad);
  EXPECT_NEAR(std::sqrt(s_rate / seeds), want.rate_radps, 0.15 * want.rate_radps);
  // none: the reading itself
  o.noise.bias = {};
  EXPECT_EQ(held(e, o, 0.3, 1e-4, 1).front().a_com, 0.3);
}

ENGINE_TEST(SensorSetHost, BandwidthsAreTheFirstOrderStepResponse) {
  // a_com held at 0.2 m/s^2 from tick 0: the accelerometers follow 1 - c a^k at
  // their corner, and the tilt (coupling off) stays zero
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  HostOptions o = with_set("typical", false);
  o.sensors.tilt_reads_lateral_acceleration = false;
  const auto y = held(e, o, 0.2, 0.0, 40);
  ASSERT_EQ(y.size(), 40u);
  const double wT = 2 * M_PI * o.sensors.accel_hz / o.control_rate_hz;
  const double a = std::exp(-wT), c = (1 - a) / wT;
  for (size_t k = 0; k < y.size(); ++k) {
    ASSERT_NEAR(y[k].a_com, 0.2 * (1 - c * std::pow(a, k)), 1e-12) << k;
    ASSERT_EQ(y[k].a_com_2, y[k].a_com) << k;  // noise off: the second pair reads the first
    ASSERT_EQ(y[k].theta, 0.0) << k;
  }
}

ENGINE_TEST(SensorSetHost, InclinometerReadsTheLateralAccelerationOverGThroughItsBandwidth) {
  // theta = 0 and a held lateral acceleration a: the accelerometer reads a, and
  // the inclinometer, which reads the direction of gravity, theta - a/g through
  // its low-pass: -(a/g)(1 - c a_f^k), -a/g once settled
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const double g = -e.model()->opt.gravity[2], acc = 0.05;
  for (const char* name : {"typical", "low-cost"}) {
    const HostOptions o = with_set(name, false);
    const auto y = held(e, o, acc, 0.0, 2000);
    const double wT = 2 * M_PI * o.sensors.tilt_hz / o.control_rate_hz;
    const double a = std::exp(-wT), c = (1 - a) / wT;
    for (size_t k = 0; k < y.size(); ++k)
      ASSERT_NEAR(y[k].theta, -acc / g * (1 - c * std::pow(a, k)), 1e-15) << name << " tick " << k;
    EXPECT_NEAR(y.back().theta, -acc / g, 1e-12) << name;  // settled: 5 s at 10 Hz, 2 s at 5 Hz
  }
  // a car tilted at rest: its accelerometer reads -g theta, no lateral
  // acceleration, and the inclinometer reads theta once settled
  const auto tilted = held(e, with_set("typical", false), -g * 2e-4, 2e-4, 1000);
  EXPECT_NEAR(tilted.back().theta, 2e-4, 1e-12);
}

ENGINE_TEST(SensorSetHost, NoiseRmsPerSampleIsTheDensityTimesRootOfHalfTheRate) {
  // the car at rest on straight rails: noise on minus noise off is the noise
  // alone, added after the bandwidths; 10000 samples: 1.4% standard error
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto none = make_rail("none", RailContext{});
  for (const char* name : {"typical", "low-cost"}) {
    const auto n = run(e, *none, with_set(name, true), 20000), q = run(e, *none, with_set(name, false), 20000);
    ASSERT_EQ(n.size(), 10000u);
    const SensorDensities& d = sensor_set(name).density;
    auto rms = [&](double Measurement::*f) {
      double ss = 0;
      for (size_t k = 0; k < n.size(); ++k) ss += std::pow(n[k].*f - q[k].*f, 2);
      return std::sqrt(ss / n.size());
    };
    double ss_gap = 0, ss_force = 0;
    for (size_t k = 0; k < n.size(); ++k) {
      ss_gap += std::pow(n[k].gap[2] - q[k].gap[2], 2);
      ss_force += std::pow(n[k].force[1] - q[k].force[1], 2);
    }
    const double k = std::sqrt(1000.0 / 2);  // f_s = 1 kHz
    EXPECT_NEAR(rms(&Measurement::a_com), d.accel * k, 0.05 * d.accel * k) << name;
    EXPECT_NEAR(rms(&Measurement::a_floor_2), d.accel * k, 0.05 * d.accel * k) << name;
    EXPECT_NEAR(rms(&Measurement::theta), d.tilt * k, 0.05 * d.tilt * k) << name;
    EXPECT_NEAR(rms(&Measurement::theta_dot), d.rate * k, 0.05 * d.rate * k) << name;
    EXPECT_NEAR(std::sqrt(ss_gap / n.size()), d.gap * k, 0.05 * d.gap * k) << name;
    EXPECT_NEAR(std::sqrt(ss_force / n.size()), d.force * k, 0.05 * d.force * k) << name;
  }
}

ENGINE_TEST(SensorSetHost, AResetStartsTheFiltersAtRest) {
  // a run, mj_resetData, the same run again: the same measurements, bit for bit
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto rail = test::rail_for(e, 1, 5);
  DataPtr d = e.make_data();
  Readings c;
  ControllerHost host(e, d.get(), &c, *rail, with_set("low-cost", true));
  for (int s = 0; s < 400; ++s) mj_step(e.model(), d.get());
  mj_resetData(e.model(), d.get());
  for (int s = 0; s < 400; ++s) mj_step(e.model(), d.get());
  ASSERT_EQ(c.seen.size(), 400u);
  for (size_t k = 0; k < 200; ++k) expect_same(c.seen[k], c.seen[200 + k], k);
}

ENGINE_TEST(SensorSetHost, NegativeBandwidthIsRefused) {
  const EngineModel e = EngineModel::load(half_millisecond_car_model());
  const auto none = make_rail("none", RailContext{});
  DataPtr d = e.make_data();
  Readings c;
  HostOptions o = with_set("typical", true);
  o.sensors.gap_hz = -1;
  EXPECT_THROW(ControllerHost(e, d.get(), &c, *none, o), std::exception);
}

using elevsim::cli::Result;

Result elevsim(const std::string& args) { return elevsim::cli::run("" + args); }

using elevsim::cli::scratch;

TEST(CliSensors, AnUnknownSetExitsTwoNamingTheFlagAndWritesNothing) {
  const auto out = scratch("unknown");
  const Result r = elevsim("run --sensors perfect --duration 2 --warmup 1 --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--sensors"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ideal, typical or low-cost"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliSensors, TheSetIsRecordedInTheResults) {
  const auto out = scratch("low_cost");
  const Result r = elevsim("run --controller lqg --sensors low-cost --duration 3 --warmup 1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  const auto& s = m["control"]["sensors"];
  EXPECT_EQ(s["set"], "low-cost");
  EXPECT_EQ(s["density"]["tilt_rad_per_sqrt_hz"].get<double>(), sensor_set("low-cost").density.tilt);
  EXPECT_EQ(s["bandwidth_hz"]["tilt"].get<double>(), sensor_set("low-cost").response.tilt_hz);
  EXPECT_TRUE(s["tilt_reads_lateral_acceleration"].get<bool>());
  EXPECT_EQ(m["control"]["sensor_bias"], "on");
  EXPECT_EQ(s["offset_sd"]["accel_mps2"].get<double>(), sensor_set("low-cost").bias.accel_mps2);
  std::filesystem::remove_all(out);
}

TEST(CliSensors, EveryCommandThatSimulatesAControlledCarDefaultsToTheSameSetWithOffsets) {
  for (const char* command : {"run", "compare", "render", "trip", "benchmark"}) {
    const Result r = elevsim(std::string(command) + " --help");
    ASSERT_EQ(r.status, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find("--sensors TEXT:SET=typical"), std::string::npos) << command << ": " << r.output;
    EXPECT_NE(r.output.find("--sensor-bias TEXT:{on,off}=on"), std::string::npos) << command << ": " << r.output;
  }
  EXPECT_EQ(ControlOptions{}.sensors, "typical");  // a sweep's cases start from these
}

}  // namespace
}  // namespace elevsim
